//! `candela::attenuation` (`wgsl/attenuation.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    /// Distances beyond 2^42 count as 2^42 (`MAX_DISTANCE` in `candela::attenuation`).
    pub const MAX_DISTANCE: f64 = 4_398_046_511_104.0;
    /// Attenuation coefficients beyond 2^40 count as 2^40 (`MAX_COEFFICIENT`).
    pub const MAX_COEFFICIENT: f64 = 1_099_511_627_776.0;
    /// Denominators below 2^-40 count as 2^-40 (`MIN_DENOMINATOR`): no falloff exceeds 2^40.
    pub const MIN_DENOMINATOR: f64 = 1.0 / 1_099_511_627_776.0;
    /// Positive ranges beyond 2^126 count as 2^126 (`MAX_RANGE`).
    pub const MAX_RANGE: f64 = 8.507_059_173_023_462e37;

    use glam::DVec3;

    use crate::reference::MIN_NORMAL;

    /// `1 / (Kc + Kl d + Kq d^2)` with the coefficients clamped into [0, 2^40], d into [0, 2^42] and
    /// the denominator at least 2^-40; 1 where every coefficient is 0 (or negative). Twin of
    /// `candela::attenuation::attenuation`.
    pub fn attenuation(coefficients: DVec3, d: f64) -> f64 {
        let k = coefficients.clamp(DVec3::ZERO, DVec3::splat(MAX_COEFFICIENT));
        if k.max_element() <= 0.0 {
            return 1.0;
        }
        let d = d.clamp(0.0, MAX_DISTANCE);
        1.0 / (k.x + k.y * d + k.z * d * d).max(MIN_DENOMINATOR)
    }

    /// `saturate(1 - (d / range)^4)^2` with d clamped into [0, 2^42] and the range into
    /// [2^-126, 2^126]; 1 where `range <= 0`. Twin of `candela::attenuation::range_window`.
    pub fn range_window(d: f64, range: f64) -> f64 {
        if range <= 0.0 {
            return 1.0;
        }
        let r = range.clamp(MIN_NORMAL, MAX_RANGE);
        let x = d.clamp(0.0, MAX_DISTANCE).min(r) / r;
        let w = (1.0 - x.powi(4)).clamp(0.0, 1.0);
        w * w
    }

    /// `range_window(d, range) / d^2`, as `attenuation((0, 0, 1), d) * range_window(d, range)`.
    /// Twin of `candela::attenuation::inverse_square`.
    pub fn inverse_square(d: f64, range: f64) -> f64 {
        attenuation(DVec3::Z, d) * range_window(d, range)
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::order::{clamp, min, select};
    use crate::accuracy::{BVec3, Bounded, sum};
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
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::attenuation`: attenuation, range_window, inverse_square.

    use rand::Rng;
    use rand::rngs::StdRng;

    use glam::{Vec3, vec3};

    use crate::defs::NumericRange;
    use crate::verify::cases::one_scaled;
    use crate::verify::sample::{
        LEARNOPENGL_FALLOFF, falloff, log_uniform, stress_falloffs, uniform,
    };
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    /// Distances of the stress inputs: the light at the fragment, subnormal, tiny, the lecture's, at
    /// and beyond 2^42, 1e20, the f32 maximum, and negative.
    const STRESS_DISTANCES: [f32; 15] = [
        0.0,
        1e-40,
        f32::MIN_POSITIVE,
        1e-20,
        1e-6,
        0.5,
        1.0,
        7.0,
        3250.0,
        1e6,
        4_398_046_511_104.0,
        1e13,
        1e20,
        3e38,
        -1.0,
    ];

    /// Ranges of the stress inputs: none (0), negative, subnormal, tiny, the lecture's, huge.
    const STRESS_RANGES: [f32; 9] = [0.0, -1.0, 1e-40, 1e-20, 1.0, 7.0, 1e20, 8.6e37, 3e38];

    fn distance(rng: &mut StdRng) -> f32 {
        if rng.random_bool(0.9) {
            log_uniform(rng, 1e-3, 1e4) as f32
        } else {
            log_uniform(rng, 1e-30, 1e30) as f32
        }
    }

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::attenuation::attenuation",
            domain: "LearnOpenGL's table, random coefficients 1e-6..1e2 (some 0), d 1e-3..1e4 and 1e-30..1e30",
            rule: "clamps exact; 3 products u, sum of 3 γ(2); 1 / x 2.5 ULP",
            sample: |rng, _| {
                let (k, _) = falloff(rng);
                (Vec3::from(k), distance(rng))
            },
            edges: || {
                let mut edges: Vec<(Vec3, f32)> = LEARNOPENGL_FALLOFF
                    .iter()
                    .map(|&(d, kc, kl, kq)| (vec3(kc, kl, kq), d))
                    .collect();
                edges.push((Vec3::X, 1e20));
                edges.push((Vec3::Z, 0.0));
                edges.push((Vec3::ZERO, 3.0));
                edges
            },
            stress: || {
                stress_falloffs()
                    .iter()
                    .flat_map(|(k, _)| STRESS_DISTANCES.map(|d| (Vec3::from(*k), d)))
                    .collect()
            },
            check: |(k, d), g, _| {
                one_scaled(
                    g,
                    reference::attenuation(k.as_dvec3(), f64::from(d)),
                    accuracy::attenuation(k, d),
                )
            },
        }.case(),
        Declaration {
            function: "candela::attenuation::range_window",
            domain: "range 0.1..100, d in [0, 1.2 range); d 1e-30..1e30 with no range",
            rule: "clamps exact; min(d, r) / r 2.5 ULP, then x^2, 1 - x^4 and its square u each",
            sample: window_sample,
            edges: window_edges,
            stress: window_stress,
            check: |(d, r), g, _| {
                one_scaled(
                    g,
                    reference::range_window(f64::from(d), f64::from(r)),
                    accuracy::range_window(d, r),
                )
            },
        }.case(),
        Declaration {
            function: "candela::attenuation::inverse_square",
            domain: "as for range_window",
            rule: "attenuation((0, 0, 1), d) times range_window, one more product u",
            sample: window_sample,
            edges: window_edges,
            stress: window_stress,
            check: |(d, r), g, _| {
                one_scaled(
                    g,
                    reference::inverse_square(f64::from(d), f64::from(r)),
                    accuracy::inverse_square(d, r),
                )
            },
        }.case(),
    ]
    }

    fn window_sample(rng: &mut StdRng, _: NumericRange) -> (f32, f32) {
        if rng.random_bool(0.8) {
            let r = log_uniform(rng, 0.1, 100.0);
            (uniform(rng, 0.0, 1.2 * r), r as f32)
        } else {
            (distance(rng), 0.0)
        }
    }

    fn window_edges() -> Vec<(f32, f32)> {
        vec![
            (0.0, 10.0),
            (10.0, 10.0),
            (9.999, 10.0),
            (5.0, 10.0),
            (20.0, 10.0),
            (0.0, 0.0),
            (1e20, 0.0),
            (1e20, 1e20),
            (3.0, -2.0),
        ]
    }

    fn window_stress() -> Vec<(f32, f32)> {
        STRESS_RANGES
            .iter()
            .flat_map(|&r| STRESS_DISTANCES.map(|d| (d, r)))
            .collect()
    }
}
