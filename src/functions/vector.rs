//! `candela::vector` (`wgsl/vector.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// The smallest normal f32, 2^-126: vectors whose largest component is below it count as zero
    /// (`MIN_NORMAL` in `candela::vector`), because GPUs may flush such values to zero.
    pub const MIN_NORMAL: f64 = f32::MIN_POSITIVE as f64;

    fn max_abs(v: DVec3) -> f64 {
        v.abs().max_element()
    }

    /// `v * 2^k`, with the power of two that brings `max_i |v_i|` into [0.5, 1), k clamped to
    /// [-126, 126]; `v` itself where `max_i |v_i| < 2^-126`. Twin of `candela::vector::frexp_scale`.
    pub fn frexp_scale(v: DVec3) -> DVec3 {
        v * power_of_two_scale(max_abs(v))
    }

    /// `2^k` with `k = clamp(-e, -126, 126)` for `largest = f 2^e`, f in [0.5, 1); 1 where
    /// `largest < 2^-126`: the scaling of `frexp_scale` and `normal_matrix`.
    pub(crate) fn power_of_two_scale(largest: f64) -> f64 {
        if largest < MIN_NORMAL {
            return 1.0;
        }
        // The exponent read off the f64 bits (largest is normal here).
        let e = ((largest.to_bits() >> 52) & 0x7ff) as i32 - 1022;
        2f64.powi((-e).clamp(-126, 126))
    }

    /// `v / |v|`, or `fallback` where `max_i |v_i| < 2^-126`. Twin of `candela::vector::normalize_or`.
    pub fn normalize_or(v: DVec3, fallback: DVec3) -> DVec3 {
        if max_abs(v) < MIN_NORMAL {
            return fallback;
        }
        // Scaling first keeps the f64 arithmetic exact-range for every f32 input as well.
        let t = v / max_abs(v);
        t / t.length()
    }

    /// `v / |v|`, or zero where `v` counts as zero. Twin of `candela::vector::normalize_or_zero`.
    pub fn normalize_or_zero(v: DVec3) -> DVec3 {
        normalize_or(v, DVec3::ZERO)
    }

    /// `(to_pos - from_pos) / |to_pos - from_pos|`, or zero where the points coincide. Twin of
    /// `candela::vector::direction_to`.
    pub fn direction_to(to_pos: DVec3, from_pos: DVec3) -> DVec3 {
        normalize_or_zero(to_pos - from_pos)
    }
}

pub mod bound {
    use glam::{DVec3, Vec3};

    use crate::accuracy::{BVec3, Bounded, FLUSH, U, ULP, gamma};
    use crate::defs::NumericRange;
    use crate::reference::{self, MIN_NORMAL};

    /// The ordinary path's largest component in `candela::vector`, 2^63: past it the result is
    /// the fallback.
    pub(crate) const ORDINARY_CLAMP: f64 = 9_223_372_036_854_775_808.0;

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

    /// `normalize_or(v, fallback)` for an f32 input, on the numeric path `range`.
    pub fn normalize_or(v: Vec3, fallback: Vec3, range: NumericRange) -> BVec3 {
        normalize_bounded(BVec3::input(v), fallback.as_dvec3(), range)
    }

    /// `normalize_or_zero(v)` for an f32 input, on the numeric path `range`.
    pub fn normalize_or_zero(v: Vec3, range: NumericRange) -> BVec3 {
        normalize_zero_bounded(BVec3::input(v), range)
    }

    /// `direction_to(to_pos, from_pos)` on the numeric path `range`: the difference rounded once (`u`
    /// relative; under `CANDELA_FULL_RANGE` of the halved points, each halving exact but for a flush
    /// below 2^-125), then normalize's rule.
    pub fn direction_to(to_pos: Vec3, from_pos: Vec3, range: NumericRange) -> BVec3 {
        direction_to_bounded(BVec3::input(to_pos), BVec3::input(from_pos), range)
    }

    /// `direction_to(to_pos, from_pos)` of computed points.
    pub(crate) fn direction_to_bounded(to: BVec3, from: BVec3, range: NumericRange) -> BVec3 {
        let separation = match range {
            NumericRange::Ordinary => to - from,
            NumericRange::Full => halved(to) - halved(from),
        };
        normalize_zero_bounded(separation, range)
    }

    /// `0.5 * v`: exact, but for a product that falls below 2^-126 and may be flushed.
    pub(crate) fn halved(v: BVec3) -> BVec3 {
        v.map(|x| Bounded::exact(0.5 * x.value).with_error(0.5 * x.error + FLUSH))
    }

