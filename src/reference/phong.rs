use glam::DVec3;

use super::{Light, Material, lambert, normalize_or_zero, phong};

/// The lecture's final model:
/// `light.ambient * material.ambient + light.diffuse * diff * material.diffuse
///  + light.specular * spec * material.specular`, with `diff = lambert(n, l)`,
/// `spec = phong(n, l, v, material.shininess)` where `diff > 0` and 0 elsewhere, and n, l, v
/// normalized (zero where undefined). Twin of `candela::phong::shade`.
pub fn shade(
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
        phong(norm, light_dir, view_dir, material.shininess)
    } else {
        0.0
    };
    light.ambient * material.ambient
        + light.diffuse * (diff * material.diffuse)
        + light.specular * (spec * material.specular)
}
