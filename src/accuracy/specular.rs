use glam::Vec3;

use super::vector::normalize_zero_bounded;
use super::{BVec3, Bounded, U, ULP};
use crate::reference;
use crate::variant::NumericRange;

/// `specular_power(cos_angle, shininess) = min(pow(saturate(x), max(s, 0)), 1)`, 0 where x <= 0.
///
/// The base's error goes through exactly (x^s is monotone on [0, 1]). pow's own error, from
/// `exp2(s log2 x)` with P = s log2 x <= 0 and r = 2^P:
///   r [ln 2 (s 2^-21 + 3 ULP |P| + u |P|) + (3 + 2 |P|) ULP]
/// = r (ln 2 s 2^-21 + 3 ULP) + r |P| (ln 2 (u + 3 ULP) + 2 ULP),
/// with `r |P| <= 1 / (e ln 2)` and at most `hi^s |P(lo)|` over the base's range.
pub fn specular_power(cos_angle: f32, shininess: f32) -> Bounded {
    specular_power_bounded(Bounded::input(cos_angle), shininess)
}

pub(crate) fn specular_power_bounded(cos_angle: Bounded, shininess: f32) -> Bounded {
    let s = f64::from(shininess).max(0.0);
    let f = |x: f64| reference::specular_power(x, s);
    let x = cos_angle.value.clamp(0.0, 1.0);
    let lo = cos_angle.lo().clamp(0.0, 1.0);
    let hi = cos_angle.hi().clamp(0.0, 1.0);
    let value = f(x);
    let propagated = (f(hi) - value).max(value - f(lo));
    let own = if hi == 0.0 {
        0.0
    } else {
        let r_hi = f(hi);
        let p_lo = if s == 0.0 { 0.0 } else { s * lo.log2().abs() };
        let r_p = (r_hi * p_lo).min(1.0 / (std::f64::consts::E * std::f64::consts::LN_2));
        let ln2 = std::f64::consts::LN_2;
        let first = r_hi * (ln2 * s * 2f64.powi(-21) + 3.0 * ULP);
        let second = r_p * (ln2 * (U + 3.0 * ULP) + 2.0 * ULP);
        // Second-order terms of 2^(P + dP) = 2^P (1 + ln 2 dP + ...).
        1.01 * (first + second)
    };
    // The final min(., 1) is 1-Lipschitz and the exact value is at most 1: no further error.
    Bounded::exact(value).with_error(propagated + own + super::FLUSH)
}

/// `phong(n, l, v, s)`: `reflect(-l, n) = -l - 2 dot(n, -l) n` and `dot(v, r)`, rounded step by
/// step, then [`specular_power`].
pub fn phong(normal: Vec3, light_dir: Vec3, view_dir: Vec3, shininess: f32) -> Bounded {
    phong_bounded(
        BVec3::input(normal),
        BVec3::input(light_dir),
        BVec3::input(view_dir),
        shininess,
    )
}

pub(crate) fn phong_bounded(n: BVec3, l: BVec3, v: BVec3, shininess: f32) -> Bounded {
    let incident = -l;
    let twice = n.dot(incident) * 2.0;
    let reflect_dir = incident - n.scale(twice);
    specular_power_bounded(v.dot(reflect_dir), shininess)
}

/// `blinn_phong(n, l, v, s)`: the half vector `normalize_or_zero(l + v)`, `dot(n, h)`, then
/// [`specular_power`].
pub fn blinn_phong(
    normal: Vec3,
    light_dir: Vec3,
    view_dir: Vec3,
    shininess: f32,
    range: NumericRange,
) -> Bounded {
    blinn_phong_bounded(
        BVec3::input(normal),
        BVec3::input(light_dir),
        BVec3::input(view_dir),
        shininess,
        range,
    )
}

pub(crate) fn blinn_phong_bounded(
    n: BVec3,
    l: BVec3,
    v: BVec3,
    shininess: f32,
    range: NumericRange,
) -> Bounded {
    let halfway = normalize_zero_bounded(l + v, range);
    specular_power_bounded(n.dot(halfway), shininess)
}

/// `specular(n, l, v, s)` without defs: [`phong`].
pub fn specular(normal: Vec3, light_dir: Vec3, view_dir: Vec3, shininess: f32) -> Bounded {
    phong(normal, light_dir, view_dir, shininess)
}
