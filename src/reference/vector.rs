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
