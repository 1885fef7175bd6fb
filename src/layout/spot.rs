//! `candela::spot::SpotLight` as uniform-buffer bytes.

use crate::reference;

use super::{to_f32, to_f64};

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

impl From<SpotLight> for reference::SpotLight {
    fn from(l: SpotLight) -> Self {
        Self {
            position: to_f64(l.position),
            range: f64::from(l.range),
            direction: to_f64(l.direction),
            cos_inner: f64::from(l.cos_inner),
            attenuation: to_f64(l.attenuation),
            cos_outer: f64::from(l.cos_outer),
            ambient: to_f64(l.ambient),
            diffuse: to_f64(l.diffuse),
            specular: to_f64(l.specular),
        }
    }
}

impl From<reference::SpotLight> for SpotLight {
    /// Rounds each member to the nearest f32.
    fn from(l: reference::SpotLight) -> Self {
        Self {
            position: to_f32(l.position),
            range: l.range as f32,
            direction: to_f32(l.direction),
            cos_inner: l.cos_inner as f32,
            attenuation: to_f32(l.attenuation),
            cos_outer: l.cos_outer as f32,
            ambient: to_f32(l.ambient),
            diffuse: to_f32(l.diffuse),
            specular: to_f32(l.specular),
            ..Self::default()
        }
    }
}
