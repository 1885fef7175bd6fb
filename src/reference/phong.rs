use glam::DVec3;

use super::{Light, Material, blinn_phong, lambert, normalize_or_zero, phong};
use crate::variant::{SpecularModel, Variant};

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
    let blinn = Variant {
        specular: Some(SpecularModel::BlinnPhong),
        ..Variant::COMPLETE
    };
    shade_for(&blinn, material, light, normal, frag_pos, view_pos)
}

/// `candela::phong::shade` as a specialised pipeline composes it for `variant`
/// ([`Variant::defs`]): each term the variant leaves out is zero, and the specular lobe is the
/// variant's (Phong's or Blinn-Phong's). With [`Variant::COMPLETE`] this is [`shade`]. The one
/// twin of every specialised variant, used by the render probe, the variant tests and the
/// benchmark alike. Where the variant shades per vertex, evaluate it at the vertices and
/// interpolate the colour.
pub fn shade_for(
    variant: &Variant,
    material: Material,
    light: Light,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
) -> DVec3 {
    let mut material = material;
    if !variant.ambient {
        material.ambient = DVec3::ZERO;
    }
    if !variant.diffuse {
        material.diffuse = DVec3::ZERO;
    }
    let lobe: fn(DVec3, DVec3, DVec3, f64) -> f64 = match variant.specular {
        None => {
            material.specular = DVec3::ZERO;
            phong
        }
        Some(SpecularModel::Phong) => phong,
        Some(SpecularModel::BlinnPhong) => blinn_phong,
    };
    light.ambient * material.ambient
        + direct_light_with(lobe, material, light, normal, frag_pos, view_pos)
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
