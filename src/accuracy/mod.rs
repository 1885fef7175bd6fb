//! Error bounds derived from WGSL's accuracy rules, for every public WGSL function. Each bound is
//! declared beside its twin and its GPU case (`src/functions/<module>.rs`, its `bound` part);
//! this module lists them all and holds the arithmetic they are built from.
//!
//! A [`Bounded`] is a value computed exactly (f64 stands in for exact arithmetic) together with a
//! bound on how far any conforming f32 evaluation of the same formula can be from it. Each bound
//! function here follows its WGSL function's formula step by step and applies, at each step, the
//! rule that WGSL (and Vulkan) promise for that operation:
//!
//! | operation | rule used |
//! |---|---|
//! | `+ - *` | correctly rounded: `u |x|`, u = 2^-24 |
//! | sums of n terms | `γ(n-1) Σ|t|`, γ(k) = k u / (1 - k u): holds whatever order the implementation adds in (WGSL may reassociate) and whether or not it fuses `a * b + c` |
//! | `x / y` | 2.5 ULP for `|y|` in [2^-126, 2^126] |
//! | `inverseSqrt` | 2 ULP |
//! | `sin`, `cos` | 2^-11 absolute on [-pi, pi] (nothing is promised outside, so candela wraps first); `candela::trig`'s own, from `+ - *` alone, are within [`SIN_COS_ERROR`] |
//! | `pow(x, y)` | inherited from `exp2(y * log2(x))`: log2 2^-21 absolute on [0.5, 2] and 3 ULP elsewhere, exp2 `3 + 2|x|` ULP |
//! | `frexp`, `ldexp`, `bitcast` and integer operations, a product with a power of two, `abs`, `max`, `min`, `clamp`, `select`, `saturate` | exact (a power-of-two product that falls below 2^-126 is the subnormal case below) |
//! | subnormals | may be flushed: every result carries an extra 2^-126 |
//!
//! ULP is bounded by `2^-23 |x|`. Errors of inputs are propagated to first order with the exact
//! derivative's magnitude, or exactly through monotone functions (pow, inverseSqrt). Where a
//! comparison in the shader could go either way within the error (a `select` near its threshold),
//! the bound covers both outcomes. The bound is a property of WGSL, not of one driver: a test that
//! checks a GPU against the f64 twin with it passes on any conforming implementation.

mod bounded;
pub(crate) mod order;

pub use bounded::{BVec3, Bounded, FLUSH, U, ULP, gamma, sum};

macro_rules! bounds {
    ($m:ident) => {
        pub use crate::functions::$m::bound::*;
    };
}
each_module_with_bounds!(bounds);
