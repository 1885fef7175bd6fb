//! The list of every [`Case`] and the checks and samplers the cases share. Each case is declared
//! in its module's Rust file, `src/functions/<module>.rs` (its `cases` part, beside the twin and
//! the bound), in the WGSL file's order with its edge and stress inputs; the build script lists
//! the modules.
//!
//! Stress inputs are degenerate, extreme and adversarial, per function: zero and near-zero
//! vectors, parallel, antiparallel and grazing pairs, coordinates 1e-20 to 1e20, shininess 0 to
//! 1e4, negative light colours, singular, mirrored and anisotropic matrices, uniform scales 1e-19
//! to 1e19, the ripple at r = 0 and times to 1e7 s.

use glam::{DVec3, Vec3, Vec4};
use rand::Rng;
use rand::rngs::StdRng;

use super::sample::{log_uniform, unit};
use super::{Case, Measure};
use crate::accuracy::{BVec3, Bounded};
use crate::gpu::ArgType;
use crate::variant::NumericRange;

/// Every public WGSL function: each module's cases (modules in the order their imports give,
/// functions in their file's order).
pub fn cases() -> Vec<Case> {
    let mut all = Vec::new();
    macro_rules! gather {
        ($m:ident) => {
            all.extend(crate::functions::$m::cases::cases());
        };
    }
    each_module_with_cases!(gather);
    all
}

/// normalize's rule, shared by the functions that end in a normalize.
pub(crate) const NORMALIZE: &str = "dot γ(3), inverseSqrt 2 ULP, * u; direction 2|e|/|v|";

/// A scalar result against its twin and bound.
pub(crate) fn one(gpu: f32, twin: f64, bound: Bounded) -> Measure {
    Measure::compare(&[gpu], &[twin], &[bound.error], &[bound.value])
}

/// One of candela's structs as an argument type, its members read from the composed WGSL (a
/// struct without members where that fails, which the kernel then reports).
pub(crate) fn strukt(path: &str) -> ArgType {
    ArgType::candela_struct(path).unwrap_or_else(|_| ArgType::Struct {
        path: path.to_string(),
        fields: Vec::new(),
    })
}

/// The scale of a result that may be large (a falloff of up to 2^40, and the colours it
/// multiplies): its largest component where that is beyond 1, else 1. Errors and bounds are
/// compared relative to it.
pub(crate) fn scale_of(twin: &[f64]) -> f64 {
    twin.iter().fold(1.0f64, |m, x| m.max(x.abs()))
}

/// [`one`] relative to the result's scale ([`scale_of`]).
pub(crate) fn one_scaled(gpu: f32, twin: f64, bound: Bounded) -> Measure {
    Measure::compare_scaled(
        &[gpu],
        &[twin],
        &[bound.error],
        &[bound.value],
        scale_of(&[twin]),
    )
}

/// [`three`] relative to the result's scale ([`scale_of`]).
pub(crate) fn three_scaled(gpu: Vec3, twin: DVec3, bound: BVec3) -> Measure {
    let twin = twin.to_array();
    Measure::compare_scaled(
        &gpu.to_array(),
        &twin,
        &bound.error().to_array(),
        &bound.value().to_array(),
        scale_of(&twin),
    )
}

/// A four-component result (an incidence: direction and strength) relative to its scale
/// ([`scale_of`]).
pub(crate) fn four_scaled(gpu: Vec4, twin: glam::DVec4, bound: [Bounded; 4]) -> Measure {
    let twin = twin.to_array();
    Measure::compare_scaled(
        &gpu.to_array(),
        &twin,
        &bound.map(|b| b.error),
        &bound.map(|b| b.value),
        scale_of(&twin),
    )
}

/// A three-component result against its twin and bound, componentwise.
pub(crate) fn three(gpu: Vec3, twin: DVec3, bound: BVec3) -> Measure {
    Measure::compare(
        &gpu.to_array(),
        &twin.to_array(),
        &bound.error().to_array(),
        &bound.value().to_array(),
    )
}

/// A struct argument's floats from the Rust value whose bytes are its buffer layout. Empty if
/// the sizes disagree, which the sweep reports as a sample or edge case of the wrong length.
pub(crate) fn packed<T: crate::layout::WgslLayout>(ty: &ArgType, value: &T) -> Vec<f32> {
    ty.pack(&value.to_bytes()).unwrap_or_default()
}

/// A random direction scaled by a length log-uniform in [1e-30, 1e30].
pub(crate) fn wide_vector(rng: &mut StdRng) -> Vec3 {
    wide_vector_between(rng, 1e-30, 1e30)
}

/// A random direction scaled by a length log-uniform in [lo, hi], or one time in five three
/// independent components of such magnitudes (either sign, sometimes 0).
pub(crate) fn wide_vector_between(rng: &mut StdRng, lo: f64, hi: f64) -> Vec3 {
    if rng.random_bool(0.2) {
        return loop {
            let mut c = || {
                if rng.random_bool(0.05) {
                    return 0.0;
                }
                let m = log_uniform(rng, lo, hi);
                (if rng.random_bool(0.5) { m } else { -m }) as f32
            };
            let v = Vec3::new(c(), c(), c());
            // The length, not only the components, in [lo, hi] (or exactly 0).
            let length = f64::from(v.length());
            if v == Vec3::ZERO || (lo..=hi).contains(&length) {
                break v;
            }
        };
    }
    (unit(rng).as_dvec3() * log_uniform(rng, lo, hi)).as_vec3()
}

/// A vector from the domain of `candela::vector`'s normalizations on the path `range`: lengths
/// 1e-15 to 1e18 (inside 2^-50 to 2^60) on the ordinary path, 1e-30 to 1e30 on the full one.
pub(crate) fn vector_in(rng: &mut StdRng, range: NumericRange) -> Vec3 {
    match range {
        NumericRange::Ordinary => wide_vector_between(rng, 1e-15, 1e18),
        NumericRange::Full => wide_vector(rng),
    }
}
