//! Drawing the lecture's scenes with candela's pipeline shaders: meshes, an orbit camera, the
//! scenes themselves (and those lit by light sources), a renderer for windows and offscreen
//! targets, and a CPU probe that says what colour a pixel must have.
//!
//! The library opens no window: it draws into any wgpu texture view, and [`render`] draws a
//! scene offscreen and reads it back. The example viewers (one per lecture scene, `cargo run
//! --release --example colors`) add the window, the panel and the screenshot path.
//!
//! ```no_run
//! use candela_render::{OFFSCREEN_FORMAT, Renderer, lecture, render};
//! let gpu = candela::gpu::Gpu::new()?;
//! let mut renderer = Renderer::new(gpu.device(), OFFSCREEN_FORMAT)?;
//! let image = render(&gpu, &mut renderer, &lecture::colors(), 320, 240)?;
//! assert_eq!(image.rgba.len(), 320 * 240 * 4);
//! # Ok::<(), candela::Error>(())
//! ```

#![warn(missing_docs)]

pub mod camera;
pub mod lecture;
pub mod light_scenes;
pub mod mesh;
pub mod probe;
mod renderer;
mod sources;
pub mod web;

pub use renderer::{
    DEPTH_FORMAT, Image, OFFSCREEN_FORMAT, Renderer, Viewport, read_texture, render,
};
