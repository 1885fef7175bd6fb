/// Distances beyond 2^42 count as 2^42 (`MAX_DISTANCE` in `candela::attenuation`).
pub const MAX_DISTANCE: f64 = 4_398_046_511_104.0;
/// Attenuation coefficients beyond 2^40 count as 2^40 (`MAX_COEFFICIENT`).
pub const MAX_COEFFICIENT: f64 = 1_099_511_627_776.0;
/// Denominators below 2^-40 count as 2^-40 (`MIN_DENOMINATOR`): no falloff exceeds 2^40.
pub const MIN_DENOMINATOR: f64 = 1.0 / 1_099_511_627_776.0;
/// Positive ranges beyond 2^126 count as 2^126 (`MAX_RANGE`).
pub const MAX_RANGE: f64 = 8.507_059_173_023_462e37;

use glam::DVec3;

use super::MIN_NORMAL;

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
