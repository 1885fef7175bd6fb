use std::f64::consts::PI;

use glam::{Vec2, Vec3};

use super::vector::{normalize_bounded, normalize_zero_bounded, scaled_bounded};
use super::{BVec3, Bounded, Trig, U};
use crate::reference::{self, MIN_NORMAL};
use crate::variant::NumericRange;

/// The f32 just below pi, the clamp of `wrap_angle`.
const PI_BELOW: f64 = 3.141_592_502_593_994;
/// `|f32(2 pi) - 2 pi|`: what each multiple of 2 pi can cost if the implementation folds the
/// Cody-Waite pair `TWO_PI_HI + TWO_PI_LO` back into one f32 (WGSL allows reassociation).
const TWO_PI_ERROR: f64 = 1.75e-7;
/// `RADIUS_CLAMP` of `candela::surface`.
const RADIUS_CLAMP: f64 = 1_099_511_627_776.0;
/// `TANGENT_CLAMP` of `candela::surface`, 2^62.
const TANGENT_CLAMP: f64 = 4_611_686_018_427_387_904.0;
/// 2^-63: below it, on the ordinary path, `dot(q, q)` is no normal f32.
const TINY_RADIUS: f64 = 1.0 / 9_223_372_036_854_775_808.0;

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

/// The polar form's direction `(p / r, 0)` and radius `r` on the numeric path `range`:
/// - full range: `dir = normalize_or_zero(q)`, `r = dot(q, dir)`;
/// - ordinary: `d = dot(q, q)` (γ(1) and a flush per square), `s = inverseSqrt(max(d, 2^-126))`,
///   `dir = q s`, `r = d s` (each product rounded). Where `d` may be below 2^-126 the direction
///   may be shorter than 1 (within 1 of the unit one) and `r` is within 2^-62 of `|q|`.
///
/// Beyond the clamp (2^40) the radius is not the true one and nothing is promised.
fn radius(p: Vec2, range: NumericRange) -> (BVec3, Bounded) {
    let q = BVec3::input2(p, 0.0);
    let (dir, mut r) = match range {
        NumericRange::Full => {
            let dir = normalize_zero_bounded(q, range);
            (dir, q.dot(dir))
        }
        NumericRange::Ordinary => {
            let d = q.dot(q);
            let exact = reference::polar(p.as_dvec2());
            if d.lo() < MIN_NORMAL {
                let dir = BVec3(std::array::from_fn(|i| {
                    Bounded::exact(if i < 2 { exact[i] } else { 0.0 }).with_error(1.0)
                }));
                (dir, Bounded::exact(exact.z).with_error(2.0 * TINY_RADIUS))
            } else {
                let s = d.inverse_sqrt();
                (q.scale(s), d * s)
            }
        }
    };
    if f64::from(p.abs().max_element()) > RADIUS_CLAMP {
        r = r.with_error(f64::INFINITY);
        return (dir.map(|c| c.with_error(f64::INFINITY)), r);
    }
    (dir, r)
}

/// `polar(p) = (p / r, r)`: [`radius`]'s direction and radius.
pub fn polar(p: Vec2, range: NumericRange) -> BVec3 {
    let (dir, r) = radius(p, range);
    BVec3([dir.0[0], dir.0[1], r])
}

/// `wrap_angle(2 r + phase)`: 2r exact, the sum rounded, then the reduction.
fn angle(r: Bounded, phase: f32) -> Bounded {
    wrap_bounded(r * 2.0 + Bounded::input(phase))
}

/// `ripple(p, phase)`: x and y are exact; `z = cos(wrap_angle(2 r + phase))`.
pub fn ripple(p: Vec2, phase: f32, range: NumericRange) -> BVec3 {
    ripple_with(p, phase, range, Trig::Builtin)
}

/// [`ripple`] with sine and cosine from `trig` ([`Trig::Accurate`] under
/// `CANDELA_ACCURATE_TRIG`).
pub fn ripple_with(p: Vec2, phase: f32, range: NumericRange, trig: Trig) -> BVec3 {
    let (_, r) = radius(p, range);
    let (_, cos) = sin_cos(angle(r, phase), trig);
    BVec3([Bounded::input(p.x), Bounded::input(p.y), cos])
}

