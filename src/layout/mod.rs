//! The uniform-buffer layouts of candela's WGSL structs, byte for byte as naga lays them out:
//! one file per WGSL module that declares them (`material.rs` for `candela::material`,
//! `scene.rs` for `candela::scene`, `point.rs` for `candela::point`, ...). Each struct is
//! declared once, with its f64 twin beside it (`DMaterial` for `Material`, as glam names
//! `DVec3` for `Vec3`); upload a struct's `to_bytes`, or for the light lists their `to_bytes`,
//! `storage_bytes` and `uniform_bytes`.

mod declare;
mod directional;
mod light_list;
mod lights;
mod material;
mod pbr;
mod point;
mod scene;
mod spot;

pub use declare::{WgslLayout, to_bytes};
pub use directional::{DDirectionalLight, DirectionalLight};
pub use light_list::{
    DEFAULT_LIGHT_LIST_CAPACITY, DLightList, DPackedLight, LightList, LightListHeader, PackedLight,
};
pub use lights::{DLights, LIGHTS_HEADER, Lights};
pub use material::{DLight, DMaterial, Light, Material};
pub use pbr::{DPbrMaterial, PbrMaterial};
pub use point::{DPointLight, PointLight};
pub use scene::{Camera, DCamera, Model, Wave, phase, phase_angle};
pub use spot::{DSpotLight, SpotLight};

/// WebGPU's default `maxUniformBufferBindingSize`, 64 KiB: the largest uniform binding a device
/// created with the default limits (`wgpu::Limits::default()`, every browser's baseline)
/// accepts. candela refuses to compose its own uniforms beyond it
/// ([`crate::Error::UniformTooLarge`]); the storage light list (`candela::light_list`) has no
/// such bound.
pub const MAX_UNIFORM_BINDING_SIZE: u64 = 65_536;
