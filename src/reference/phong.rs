use glam::DVec3;

use super::{Light, Material, blinn_phong, lambert, normalize_or_zero, phong};

/// The lecture's final model:
/// `light.ambient * material.ambient + light.diffuse * diff * material.diffuse
///  + light.specular * spec * material.specular`, with `diff = lambert(n, l)`,
/// `spec = phong(n, l, v, material.shininess)` where `diff > 0` and 0 elsewhere, and n, l, v
/// normalized (zero where undefined). Twin of `candela::phong::shade` without defs.
pub fn shade(
    material: Material,
    light: Light,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
) -> DVec3 {
    light.ambient * material.ambient + direct_light(material, light, normal, frag_pos, view_pos)
}

/// [`shade`] without its ambient term. Twin of `candela::phong::direct_light` without defs.
pub fn direct_light(
    material: Material,
    light: Light,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
) -> DVec3 {
    direct_light_with(phong, material, light, normal, frag_pos, view_pos)
}

/// [`shade`] with Blinn-Phong's specular term: the twin of `candela::phong::shade` under
/// `CANDELA_BLINN_PHONG`.
pub fn shade_blinn_phong(
    material: Material,
    light: Light,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
) -> DVec3 {
    light.ambient * material.ambient
        + direct_light_with(blinn_phong, material, light, normal, frag_pos, view_pos)
}

fn direct_light_with(
    specular: fn(DVec3, DVec3, DVec3, f64) -> f64,
    material: Material,
    light: Light,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
) -> DVec3 {
    let norm = normalize_or_zero(normal);
    let light_dir = normalize_or_zero(light.position - frag_pos);
    let view_dir = normalize_or_zero(view_pos - frag_pos);
    let diff = lambert(norm, light_dir);
    let spec = if diff > 0.0 {
        specular(norm, light_dir, view_dir, material.shininess)
    } else {
        0.0
    };
    light.diffuse * (diff * material.diffuse) + light.specular * (spec * material.specular)
}
