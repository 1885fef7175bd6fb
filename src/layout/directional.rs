//! `candela::directional::DirectionalLight` as uniform-buffer bytes.

/// The WGSL `candela::directional::DirectionalLight` as it sits in a uniform or storage buffer:
/// `direction` at byte 0, `ambient` at 16, `diffuse` at 32, `specular` at 48; 64 bytes.
///
/// A plain container, as the shader reads it; [`crate::lights::LightSource::directional`]
/// checks the parameters and names the one that is wrong.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct DirectionalLight {
    /// The direction the light shines in, from the light into the scene (any length).
    pub direction: [f32; 3],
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
