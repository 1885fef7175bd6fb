//! The uniform-buffer layouts of candela's WGSL structs, byte for byte as naga lays them out:
//! one file per WGSL module that declares them (`material.rs` for `candela::material`,
//! `scene.rs` for `candela::scene`, `point.rs` for `candela::point`, ...). Upload with
//! `bytemuck::bytes_of`, or for the light lists with their `to_bytes`, `storage_bytes` and
//! `uniform_bytes`.

mod directional;
mod light_list;
mod lights;
mod material;
mod point;
mod scene;
mod spot;

pub use directional::DirectionalLight;
pub use light_list::{DEFAULT_LIGHT_LIST_CAPACITY, LightList, LightListHeader, PackedLight};
pub use lights::{LIGHTS_HEADER, Lights};
pub use material::{Light, Material};
pub use point::PointLight;
pub use scene::{Camera, Model, Wave, phase, phase_angle};
pub use spot::SpotLight;

/// WebGPU's default `maxUniformBufferBindingSize`, 64 KiB: the largest uniform binding a device
/// created with the default limits (`wgpu::Limits::default()`, every browser's baseline)
/// accepts. candela refuses to compose its own uniforms beyond it
/// ([`crate::Error::UniformTooLarge`]); the storage light list (`candela::light_list`) has no
/// such bound.
pub const MAX_UNIFORM_BINDING_SIZE: u64 = 65_536;

pub(crate) fn to_f64(v: [f32; 3]) -> glam::DVec3 {
    glam::Vec3::from(v).as_dvec3()
}

pub(crate) fn to_f32(v: glam::DVec3) -> [f32; 3] {
    v.as_vec3().into()
}