    /// `normalize_or(v, fallback)` of a computed vector.
    pub(crate) fn normalize_bounded(v: BVec3, fallback: DVec3, range: NumericRange) -> BVec3 {
        match range {
            NumericRange::Full => normalize_full_range(v, fallback),
            NumericRange::Ordinary => normalize_ordinary(v, fallback, true),
        }
    }

    /// `normalize_or_zero(v)` of a computed vector.
    pub(crate) fn normalize_zero_bounded(v: BVec3, range: NumericRange) -> BVec3 {
        match range {
            NumericRange::Full => normalize_full_range(v, DVec3::ZERO),
            NumericRange::Ordinary => normalize_ordinary(v, DVec3::ZERO, false),
        }
    }

    /// Where the result may be the fallback or any unit vector (or, on the ordinary path, a vector
    /// shorter than 1): within `|fallback_i| + 1`, or 2, of the exact value.
    fn either(value: DVec3, fallback: DVec3) -> BVec3 {
        BVec3(std::array::from_fn(|i| {
            Bounded::exact(value[i]).with_error((1.0 + fallback[i].abs()).max(2.0))
        }))
    }

    /// The unit vector `value` with direction error `direction` (from the input's errors) and an
    /// own relative error `own`; a component flushed at the end loses 2^-126 more.
    fn unit(value: DVec3, direction: f64, own: f64) -> BVec3 {
        BVec3(std::array::from_fn(|i| {
            let c = value[i];
            Bounded::exact(c).with_error(direction + own * (c.abs() + direction) + 2.0 * FLUSH)
        }))
    }

