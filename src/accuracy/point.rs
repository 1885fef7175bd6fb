use glam::Vec3;

use super::attenuation::{attenuation_bounded, range_window_bounded};
use super::light::shade_from_bounded;
use super::vector::{ORDINARY_CLAMP, halved, normalize_zero_bounded};
use super::{BVec3, Bounded, U, ULP, gamma};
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
    let position = BVec3::input(Vec3::from(light.position));
    let (dir, distance) = match range {
        NumericRange::Ordinary => ordinary_incidence(position - frag_pos),
        NumericRange::Full => {
            let h = halved(position) - halved(frag_pos);
            let dir = normalize_zero_bounded(h, range);
            let may_clamp = h.0.iter().any(|c| c.value.abs() + c.error >= MAX_DISTANCE);
            // Unclamped, c is h, and normalize(c) the light's direction itself.
            let distance = if may_clamp {
                Bounded::exact(MAX_DISTANCE)
            } else {
                h.dot(dir) * 2.0
            };
            (dir, distance)
        }
    };
    let k = BVec3::input(Vec3::from(light.attenuation));
    let falloff = attenuation_bounded(k, distance) * range_window_bounded(distance, light.range);
    (dir, falloff)
}

/// The ordinary path's direction and distance from the difference `c` (with its error):
/// `w s` by normalize's rule, and `d = q s` with `q = dot(w, w)` and `s = inverseSqrt(max(q,
/// 2^-126))`: `|c| (1 + γ(3))^(1/2) (1 + 2 ULP)(1 + u)`, and where q may fall below 2^-126 or its
/// squares be flushed, within 2^-61 of it. Where a component may reach the clamp, both the true
/// and the computed distance are past 2^42, where attenuation's clamp makes them equal.
fn ordinary_incidence(c: BVec3) -> (BVec3, Bounded) {
    let dir = normalize_zero_bounded(c, NumericRange::Ordinary);
    if (c.value().abs() + c.error()).max_element() >= ORDINARY_CLAMP {
        return (dir, Bounded::exact(MAX_DISTANCE));
    }
    let length = c.value().length();
    let own = length * (gamma(3) / 2.0 + 2.0 * ULP + U);
    // sqrt(3 2^-126) from flushed squares, and 2^-63 from the max: below 2^-61 together.
    let tiny = 2.0f64.powi(-61);
    (
        dir,
        Bounded::exact(length).with_error(c.error_norm() + own + tiny),
    )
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
