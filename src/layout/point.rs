//! `candela::point::PointLight` as uniform-buffer bytes.

use crate::reference;

use super::{to_f32, to_f64};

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

impl From<PointLight> for reference::PointLight {
    fn from(l: PointLight) -> Self {
        Self {
            position: to_f64(l.position),
            range: f64::from(l.range),
            attenuation: to_f64(l.attenuation),
            ambient: to_f64(l.ambient),
            diffuse: to_f64(l.diffuse),
            specular: to_f64(l.specular),
        }
    }
}

impl From<reference::PointLight> for PointLight {
    /// Rounds each member to the nearest f32.
    fn from(l: reference::PointLight) -> Self {
        Self {
            position: to_f32(l.position),
            range: l.range as f32,
            attenuation: to_f32(l.attenuation),
            ambient: to_f32(l.ambient),
            diffuse: to_f32(l.diffuse),
            specular: to_f32(l.specular),
            ..Self::default()
        }
    }
}
