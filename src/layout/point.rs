//! `candela::point::PointLight` as uniform-buffer bytes.

/// The WGSL `candela::point::PointLight` as it sits in a uniform or storage buffer: `position`
/// at byte 0, `range` at 12, `attenuation` at 16, `ambient` at 32, `diffuse` at 48, `specular`
/// at 64; 80 bytes.
///
/// A plain container, as the shader reads it; [`crate::lights::LightSource::point`] checks the
/// parameters and names the one that is wrong.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct PointLight {
    /// World-space position.
    pub position: [f32; 3],
    /// Where the light ends (the range window); 0 for nowhere.
    pub range: f32,
    /// `(Kc, Kl, Kq)` of `1 / (Kc + Kl d + Kq d^2)`.
    pub attenuation: [f32; 3],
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
