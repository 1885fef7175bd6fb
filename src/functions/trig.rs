//! `candela::trig` (`wgsl/trig.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    /// The coefficients `S3, S5, S7, S9` of `candela::trig`, as the f32s the WGSL declares:
    /// `P(y) = y + S3 y^3 + S5 y^5 + S7 y^7 + S9 y^9`, sin's f32 minimax polynomial on
    /// [-pi/2, pi/2] for the absolute error, with the linear term fixed at 1.
    pub const SIN_COEFFICIENTS: [f32; 4] = [
        -0.166_666_57,
        0.008_333_009,
        -0.000_198_060_5,
        2.598_921_8e-6,
    ];

    /// `sin x`, of the f32 input exactly. Twin of `candela::trig::sine` on [-pi, pi].
    pub fn sine(x: f64) -> f64 {
        x.sin()
    }

    /// `cos x`, of the f32 input exactly. Twin of `candela::trig::cosine` on [-pi, pi].
    pub fn cosine(x: f64) -> f64 {
        x.cos()
    }

    /// `P(y) = y + y^3 (S3 + y^2 (S5 + y^2 (S7 + y^2 S9)))` with [`SIN_COEFFICIENTS`] in exact
    /// (f64) arithmetic: what `candela::trig` evaluates after its fold, before any f32 rounding. The
    /// bound model measures the polynomial's truncation `|P(y) - sin y|` with it.
    pub fn sin_polynomial(y: f64) -> f64 {
        let [s3, s5, s7, s9] = SIN_COEFFICIENTS.map(f64::from);
        let z = y * y;
        y + y * z * (s3 + z * (s5 + z * (s7 + z * s9)))
    }
}

pub mod bound {
    use std::f64::consts::{FRAC_PI_2, PI};

    use crate::accuracy::Bounded;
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
    #[non_exhaustive]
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
        let curvature = m
            * (6.0 * s3.abs()
                + m * m * (20.0 * s5 + m * m * (42.0 * s7.abs() + m * m * 72.0 * s9)));
        let propagated = t.error + (slope.abs() + e * curvature) * e;
        Bounded::rounded(reference::sin_polynomial(y), propagated, 0.5).error
    }

    /// The bound at a folded angle `y` (the f32 one within `e`) whose sine is `value`: the
    /// evaluation's, the polynomial's own truncation `|P(y) - sin y|` (with f64's rounding of both),
    /// and `shift`, how far f64's `y` can be from the exact one.
    fn folded(y: f64, e: f64, shift: f64, value: f64) -> Bounded {
        let truncation =
            (reference::sin_polynomial(y) - y.sin()).abs() + 8.0 * f64::EPSILON * y.abs();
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
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::trig`: sine, cosine.

    use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::verify::cases::one;
    use crate::verify::sample::{log_uniform, uniform};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    const DOMAIN: &str = "x in [-pi, pi] (the f32s up to f32(pi), just above pi), uniform and |x| log-uniform from 1e-30";
    const RULE: &str = "fold exact (Sterbenz) but its low part, u; Horner on magnitudes, each of P's 10 operations u; P's truncation (f32 minimax, < 5e-9)";

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::trig::sine",
                domain: DOMAIN,
                rule: RULE,
                sample: |rng, _| angle(rng),
                edges,
                stress,
                check: |(x,), g, _| one(g, reference::sine(f64::from(x)), accuracy::sine(x)),
            }
            .case(),
            Declaration {
                function: "candela::trig::cosine",
                domain: DOMAIN,
                rule: RULE,
                sample: |rng, _| angle(rng),
                edges,
                stress,
                check: |(x,), g, _| one(g, reference::cosine(f64::from(x)), accuracy::cosine(x)),
            }
            .case(),
        ]
    }

    fn angle(rng: &mut StdRng) -> (f32,) {
        let x = if rng.random_bool(0.7) {
            uniform(rng, -std::f64::consts::PI, std::f64::consts::PI)
        } else {
            let m = log_uniform(rng, 1e-30, std::f64::consts::PI) as f32;
            if rng.random_bool(0.5) { m } else { -m }
        };
        (x,)
    }

    /// The largest f32 below pi: `candela::surface::wrap_angle`'s clamp.
    const PI_BELOW: f32 = 3.141_592_5;

    fn edges() -> Vec<(f32,)> {
        [
            0.0, -0.0, FRAC_PI_4, -FRAC_PI_4, FRAC_PI_2, -FRAC_PI_2, PI, -PI, PI_BELOW, -PI_BELOW,
            1.0, 2.0, 3.0, 1e-20, 1e-40, -1e-45,
        ]
        .iter()
        .map(|&x| (x,))
        .collect()
    }

    /// Where the arithmetic changes: four ULP either side of pi/4 (where cosine's subtraction
    /// becomes exact) and pi/2 (where sine folds), the eight f32s up to pi; where the cubic term
    /// drops below half an ULP (6e-4); tiny, smallest normal and subnormal angles.
    fn stress() -> Vec<(f32,)> {
        let mut xs = Vec::new();
        for centre in [FRAC_PI_4, FRAC_PI_2] {
            xs.extend((0..=8).map(|k| f32::from_bits(centre.to_bits() - 4 + k)));
        }
        xs.extend((0..8).map(|k| f32::from_bits(PI.to_bits() - k)));
        xs.extend([
            f32::MIN_POSITIVE,
            f32::MIN_POSITIVE / 2.0,
            1e-38,
            1e-30,
            1e-10,
            1e-5,
            6e-4,
            0.1,
        ]);
        xs.iter().flat_map(|&x| [(x,), (-x,)]).collect()
    }
}
