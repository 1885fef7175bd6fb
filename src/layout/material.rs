//! `Material` and `Light` as uniform-buffer bytes, matching `candela::material` exactly.

use glam::Vec3;

/// The WGSL `candela::material::Material` as it sits in a uniform or storage buffer:
/// `ambient` at byte 0, `diffuse` at 16, `specular` at 32, `shininess` at 44 (it packs into the
/// fourth slot of `specular`); 48 bytes. Upload with `bytemuck::bytes_of`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Material {
    /// Colour reflected under ambient light (usually the object's colour).
    pub ambient: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad0: f32,
    /// Colour reflected under diffuse light (the object's colour).
    pub diffuse: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad1: f32,
    /// Colour of the specular highlight.
    pub specular: [f32; 3],
    /// The specular exponent itself (the classic table's value times 128).
    pub shininess: f32,
}

/// The WGSL `candela::material::Light` as it sits in a uniform or storage buffer:
/// `position` at byte 0, `ambient` at 16, `diffuse` at 32, `specular` at 48; 64 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Light {
    /// World-space position (lightPos).
    pub position: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad0: f32,
    /// Ambient intensity.
    pub ambient: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad1: f32,
    /// Diffuse intensity.
    pub diffuse: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad2: f32,
    /// Specular intensity.
    pub specular: [f32; 3],
    /// vec3's 16-byte alignment (the struct's size is a multiple of 16).
    pub _pad3: f32,
}

impl Material {
    /// A material from its three colours and its exponent.
    pub fn new(ambient: Vec3, diffuse: Vec3, specular: Vec3, shininess: f32) -> Self {
        Self {
            ambient: ambient.into(),
            diffuse: diffuse.into(),
            specular: specular.into(),
            shininess,
            ..Self::default()
        }
    }
}

impl Light {
    /// A light from its position and its three intensities.
    pub fn new(position: Vec3, ambient: Vec3, diffuse: Vec3, specular: Vec3) -> Self {
        Self {
            position: position.into(),
            ambient: ambient.into(),
            diffuse: diffuse.into(),
            specular: specular.into(),
            ..Self::default()
        }
    }
}
