use glam::{DVec3, Vec3};

use super::{BVec3, Bounded, FLUSH, U, ULP, gamma};
use crate::reference::{self, MIN_NORMAL};

/// `frexp_scale(v)`: exact, but components that end up below 2^-126 may be flushed.
pub fn frexp_scale(v: Vec3) -> BVec3 {
    scaled(BVec3::input(v))
}

fn scaled(v: BVec3) -> BVec3 {
    let value = reference::frexp_scale(v.value());
    let factor = if v.value().abs().max_element() < MIN_NORMAL {
        1.0
    } else {
        value.abs().max_element() / v.value().abs().max_element()
    };
    BVec3(std::array::from_fn(|i| {
        Bounded::exact(value[i]).with_error(v.0[i].error * factor + FLUSH)
    }))
}

/// `normalize_or(v, fallback)` for an f32 input.
pub fn normalize_or(v: Vec3, fallback: Vec3) -> BVec3 {
    normalize_bounded(BVec3::input(v), fallback.as_dvec3())
}

/// `normalize_or_zero(v)` for an f32 input.
pub fn normalize_or_zero(v: Vec3) -> BVec3 {
    normalize_bounded(BVec3::input(v), DVec3::ZERO)
}

/// `normalize_or(v, fallback)` of a computed vector.
///
/// The power-of-two scaling is exact; `t * inverseSqrt(dot(t, t))` then costs
/// `γ(3)/2 + 2 ULP + u` relative per component. An input error `e` moves the direction by at
/// most `2 |e| / |v|`. Where the largest component could lie on either side of 2^-126, the
/// result may be the fallback or a unit vector.
pub(crate) fn normalize_bounded(v: BVec3, fallback: DVec3) -> BVec3 {
    let exact = v.value();
    let m = exact.abs().max_element();
    let m_error = v.error().max_element();
    let value = reference::normalize_or(exact, fallback);
    if m + m_error < MIN_NORMAL {
        return BVec3::exact(value);
    }
    // The computed largest component is at least each |v_i| - e_i: one exact component (the 1
    // of a height field's normal) settles it whatever the others' errors.
    let least = (exact.abs() - v.error()).max_element();
    if least < MIN_NORMAL {
        // The fallback, or any unit vector: within |fallback_i| + 1, or 2, of the exact value.
        return BVec3(std::array::from_fn(|i| {
            Bounded::exact(value[i]).with_error((1.0 + fallback[i].abs()).max(2.0))
        }));
    }
    let direction = (2.0 * v.error_norm() / exact.length()).min(2.0);
    let own = gamma(3) / 2.0 + 2.0 * ULP + U;
    BVec3(std::array::from_fn(|i| {
        let c = value[i];
        // A flushed scaled component, times inverseSqrt(.) <= 2, loses up to 2^-125.
        Bounded::exact(c).with_error(direction + own * (c.abs() + direction) + 2.0 * FLUSH)
    }))
}

pub(crate) fn normalize_zero_bounded(v: BVec3) -> BVec3 {
    normalize_bounded(v, DVec3::ZERO)
}

pub(crate) fn scaled_bounded(v: BVec3) -> BVec3 {
    scaled(v)
}
