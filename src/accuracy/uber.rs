use glam::Vec3;

use super::BVec3;
use super::phong::shade_with;
use crate::reference::{self, UBER_BLINN_PHONG};
use crate::variant::NumericRange;
use crate::{Light, Material};

/// `shade_uber(..., flags)`: the complete model's bound with the switched-off terms' colours set
/// to zero (their products are then exactly zero, as the skipped branches are).
pub fn shade_uber(
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag_pos: Vec3,
    view_pos: Vec3,
    flags: u32,
    range: NumericRange,
) -> BVec3 {
    let material = Material::from(reference::uber_material((*material).into(), flags));
    shade_with(
        flags & UBER_BLINN_PHONG != 0,
        &material,
        light,
        normal,
        frag_pos,
        view_pos,
        range,
    )
}
