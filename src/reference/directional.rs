use glam::{DVec3, DVec4};

use super::light::{Lobe, shade_from_with};
use super::{Material, normalize_or_zero, phong};

/// Twin of the WGSL `candela::directional::DirectionalLight`, in f64. See
/// [`crate::layout::DirectionalLight`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectionalLight {
    /// The direction the light shines in (any length).
    pub direction: DVec3,
    /// Ambient intensity.
    pub ambient: DVec3,
    /// Diffuse intensity.
    pub diffuse: DVec3,
    /// Specular intensity.
    pub specular: DVec3,
}

impl DirectionalLight {
    pub(crate) fn intensities(&self) -> [DVec3; 3] {
        [self.ambient, self.diffuse, self.specular]
    }
}

/// `(normalize_or_zero(-direction), 1)`. Twin of `candela::directional::directional_incidence`.
pub fn directional_incidence(light: DirectionalLight) -> DVec4 {
    normalize_or_zero(-light.direction).extend(1.0)
}

/// `shade_from` with the light's intensities from its direction. Twin of
/// `candela::directional::directional_light` without defs.
pub fn directional_light(
    material: Material,
    light: DirectionalLight,
    normal: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    directional_light_with(phong, material, light, normal, view_dir)
}

pub(crate) fn directional_light_with(
    lobe: Lobe,
    material: Material,
    light: DirectionalLight,
    normal: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    let incidence = directional_incidence(light);
    incidence.w
        * shade_from_with(
            lobe,
            material,
            light.intensities(),
            normal,
            incidence.truncate(),
            view_dir,
        )
}
