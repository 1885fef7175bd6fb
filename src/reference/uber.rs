use glam::DVec3;

use super::{Light, Material, shade_for};
use crate::variant::{SpecularModel, Variant};

/// The ambient term's flag of `candela::uber`.
pub const UBER_AMBIENT: u32 = 1;
/// The diffuse term's flag.
pub const UBER_DIFFUSE: u32 = 2;
/// The specular term's flag.
pub const UBER_SPECULAR: u32 = 4;
/// Blinn-Phong's lobe instead of Phong's.
pub const UBER_BLINN_PHONG: u32 = 8;

/// `shade` with each term whose flag is clear set to zero, and Blinn-Phong's lobe under
/// [`UBER_BLINN_PHONG`]: [`shade_for`] of the variant the flags switch on
/// ([`Variant::uber_flags`] is the inverse). Twin of `candela::uber::shade_uber`.
pub fn shade_uber(
    material: Material,
    light: Light,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
    flags: u32,
) -> DVec3 {
    let specular = (flags & UBER_SPECULAR != 0).then_some(if flags & UBER_BLINN_PHONG != 0 {
        SpecularModel::BlinnPhong
    } else {
        SpecularModel::Phong
    });
    let variant = Variant {
        ambient: flags & UBER_AMBIENT != 0,
        diffuse: flags & UBER_DIFFUSE != 0,
        specular,
        ..Variant::COMPLETE
    };
    shade_for(&variant, material, light, normal, frag_pos, view_pos)
}

/// The material with the colours of the terms whose flags are clear set to zero: the complete
/// model then computes exactly what the switched-off shader does.
pub fn uber_material(mut material: Material, flags: u32) -> Material {
    if flags & UBER_AMBIENT == 0 {
        material.ambient = DVec3::ZERO;
    }
    if flags & UBER_DIFFUSE == 0 {
        material.diffuse = DVec3::ZERO;
    }
    if flags & UBER_SPECULAR == 0 {
        material.specular = DVec3::ZERO;
    }
    material
}
