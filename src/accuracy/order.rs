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

/// `select(other, chosen, condition)` where the exact inputs choose `chosen`: if the computed
/// condition could come out the other way (`uncertain`), the bound covers `other` too.
pub(crate) fn select(chosen: Bounded, other: Bounded, uncertain: bool) -> Bounded {
    if !uncertain {
        return chosen;
    }
    let spread = (other.value - chosen.value).abs() + other.error;
    Bounded::exact(chosen.value).with_error(chosen.error.max(spread))
}
