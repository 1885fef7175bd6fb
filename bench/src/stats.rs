//! Medians, spreads and error statistics of the benchmarks.

use glam::DVec3;

/// The median and interquartile range of a set of samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The median.
    pub median: f64,
    /// The first quartile.
    pub low: f64,
    /// The third quartile.
    pub high: f64,
}

impl Spread {
    /// The median and quartiles of `samples` (linear interpolation between order statistics);
    /// NaN for no samples.
    pub fn of(samples: &[f64]) -> Spread {
        let mut sorted: Vec<f64> = samples.to_vec();
        sorted.sort_by(f64::total_cmp);
        Spread {
            median: quantile(&sorted, 0.5),
            low: quantile(&sorted, 0.25),
            high: quantile(&sorted, 0.75),
        }
    }

    /// The interquartile range relative to the median: `(high - low) / median`.
    pub fn relative(&self) -> f64 {
        (self.high - self.low) / self.median
    }
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        n => {
            let at = q * (n - 1) as f64;
            let (i, f) = (at.floor() as usize, at.fract());
            let next = sorted[(i + 1).min(n - 1)];
            sorted[i] + f * (next - sorted[i])
        }
    }
}

/// What a group's error is measured in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// Linear colour, `max |c - c_ref|` over the three channels (1 is full intensity; one 8-bit
    /// step is 1/255 ~ 3.9e-3).
    Color,
    /// The angle between the unit normal and the exact one, `atan2(|a x b|, a . b)`, in radians.
    Angle,
    /// The absolute difference of a height, in the surface's units.
    Height,
    /// A vertex stage's outputs, a position and a unit normal (six floats): the larger of the
    /// position's largest absolute difference and the normal's [`Unit::Angle`].
    Varyings,
    /// One positive quantity that spans many orders of magnitude (a light's falloff), relative:
    /// `|r - e| / e`; 0 where both are 0, infinite where only the exact one is.
    Relative,
}

impl Unit {
    /// f32s per element in this unit's results.
    pub fn floats(self) -> usize {
        match self {
            Unit::Color | Unit::Angle => 3,
            Unit::Height | Unit::Relative => 1,
            Unit::Varyings => 6,
        }
    }

    /// The unit as the table shows it.
    pub fn describe(self) -> &'static str {
        match self {
            Unit::Color => "linear colour, max over channels",
            Unit::Angle => "angle, radians",
            Unit::Height => "height, surface units",
            Unit::Relative => "relative, |r - e| / e",
            Unit::Varyings => {
                "the larger of the position's (surface units) and the normal's angle (radians)"
            }
        }
    }

    /// The error of one element: `result` from the GPU against `exact`, both packed as
    /// [`Unit::floats`] values. A non-finite result has an infinite error; a zero normal where
    /// the exact one is a unit vector has the error pi.
    pub fn error(self, result: &[f32], exact: &[f64]) -> f64 {
        if result.iter().any(|v| !v.is_finite()) {
            return f64::INFINITY;
        }
        match self {
            Unit::Color => result
                .iter()
                .zip(exact)
                .map(|(&r, &e)| (f64::from(r) - e).abs())
                .fold(0.0, f64::max),
            Unit::Height => (f64::from(result[0]) - exact[0]).abs(),
            Unit::Relative => {
                let (r, e) = (f64::from(result[0]), exact[0]);
                match (r == e, e == 0.0) {
                    (true, _) => 0.0,
                    (false, true) => f64::INFINITY,
                    (false, false) => ((r - e) / e).abs(),
                }
            }
            Unit::Varyings => Unit::Color
                .error(&result[..3], &exact[..3])
                .max(Unit::Angle.error(&result[3..], &exact[3..])),
            Unit::Angle => {
                let a = DVec3::new(result[0].into(), result[1].into(), result[2].into());
                let b = DVec3::from_slice(exact);
                if a == DVec3::ZERO {
                    return if b == DVec3::ZERO {
                        0.0
                    } else {
                        std::f64::consts::PI
                    };
                }
                a.cross(b).length().atan2(a.dot(b))
            }
        }
    }
}

/// A variant's error over every element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Errors {
    /// The largest error (infinite if any result is not finite).
    pub max: f64,
    /// The median error.
    pub median: f64,
    /// How many results are not finite.
    pub non_finite: usize,
}

