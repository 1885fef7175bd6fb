//! The uniform-buffer layouts of candela's WGSL structs, byte for byte as naga lays them out:
//! one file per WGSL module that declares them (`material.rs` for `candela::material`,
//! `scene.rs` for `candela::scene`). Upload with `bytemuck::bytes_of`.

mod material;
mod scene;

pub use material::{Light, Material};
pub use scene::{Camera, Model, Wave, phase, phase_angle};
