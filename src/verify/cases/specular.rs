//! `candela::specular`: specular_power, phong, blinn_phong, specular.

use rand::Rng;
use rand::rngs::StdRng;

use super::{call, flat, one};
use crate::gpu::ArgType;
use crate::verify::sample::{
    STRESS_SHININESS, log_uniform, shininess, stress_pairs, uniform, unit,
};
use crate::verify::{Args, Case, Measure};
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    let args = [Vec3, Vec3, Vec3, F32];
    vec![
        Case {
            call: call("candela::specular::specular_power", &[F32, F32], F32),
            domain: "cos in [-0.2, 1], shininess 1..256 and 1e-3..1e4",
            rule: "pow = exp2(s log2 x): log2 2^-21 abs on [0.5, 2] else 3 ULP, exp2 3 + 2|x| ULP",
            sample: |rng, _| {
                let x = if rng.random_bool(0.5) {
                    uniform(rng, -0.2, 1.0)
                } else {
                    1.0 - log_uniform(rng, 1e-7, 1.0) as f32
                };
                vec![x, shininess(rng)]
            },
            edges: || {
                vec![
                    vec![0.0, 0.0],
                    vec![1.0, 0.0],
                    vec![0.5, 0.0],
                    vec![-1.0, 5.0],
                    vec![1.5, 2.0],
                    vec![0.5, -3.0],
                    vec![1e-30, 128.0],
                    vec![0.9, 1e4],
                    vec![0.999, 1e-4],
                ]
            },
            stress: stress_specular_power,
            check: |a, g, _| {
                let (x, s) = (a.f32(), a.f32());
                one(
                    g,
                    reference::specular_power(f64::from(x), f64::from(s)),
                    accuracy::specular_power(x, s),
                )
            },
        },
        Case {
            call: call("candela::specular::phong", &args, F32),
            domain: "unit n, l, v (half of the v near the mirror direction), shininess 1e-3..1e4",
            rule: "reflect and dot by their formulas (γ(3)), then pow's rule",
            sample: |rng, _| phong_sample(rng, false),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g, _| check_specular(a, g, reference::phong, accuracy::phong),
        },
        Case {
            call: call("candela::specular::blinn_phong", &args, F32),
            domain: "unit n, l, v (half of the v near the mirror direction), shininess 1e-3..1e4",
            rule: "half vector by normalize's rule, dot γ(3), then pow's rule",
            sample: |rng, _| phong_sample(rng, true),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g, range| {
                check_specular(a, g, reference::blinn_phong, |n, l, v, s| {
                    accuracy::blinn_phong(n, l, v, s, range)
                })
            },
        },
        Case {
            call: call("candela::specular::specular", &args, F32),
            domain: "as for phong (no defs: specular is phong)",
            rule: "as for phong",
            sample: |rng, _| phong_sample(rng, false),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g, _| check_specular(a, g, reference::specular, accuracy::specular),
        },
    ]
}

/// A specular term's (n, l, v, shininess) against its twin and bound.
fn check_specular(
    a: &mut Args<'_>,
    gpu: &[f32],
    twin: fn(glam::DVec3, glam::DVec3, glam::DVec3, f64) -> f64,
    bound: impl Fn(glam::Vec3, glam::Vec3, glam::Vec3, f32) -> accuracy::Bounded,
) -> Measure {
    let (n, l, v, s) = (a.vec3(), a.vec3(), a.vec3(), a.f32());
    one(
        gpu,
        twin(n.as_dvec3(), l.as_dvec3(), v.as_dvec3(), f64::from(s)),
        bound(n, l, v, s),
    )
}

fn phong_sample(rng: &mut StdRng, blinn: bool) -> Vec<f32> {
    let n = unit(rng);
    let l = unit(rng);
    let v = if rng.random_bool(0.5) {
        let n64 = n.as_dvec3();
        let l64 = l.as_dvec3();
        let mirror = if blinn {
            2.0 * n64 * n64.dot(l64) - l64
        } else {
            -l64 + 2.0 * n64.dot(l64) * n64
        };
        let jitter = unit(rng).as_dvec3() * log_uniform(rng, 1e-4, 0.5);
        (mirror + jitter).normalize().as_vec3()
    } else {
        unit(rng)
    };
    flat(&[
        &n.to_array(),
        &l.to_array(),
        &v.to_array(),
        &[shininess(rng)],
    ])
}

fn specular_edges() -> Vec<Vec<f32>> {
    let z = [0.0, 0.0, 1.0];
    let s = 0.6f32;
    let c = 0.8f32;
    vec![
        flat(&[&z, &z, &z, &[32.0]]),
        flat(&[&z, &z, &z, &[0.0]]),
        flat(&[&z, &z, &[0.0, 0.0, -1.0], &[0.0]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, c], &[128.0]]),
        flat(&[&z, &[0.0, 0.0, -1.0], &z, &[32.0]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, -c], &[32.0]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, c], &[1e-4]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, c], &[1e4]]),
        flat(&[&z, &[1.0, 0.0, 0.0], &[-1.0, 0.0, 0.0], &[8.0]]),
    ]
}

fn stress_specular_power() -> Vec<Vec<f32>> {
    let bases = [
        -1.0f32,
        -1e-7,
        0.0,
        1e-30,
        1e-7,
        0.5,
        1.0 - 1e-7,
        1.0,
        1.000_001,
    ];
    bases
        .iter()
        .flat_map(|&b| STRESS_SHININESS.map(|s| vec![b, s]))
        .collect()
}

fn stress_specular() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for (n, l) in stress_pairs() {
        let n64 = n.as_dvec3();
        let l64 = l.as_dvec3();
        let mirror = (-l64 + 2.0 * n64.dot(l64) * n64).as_vec3();
        // The mirror direction, the normal, the light itself and its opposite (l = -v).
        for v in [mirror, n, l, -l] {
            for s in STRESS_SHININESS {
                out.push(flat(&[&n.to_array(), &l.to_array(), &v.to_array(), &[s]]));
            }
        }
    }
    out
}
