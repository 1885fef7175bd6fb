//! `candela::spot::SpotLight` as uniform-buffer bytes.

/// The WGSL `candela::spot::SpotLight` as it sits in a uniform or storage buffer: `position` at
/// byte 0, `range` at 12, `direction` at 16, `cos_inner` at 28, `attenuation` at 32, `cos_outer`
/// at 44, `ambient` at 48, `diffuse` at 64, `specular` at 80; 96 bytes.
///
/// A plain container, as the shader reads it; [`crate::lights::LightSource::spot`] checks the
/// parameters (angles, not cosines) and names the one that is wrong.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct SpotLight {
    /// World-space position.
    pub position: [f32; 3],
    /// Where the light ends (the range window); 0 for nowhere.
    pub range: f32,
    /// The cone's axis, from the light into the scene (any length).
    pub direction: [f32; 3],
    /// Cosine of the inner cone's half-angle.
    pub cos_inner: f32,
    /// `(Kc, Kl, Kq)` of `1 / (Kc + Kl d + Kq d^2)`.
    pub attenuation: [f32; 3],
    /// Cosine of the outer cone's half-angle.
    pub cos_outer: f32,
    /// Ambient intensity.
    pub ambient: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad0: f32,
    /// Diffuse intensity.
    pub diffuse: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad1: f32,
    /// Specular intensity.
    pub specular: [f32; 3],
    /// vec3's 16-byte alignment (the struct's size is a multiple of 16).
    pub _pad2: f32,
}
