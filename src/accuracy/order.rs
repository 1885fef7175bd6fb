//! `min`, `max`, `clamp` and `select` of bounded values: exact in WGSL, so their bounds follow
//! from where the inputs can lie, tightly (a clamp that settles the value settles its error).

use super::Bounded;

/// `clamp(x, lo, hi)` for constants lo <= hi: the interval [x.lo, x.hi] clamped.
pub(crate) fn clamp(x: Bounded, lo: f64, hi: f64) -> Bounded {
    let value = x.value.clamp(lo, hi);
    let low = x.lo().clamp(lo, hi);
    let high = x.hi().clamp(lo, hi);
    Bounded::exact(value).with_error((value - low).max(high - value))
}

/// `min(a, b)`: 1-Lipschitz in each argument.
pub(crate) fn min(a: Bounded, b: Bounded) -> Bounded {
    let value = a.value.min(b.value);
    let low = a.lo().min(b.lo());
    let high = a.hi().min(b.hi());
    Bounded::exact(value).with_error((value - low).max(high - value))
}

/// `max(a, b)`: 1-Lipschitz in each argument.
pub(crate) fn max(a: Bounded, b: Bounded) -> Bounded {
    -min(-a, -b)
}

/// `select(other, chosen, condition)` where the exact inputs choose `chosen`: if the computed
/// condition could come out the other way (`uncertain`), the bound covers `other` too.
pub(crate) fn select(chosen: Bounded, other: Bounded, uncertain: bool) -> Bounded {
    if !uncertain {
        return chosen;
    }
    let spread = (other.value - chosen.value).abs() + other.error;
    Bounded::exact(chosen.value).with_error(chosen.error.max(spread))
}

/// `n / max(d, floor)` for a constant floor > 0: the quotient over every numerator and
/// denominator the inputs allow (the max keeps the denominator at `floor` or above, which a
/// symmetric bound on it would lose), then WGSL's 2.5 ULP. Unbounded where the denominator can
/// pass 2^126.
pub(crate) fn div_by_max(n: Bounded, d: Bounded, floor: f64) -> Bounded {
    let (d_value, d_lo, d_hi) = (d.value.max(floor), d.lo().max(floor), d.hi().max(floor));
    let value = n.value / d_value;
    if d_hi > 2f64.powi(126) {
        return Bounded::exact(value).with_error(f64::INFINITY);
    }
    let corners = [n.lo() / d_lo, n.lo() / d_hi, n.hi() / d_lo, n.hi() / d_hi];
    let propagated = corners
        .iter()
        .fold(0.0f64, |e, &q| e.max((q - value).abs()));
    Bounded::rounded(value, propagated, 2.5)
}

/// `sqrt(max(x, floor))` for a constant floor > 0. WGSL's `sqrt` inherits
/// `1 / inverseSqrt(x)`: inverseSqrt's 2 ULP over every argument the input allows (all at
/// `floor` or above), then the quotient's 2.5 ULP.
pub(crate) fn sqrt_of_max(x: Bounded, floor: f64) -> Bounded {
    let (value, lo, hi) = (x.value.max(floor), x.lo().max(floor), x.hi().max(floor));
    let inverse = 1.0 / value.sqrt();
    let propagated = (1.0 / lo.sqrt() - inverse).max(inverse - 1.0 / hi.sqrt());
    Bounded::exact(1.0) / Bounded::rounded(inverse, propagated, 2.0)
}
