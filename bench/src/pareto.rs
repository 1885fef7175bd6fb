//! The time-against-error front: which variants no other variant beats on both.
//!
//! Two measurements are told apart only beyond what the run can resolve. Times are compared
//! round by round (the two variants ran in the same rounds, so drift cancels): one is faster
//! when it is faster by more than [`TIME_RESOLUTION`] in three rounds of four (the upper
//! quartile of the per-round ratios), and not slower when the median ratio exceeds 1 by no more
//! than that. Errors within a factor of [`ERROR_RESOLUTION`] or both below [`ERROR_FLOOR`] (f32
//! rounding) count as equal. A variant is dominated when another is better in one and not worse in the other,
//! and a variant with results that are not finite is dominated by every one whose are.

use super::stats::Spread;

/// Relative time difference below which two medians count as equal (3%).
pub const TIME_RESOLUTION: f64 = 0.03;
/// Factor between two errors below which they count as equal.
pub const ERROR_RESOLUTION: f64 = 2.0;
/// Errors below this count as equal: a few units of f32 rounding at 1 (2^-21).
pub const ERROR_FLOOR: f64 = 4.76837158203125e-7;

/// One variant on the plane.
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Its time in each round (any unit, the same for every point and round).
    pub rounds: Vec<f64>,
    /// The error (infinite for non-finite results).
    pub error: f64,
}

impl Point {
    /// The median time.
    pub fn time(&self) -> f64 {
        Spread::of(&self.rounds).median
    }
}

/// `b`'s time over `a`'s, round by round.
fn ratios(b: &Point, a: &Point) -> Spread {
    let r: Vec<f64> = b.rounds.iter().zip(&a.rounds).map(|(x, y)| x / y).collect();
    Spread::of(&r)
}

fn error_of(p: &Point) -> f64 {
    if p.error.is_nan() {
        f64::INFINITY
    } else {
        p.error.max(ERROR_FLOOR)
    }
}

/// Whether `b` dominates `a`: clearly faster and not clearly less accurate, or clearly more
/// accurate and not clearly slower; or `b`'s results are finite and `a`'s are not, however fast.
pub fn dominates(b: &Point, a: &Point) -> bool {
    if !a.error.is_finite() && b.error.is_finite() {
        return true;
    }
    let r = ratios(b, a);
    let faster = r.high < 1.0 - TIME_RESOLUTION;
    let not_slower = r.median <= 1.0 + TIME_RESOLUTION;
    let (eb, ea) = (error_of(b), error_of(a));
    let more_accurate = eb * ERROR_RESOLUTION < ea;
    let not_less_accurate = eb <= ea * ERROR_RESOLUTION;
    (faster && not_less_accurate) || (more_accurate && not_slower)
}

/// For each point, the index of a point that dominates it (`None`: it is on the front).
pub fn dominated_by(points: &[Point]) -> Vec<Option<usize>> {
    points
        .iter()
        .enumerate()
        .map(|(i, a)| {
            points
                .iter()
                .enumerate()
                .filter(|&(j, b)| j != i && dominates(b, a))
                .min_by(|(_, x), (_, y)| x.time().total_cmp(&y.time()))
                .map(|(j, _)| j)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(time: f64, error: f64) -> Point {
        Point {
            rounds: vec![time; 5],
            error,
        }
    }

    #[test]
    fn faster_and_as_accurate_dominates() {
        assert!(dominates(&p(1.0, 1e-6), &p(2.0, 1e-6)));
        assert!(!dominates(&p(2.0, 1e-6), &p(1.0, 1e-6)));
    }

    #[test]
    fn a_trade_off_leaves_both_on_the_front() {
        let points = [p(1.0, 1e-2), p(2.0, 1e-6)];
        assert_eq!(dominated_by(&points), [None, None]);
    }

    #[test]
    fn differences_inside_the_resolution_do_not_count() {
        // 2% faster is within the 3% resolution; 1.5x the error is within the factor 2.
        assert!(!dominates(&p(0.98, 1.5e-5), &p(1.0, 1e-5)));
        assert!(!dominates(&p(0.98, 1e-5), &p(1.0, 1e-5)));
        // Both errors below the f32 floor are equal, so only time decides.
        assert!(dominates(&p(0.5, 1e-7), &p(1.0, 3e-8)));
        // Faster in only two rounds of five is not faster.
        let noisy = Point {
            rounds: vec![0.8, 0.8, 1.0, 1.0, 1.0],
            error: 1e-6,
        };
        assert!(!dominates(&noisy, &p(1.0, 1e-6)));
        // Faster in four rounds of five, whatever the drift between rounds, is.
        let drifting = |scale: f64| Point {
            rounds: [1.0, 2.0, 3.0, 4.0, 5.0].map(|x| x * scale).to_vec(),
            error: 1e-6,
        };
        assert!(dominates(&drifting(0.9), &drifting(1.0)));
    }

    #[test]
    fn non_finite_results_are_dominated_by_any_finite_ones() {
        assert!(dominates(&p(1.0, 0.5), &p(1.0, f64::INFINITY)));
        assert!(dominates(&p(1.0, 0.5), &p(1.0, f64::NAN)));
        assert!(dominates(&p(9.0, 0.5), &p(1.0, f64::INFINITY)));
        assert!(!dominates(&p(1.0, f64::INFINITY), &p(9.0, 0.5)));
    }

    #[test]
    fn the_dominating_point_named_is_the_fastest() {
        let points = [p(3.0, 1e-3), p(1.0, 1e-4), p(2.0, 1e-5)];
        assert_eq!(dominated_by(&points), [Some(1), None, None]);
    }
}
