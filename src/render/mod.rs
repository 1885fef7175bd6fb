//! Drawing the lecture's scenes with the pipeline shaders: meshes, an orbit camera, the scenes
//! themselves (and those lit by light sources), a renderer for windows and offscreen targets,
//! and a CPU probe that says what colour a pixel must have.

pub mod camera;
pub mod lecture;
pub mod light_scenes;
pub mod mesh;
pub mod probe;
mod renderer;
mod sources;

pub use renderer::{
    DEPTH_FORMAT, Image, OFFSCREEN_FORMAT, Renderer, Viewport, read_texture, render,
};
