use glam::Vec3;

use super::diffuse::lambert_bounded;
use super::specular::{blinn_phong_bounded, phong_bounded};
use super::vector::{direction_to_bounded, normalize_zero_bounded};
use super::{BVec3, Bounded, sum};
use crate::variant::NumericRange;
use crate::{Light, Material};

/// `shade(material, light, normal, frag_pos, view_pos)`: the three normalized directions, Lambert,
/// Phong (dropped where `diff == 0`, which may go either way where the cosine is within its error
/// of 0), and per channel a three-term sum in any order.
pub fn shade(
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag_pos: Vec3,
    view_pos: Vec3,
    range: NumericRange,
) -> BVec3 {
    shade_with(false, material, light, normal, frag_pos, view_pos, range)
}

/// [`shade`] under `CANDELA_BLINN_PHONG`.
pub fn shade_blinn_phong(
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag_pos: Vec3,
    view_pos: Vec3,
    range: NumericRange,
) -> BVec3 {
    shade_with(true, material, light, normal, frag_pos, view_pos, range)
}

/// `direct_light(...)`: [`shade`] without the ambient term.
pub fn direct_light(
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag_pos: Vec3,
    view_pos: Vec3,
    range: NumericRange,
) -> BVec3 {
    let terms = terms(false, material, light, normal, frag_pos, view_pos, range);
    BVec3(std::array::from_fn(|i| {
        sum(&[terms[1].0[i], terms[2].0[i]])
    }))
}

pub(crate) fn shade_with(
    blinn: bool,
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag_pos: Vec3,
    view_pos: Vec3,
    range: NumericRange,
) -> BVec3 {
    let [ambient, diffuse, specular] =
        terms(blinn, material, light, normal, frag_pos, view_pos, range);
    BVec3(std::array::from_fn(|i| {
        sum(&[ambient.0[i], diffuse.0[i], specular.0[i]])
    }))
}

/// The ambient, diffuse and specular terms with their bounds.
fn terms(
    blinn: bool,
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag_pos: Vec3,
    view_pos: Vec3,
    range: NumericRange,
) -> [BVec3; 3] {
    let geometry = Geometry {
        light_pos: BVec3::input(Vec3::from(light.position)),
        normal: BVec3::input(normal),
        frag_pos: BVec3::input(frag_pos),
        view_pos: BVec3::input(view_pos),
    };
    terms_bounded(blinn, material, light, &geometry, range)
}

/// The points and the normal `shade` sees, each with its own bound (computed upstream, as in
/// view space).
pub(crate) struct Geometry {
    pub light_pos: BVec3,
    pub normal: BVec3,
    pub frag_pos: BVec3,
    pub view_pos: BVec3,
}

/// The three terms for computed geometry; `blinn` picks the lobe.
pub(crate) fn terms_bounded(
    blinn: bool,
    material: &Material,
    light: &Light,
    g: &Geometry,
    range: NumericRange,
) -> [BVec3; 3] {
    let input = |v: [f32; 3]| BVec3::input(Vec3::from(v));
    let norm = normalize_zero_bounded(g.normal, range);
    let light_dir = direction_to_bounded(g.light_pos, g.frag_pos, range);
    let view_dir = direction_to_bounded(g.view_pos, g.frag_pos, range);
    let cosine = norm.dot(light_dir);
    let diff = lambert_bounded(norm, light_dir);
    let lobe = || {
        if blinn {
            blinn_phong_bounded(norm, light_dir, view_dir, material.shininess, range)
        } else {
            phong_bounded(norm, light_dir, view_dir, material.shininess)
        }
    };
    let spec = if cosine.value > 0.0 {
        lobe()
    } else {
        Bounded::exact(0.0)
    };
    let spec = if cosine.sign_uncertain() {
        spec.with_error(lobe().hi().abs())
    } else {
        spec
    };
    let ambient = input(light.ambient).zip(input(material.ambient), |a, b| a * b);
    let diffuse = input(light.diffuse).zip(input(material.diffuse).scale(diff), |a, b| a * b);
    let specular = input(light.specular).zip(input(material.specular).scale(spec), |a, b| a * b);
    [ambient, diffuse, specular]
}
