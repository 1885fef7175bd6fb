//! One [`Case`] per public WGSL function, a file per WGSL module: each holds its module's cases
//! in the WGSL file's order with their edge and stress inputs.
//!
//! Stress inputs are degenerate, extreme and adversarial, per function: zero and near-zero
//! vectors, parallel, antiparallel and grazing pairs, coordinates 1e-20 to 1e20, shininess 0 to
//! 1e4, negative light colours, singular, mirrored and anisotropic matrices, uniform scales 1e-19
//! to 1e19, the ripple at r = 0 and times to 1e7 s.

mod ambient;
mod attenuation;
mod color;
mod diffuse;
mod directional;
mod light;
mod light_list;
mod lights;
mod normal;
mod phong;
mod point;
mod scene;
mod specular;
mod spot;
mod surface;
mod trig;
mod uber;
mod vector;

use glam::{DVec3, Vec3};
use rand::Rng;
use rand::rngs::StdRng;

use super::sample::{log_uniform, unit};
use super::{Case, Measure};
use crate::accuracy::{BVec3, Bounded};
use crate::gpu::{ArgType, Call};
use crate::variant::NumericRange;

/// Every public WGSL function, in module order.
pub fn cases() -> Vec<Case> {
    // `candela::MODULES` lists surface before scene (neither imports the other); the sweep seeds
    // each case by its index, so scene keeps its place before surface and the figures recorded in
    // docs/accuracy.md stay comparable; trig, which surface imports, comes last for the same
    // reason.
    [
        vector::cases,
        color::cases,
        ambient::cases,
        diffuse::cases,
        specular::cases,
        normal::cases,
        phong::cases,
        scene::cases,
        surface::cases,
        uber::cases,
        trig::cases,
        // The light modules come after every earlier case, so those keep their seeds.
        attenuation::cases,
        light::cases,
        directional::cases,
        point::cases,
        spot::cases,
        lights::cases,
        light_list::cases,
    ]
    .into_iter()
    .flat_map(|module| module())
    .collect()
}

/// normalize's rule, shared by the functions that end in a normalize.
const NORMALIZE: &str = "dot γ(3), inverseSqrt 2 ULP, * u; direction 2|e|/|v|";

fn one(gpu: &[f32], twin: f64, bound: Bounded) -> Measure {
    Measure::compare(gpu, &[twin], &[bound.error], &[bound.value])
}

/// One of candela's structs as an argument type, its members read from the composed WGSL (a
/// struct without members where that fails, which the kernel then reports).
fn strukt(path: &str) -> ArgType {
    ArgType::candela_struct(path).unwrap_or_else(|_| ArgType::Struct {
        path: path.to_string(),
        fields: Vec::new(),
    })
}

/// The scale of a result that may be large (a falloff of up to 2^40, and the colours it
/// multiplies): its largest component where that is beyond 1, else 1. Errors and bounds are
/// compared relative to it.
fn scale_of(twin: &[f64]) -> f64 {
    twin.iter().fold(1.0f64, |m, x| m.max(x.abs()))
}

/// [`one`] relative to the result's scale ([`scale_of`]).
fn one_scaled(gpu: &[f32], twin: f64, bound: Bounded) -> Measure {
    Measure::compare_scaled(
        gpu,
        &[twin],
        &[bound.error],
        &[bound.value],
        scale_of(&[twin]),
    )
}

/// [`three`] relative to the result's scale ([`scale_of`]).
fn three_scaled(gpu: &[f32], twin: DVec3, bound: BVec3) -> Measure {
    let twin = twin.to_array();
    Measure::compare_scaled(
        gpu,
        &twin,
        &bound.error().to_array(),
        &bound.value().to_array(),
        scale_of(&twin),
    )
}

/// A four-component result (an incidence: direction and strength) relative to its scale
/// ([`scale_of`]).
fn four_scaled(gpu: &[f32], twin: glam::DVec4, bound: [Bounded; 4]) -> Measure {
    let twin = twin.to_array();
    Measure::compare_scaled(
        gpu,
        &twin,
        &bound.map(|b| b.error),
        &bound.map(|b| b.value),
        scale_of(&twin),
    )
}

fn three(gpu: &[f32], twin: DVec3, bound: BVec3) -> Measure {
    Measure::compare(
        gpu,
        &twin.to_array(),
        &bound.error().to_array(),
        &bound.value().to_array(),
    )
}

fn call(function: &str, args: &[ArgType], ret: ArgType) -> Call {
    Call::new(function, args.iter().cloned(), ret)
}

fn flat(parts: &[&[f32]]) -> Vec<f32> {
    parts.concat()
}

/// A struct argument's floats from the Rust value whose bytes are its buffer layout. Empty if
/// the sizes disagree, which the sweep reports as a sample or edge case of the wrong length.
fn packed<T: bytemuck::Pod>(ty: &ArgType, value: &T) -> Vec<f32> {
    ty.pack(bytemuck::bytes_of(value)).unwrap_or_default()
}

/// A random direction scaled by a length log-uniform in [1e-30, 1e30].
fn wide_vector(rng: &mut StdRng) -> Vec3 {
    wide_vector_between(rng, 1e-30, 1e30)
}

/// A random direction scaled by a length log-uniform in [lo, hi], or one time in five three
/// independent components of such magnitudes (either sign, sometimes 0).
fn wide_vector_between(rng: &mut StdRng, lo: f64, hi: f64) -> Vec3 {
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
fn vector_in(rng: &mut StdRng, range: NumericRange) -> Vec3 {
    match range {
        NumericRange::Ordinary => wide_vector_between(rng, 1e-15, 1e18),
        NumericRange::Full => wide_vector(rng),
    }
}
