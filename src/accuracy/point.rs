use glam::Vec3;

use super::attenuation::{attenuation_bounded, range_window_bounded};
use super::light::shade_from_bounded;
use super::vector::normalize_zero_bounded;
use super::{BVec3, Bounded};
use crate::Material;
use crate::layout::PointLight;
use crate::reference::MAX_DISTANCE;
use crate::variant::NumericRange;

/// `point_incidence(light, frag)`: the halved difference (exact halving, a rounded
/// subtraction), normalize's rule, `d = 2 dot(c, normalize(c))` (normalize's rule, γ(3)), then
/// [`super::attenuation`] and [`super::range_window`] of that d and their product. Where no
/// component of h can reach 2^42 the clamp leaves c = h; where one may, the true and the
/// computed distance are both beyond 2^42, which attenuation's clamp settles d at exactly. As
/// `[x, y, z, w]`.
pub fn point_incidence(light: &PointLight, frag_pos: Vec3, range: NumericRange) -> [Bounded; 4] {
    let (dir, w) = point_incidence_bounded(light, BVec3::input(frag_pos), range);
    [dir.0[0], dir.0[1], dir.0[2], w]
}

pub(crate) fn point_incidence_bounded(
    light: &PointLight,
    frag_pos: BVec3,
    range: NumericRange,
) -> (BVec3, Bounded) {
    let h = super::vector::halved(BVec3::input(Vec3::from(light.position)))
        - super::vector::halved(frag_pos);
    let dir = normalize_zero_bounded(h, range);
    let may_clamp = h.0.iter().any(|c| c.value.abs() + c.error >= MAX_DISTANCE);
    // Unclamped, c is h, and normalize(c) the light's direction itself.
    let distance = if may_clamp {
        Bounded::exact(MAX_DISTANCE)
    } else {
        h.dot(dir) * 2.0
    };
    let k = BVec3::input(Vec3::from(light.attenuation));
    let falloff = attenuation_bounded(k, distance) * range_window_bounded(distance, light.range);
    (dir, falloff)
}

/// `point_light(material, light, n, frag, v)`: the incidence, [`super::shade_from`] and its
/// product with the falloff.
pub fn point_light(
    material: &Material,
    light: &PointLight,
    normal: Vec3,
    frag_pos: Vec3,
    view_dir: Vec3,
    range: NumericRange,
) -> BVec3 {
    point_light_bounded(
        false,
        material,
        light,
        BVec3::input(normal),
        BVec3::input(frag_pos),
        BVec3::input(view_dir),
        range,
    )
}

pub(crate) fn point_light_bounded(
    blinn: bool,
    material: &Material,
    light: &PointLight,
    normal: BVec3,
    frag_pos: BVec3,
    view_dir: BVec3,
    range: NumericRange,
) -> BVec3 {
    let (dir, w) = point_incidence_bounded(light, frag_pos, range);
    let intensities =
        [light.ambient, light.diffuse, light.specular].map(|v| BVec3::input(v.into()));
    shade_from_bounded(blinn, material, intensities, normal, dir, view_dir, range).scale(w)
}
