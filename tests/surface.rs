//! `candela::surface` on the GPU against its twins: the ripple through angle reduction and sin/cos
//! (2^-11 absolute on [-pi, pi]), its normal through the split gradient, and the property the
//! lecture builds the normal from: it is perpendicular to the surface's two tangents.

mod common;

use candela::gpu::{ArgType, Call};
use candela::variant::NumericRange;
use glam::{DVec2, DVec3, Vec2};
use rand::{Rng, SeedableRng};

#[test]
fn twin_ripple_is_the_lectures_surface() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(3);
    for _ in 0..10_000 {
        let p = DVec2::new(rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0));
        let t: f64 = rng.random_range(0.0..100.0);
        let phase = candela::phase_angle(t);
        let z = (2.0 * p.length() + 2.0 * t).cos();
        assert!(
            (candela::reference::ripple(p, phase) - p.extend(z))
                .abs()
                .max_element()
                < 1e-9
        );
    }
}

/// The surface's tangents from the twin: d/dx and d/dy of (x, y, z(x, y)), by the lecture's
/// derivative -2 x sin(2r + 2t) / r.
fn tangents(p: DVec2, t: f64) -> (DVec3, DVec3) {
    let r = p.length();
    let s = (2.0 * r + 2.0 * t).sin();
    (
        DVec3::new(1.0, 0.0, -2.0 * p.x * s / r),
        DVec3::new(0.0, 1.0, -2.0 * p.y * s / r),
    )
}

#[test]
fn ripple_normal_is_unit_and_perpendicular_to_both_tangents() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    let mut inputs = Vec::new();
    let mut points = Vec::new();
    for _ in 0..50_000 {
        let p = Vec2::new(rng.random_range(-5.0..5.0), rng.random_range(-5.0..5.0));
        let t = rng.random_range(0.0..1e3);
        let phase = candela::phase(t);
        inputs.extend_from_slice(&[p.x, p.y, phase]);
        points.push((p, phase));
    }
    let call = Call::new(
        "candela::surface::ripple_normal",
        [ArgType::Vec2, ArgType::F32],
        ArgType::Vec3,
    );
    let out = common::run(&call, &inputs);
    for (i, (p, phase)) in points.iter().enumerate() {
        let n = glam::Vec3::from_slice(&out[3 * i..3 * i + 3]).as_dvec3();
        // The phase the GPU saw, so the tangents are those of the same surface.
        let t = f64::from(*phase) / 2.0;
        let (tx, ty) = tangents(p.as_dvec2(), t);
        // The bound: accuracy::ripple_normal's componentwise bound moves n by at most its norm.
        let bound = candela::accuracy::ripple_normal(*p, *phase, NumericRange::Ordinary)
            .error()
            .length()
            + 1e-9;
        // Unit to normalize's own rounding (a few u), whatever the gradient's error.
        assert!((n.length() - 1.0).abs() <= 1e-6, "not unit at {p}: {n}");
        assert!(n.z > 0.0, "not oriented +z at {p}: {n}");
        assert!(
            n.dot(tx.normalize()).abs() <= bound,
            "not perpendicular to d/dx at {p}: {n}"
        );
        assert!(
            n.dot(ty.normalize()).abs() <= bound,
            "not perpendicular to d/dy at {p}: {n}"
        );
    }
}

#[test]
fn ripple_normal_is_finite_at_and_near_the_origin() {
    let phase = candela::phase(0.4);
    let points = [
        0.0f32, 1e-45, 1e-40, 1e-30, 1e-20, 1e-10, 1e-5, 0.05, 0.099_999, 0.1, 0.100_001,
    ];
    let mut inputs = Vec::new();
    for &x in &points {
        inputs.extend_from_slice(&[x, 0.0, phase]);
        inputs.extend_from_slice(&[-x, x, phase]);
    }
    let call = Call::new(
        "candela::surface::ripple_normal",
        [ArgType::Vec2, ArgType::F32],
        ArgType::Vec3,
    );
    let out = common::run(&call, &inputs);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    for n in out.chunks(3) {
        let n = glam::Vec3::from_slice(n);
        assert!((n.length() - 1.0).abs() < 1e-5 && n.z > 0.0, "{n}");
    }
    // At the origin: the symmetric choice (0, 0, 1).
    assert_eq!(&out[0..3], &[0.0, 0.0, 1.0]);
}
