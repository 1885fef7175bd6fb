//! # candela
//!
//! Composable WGSL lighting modules for wgpu, after the lecture *Computer Graphics: Lighting I*:
//! colours, ambient, Lambert diffuse, Phong and Blinn-Phong specular, the normal matrix, materials
//! and light properties, and parametric surfaces with analytic normals; and light casters
//! (directional, point and spot lights, the lecture family's and the physically based falloff)
//! summed over a scene's lights, specialised per scene (`candela::lights`) or read from a buffer
//! (`candela::light_list`).
//!
//! - The WGSL modules are the product ([`MODULES`]): register them with naga_oil
//!   ([`register`]) and `#import candela::phong::shade` in your own shaders, or compose a shader
//!   with [`Shaders`] and take its validated `naga::Module` or WGSL text.
//! - [`reference`](mod@reference) is the f64 twin of every public WGSL function, the truth they are measured
//!   against; [`accuracy`] gives each function's error bound from WGSL's accuracy rules.
//! - [`lights`] describes a scene's light sources, checks them, and gives the buffers of both
//!   light lists.
//! - [`Material`] and [`Light`] (and the rest of [`layout`]) are the uniform-buffer layouts,
//!   each declared once with its f64 twin ([`layout::DMaterial`]);
//!   [`material_table`] is the lecture's table; [`variant`] and [`pipelines`] compile for each
//!   scene only what it uses, with the shader defs of [`defs`] (which also holds the choices
//!   they encode: the numeric path, the lobe and terms, the light counts); [`stages`] rebuilds the
//!   lecture's earlier steps from the one final model.
//!
//! That is the core, and all a shader library needs: it depends on naga, naga_oil, glam,
//! encase, bytemuck and thiserror, not on wgpu. The rest is opt-in, by feature:
//!
//! | feature | adds |
//! |---|---|
//! | `gpu` | `candela::gpu`, which runs any WGSL function once per input element on a GPU (wgpu 30), so you can test your own shaders the same way, and `candela::verify`, candela's own GPU-against-twin sweep |
//! | `lang` | `candela::lang`: a composed shader in GLSL, SPIR-V, MSL or HLSL, through naga's back ends |
//! | `wesl` | `candela::wesl`: the modules as a WESL package for the `wesl` compiler, the converter that generates it, and kernels composed by wesl in `candela::gpu` |
//!
//! The programs built on the library are crates of their own in its repository, so that the
//! library compiles none of their dependencies: `candela-render` (the lecture's scenes, their
//! renderer and CPU probe, and the example viewers), `candela-bench` (run time against error for
//! every variant, with its plot) and `candela-cli` (the `candela` program).
//!
//! ```
//! let mut shaders = candela::Shaders::new()?;
//! let composed = shaders.compose("lit.wgsl", r#"
//! #import candela::phong::shade
//! #import candela::material::{Material, Light}
//!
//! @group(0) @binding(0) var<uniform> material: Material;
//! @group(0) @binding(1) var<uniform> light: Light;
//! @group(0) @binding(2) var<uniform> view_pos: vec3<f32>;
//!
//! @fragment
//! fn fs_main(@location(0) world_pos: vec3<f32>, @location(1) normal: vec3<f32>) -> @location(0) vec4<f32> {
//!     return vec4<f32>(shade(material, light, normal, world_pos, view_pos), 1.0);
//! }
//! "#, &[])?;
//! assert!(composed.wgsl.contains("fn fs_main"));
//! # Ok::<(), candela::Error>(())
//! ```

#![warn(missing_docs)]

// `crate::functions` (each WGSL module's twins, bounds and cases) and the macros that list them,
// written by the build script from `wgsl/` and `src/functions/`.
include!(concat!(env!("OUT_DIR"), "/functions.rs"));

pub mod accuracy;
#[cfg(feature = "browser")]
pub mod browser;
mod compose;
pub mod cost;
pub mod defs;
mod error;
#[cfg(feature = "gpu")]
pub mod gpu;
#[cfg(feature = "lang")]
pub mod lang;
pub mod layout;
pub mod lights;
pub mod material_table;
mod modules;
pub mod pipelines;
pub mod reference;
pub mod stages;
pub mod variant;
#[cfg(feature = "gpu")]
pub mod verify;
#[cfg(feature = "wesl")]
pub mod wesl;

pub use compose::{Composed, Shaders, compact, parse_def, undecorate, validate};
pub use error::Error;
pub use layout::{Light, Material, phase, phase_angle};
pub use modules::{Item, MODULES, Module, find as find_module, items, register};
pub use naga_oil::compose::ShaderDefValue;

/// The README's code compiles.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
