//! The arithmetic of bounds: a value computed exactly with the largest error any conforming f32
//! evaluation can have, and the rules of WGSL's operations applied to it.

use std::ops::{Add, Div, Mul, Neg, Sub};

use glam::{Vec2, Vec3};

/// Unit roundoff of f32: a correctly rounded result is within `U |x|`.
pub const U: f64 = 1.0 / 16_777_216.0;
/// An upper bound on `ulp(x) / |x|` for normal f32 x.
pub const ULP: f64 = 2.0 * U;
/// The smallest normal f32: what a flushed subnormal can lose.
pub const FLUSH: f64 = f32::MIN_POSITIVE as f64;

/// `γ(n) = n u / (1 - n u)`, the classic bound factor for n rounded operations.
pub fn gamma(n: u32) -> f64 {
    let nu = f64::from(n) * U;
    nu / (1.0 - nu)
}

/// An exact value and a bound on the error of its f32 evaluation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounded {
    /// The exact value.
    pub value: f64,
    /// A bound on `|computed - value|` for any conforming f32 evaluation.
    pub error: f64,
}

impl Bounded {
    /// A value known exactly.
    pub const fn exact(value: f64) -> Self {
        Self { value, error: 0.0 }
    }

    /// An f32 input: exact, unless it is subnormal and may be flushed to zero.
    pub fn input(x: f32) -> Self {
        let error = if x.is_subnormal() {
            x.abs() as f64
        } else {
            0.0
        };
        Self::exact(f64::from(x)).with_error(error)
    }

    /// The same value with `extra` added to the bound.
    pub fn with_error(self, extra: f64) -> Self {
        Self {
            value: self.value,
            error: self.error + extra,
        }
    }

    /// The result of an operation: exact `value`, input error `propagated`, and an own rounding
    /// of `ulps` ULP (relative to the result's magnitude) plus a possible flush.
    pub fn rounded(value: f64, propagated: f64, ulps: f64) -> Self {
        Self {
            value,
            error: overflow_checked(
                value,
                propagated + ulps * ULP * (value.abs() + propagated) + FLUSH,
            ),
        }
    }

    /// The lowest value the computation can take.
    pub fn lo(self) -> f64 {
        self.value - self.error
    }

    /// The highest value the computation can take.
    pub fn hi(self) -> f64 {
        self.value + self.error
    }

    /// Whether `computed > 0` can come out either way.
    pub fn sign_uncertain(self) -> bool {
        self.lo() <= 0.0 && self.hi() > 0.0
    }

    /// `max(self, c)` for a constant c: exact, and 1-Lipschitz.
    pub fn max_const(self, c: f64) -> Self {
        Self {
            value: self.value.max(c),
            error: self.error,
        }
    }

    /// `inverseSqrt(a)`, 2 ULP; the input error goes through exactly (the function is monotone).
    pub fn inverse_sqrt(self) -> Self {
        let value = 1.0 / self.value.sqrt();
        let lo = self.lo();
        if lo <= 0.0 {
            return Self::exact(value).with_error(f64::INFINITY);
        }
        Self::rounded(value, 1.0 / lo.sqrt() - value, 2.0)
    }

    /// A constant: exact when it is an f32, else off by its rounding.
    pub fn constant(c: f64) -> Self {
        Self::exact(c).with_error((c - f64::from(c as f32)).abs())
    }
}

impl Add for Bounded {
    type Output = Bounded;
    fn add(self, b: Bounded) -> Bounded {
        Bounded::rounded(self.value + b.value, self.error + b.error, 0.5)
    }
}

impl Sub for Bounded {
    type Output = Bounded;
    fn sub(self, b: Bounded) -> Bounded {
        Bounded::rounded(self.value - b.value, self.error + b.error, 0.5)
    }
}

impl Div for Bounded {
    type Output = Bounded;
    /// `a / b`, 2.5 ULP where `|b|` is in [2^-126, 2^126] and unbounded elsewhere.
    fn div(self, b: Self) -> Self {
        let value = self.value / b.value;
        let margin = b.value.abs() - b.error;
        if margin < FLUSH || b.value.abs() + b.error > 2f64.powi(126) {
            return Bounded::exact(value).with_error(f64::INFINITY);
        }
        let propagated = (self.error + value.abs() * b.error) / margin;
        Bounded::rounded(value, propagated, 2.5)
    }
}