impl Errors {
    /// The errors of `results` against `exact`, element by element, in `unit`.
    pub fn of(unit: Unit, results: &[f32], exact: &[f64]) -> Errors {
        let n = unit.floats();
        let mut errors: Vec<f64> = results
            .chunks_exact(n)
            .zip(exact.chunks_exact(n))
            .map(|(r, e)| unit.error(r, e))
            .collect();
        let non_finite = results
            .chunks_exact(n)
            .filter(|r| r.iter().any(|v| !v.is_finite()))
            .count();
        if errors.is_empty() {
            return Errors {
                max: f64::NAN,
                median: f64::NAN,
                non_finite,
            };
        }
        let max = errors.iter().copied().fold(0.0, f64::max);
        let middle = errors.len() / 2;
        let (_, median, _) = errors.select_nth_unstable_by(middle, f64::total_cmp);
        Errors {
            max,
            median: *median,
            non_finite,
        }
    }

    /// The worse of two: the larger maximum, median and count.
    pub fn worst(self, other: Errors) -> Errors {
        Errors {
            max: self.max.max(other.max),
            median: self.median.max(other.median),
            non_finite: self.non_finite.max(other.non_finite),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quartiles_interpolate_between_order_statistics() {
        let s = Spread::of(&[5.0, 1.0, 3.0, 2.0, 4.0]);
        assert_eq!((s.low, s.median, s.high), (2.0, 3.0, 4.0));
        let s = Spread::of(&[1.0, 2.0]);
        assert_eq!(s.median, 1.5);
        assert!(Spread::of(&[]).median.is_nan());
    }

    #[test]
    fn angle_error_is_the_angle_and_handles_zero_and_nan() {
        let e = Unit::Angle.error(&[1.0, 0.0, 0.0], &[0.0, 1.0, 0.0]);
        assert!((e - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(
            Unit::Angle.error(&[0.0; 3], &[0.0, 0.0, 1.0]),
            std::f64::consts::PI
        );
        assert_eq!(
            Unit::Angle.error(&[f32::NAN, 0.0, 1.0], &[0.0, 0.0, 1.0]),
            f64::INFINITY
        );
        // A tiny angle stays accurate where acos(a . b) would round to 0.
        let e = Unit::Angle.error(&[1.0, 1e-7, 0.0], &[1.0, 0.0, 0.0]);
        assert!((e - 1e-7).abs() < 1e-12, "{e}");
    }

    #[test]
    fn errors_report_max_median_and_non_finite_results() {
        let results = [0.0, 0.5, 1.0, f32::NAN];
        let exact = [0.0, 0.0, 0.0, 0.0];
        let e = Errors::of(Unit::Height, &results, &exact);
        assert_eq!(e.max, f64::INFINITY);
        assert_eq!(e.non_finite, 1);
        assert_eq!(e.median, 1.0);
        let c = Errors::of(Unit::Color, &[0.1, 0.2, 0.3], &[0.1, 0.25, 0.3]);
        assert!((c.max - 0.05).abs() < 1e-7);
        // A vertex's position off by 0.01 and its normal by 0.5 rad: the larger counts.
        let v = [1.0, 2.0, 0.51, 0.0, 0.5f32.sin(), 0.5f32.cos()];
        let e = Unit::Varyings.error(&v, &[1.0, 2.0, 0.5, 0.0, 0.0, 1.0]);
        assert!((e - 0.5).abs() < 1e-6, "{e}");
        let e = Unit::Varyings.error(
            &[1.0, 2.0, 0.8, 0.0, 0.0, 1.0],
            &[1.0, 2.0, 0.5, 0.0, 0.0, 1.0],
        );
        assert!((e - 0.3).abs() < 1e-6, "{e}");
        // A falloff of 2^40 off by one part in 2^20, and one that should be 0 and is not.
        let e = Unit::Relative.error(
            &[(1u64 << 40) as f32 * (1.0 + 2f32.powi(-20))],
            &[2f64.powi(40)],
        );
        assert_eq!(e, 2f64.powi(-20));
        assert_eq!(Unit::Relative.error(&[1e-30], &[0.0]), f64::INFINITY);
        assert_eq!(Unit::Relative.error(&[0.0], &[0.0]), 0.0);
    }
}