/// `ripple_normal_unnormalized(p, phase) = (2 s dir, 1)`: the slope `s = sin(wrap_angle(2r +
/// phase))` (sin's own error and the angle's), each product rounded, dir as [`radius`] has it.
pub fn ripple_normal_unnormalized(p: Vec2, phase: f32, range: NumericRange) -> BVec3 {
    ripple_normal_unnormalized_with(p, phase, range, Trig::Builtin)
}

/// [`ripple_normal_unnormalized`] with sine and cosine from `trig`.
pub fn ripple_normal_unnormalized_with(
    p: Vec2,
    phase: f32,
    range: NumericRange,
    trig: Trig,
) -> BVec3 {
    let (dir, r) = radius(p, range);
    let (sin, _) = sin_cos(angle(r, phase), trig);
    let twice = sin * 2.0;
    // At the origin dir = 0: m = (0, 0, 1) exactly.
    BVec3([twice * dir.0[0], twice * dir.0[1], Bounded::exact(1.0)])
}

/// `ripple_normal(p, phase) = m * inverseSqrt(dot(m, m))` for `m` of
/// [`ripple_normal_unnormalized`]: normalize's ordinary rule, whose clamp and floor cannot act
/// here (`1 <= |m| <= 2.3`).
pub fn ripple_normal(p: Vec2, phase: f32, range: NumericRange) -> BVec3 {
    ripple_normal_with(p, phase, range, Trig::Builtin)
}

/// [`ripple_normal`] with sine and cosine from `trig`.
pub fn ripple_normal_with(p: Vec2, phase: f32, range: NumericRange, trig: Trig) -> BVec3 {
    normalize_bounded(
        ripple_normal_unnormalized_with(p, phase, range, trig),
        glam::DVec3::Z,
        NumericRange::Ordinary,
    )
}

fn slope_normal(dz_dx: Bounded, dz_dy: Bounded, range: NumericRange) -> BVec3 {
    normalize_bounded(
        BVec3([-dz_dx, -dz_dy, Bounded::exact(1.0)]),
        glam::DVec3::Z,
        range,
    )
}

/// `height_field_normal(dz_dx, dz_dy) = normalize_or((-dz_dx, -dz_dy, 1), (0, 0, 1))`.
pub fn height_field_normal(dz_dx: f32, dz_dy: f32, range: NumericRange) -> BVec3 {
    slope_normal(Bounded::input(dz_dx), Bounded::input(dz_dy), range)
}

/// `parametric_normal(du, dv)`: on the full-range path
/// `normalize_or_zero(cross(frexp_scale(du), frexp_scale(dv)))`; on the ordinary path the
/// cross product of the tangents clamped to 2^62 (nothing promised but finiteness beyond).
pub fn parametric_normal(du: Vec3, dv: Vec3, range: NumericRange) -> BVec3 {
    let (a, b) = match range {
        NumericRange::Full => (
            scaled_bounded(BVec3::input(du)),
            scaled_bounded(BVec3::input(dv)),
        ),
        NumericRange::Ordinary => (BVec3::input(du), BVec3::input(dv)),
    };
    let n = normalize_zero_bounded(a.cross(b), range);
    let largest = f64::from(du.abs().max_element().max(dv.abs().max_element()));
    if range == NumericRange::Ordinary && largest > TANGENT_CLAMP {
        return n.map(|c| c.with_error(f64::INFINITY));
    }
    let twin = reference::parametric_normal(du.as_dvec3(), dv.as_dvec3());
    if (n.value() - twin).length() > 1e-9 {
        // The twin calls tangents parallel where the full-range path's scaled cross product is
        // below 2^-126; the ordinary path may still find a direction there, or none.
        return BVec3(std::array::from_fn(|i| {
            Bounded::exact(twin[i]).with_error(2.0)
        }));
    }
    n
}
