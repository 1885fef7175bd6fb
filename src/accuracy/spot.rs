use glam::Vec3;

use super::light::shade_from_bounded;
use super::order::{clamp, min, select};
use super::point::point_incidence_bounded;
use super::vector::normalize_zero_bounded;
use super::{BVec3, Bounded};
use crate::Material;
use crate::layout::{PointLight, SpotLight};
use crate::reference::MIN_NORMAL;
use crate::variant::NumericRange;

/// `spot_cone(theta, phi, gamma)`: `epsilon = phi - gamma` and `theta - gamma` rounded, the
/// clamps exact, the quotient 2.5 ULP, `t t (3 - 2 t)` step by step (at most 1 off, as the
/// result lies in [0, 1]). The hard edge is exact unless theta may lie on either side of gamma;
/// the choice between the edges follows epsilon's exact value (rounding keeps it on its side of
/// 2^-126) unless a cosine is subnormal.
pub fn spot_cone(cos_theta: f32, cos_inner: f32, cos_outer: f32) -> Bounded {
    spot_cone_bounded(Bounded::input(cos_theta), cos_inner, cos_outer)
}

pub(crate) fn spot_cone_bounded(cos_theta: Bounded, cos_inner: f32, cos_outer: f32) -> Bounded {
    let (inner, outer) = (Bounded::input(cos_inner), Bounded::input(cos_outer));
    let epsilon = inner - outer;
    // Interval clamps, not max_const: outside the outer cone x is exactly 0 on any conforming
    // GPU, and the cone then multiplies a falloff of up to 2^40.
    let x = min(
        clamp(cos_theta - outer, 0.0, f64::INFINITY),
        clamp(epsilon, 0.0, f64::INFINITY),
    );
    let t = x / epsilon.max_const(MIN_NORMAL);
    let smooth = t * t * (Bounded::exact(3.0) - t * 2.0);
    // The result of smoothstep's formula on a t the shader keeps in [0, 1].
    let smooth = Bounded::exact(smooth.value).with_error(
        smooth
            .error
            .min(smooth.value.max(1.0 - smooth.value) + 1e-6),
    );
    let inside = cos_theta.value >= outer.value;
    let hard = Bounded::exact(if inside { 1.0 } else { 0.0 });
    let hard_uncertain = cos_theta.lo() < outer.hi() && cos_theta.hi() >= outer.lo();
    let hard = select(
        hard,
        Bounded::exact(if inside { 0.0 } else { 1.0 }),
        hard_uncertain,
    );
    // Rounding keeps epsilon on its side of 2^-126 (a representable threshold), and a
    // difference below it is 0 or flushed, below it either way: only a subnormal cosine, which
    // may itself be flushed, can move epsilon across.
    let edge_uncertain = inner.error > 0.0 || outer.error > 0.0;
    if epsilon.value >= MIN_NORMAL {
        select(smooth, hard, edge_uncertain)
    } else {
        select(hard, smooth, edge_uncertain)
    }
}

/// `spot_incidence(light, frag)`: [`super::point_incidence`], the axis by normalize's rule, the
/// cosine (γ(3)), [`spot_cone`] and its product with the falloff. As `[x, y, z, w]`.
pub fn spot_incidence(light: &SpotLight, frag_pos: Vec3, range: NumericRange) -> [Bounded; 4] {
    let (dir, w) = spot_incidence_bounded(light, BVec3::input(frag_pos), range);
    [dir.0[0], dir.0[1], dir.0[2], w]
}

pub(crate) fn spot_incidence_bounded(
    light: &SpotLight,
    frag_pos: BVec3,
    range: NumericRange,
) -> (BVec3, Bounded) {
    let point = PointLight {
        position: light.position,
        range: light.range,
        attenuation: light.attenuation,
        ambient: light.ambient,
        diffuse: light.diffuse,
        specular: light.specular,
        ..PointLight::default()
    };
    let (dir, falloff) = point_incidence_bounded(&point, frag_pos, range);
    let axis = normalize_zero_bounded(-BVec3::input(Vec3::from(light.direction)), range);
    let cone = spot_cone_bounded(dir.dot(axis), light.cos_inner, light.cos_outer);
    (dir, falloff * clamp(cone, 0.0, 1.0))
}

/// `spot_light(material, light, n, frag, v)`: the incidence, [`super::shade_from`] and its
/// product with the strength.
pub fn spot_light(
    material: &Material,
    light: &SpotLight,
    normal: Vec3,
    frag_pos: Vec3,
    view_dir: Vec3,
    range: NumericRange,
) -> BVec3 {
    spot_light_bounded(
        false,
        material,
        light,
        BVec3::input(normal),
        BVec3::input(frag_pos),
        BVec3::input(view_dir),
        range,
    )
}

pub(crate) fn spot_light_bounded(
    blinn: bool,
    material: &Material,
    light: &SpotLight,
    normal: BVec3,
    frag_pos: BVec3,
    view_dir: BVec3,
    range: NumericRange,
) -> BVec3 {
    let (dir, w) = spot_incidence_bounded(light, frag_pos, range);
    let intensities =
        [light.ambient, light.diffuse, light.specular].map(|v| BVec3::input(v.into()));
    shade_from_bounded(blinn, material, intensities, normal, dir, view_dir, range).scale(w)
}
