use std::f64::consts::PI;

use glam::{Vec2, Vec3};

use super::vector::{normalize_bounded, normalize_zero_bounded, scaled_bounded};
use super::{BVec3, Bounded, Trig, U};
use crate::reference;

/// The f32 just below pi, the clamp of `wrap_angle`.
const PI_BELOW: f64 = 3.141_592_502_593_994;
/// `|f32(2 pi) - 2 pi|`: what each multiple of 2 pi can cost if the implementation folds the
/// Cody-Waite pair `TWO_PI_HI + TWO_PI_LO` back into one f32 (WGSL allows reassociation).
const TWO_PI_ERROR: f64 = 1.75e-7;
/// `RADIUS_CLAMP` of `candela::surface`.
const RADIUS_CLAMP: f64 = 1_099_511_627_776.0;

/// `wrap_angle(x)` of a computed angle, as an angle: `value` is `x` wrapped exactly, and the bound
/// holds modulo 2 pi. The products `k * TWO_PI_*` and the two subtractions are each within
/// `u |x|`, the constant within `|k| TWO_PI_ERROR`; the clamp can move a result near +-pi by its
/// distance to `PI_BELOW`.
pub fn wrap_angle(x: f32) -> Bounded {
    wrap_bounded(Bounded::input(x))
}

pub(crate) fn wrap_bounded(x: Bounded) -> Bounded {
    let value = reference::wrap_angle(x.value);
    let magnitude = x.value.abs() + x.error;
    let k = (magnitude / (2.0 * PI)).round() + 1.0;
    let error = x.error + 3.0 * U * magnitude + k * TWO_PI_ERROR + U * PI;
    let clamp_shift = (value.abs() + error - PI_BELOW).max(0.0);
    Bounded::exact(value).with_error(error + clamp_shift)
}

/// `sin` and `cos` of a wrapped angle: the angle's error (each is 1-Lipschitz; no two values are
/// further apart than 2) and the absolute error of `trig`'s sine and cosine on [-pi, pi].
fn sin_cos(angle: Bounded, trig: Trig) -> (Bounded, Bounded) {
    let propagated = angle.error.min(2.0);
    let at = |v: f64| Bounded::exact(v).with_error(propagated + trig.error());
    (at(angle.value.sin()), at(angle.value.cos()))
}

/// The clamped coordinates, the unit direction `q / |q|` and `r = dot(q, dir)`. Beyond the clamp
/// the radius is not the true one and nothing is promised.
fn radius(p: Vec2) -> (BVec3, BVec3, Bounded) {
    let q = BVec3::input2(p, 0.0);
    let dir = normalize_zero_bounded(q);
    let mut r = q.dot(dir);
    if f64::from(p.abs().max_element()) > RADIUS_CLAMP {
        r = r.with_error(f64::INFINITY);
    }
    (q, dir, r)
}

/// `ripple(p, phase)`: x and y are exact; `z = cos(a) c - sin(a) s` with `a = wrap_angle(2 r)`.
pub fn ripple(p: Vec2, phase: Vec2) -> BVec3 {
    ripple_with(p, phase, Trig::Builtin)
}

/// [`ripple`] with sine and cosine from `trig` ([`Trig::Accurate`] under
/// `CANDELA_ACCURATE_TRIG`).
pub fn ripple_with(p: Vec2, phase: Vec2, trig: Trig) -> BVec3 {
    let (_, _, r) = radius(p);
    let (sin, cos) = sin_cos(wrap_bounded(r * 2.0), trig);
    let z = cos * Bounded::input(phase.x) - sin * Bounded::input(phase.y);
    BVec3([Bounded::input(p.x), Bounded::input(p.y), z])
}

/// `ripple_normal(p, phase)`: the slope `s = sin(a) c + cos(a) s_t` (sin's and cos's 2^-11,
/// the products and the sum rounded), `m = (2 s dir, 1)` (each product rounded, dir by
/// normalize's rule) and `m * inverseSqrt(dot(m, m))`: normalize's rule without its scaling,
/// which would be exact here (`|m| >= 1`), so the bound is the same.
pub fn ripple_normal(p: Vec2, phase: Vec2) -> BVec3 {
    ripple_normal_with(p, phase, Trig::Builtin)
}

/// [`ripple_normal`] with sine and cosine from `trig` ([`Trig::Accurate`] under
/// `CANDELA_ACCURATE_TRIG`).
pub fn ripple_normal_with(p: Vec2, phase: Vec2, trig: Trig) -> BVec3 {
    let (_, dir, r) = radius(p);
    let (sin, cos) = sin_cos(wrap_bounded(r * 2.0), trig);
    let slope = sin * Bounded::input(phase.x) + cos * Bounded::input(phase.y);
    let [dx, dy, _] = dir.0;
    let twice = slope * 2.0;
    // At the origin dir = 0: m = (0, 0, 1) and the normal is (0, 0, 1) exactly.
    normalize_bounded(
        BVec3([twice * dx, twice * dy, Bounded::exact(1.0)]),
        glam::DVec3::Z,
    )
}

fn slope_normal(dz_dx: Bounded, dz_dy: Bounded) -> BVec3 {
    normalize_bounded(BVec3([-dz_dx, -dz_dy, Bounded::exact(1.0)]), glam::DVec3::Z)
}

/// `height_field_normal(dz_dx, dz_dy) = normalize_or((-dz_dx, -dz_dy, 1), (0, 0, 1))`.
pub fn height_field_normal(dz_dx: f32, dz_dy: f32) -> BVec3 {
    slope_normal(Bounded::input(dz_dx), Bounded::input(dz_dy))
}

/// `parametric_normal(du, dv) = normalize_or_zero(cross(frexp_scale(du), frexp_scale(dv)))`.
pub fn parametric_normal(du: Vec3, dv: Vec3) -> BVec3 {
    let du = scaled_bounded(BVec3::input(du));
    let dv = scaled_bounded(BVec3::input(dv));
    normalize_zero_bounded(du.cross(dv))
}
