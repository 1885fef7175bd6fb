//! `candela::surface`: wrap_angle, polar, ripple, ripple_normal_unnormalized, ripple_normal,
//! height_field_normal, parametric_normal.

use glam::Vec2;
use rand::Rng;
use rand::rngs::StdRng;

use super::{NORMALIZE, call, flat, three, wide_vector, wide_vector_between};
use crate::gpu::ArgType;
use crate::variant::NumericRange;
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
            sample: |rng, _| {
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
            check: |a, g, _| {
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
            call: call("candela::surface::polar", &[Vec2], Vec3),
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2",
            rule: "ordinary: d = dot(q, q), inverseSqrt(max(d, 2^-126)) 2 ULP, q s and d s rounded; full range: normalize's rule, r = dot(q, dir)",
            sample: |rng, _| {
                let p = grid_point(rng);
                vec![p.x, p.y]
            },
            edges: || ripple_points().iter().map(|p| vec![p.x, p.y]).collect(),
            stress: || {
                stress_ripple_points()
                    .iter()
                    .map(|p| vec![p.x, p.y])
                    .collect()
            },
            check: |a, g, range| {
                let p = a.vec2();
                three(g, reference::polar(p.as_dvec2()), accuracy::polar(p, range))
            },
        },
        Case {
            call: call("candela::surface::ripple", &[Vec2, F32], Vec3),
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2, phase of t in [0, 1e4) s",
            rule: "polar's r, 2r + phase rounded, wrap_angle, cos 2^-11 absolute on [-pi, pi]",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g, range| {
                let (p, phase) = (a.vec2(), a.f32());
                three(
                    g,
                    reference::ripple(p.as_dvec2(), f64::from(phase)),
                    accuracy::ripple(p, phase, range),
                )
            },
        },
        Case {
            call: call(
                "candela::surface::ripple_normal_unnormalized",
                &[Vec2, F32],
                Vec3,
            ),
            domain: "as for ripple",
            rule: "polar's r and direction, sin 2^-11, (2 s dir, 1) rounded",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g, range| {
                let (p, phase) = (a.vec2(), a.f32());
                three(
                    g,
                    reference::ripple_normal_unnormalized(p.as_dvec2(), f64::from(phase)),
                    accuracy::ripple_normal_unnormalized(p, phase, range),
                )
            },
        },
        Case {
            call: call("candela::surface::ripple_normal", &[Vec2, F32], Vec3),
            domain: "as for ripple",
            rule: "ripple_normal_unnormalized's rule, then normalize's (no clamp or floor acts)",
            sample: ripple_sample,
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g, range| {
                let (p, phase) = (a.vec2(), a.f32());
                three(
                    g,
                    reference::ripple_normal(p.as_dvec2(), f64::from(phase)),
                    accuracy::ripple_normal(p, phase, range),
                )
            },
        },
        Case {
            call: call("candela::surface::height_field_normal", &[F32, F32], Vec3),
            domain: "slopes of magnitude 1e-30..1e18 (ordinary), 1e-30..1e30 (full range), either sign",
            rule: NORMALIZE,
            sample: |rng, range| {
                let hi = match range {
                    NumericRange::Ordinary => 1e18,
                    NumericRange::Full => 1e30,
                };
                let mut slope = || {
                    let m = log_uniform(rng, 1e-30, hi) as f32;
                    if rng.random_bool(0.5) { m } else { -m }
                };
                vec![slope(), slope()]
            },
            edges: || {
                vec![
                    vec![0.0, 0.0],
                    vec![1e30, -1e30],
                    vec![3e38, 0.0],
                    vec![1.0, 0.0],
                ]
            },
            stress: stress_slopes,
            check: |a, g, range| {
                let (dx, dy) = (a.f32(), a.f32());
                three(
                    g,
                    reference::height_field_normal(f64::from(dx), f64::from(dy)),
                    accuracy::height_field_normal(dx, dy, range),
                )
            },
        },
        Case {
            call: call("candela::surface::parametric_normal", &[Vec3, Vec3], Vec3),
            domain: "tangents of length 1e-7..1e9 (ordinary), 1e-30..1e30 (full range)",
            rule: "cross by its formula (full range: after an exact scaling), then normalize's rule",
            sample: |rng, range| {
                let mut tangent = || match range {
                    NumericRange::Ordinary => wide_vector_between(rng, 1e-7, 1e9),
                    NumericRange::Full => wide_vector(rng),
                };
                flat(&[&tangent().to_array(), &tangent().to_array()])
            },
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
            check: |a, g, range| {
                let (du, dv) = (a.vec3(), a.vec3());
                three(
                    g,
                    reference::parametric_normal(du.as_dvec3(), dv.as_dvec3()),
                    accuracy::parametric_normal(du, dv, range),
                )
            },
        },
    ]
}

/// A point of the lecture's grid [-5, 5)^2, or one time in five of [-100, 100)^2.
fn grid_point(rng: &mut StdRng) -> Vec2 {
    let half = if rng.random_bool(0.8) { 5.0 } else { 100.0 };
    Vec2::new(uniform(rng, -half, half), uniform(rng, -half, half))
}

fn ripple_sample(rng: &mut StdRng, _: NumericRange) -> Vec<f32> {
    let p = grid_point(rng);
    vec![p.x, p.y, crate::phase(rng.random_range(0.0..1e4))]
}

/// The origin, points near it on both sides of where `dot(q, q)` stops being a normal f32
/// (|q| = 2^-63) and of 2^-126, the grid's corner, the radius clamp (2^40) and beyond.
fn ripple_points() -> Vec<Vec2> {
    let below = 2f32.powi(-63);
    vec![
        Vec2::ZERO,
        Vec2::new(1e-20, 0.0),
        Vec2::new(1e-20, -1e-20),
        Vec2::new(1e-40, 0.0),
        Vec2::new(below, 0.0),
        Vec2::new(below * 0.75, 0.0),
        Vec2::new(below * 1.5, -below),
        Vec2::new(f32::MIN_POSITIVE, 0.0),
        Vec2::new(0.1, 0.0),
        Vec2::new(0.099_999_99, 0.0),
        Vec2::new(5.0, 5.0),
        Vec2::new(1_099_511_627_776.0, 0.0),
        Vec2::new(1_099_511_627_776.0 * 1.5, 0.0),
        Vec2::new(1e20, -1e20),
        Vec2::new(3e38, 3e38),
    ]
}

fn ripple_edges() -> Vec<Vec<f32>> {
    let phase = crate::phase(0.3);
    ripple_points()
        .iter()
        .map(|p| vec![p.x, p.y, phase])
        .collect()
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
            out.push(vec![p.x, p.y, crate::phase(t)]);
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
