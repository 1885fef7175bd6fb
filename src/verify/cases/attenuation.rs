//! `candela::attenuation`: attenuation, range_window, inverse_square.

use rand::Rng;
use rand::rngs::StdRng;

use super::{call, flat, one_scaled};
use crate::gpu::ArgType;
use crate::variant::NumericRange;
use crate::verify::Case;
use crate::verify::sample::{LEARNOPENGL_FALLOFF, falloff, log_uniform, stress_falloffs, uniform};
use crate::{accuracy, reference};

/// Distances of the stress inputs: the light at the fragment, subnormal, tiny, the lecture's, at
/// and beyond 2^42, 1e20, the f32 maximum, and negative.
const STRESS_DISTANCES: [f32; 15] = [
    0.0,
    1e-40,
    f32::MIN_POSITIVE,
    1e-20,
    1e-6,
    0.5,
    1.0,
    7.0,
    3250.0,
    1e6,
    4_398_046_511_104.0,
    1e13,
    1e20,
    3e38,
    -1.0,
];

/// Ranges of the stress inputs: none (0), negative, subnormal, tiny, the lecture's, huge.
const STRESS_RANGES: [f32; 9] = [0.0, -1.0, 1e-40, 1e-20, 1.0, 7.0, 1e20, 8.6e37, 3e38];

fn distance(rng: &mut StdRng) -> f32 {
    if rng.random_bool(0.9) {
        log_uniform(rng, 1e-3, 1e4) as f32
    } else {
        log_uniform(rng, 1e-30, 1e30) as f32
    }
}

pub(super) fn cases() -> Vec<Case> {
    use ArgType::{F32, Vec3 as V3};
    vec![
        Case {
            call: call("candela::attenuation::attenuation", &[V3, F32], F32),
            domain: "LearnOpenGL's table, random coefficients 1e-6..1e2 (some 0), d 1e-3..1e4 and 1e-30..1e30",
            rule: "clamps exact; 3 products u, sum of 3 γ(2); 1 / x 2.5 ULP",
            sample: |rng, _| {
                let (k, _) = falloff(rng);
                flat(&[&k, &[distance(rng)]])
            },
            edges: || {
                let mut edges: Vec<Vec<f32>> = LEARNOPENGL_FALLOFF
                    .iter()
                    .map(|&(d, kc, kl, kq)| vec![kc, kl, kq, d])
                    .collect();
                edges.push(vec![1.0, 0.0, 0.0, 1e20]);
                edges.push(vec![0.0, 0.0, 1.0, 0.0]);
                edges.push(vec![0.0, 0.0, 0.0, 3.0]);
                edges
            },
            stress: || {
                stress_falloffs()
                    .iter()
                    .flat_map(|(k, _)| STRESS_DISTANCES.map(|d| flat(&[k, &[d]])))
                    .collect()
            },
            check: |a, g, _| {
                let (k, d) = (a.vec3(), a.f32());
                one_scaled(
                    g,
                    reference::attenuation(k.as_dvec3(), f64::from(d)),
                    accuracy::attenuation(k, d),
                )
            },
        },
        Case {
            call: call("candela::attenuation::range_window", &[F32, F32], F32),
            domain: "range 0.1..100, d in [0, 1.2 range); d 1e-30..1e30 with no range",
            rule: "clamps exact; min(d, r) / r 2.5 ULP, then x^2, 1 - x^4 and its square u each",
            sample: window_sample,
            edges: window_edges,
            stress: window_stress,
            check: |a, g, _| {
                let (d, r) = (a.f32(), a.f32());
                one_scaled(
                    g,
                    reference::range_window(f64::from(d), f64::from(r)),
                    accuracy::range_window(d, r),
                )
            },
        },
        Case {
            call: call("candela::attenuation::inverse_square", &[F32, F32], F32),
            domain: "as for range_window",
            rule: "attenuation((0, 0, 1), d) times range_window, one more product u",
            sample: window_sample,
            edges: window_edges,
            stress: window_stress,
            check: |a, g, _| {
                let (d, r) = (a.f32(), a.f32());
                one_scaled(
                    g,
                    reference::inverse_square(f64::from(d), f64::from(r)),
                    accuracy::inverse_square(d, r),
                )
            },
        },
    ]
}

fn window_sample(rng: &mut StdRng, _: NumericRange) -> Vec<f32> {
    if rng.random_bool(0.8) {
        let r = log_uniform(rng, 0.1, 100.0);
        vec![uniform(rng, 0.0, 1.2 * r), r as f32]
    } else {
        vec![distance(rng), 0.0]
    }
}

fn window_edges() -> Vec<Vec<f32>> {
    vec![
        vec![0.0, 10.0],
        vec![10.0, 10.0],
        vec![9.999, 10.0],
        vec![5.0, 10.0],
        vec![20.0, 10.0],
        vec![0.0, 0.0],
        vec![1e20, 0.0],
        vec![1e20, 1e20],
        vec![3.0, -2.0],
    ]
}

fn window_stress() -> Vec<Vec<f32>> {
    STRESS_RANGES
        .iter()
        .flat_map(|&r| STRESS_DISTANCES.map(|d| vec![d, r]))
        .collect()
}
