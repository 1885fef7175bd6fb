//! Error bounds derived from WGSL's accuracy rules, for every public WGSL function.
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

mod ambient;
mod attenuation;
mod bounded;
mod color;
mod diffuse;
mod directional;
mod light;
mod light_list;
mod lights;
mod normal;
mod order;
mod phong;
mod point;
mod scene;
mod specular;
mod spot;
mod surface;
mod trig;
mod uber;
mod vector;

pub use ambient::ambient;
pub use attenuation::{attenuation, inverse_square, range_window};
pub use bounded::{BVec3, Bounded, FLUSH, U, ULP, gamma, sum};
pub use color::reflected;
pub use diffuse::lambert;
pub use directional::{directional_incidence, directional_light};
pub use light::shade_from;
pub use light_list::{
    packed_incidence, packed_light, shade_light_list, shade_light_range, shade_light_range_for,
};
pub use lights::{shade_lights, shade_lights_for};
pub use normal::{normal_matrix, transform_normal, world_normal};
pub use phong::{direct_light, shade, shade_blinn_phong};
pub use point::{point_incidence, point_light};
pub use scene::{lit, lit_view_space};
pub use specular::{blinn_phong, phong, specular, specular_power};
pub use spot::{spot_cone, spot_incidence, spot_light};
pub use surface::{
    height_field_normal, parametric_normal, polar, ripple, ripple_normal,
    ripple_normal_unnormalized, ripple_normal_unnormalized_with, ripple_normal_with, ripple_with,
    wrap_angle,
};
pub use trig::{SIN_COS_ERROR, Trig, cosine, sine};
pub use uber::shade_uber;
pub use vector::{direction_to, frexp_scale, normalize_or, normalize_or_zero};