impl Neg for Bounded {
    type Output = Bounded;
    fn neg(self) -> Bounded {
        Bounded {
            value: -self.value,
            error: self.error,
        }
    }
}

impl Mul for Bounded {
    type Output = Bounded;
    fn mul(self, b: Bounded) -> Bounded {
        // A factor that is exactly zero contributes nothing, even against an unbounded error
        // (where `0 * inf` would make the bound NaN).
        let times = |x: f64, y: f64| if x == 0.0 || y == 0.0 { 0.0 } else { x * y };
        let propagated = times(self.value.abs(), b.error)
            + times(b.value.abs(), self.error)
            + times(self.error, b.error);
        Bounded::rounded(self.value * b.value, propagated, 0.5)
    }
}

impl Mul<f64> for Bounded {
    type Output = Bounded;
    /// Times an f32 constant.
    fn mul(self, c: f64) -> Bounded {
        self * Bounded::constant(c)
    }
}

/// `t0 + t1 + ...` in any order: `Σ e_i + γ(n-1) Σ(|t_i| + e_i)`.
pub fn sum(terms: &[Bounded]) -> Bounded {
    let value = terms.iter().map(|t| t.value).sum();
    let propagated: f64 = terms.iter().map(|t| t.error).sum();
    let magnitude: f64 = terms.iter().map(|t| t.value.abs() + t.error).sum();
    let n = terms.len().saturating_sub(1) as u32;
    Bounded {
        value,
        error: overflow_checked(value, propagated + gamma(n) * magnitude + FLUSH),
    }
}

/// An error bound, or infinity where the computed value could exceed f32's range: WGSL makes an
/// overflowing result indeterminate.
fn overflow_checked(value: f64, error: f64) -> f64 {
    if value.abs() + error > f64::from(f32::MAX) {
        f64::INFINITY
    } else {
        error
    }
}

/// A three-component vector of [`Bounded`]s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BVec3(pub [Bounded; 3]);

impl BVec3 {
    /// An f32 input vector.
    pub fn input(v: Vec3) -> Self {
        Self(v.to_array().map(Bounded::input))
    }

    /// An exact f64 vector.
    pub fn exact(v: glam::DVec3) -> Self {
        Self(v.to_array().map(Bounded::exact))
    }

    /// `(v.x, v.y, z)` from an f32 input pair.
    pub fn input2(v: Vec2, z: f32) -> Self {
        Self::input(v.extend(z))
    }

    /// The exact values.
    pub fn value(&self) -> glam::DVec3 {
        glam::DVec3::from_array(self.0.map(|c| c.value))
    }

    /// The bound of each component.
    pub fn error(&self) -> glam::DVec3 {
        glam::DVec3::from_array(self.0.map(|c| c.error))
    }

    /// Componentwise.
    pub fn map(self, f: impl Fn(Bounded) -> Bounded) -> Self {
        Self(self.0.map(f))
    }

    /// Componentwise with another vector.
    pub fn zip(self, b: Self, f: impl Fn(Bounded, Bounded) -> Bounded) -> Self {
        let [a0, a1, a2] = self.0;
        let [b0, b1, b2] = b.0;
        Self([f(a0, b0), f(a1, b1), f(a2, b2)])
    }

    /// `dot(a, b)`: three rounded products and a sum in any order.
    pub fn dot(self, b: Self) -> Bounded {
        let [p0, p1, p2] = self.zip(b, |x, y| x * y).0;
        sum(&[p0, p1, p2])
    }

    /// `cross(a, b)`, each component `a_i b_j - a_j b_i` with two rounded products.
    pub fn cross(self, b: Self) -> Self {
        let [a0, a1, a2] = self.0;
        let [b0, b1, b2] = b.0;
        Self([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
    }

    /// `s * v`.
    pub fn scale(self, s: Bounded) -> Self {
        self.map(|c| c * s)
    }

    /// The Euclidean length of the componentwise bounds.
    pub fn error_norm(&self) -> f64 {
        self.error().length()
    }
}

impl Add for BVec3 {
    type Output = BVec3;
    fn add(self, b: BVec3) -> BVec3 {
        self.zip(b, |x, y| x + y)
    }
}

impl Sub for BVec3 {
    type Output = BVec3;
    fn sub(self, b: BVec3) -> BVec3 {
        self.zip(b, |x, y| x - y)
    }
}

impl Neg for BVec3 {
    type Output = BVec3;
    fn neg(self) -> BVec3 {
        self.map(|c| -c)
    }
}
