use glam::Vec3;

use super::order::{clamp, min, select};
use super::{BVec3, Bounded, sum};
use crate::reference::{MAX_COEFFICIENT, MAX_DISTANCE, MAX_RANGE, MIN_DENOMINATOR, MIN_NORMAL};

/// `attenuation(k, d)`: the clamps exact; `Kc + Kl d + Kq (d d)`, three rounded products and a
/// sum of three terms in any order (γ(2)); the quotient 2.5 ULP with the denominator's error
/// propagated. Where the largest coefficient is subnormal the select may go either way.
pub fn attenuation(coefficients: Vec3, d: f32) -> Bounded {
    attenuation_bounded(BVec3::input(coefficients), Bounded::input(d))
}

pub(crate) fn attenuation_bounded(coefficients: BVec3, d: Bounded) -> Bounded {
    let [kc, kl, kq] = coefficients.map(|k| clamp(k, 0.0, MAX_COEFFICIENT)).0;
    let d = clamp(d, 0.0, MAX_DISTANCE);
    let denominator = sum(&[kc, kl * d, kq * (d * d)]).max_const(MIN_DENOMINATOR);
    let quotient = Bounded::exact(1.0) / denominator;
    let largest = [kc, kl, kq].into_iter().fold(Bounded::exact(0.0), max);
    let none = Bounded::exact(1.0);
    if largest.value > 0.0 {
        select(quotient, none, largest.lo() <= 0.0)
    } else {
        select(none, quotient, largest.hi() > 0.0)
    }
}

fn max(a: Bounded, b: Bounded) -> Bounded {
    -min(-a, -b)
}

/// `range_window(d, range)`: the clamps exact, `min(d, r) / r` 2.5 ULP, then `x2 = x x`,
/// `1 - x2 x2` and its square rounded step by step (the saturate exact). A subnormal range may
/// be flushed, and the select on `range > 0` go either way.
pub fn range_window(d: f32, range: f32) -> Bounded {
    range_window_bounded(Bounded::input(d), range)
}

pub(crate) fn range_window_bounded(d: Bounded, range: f32) -> Bounded {
    let range = Bounded::input(range);
    let r = clamp(range, MIN_NORMAL, MAX_RANGE);
    let x = min(clamp(d, 0.0, MAX_DISTANCE), r) / r;
    let x2 = x * x;
    let w = clamp(Bounded::exact(1.0) - x2 * x2, 0.0, 1.0);
    let window = w * w;
    let none = Bounded::exact(1.0);
    if range.value > 0.0 {
        select(window, none, range.lo() <= 0.0)
    } else {
        select(none, window, range.hi() > 0.0)
    }
}

/// `inverse_square(d, range)`: [`attenuation`] with (0, 0, 1) times [`range_window`], one more
/// rounded product.
pub fn inverse_square(d: f32, range: f32) -> Bounded {
    let d = Bounded::input(d);
    attenuation_bounded(BVec3::exact(glam::DVec3::Z), d) * range_window_bounded(d, range)
}