    /// The full-range path. The power-of-two scaling is exact; `t * inverseSqrt(dot(t, t))` then
    /// costs `γ(3)/2 + 2 ULP + u` relative per component. An input error `e` moves the direction by
    /// at most `2 |e| / |v|`. Where the largest component could lie on either side of 2^-126, the
    /// result may be the fallback or a unit vector.
    fn normalize_full_range(v: BVec3, fallback: DVec3) -> BVec3 {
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
            return either(value, fallback);
        }
        let direction = (2.0 * v.error_norm() / exact.length()).min(2.0);
        unit(value, direction, gamma(3) / 2.0 + 2.0 * ULP + U)
    }

    /// The ordinary path: `d = dot(v, v)`, `v * inverseSqrt(max(d, 2^-126))`, and the fallback
    /// where `d < 2^-126` (`select`, only with a fallback; without one the product itself is the
    /// result) or where a component passes 2^63 (zero without a fallback).
    /// - a component that may pass 2^63: the result may be the fallback (error 2);
    /// - `d` costs `γ(3) d` and, for each square that may be flushed, 2^-126: `δ = γ(3) + 3 2^-126
    ///   / d` relative, so inverseSqrt's argument is off by δ and the result by `δ/2 + 2 ULP + u`;
    /// - where `d` may fall below 2^-126 the result may be the fallback or a shorter vector.
    fn normalize_ordinary(v: BVec3, fallback: DVec3, select: bool) -> BVec3 {
        let exact = v.value();
        let value = reference::normalize_or(exact, fallback);
        let error = v.error_norm();
        if (exact.abs() + v.error()).max_element() > ORDINARY_CLAMP {
            return either(value, fallback);
        }
        let length = exact.length();
        let own = gamma(3) + 3.0 * FLUSH / (length * length).max(FLUSH);
        let d_hi = (length + error).powi(2) * (1.0 + gamma(3)) + 3.0 * FLUSH;
        let d_lo = (length - error).max(0.0).powi(2) * (1.0 - gamma(3)) - 3.0 * FLUSH;
        // An exact 0: w = 0, d = 0 and the product w * inverseSqrt(2^-126) is exactly 0 (or the
        // select takes the fallback), whatever the flush allowance above.
        if length + error == 0.0 {
            return BVec3::exact(value);
        }
        if d_hi < MIN_NORMAL && value == fallback && select {
            // Certainly the fallback.
            return BVec3::exact(value);
        }
        if d_lo < MIN_NORMAL {
            return either(value, fallback);
        }
        let direction = (2.0 * error / length).min(2.0);
        unit(value, direction, own / 2.0 + 2.0 * ULP + U)
    }

    pub(crate) fn scaled_bounded(v: BVec3) -> BVec3 {
        scaled(v)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::vector`: frexp_scale, normalize_or, normalize_or_zero, direction_to.

    use glam::{Vec3, vec3};

    use crate::defs::NumericRange;
    use crate::verify::cases::{NORMALIZE, three, vector_in, wide_vector};
    use crate::verify::sample::{ORDINARY_EDGES, point, stress_vectors, unit};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    const COINCIDENT: &str = "exact (power-of-two scaling), flush 2^-126";

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::vector::frexp_scale",
            domain: "components of magnitude 1e-30..1e30 and 0",
            rule: COINCIDENT,
            sample: |rng, _| (wide_vector(rng),),
            edges: || {
                let mut edges = vec![
                    (Vec3::ZERO,),
                    (vec3(3.0e38, -1.0, 0.0),),
                    (vec3(1.0e-40, 0.0, 0.0),),
                    (vec3(f32::MIN_POSITIVE, 1e-45, 0.0),),
                    (vec3(0.5, 0.25, -1.0),),
                ];
                // Every biased exponent of the largest component, 0 (subnormal) to 254, at
                // the bottom and the top of its binade: the scale is built from its bits.
                for e in 0..=254u32 {
                    for mantissa in [1u32, 0x7f_ffff] {
                        let m = f32::from_bits((e << 23) | mantissa);
                        edges.push((vec3(-m, 0.75 * m, 0.0),));
                    }
                }
                edges
            },
            stress: stress_one_vector,
            check: |(v,), g, _| {
                three(
                    g,
                    reference::frexp_scale(v.as_dvec3()),
                    accuracy::frexp_scale(v),
                )
            },
        }.case(),
        Declaration {
            function: "candela::vector::normalize_or",
            domain: "v of length 1e-15..1e18 (ordinary), 1e-30..1e30 (full range); fallback a unit vector",
            rule: NORMALIZE,
            sample: |rng, range| (vector_in(rng, range), unit(rng)),
            edges: || {
                vec![
                    (Vec3::ZERO, Vec3::Z),
                    (vec3(1e-40, 0.0, 0.0), Vec3::Y),
                    (vec3(1e20, 1e20, -1e20), Vec3::Z),
                    (Vec3::splat(1e-20), Vec3::Z),
                    (Vec3::splat(3e38), Vec3::Z),
                ]
            },
            stress: stress_normalize_or,
            check: |(v, fallback), g, range| {
                three(
                    g,
                    reference::normalize_or(v.as_dvec3(), fallback.as_dvec3()),
                    accuracy::normalize_or(v, fallback, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::vector::normalize_or_zero",
            domain: "v of length 1e-15..1e18 (ordinary), 1e-30..1e30 (full range)",
            rule: NORMALIZE,
            sample: |rng, range| (vector_in(rng, range),),
            edges: || {
                vec![
                    (Vec3::ZERO,),
                    (vec3(-1e-39, 0.0, 0.0),),
                    (vec3(0.0, 5e37, 0.0),),
                ]
            },
            stress: stress_one_vector,
            check: |(v,), g, range| {
                three(
                    g,
                    reference::normalize_or_zero(v.as_dvec3()),
                    accuracy::normalize_or_zero(v, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::vector::direction_to",
            domain: "points with coordinates below 1e4 (ordinary), 1e20 (full range)",
            rule: "one rounding (u relative; the full range's halving exact, flush 2^-126), then \
                   normalize's",
            sample: |rng, range| {
                let half = match range {
                    NumericRange::Ordinary => 1e4,
                    NumericRange::Full => 1e20,
                };
                (point(rng, half), point(rng, half))
            },
            edges: || {
                vec![
                    (Vec3::ZERO, Vec3::ZERO),
                    (vec3(1.0, 2.0, 3.0), vec3(1.0, 2.0, 3.0)),
                    (vec3(3e38, -3e38, 1.0), vec3(-3e38, 3e38, 1.0)),
                    (vec3(1e-45, -1e-45, 0.0), vec3(-1e-45, 1e-45, 0.0)),
                    (vec3(1e-38, 0.0, 0.0), vec3(-1e-38, 0.0, 0.0)),
                ]
            },
            stress: stress_direction_to,
            check: |(to, from), g, range| {
                three(
                    g,
                    reference::direction_to(to.as_dvec3(), from.as_dvec3()),
                    accuracy::direction_to(to, from, range),
                )
            },
        }.case(),
    ]
    }

    /// Pairs of points at the ordinary domain's edges, on both sides, and the stress vectors
    /// against their negations.
    fn stress_direction_to() -> Vec<(Vec3, Vec3)> {
        let mut out: Vec<(Vec3, Vec3)> = ORDINARY_EDGES
            .iter()
            .flat_map(|&e| {
                [
                    (vec3(e, 0.0, -e), vec3(-e, 0.0, e)),
                    (vec3(e, 1.0, 0.0), Vec3::Y),
                ]
            })
            .collect();
        out.extend(stress_vectors().iter().map(|&v| (v, -v)));
        out
    }

    fn stress_one_vector() -> Vec<(Vec3,)> {
        stress_vectors().iter().map(|&v| (v,)).collect()
    }

    fn stress_normalize_or() -> Vec<(Vec3, Vec3)> {
        stress_vectors().iter().map(|&v| (v, Vec3::Z)).collect()
    }
}
