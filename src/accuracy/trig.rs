use std::f64::consts::{FRAC_PI_2, PI};

use super::Bounded;
use crate::reference::{self, SIN_COEFFICIENTS};

/// `PI` and `HALF_PI` of `candela::trig`: the f32s nearest pi and pi/2 (both above them).
const PI_HI: f64 = std::f32::consts::PI as f64;
const HALF_PI_HI: f64 = std::f32::consts::FRAC_PI_2 as f64;
/// `PI_LO` and `HALF_PI_LO`: what the f32 constants above miss, rounded to f32 themselves.
const PI_LO: f64 = (PI - PI_HI) as f32 as f64;
const HALF_PI_LO: f64 = (FRAC_PI_2 - HALF_PI_HI) as f32 as f64;
/// What each two-part constant misses of pi or pi/2 (PI_LO's own rounding), and what it loses
/// if the implementation adds the parts first: WGSL allows reassociation, `PI + PI_LO` rounds
/// to `PI`, and lavapipe does it (its `sine` of f32 pi is 0, not -8.7e-8).
const PI_MISSED: f64 = (PI - PI_HI - PI_LO).abs();
const HALF_PI_MISSED: f64 = (FRAC_PI_2 - HALF_PI_HI - HALF_PI_LO).abs();
const PI_FOLDED: f64 = -PI_LO;
const HALF_PI_FOLDED: f64 = -HALF_PI_LO;
/// f64's own pi and rounding of `pi - |x|`, where the twin and the bound compute a folded angle:
/// it moves the angle, and so the sine, by less than this.
const F64_FOLD: f64 = 1e-15;

/// The largest bound of [`sine`] and [`cosine`] over [-pi, pi]: what a caller of
/// `candela::trig` may assume at any angle there (the bounds of `candela::surface` under
/// `CANDELA_ACCURATE_TRIG`). Dense sampling of both bounds stays below it (see the tests).
pub const SIN_COS_ERROR: f64 = 2.6e-7;

/// Where sine and cosine come from in a function that takes them: the bound of each.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trig {
    /// WGSL's `sin` and `cos`: 2^-11 absolute on [-pi, pi], nothing outside.
    Builtin,
    /// `candela::trig::{sine, cosine}` (`CANDELA_ACCURATE_TRIG`): [`SIN_COS_ERROR`].
    Accurate,
}

impl Trig {
    /// The absolute error of sin and cos of an f32 angle in [-pi, pi].
    pub fn error(self) -> f64 {
        match self {
            Trig::Builtin => 1.0 / 2048.0,
            Trig::Accurate => SIN_COS_ERROR,
        }
    }
}

/// `|computed P(y_c) - P(y)|` for the f32 evaluation of `candela::trig`'s polynomial at a
/// computed angle `y_c` with `|y_c - y| <= e`.
///
/// The cubic part `t = (y z) Q(z)`, `z = y y`, rounds at each of its nine operations; its
/// bound is taken on magnitudes (`|y| + e` and the coefficients' absolute values), which bound
/// every intermediate from above whatever the signs. The angle's error enters through P's slope:
/// `|P'(y)| e` plus `e^2 max |P''|`; near `|y| = pi/2`, where the folds round the most, P is flat.
/// The final `y + t` rounds relative to `|P(y)|`.
fn polynomial(y: f64, e: f64) -> f64 {
    let c = SIN_COEFFICIENTS.map(|c| Bounded::exact(f64::from(c).abs()));
    let magnitude = Bounded::exact(y.abs() + e);
    let z = magnitude * magnitude;
    let q = c[0] + z * (c[1] + z * (c[2] + z * c[3]));
    let t = (magnitude * z) * q;
    let [s3, s5, s7, s9] = SIN_COEFFICIENTS.map(f64::from);
    let (y2, m) = (y * y, y.abs() + e);
    let slope = 1.0 + y2 * (3.0 * s3 + y2 * (5.0 * s5 + y2 * (7.0 * s7 + y2 * 9.0 * s9)));
    let curvature =
        m * (6.0 * s3.abs() + m * m * (20.0 * s5 + m * m * (42.0 * s7.abs() + m * m * 72.0 * s9)));
    let propagated = t.error + (slope.abs() + e * curvature) * e;
    Bounded::rounded(reference::sin_polynomial(y), propagated, 0.5).error
}

