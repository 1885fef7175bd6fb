//! `Material` and `Light`, matching `candela::material` exactly.

use glam::Vec3;

use super::declare::uniform;

uniform! {
    /// The WGSL `candela::material::Material` as it sits in a uniform or storage buffer:
    /// `ambient` at byte 0, `diffuse` at 16, `specular` at 32, `shininess` at 44 (it packs into
    /// the fourth slot of `specular`); 48 bytes. Upload [`Material::to_bytes`].
    pub struct Material;
    /// Twin of [`Material`] in f64, what the twins of `candela::material`'s users take.
    pub struct DMaterial;
    {
        /// Colour reflected under ambient light (usually the object's colour).
        ambient: Vec3,
        /// Colour reflected under diffuse light (the object's colour).
        diffuse: Vec3,
        /// Colour of the specular highlight.
        specular: Vec3,
        /// The specular exponent itself (the classic table's value times 128).
        shininess: f32,
    }
}

uniform! {
    /// The WGSL `candela::material::Light` as it sits in a uniform or storage buffer:
    /// `position` at byte 0, `ambient` at 16, `diffuse` at 32, `specular` at 48; 64 bytes.
    pub struct Light;
    /// Twin of [`Light`] in f64.
    pub struct DLight;
    {
        /// World-space position (lightPos).
        position: Vec3,
        /// Ambient intensity.
        ambient: Vec3,
        /// Diffuse intensity.
        diffuse: Vec3,
        /// Specular intensity.
        specular: Vec3,
    }
}

impl Material {
    /// A material from its three colours and its exponent.
    pub fn new(ambient: Vec3, diffuse: Vec3, specular: Vec3, shininess: f32) -> Self {
        Self {
            ambient,
            diffuse,
            specular,
            shininess,
        }
    }
}

impl Light {
    /// A light from its position and its three intensities.
    pub fn new(position: Vec3, ambient: Vec3, diffuse: Vec3, specular: Vec3) -> Self {
        Self {
            position,
            ambient,
            diffuse,
            specular,
        }
    }
}
