//! `PbrMaterial`, matching `candela::pbr` exactly.

use glam::Vec3;

use super::declare::uniform;

uniform! {
    /// The WGSL `candela::pbr::PbrMaterial` as it sits in a uniform or storage buffer:
    /// `base_color` at byte 0, `metallic` at 12, `emissive` at 16, `perceptual_roughness` at 28,
    /// `reflectance` at 32; 48 bytes. Upload [`PbrMaterial::to_bytes`].
    pub struct PbrMaterial;
    /// Twin of [`PbrMaterial`] in f64.
    pub struct DPbrMaterial;
    {
        /// The albedo of a dielectric, the specular colour of a metal (linear).
        base_color: Vec3,
        /// 0 for a dielectric, 1 for a metal; clamped to [0, 1] where it is read.
        metallic: f32,
        /// Light the surface gives off itself (linear radiance).
        emissive: Vec3,
        /// 0 smooth to 1 rough, as an artist paints it; the GGX roughness is its square,
        /// clamped to 0.045^2.
        perceptual_roughness: f32,
        /// A dielectric's reflectance in [0, 1]: `f0 = 0.16 reflectance^2` (0.5 gives 0.04).
        reflectance: f32,
    }
}

impl PbrMaterial {
    /// A material of `base_color`, `metallic` and `perceptual_roughness`, with the common
    /// dielectric reflectance 0.5 (f0 = 0.04) and no emission.
    pub fn new(base_color: Vec3, metallic: f32, perceptual_roughness: f32) -> Self {
        Self {
            base_color,
            metallic,
            emissive: Vec3::ZERO,
            perceptual_roughness,
            reflectance: 0.5,
        }
    }
}
