//! `candela::surface`: wrap_angle, ripple, ripple_normal, height_field_normal,
//! parametric_normal.

use glam::Vec2;
use rand::Rng;
use rand::rngs::StdRng;

use super::{NORMALIZE, call, flat, three, wide, wide_vector};
use crate::gpu::ArgType;
use crate::verify::sample::{
    STRESS_SCALES, STRESS_TIMES, log_uniform, stress_ripple_points, stress_vectors, uniform,
};
use crate::verify::{Case, Measure};
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![
        Case {
            call: call("candela::surface::wrap_angle", &[F32], F32),
            domain: "x in [-100, 100) and |x| log-uniform up to 1e4; compared modulo 2 pi",
            rule: "Cody-Waite: products and differences u|x|, 2 pi's f32 rounding per multiple",
            sample: |rng| {
                let x = if rng.random_bool(0.5) {
                    uniform(rng, -100.0, 100.0)
                } else {
                    log_uniform(rng, 1e-3, 1e4) as f32
                };
                vec![if rng.random_bool(0.5) { x } else { -x }]
            },
            edges: || {
                use std::f32::consts::PI;
                vec![
                    vec![0.0],
                    vec![PI],
                    vec![-PI],
                    vec![3.0 * PI],
                    vec![1e4],
                    vec![-2.5e4],
                ]
            },
            stress: stress_wrap_angle,
            check: |a, g| {
                let x = a.f32();
                let bound = accuracy::wrap_angle(x);
                let twin = reference::wrap_angle(f64::from(x));
                // The same angle can come out as +pi or -pi: compare modulo 2 pi.
                let diff = reference::wrap_angle(f64::from(g[0]) - twin).abs();
                let near = (twin + diff.copysign(f64::from(g[0]) - twin)) as f32;
                Measure::compare(
                    &[if g[0].is_finite() { near } else { g[0] }],
                    &[twin],
                    &[bound.error],
                    &[bound.value],
                )
            },
        },
        Case {
            call: call("candela::surface::ripple", &[Vec2, Vec2], Vec3),
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2, phase of t in [0, 1e4) s",
            rule: "r = dot(q, q/|q|), wrap_angle, sin/cos 2^-11 absolute on [-pi, pi], angle addition",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g| {
                let (p, phase) = (a.vec2(), a.vec2());
                three(
                    g,
                    reference::ripple(p.as_dvec2(), phase.as_dvec2()),
                    accuracy::ripple(p, phase),
                )
            },
        },
        Case {
            call: call("candela::surface::ripple_normal", &[Vec2, Vec2], Vec3),
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2, phase of t in [0, 1e4) s",
            rule: "sin, cos 2^-11, slope and (2 s dir, 1) rounded, normalize's rule",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g| {
                let (p, phase) = (a.vec2(), a.vec2());
                three(
                    g,
                    reference::ripple_normal(p.as_dvec2(), phase.as_dvec2()),
                    accuracy::ripple_normal(p, phase),
                )
            },
        },
        Case {
            call: call("candela::surface::height_field_normal", &[F32, F32], Vec3),
            domain: "slopes of magnitude 1e-30..1e30, either sign",
            rule: NORMALIZE,
            sample: |rng| vec![wide(rng), wide(rng)],
            edges: || {
                vec![
                    vec![0.0, 0.0],
                    vec![1e30, -1e30],
                    vec![3e38, 0.0],
                    vec![1.0, 0.0],
                ]
            },
            stress: stress_slopes,
            check: |a, g| {
                let (dx, dy) = (a.f32(), a.f32());
                three(
                    g,
                    reference::height_field_normal(f64::from(dx), f64::from(dy)),
                    accuracy::height_field_normal(dx, dy),
                )
            },
        },
        Case {
            call: call("candela::surface::parametric_normal", &[Vec3, Vec3], Vec3),
            domain: "tangents of length 1e-30..1e30",
            rule: "exact scaling, cross by its formula, then normalize's rule",
            sample: |rng| flat(&[&wide_vector(rng).to_array(), &wide_vector(rng).to_array()]),
            edges: || {
                vec![
                    vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    vec![1.0, 2.0, 3.0, 2.0, 4.0, 6.0],
                    vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    vec![1e30, 0.0, 0.0, 0.0, 1e30, 0.0],
                    vec![1e-30, 0.0, 0.0, 0.0, 1e-30, 0.0],
                ]
            },
            stress: stress_tangents,
            check: |a, g| {
                let (du, dv) = (a.vec3(), a.vec3());
                three(
                    g,
                    reference::parametric_normal(du.as_dvec3(), dv.as_dvec3()),
                    accuracy::parametric_normal(du, dv),
                )
            },
        },
    ]
}

fn ripple_sample(rng: &mut StdRng) -> Vec<f32> {
    let half = if rng.random_bool(0.8) { 5.0 } else { 100.0 };
    let p = Vec2::new(uniform(rng, -half, half), uniform(rng, -half, half));
    let phase = crate::phase(rng.random_range(0.0..1e4));
    vec![p.x, p.y, phase.x, phase.y]
}

fn ripple_edges() -> Vec<Vec<f32>> {
    let phase = crate::phase(0.3);
    let at = |x: f32, y: f32| vec![x, y, phase.x, phase.y];
    vec![
        at(0.0, 0.0),
        at(1e-20, 0.0),
        at(1e-20, -1e-20),
        at(1e-40, 0.0),
        at(0.1, 0.0),
        at(0.099_999_99, 0.0),
        at(5.0, 5.0),
        at(1e20, -1e20),
        at(3e38, 3e38),
    ]
}

fn stress_wrap_angle() -> Vec<Vec<f32>> {
    use std::f32::consts::PI;
    let xs = [
        0.0f32,
        1e-30,
        PI,
        2.0 * PI,
        3.0 * PI,
        1e3,
        1e5,
        1e7,
        1e10,
        3e38,
    ];
    xs.iter().flat_map(|&x| [vec![x], vec![-x]]).collect()
}

fn stress_ripple() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for p in stress_ripple_points() {
        for t in STRESS_TIMES {
            let phase = crate::phase(t);
            out.push(vec![p.x, p.y, phase.x, phase.y]);
        }
    }
    out
}

fn stress_slopes() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for &a in &STRESS_SCALES {
        for &b in &STRESS_SCALES {
            out.push(vec![a, -b]);
        }
    }
    out
}

fn stress_tangents() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    let vectors = stress_vectors();
    for (i, du) in vectors.iter().enumerate() {
        // Perpendicular, parallel and nearly parallel partners at other scales.
        let other = vectors[(i * 7 + 3) % vectors.len()];
        for dv in [
            du.any_orthonormal_vector() * other.length().max(1e-30),
            *du * 3.0,
            *du + du.any_orthonormal_vector() * du.length() * 1e-6,
            other,
        ] {
            out.push(flat(&[&du.to_array(), &dv.to_array()]));
        }
    }
    out
}
