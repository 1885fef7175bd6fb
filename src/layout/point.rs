//! `candela::point::PointLight`.

use glam::Vec3;

use super::declare::uniform;

uniform! {
    /// The WGSL `candela::point::PointLight` as it sits in a uniform or storage buffer:
    /// `position` at byte 0, `range` at 12, `attenuation` at 16, `ambient` at 32, `diffuse` at
    /// 48, `specular` at 64; 80 bytes.
    ///
    /// A plain container, as the shader reads it; [`crate::lights::LightSource::point`] checks
    /// the parameters and names the one that is wrong.
    pub struct PointLight;
    /// Twin of [`PointLight`] in f64.
    pub struct DPointLight;
    {
        /// World-space position.
        position: Vec3,
        /// Where the light ends (the range window); 0 for nowhere.
        range: f32,
        /// `(Kc, Kl, Kq)` of `1 / (Kc + Kl d + Kq d^2)`.
        attenuation: Vec3,
        /// Ambient intensity.
        ambient: Vec3,
        /// Diffuse intensity.
        diffuse: Vec3,
        /// Specular intensity.
        specular: Vec3,
    }
}
