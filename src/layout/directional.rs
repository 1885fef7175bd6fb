//! `candela::directional::DirectionalLight`.

use glam::Vec3;

use super::declare::uniform;

uniform! {
    /// The WGSL `candela::directional::DirectionalLight` as it sits in a uniform or storage
    /// buffer: `direction` at byte 0, `ambient` at 16, `diffuse` at 32, `specular` at 48; 64
    /// bytes.
    ///
    /// A plain container, as the shader reads it; [`crate::lights::LightSource::directional`]
    /// checks the parameters and names the one that is wrong.
    pub struct DirectionalLight;
    /// Twin of [`DirectionalLight`] in f64.
    pub struct DDirectionalLight;
    {
        /// The direction the light shines in, from the light into the scene (any length).
        direction: Vec3,
        /// Ambient intensity.
        ambient: Vec3,
        /// Diffuse intensity.
        diffuse: Vec3,
        /// Specular intensity.
        specular: Vec3,
    }
}
