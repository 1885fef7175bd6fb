//! `candela::spot::SpotLight`.

use glam::Vec3;

use super::declare::uniform;

uniform! {
    /// The WGSL `candela::spot::SpotLight` as it sits in a uniform or storage buffer: `position`
    /// at byte 0, `range` at 12, `direction` at 16, `cos_inner` at 28, `attenuation` at 32,
    /// `cos_outer` at 44, `ambient` at 48, `diffuse` at 64, `specular` at 80; 96 bytes.
    ///
    /// A plain container, as the shader reads it; [`crate::lights::LightSource::spot`] checks
    /// the parameters (angles, not cosines) and names the one that is wrong.
    pub struct SpotLight;
    /// Twin of [`SpotLight`] in f64.
    pub struct DSpotLight;
    {
        /// World-space position.
        position: Vec3,
        /// Where the light ends (the range window); 0 for nowhere.
        range: f32,
        /// The cone's axis, from the light into the scene (any length).
        direction: Vec3,
        /// Cosine of the inner cone's half-angle.
        cos_inner: f32,
        /// `(Kc, Kl, Kq)` of `1 / (Kc + Kl d + Kq d^2)`.
        attenuation: Vec3,
        /// Cosine of the outer cone's half-angle.
        cos_outer: f32,
        /// Ambient intensity.
        ambient: Vec3,
        /// Diffuse intensity.
        diffuse: Vec3,
        /// Specular intensity.
        specular: Vec3,
    }
}
