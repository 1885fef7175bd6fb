use glam::DVec3;

use super::{Material, lambert, phong};

/// `light_ambient * m.ambient + light_diffuse * diff * m.diffuse + light_specular * spec *
/// m.specular` with `diff = lambert(n, l)` and `spec = phong(n, l, v, m.shininess)` where
/// `diff > 0`, 0 elsewhere; the directions are taken as given. Twin of
/// `candela::light::shade_from` without defs.
pub fn shade_from(
    material: Material,
    light_ambient: DVec3,
    light_diffuse: DVec3,
    light_specular: DVec3,
    normal: DVec3,
    light_dir: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    let intensities = [light_ambient, light_diffuse, light_specular];
    shade_from_with(phong, material, intensities, normal, light_dir, view_dir)
}

/// A specular lobe: Phong's or Blinn-Phong's.
pub(crate) type Lobe = fn(DVec3, DVec3, DVec3, f64) -> f64;

/// [`shade_from`] with the given lobe, the intensities as (ambient, diffuse, specular).
pub(crate) fn shade_from_with(
    lobe: Lobe,
    material: Material,
    [ambient, diffuse, specular]: [DVec3; 3],
    normal: DVec3,
    light_dir: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    let diff = lambert(normal, light_dir);
    let spec = if diff > 0.0 {
        lobe(normal, light_dir, view_dir, material.shininess)
    } else {
        0.0
    };
    ambient * material.ambient
        + diffuse * (diff * material.diffuse)
        + specular * (spec * material.specular)
}
