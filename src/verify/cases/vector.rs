//! `candela::vector`: frexp_scale, normalize_or, normalize_or_zero, direction_to.

use super::{NORMALIZE, call, flat, three, vector_in, wide_vector};
use crate::gpu::ArgType;
use crate::variant::NumericRange;
use crate::verify::Case;
use crate::verify::sample::{ORDINARY_EDGES, point, stress_vectors, unit};
use crate::{accuracy, reference};

const COINCIDENT: &str = "exact (power-of-two scaling), flush 2^-126";

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![
        Case {
            call: call("candela::vector::frexp_scale", &[Vec3], Vec3),
            domain: "components of magnitude 1e-30..1e30 and 0",
            rule: COINCIDENT,
            sample: |rng, _| wide_vector(rng).to_array().to_vec(),
            edges: || {
                let mut edges = vec![
                    vec![0.0, 0.0, 0.0],
                    vec![3.0e38, -1.0, 0.0],
                    vec![1.0e-40, 0.0, 0.0],
                    vec![f32::MIN_POSITIVE, 1e-45, 0.0],
                    vec![0.5, 0.25, -1.0],
                ];
                // Every biased exponent of the largest component, 0 (subnormal) to 254, at
                // the bottom and the top of its binade: the scale is built from its bits.
                for e in 0..=254u32 {
                    for mantissa in [1u32, 0x7f_ffff] {
                        let m = f32::from_bits((e << 23) | mantissa);
                        edges.push(vec![-m, 0.75 * m, 0.0]);
                    }
                }
                edges
            },
            stress: stress_one_vector,
            check: |a, g, _| {
                let v = a.vec3();
                three(
                    g,
                    reference::frexp_scale(v.as_dvec3()),
                    accuracy::frexp_scale(v),
                )
            },
        },
        Case {
            call: call("candela::vector::normalize_or", &[Vec3, Vec3], Vec3),
            domain: "v of length 1e-15..1e18 (ordinary), 1e-30..1e30 (full range); fallback a unit vector",
            rule: NORMALIZE,
            sample: |rng, range| flat(&[&vector_in(rng, range).to_array(), &unit(rng).to_array()]),
            edges: || {
                vec![
                    vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    vec![1e-40, 0.0, 0.0, 0.0, 1.0, 0.0],
                    vec![1e20, 1e20, -1e20, 0.0, 0.0, 1.0],
                    vec![1e-20, 1e-20, 1e-20, 0.0, 0.0, 1.0],
                    vec![3e38, 3e38, 3e38, 0.0, 0.0, 1.0],
                ]
            },
            stress: stress_normalize_or,
            check: |a, g, range| {
                let (v, fallback) = (a.vec3(), a.vec3());
                three(
                    g,
                    reference::normalize_or(v.as_dvec3(), fallback.as_dvec3()),
                    accuracy::normalize_or(v, fallback, range),
                )
            },
        },
        Case {
            call: call("candela::vector::normalize_or_zero", &[Vec3], Vec3),
            domain: "v of length 1e-15..1e18 (ordinary), 1e-30..1e30 (full range)",
            rule: NORMALIZE,
            sample: |rng, range| vector_in(rng, range).to_array().to_vec(),
            edges: || vec![vec![0.0; 3], vec![-1e-39, 0.0, 0.0], vec![0.0, 5e37, 0.0]],
            stress: stress_one_vector,
            check: |a, g, range| {
                let v = a.vec3();
                three(
                    g,
                    reference::normalize_or_zero(v.as_dvec3()),
                    accuracy::normalize_or_zero(v, range),
                )
            },
        },
        Case {
            call: call("candela::vector::direction_to", &[Vec3, Vec3], Vec3),
            domain: "points with coordinates below 1e4 (ordinary), 1e20 (full range)",
            rule: "one rounding (u relative; the full range's halving exact, flush 2^-126), then \
                   normalize's",
            sample: |rng, range| {
                let half = match range {
                    NumericRange::Ordinary => 1e4,
                    NumericRange::Full => 1e20,
                };
                flat(&[&point(rng, half).to_array(), &point(rng, half).to_array()])
            },
            edges: || {
                vec![
                    vec![0.0; 6],
                    vec![1.0, 2.0, 3.0, 1.0, 2.0, 3.0],
                    vec![3e38, -3e38, 1.0, -3e38, 3e38, 1.0],
                    vec![1e-45, -1e-45, 0.0, -1e-45, 1e-45, 0.0],
                    vec![1e-38, 0.0, 0.0, -1e-38, 0.0, 0.0],
                ]
            },
            stress: stress_direction_to,
            check: |a, g, range| {
                let (to, from) = (a.vec3(), a.vec3());
                three(
                    g,
                    reference::direction_to(to.as_dvec3(), from.as_dvec3()),
                    accuracy::direction_to(to, from, range),
                )
            },
        },
    ]
}

/// Pairs of points at the ordinary domain's edges, on both sides, and the stress vectors
/// against their negations.
fn stress_direction_to() -> Vec<Vec<f32>> {
    let mut out: Vec<Vec<f32>> = ORDINARY_EDGES
        .iter()
        .flat_map(|&e| {
            [
                vec![e, 0.0, -e, -e, 0.0, e],
                vec![e, 1.0, 0.0, 0.0, 1.0, 0.0],
            ]
        })
        .collect();
    out.extend(
        stress_vectors()
            .iter()
            .map(|v| flat(&[&v.to_array(), &(-*v).to_array()])),
    );
    out
}

fn stress_one_vector() -> Vec<Vec<f32>> {
    stress_vectors()
        .iter()
        .map(|v| v.to_array().to_vec())
        .collect()
}

fn stress_normalize_or() -> Vec<Vec<f32>> {
    stress_vectors()
        .iter()
        .map(|v| flat(&[&v.to_array(), &[0.0, 0.0, 1.0]]))
        .collect()
}
