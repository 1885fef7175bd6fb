use glam::Vec3;

use super::diffuse::lambert_bounded;
use super::specular::phong_bounded;
use super::vector::normalize_zero_bounded;
use super::{BVec3, Bounded, sum};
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
) -> BVec3 {
    let input = |v: [f32; 3]| BVec3::input(Vec3::from(v));
    let frag = BVec3::input(frag_pos);
    let norm = normalize_zero_bounded(BVec3::input(normal));
    let light_dir = normalize_zero_bounded(input(light.position) - frag);
    let view_dir = normalize_zero_bounded(BVec3::input(view_pos) - frag);
    let cosine = norm.dot(light_dir);
    let diff = lambert_bounded(norm, light_dir);
    let spec = if cosine.value > 0.0 {
        phong_bounded(norm, light_dir, view_dir, material.shininess)
    } else {
        Bounded::exact(0.0)
    };
    let spec = if cosine.sign_uncertain() {
        let switched = phong_bounded(norm, light_dir, view_dir, material.shininess);
        spec.with_error(switched.hi().abs())
    } else {
        spec
    };
    let ambient = input(light.ambient).zip(input(material.ambient), |a, b| a * b);
    let diffuse = input(light.diffuse).zip(input(material.diffuse).scale(diff), |a, b| a * b);
    let specular = input(light.specular).zip(input(material.specular).scale(spec), |a, b| a * b);
    BVec3(std::array::from_fn(|i| {
        sum(&[ambient.0[i], diffuse.0[i], specular.0[i]])
    }))
}