/// The bound at a folded angle `y` (the f32 one within `e`) whose sine is `value`: the
/// evaluation's, the polynomial's own truncation `|P(y) - sin y|` (with f64's rounding of both),
/// and `shift`, how far f64's `y` can be from the exact one.
fn folded(y: f64, e: f64, shift: f64, value: f64) -> Bounded {
    let truncation = (reference::sin_polynomial(y) - y.sin()).abs() + 8.0 * f64::EPSILON * y.abs();
    Bounded::exact(value).with_error(polynomial(y, e + shift) + truncation + shift)
}

/// `sine(x)`: `y = |x|`, or `pi - |x|` beyond pi/2, where `PI - |x|` is exact (Sterbenz) and
/// only `+ PI_LO` rounds; then P. Outside [-pi, pi] nothing is promised.
pub fn sine(x: f32) -> Bounded {
    let value = reference::sine(f64::from(x));
    let input = Bounded::input(x);
    let a = f64::from(x.abs());
    if a > PI_HI {
        return Bounded::exact(value).with_error(f64::INFINITY);
    }
    if a > HALF_PI_HI {
        let y = Bounded::rounded(PI - a, input.error + PI_MISSED + PI_FOLDED, 0.5);
        folded(y.value, y.error, F64_FOLD, value)
    } else {
        folded(a, input.error, 0.0, value)
    }
}

/// `cosine(x) = P(pi/2 - |x|)`: `HALF_PI - |x|` is exact for `|x| >= pi/4` (Sterbenz) and
/// rounds below, where P's slope is small; `+ HALF_PI_LO` rounds. Outside [-pi, pi] nothing is
/// promised.
pub fn cosine(x: f32) -> Bounded {
    let value = reference::cosine(f64::from(x));
    let input = Bounded::input(x);
    let a = f64::from(x.abs());
    if a > PI_HI {
        return Bounded::exact(value).with_error(f64::INFINITY);
    }
    let difference = if a >= HALF_PI_HI / 2.0 {
        Bounded::exact(HALF_PI_HI - a).with_error(input.error)
    } else {
        Bounded::rounded(HALF_PI_HI - a, input.error, 0.5)
    };
    let propagated = difference.error + HALF_PI_MISSED + HALF_PI_FOLDED;
    let y = Bounded::rounded(FRAC_PI_2 - a, propagated, 0.5);
    folded(y.value, y.error, F64_FOLD, value)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every f32 in [0, PI] at a stride of their bits, and a uniform grid: both signs.
    fn angles() -> impl Iterator<Item = f32> {
        let top = std::f32::consts::PI.to_bits();
        let by_bits = (0..=top).step_by(997).map(f32::from_bits);
        let grid = (0..=1_000_000).map(|i| (f64::from(i) * PI_HI / 1e6) as f32);
        by_bits
            .chain(grid)
            .chain([std::f32::consts::PI, std::f32::consts::FRAC_PI_2])
            .flat_map(|x| [x, -x])
    }

    #[test]
    fn the_constant_covers_every_pointwise_bound() {
        let (mut sine_max, mut cosine_max) = ((0.0f64, 0.0), (0.0f64, 0.0));
        for x in angles() {
            let (s, c) = (sine(x), cosine(x));
            assert!(s.error.is_finite() && c.error.is_finite(), "{x}");
            if s.error > sine_max.0 {
                sine_max = (s.error, x);
            }
            if c.error > cosine_max.0 {
                cosine_max = (c.error, x);
            }
        }
        eprintln!("largest bounds on [-pi, pi]: sine {sine_max:?}, cosine {cosine_max:?}");
        assert!(sine_max.0 <= SIN_COS_ERROR && cosine_max.0 <= SIN_COS_ERROR);
        // Far tighter than WGSL's own: that is the point of the module.
        assert!(SIN_COS_ERROR < Trig::Builtin.error() / 1000.0);
    }

    #[test]
    fn the_polynomial_truncates_by_less_than_the_documented_5e_9() {
        let top = HALF_PI_HI + 1e-7;
        let worst = (0..=2_000_000)
            .map(|i| f64::from(i) * top / 2e6)
            .map(|y| (reference::sin_polynomial(y) - y.sin()).abs())
            .fold(0.0, f64::max);
        eprintln!("truncation on [0, pi/2]: {worst:.4e}");
        assert!(worst < 5.0e-9, "{worst}");
    }

    #[test]
    fn the_bounds_are_exact_where_the_arithmetic_is() {
        // sin 0 = 0 and tiny angles: only flushes (2^-126) are possible.
        assert!(sine(0.0).error < 1e-37);
        assert!(sine(1e-30).error < 1e-29);
        assert_eq!(sine(1e-40).value, f64::from(1e-40f32));
        // Outside the domain nothing is promised.
        assert!(sine(4.0).error.is_infinite() && cosine(-4.0).error.is_infinite());
    }
}
