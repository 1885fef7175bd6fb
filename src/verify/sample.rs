//! Random inputs from each function's domain, rounded to the f32s the GPU receives.

use glam::{DMat3, DVec3, Mat3, Vec3};
use rand::Rng;
use rand::rngs::StdRng;

/// Uniform in [lo, hi).
pub fn uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f32 {
    rng.random_range(lo..hi) as f32
}

/// Log-uniform in [lo, hi).
pub fn log_uniform(rng: &mut StdRng, lo: f64, hi: f64) -> f64 {
    (rng.random_range(lo.ln()..hi.ln())).exp()
}

/// A uniformly distributed unit vector, rounded to f32 (so within a few ULP of unit length).
pub fn unit(rng: &mut StdRng) -> Vec3 {
    loop {
        let v = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let len = v.length();
        if len > 1e-3 && len <= 1.0 {
            return (v / len).as_vec3();
        }
    }
}

/// A point in the box [-half, half)^3.
pub fn point(rng: &mut StdRng, half: f64) -> Vec3 {
    Vec3::new(
        uniform(rng, -half, half),
        uniform(rng, -half, half),
        uniform(rng, -half, half),
    )
}

/// A colour with channels in [lo, hi).
pub fn color(rng: &mut StdRng, lo: f64, hi: f64) -> Vec3 {
    Vec3::new(
        uniform(rng, lo, hi),
        uniform(rng, lo, hi),
        uniform(rng, lo, hi),
    )
}

/// A shininess: mostly the lecture's range [1, 256], and the extremes 1e-3 to 1e4.
pub fn shininess(rng: &mut StdRng) -> f32 {
    if rng.random_bool(0.75) {
        uniform(rng, 1.0, 256.0)
    } else {
        log_uniform(rng, 1e-3, 1e4) as f32
    }
}

/// A random rotation.
pub fn rotation(rng: &mut StdRng) -> DMat3 {
    let axis = unit(rng).as_dvec3();
    DMat3::from_axis_angle(
        axis.normalize(),
        rng.random_range(0.0..std::f64::consts::TAU),
    )
}

/// A model matrix `R1 diag(s) R2` with scales log-uniform in [1e-3, 1e3] and a random mirror.
pub fn model_matrix(rng: &mut StdRng) -> Mat3 {
    let mut scale = DVec3::new(
        log_uniform(rng, 1e-3, 1e3),
        log_uniform(rng, 1e-3, 1e3),
        log_uniform(rng, 1e-3, 1e3),
    );
    if rng.random_bool(0.5) {
        scale.x = -scale.x;
    }
    (rotation(rng) * DMat3::from_diagonal(scale) * rotation(rng)).as_mat3()
}

/// Appends a vector's components.
pub fn push3(out: &mut Vec<f32>, v: Vec3) {
    out.extend_from_slice(&v.to_array());
}

/// Appends a matrix's columns.
pub fn push_mat(out: &mut Vec<f32>, m: Mat3) {
    out.extend_from_slice(&m.to_cols_array());
}

/// Magnitudes of the stress inputs: zero, subnormal, the smallest normal, and 1e-20 to 1e20.
pub const STRESS_SCALES: [f32; 11] = [
    0.0,
    1e-40,
    f32::MIN_POSITIVE,
    1e-20,
    1e-10,
    1e-5,
    1.0,
    1e5,
    1e10,
    1e20,
    3e38,
];

/// The shininess values of the stress inputs: 0, tiny, the lecture's and huge, and below 0.
pub const STRESS_SHININESS: [f32; 8] = [0.0, 1e-4, 1.0, 10.0, 32.0, 128.0, 1e4, -1.0];

/// Directions for stress inputs: the axes both ways, a diagonal, and two unit vectors.
pub fn stress_directions() -> Vec<Vec3> {
    let mut out = vec![
        Vec3::X,
        -Vec3::X,
        Vec3::Y,
        -Vec3::Y,
        Vec3::Z,
        -Vec3::Z,
        Vec3::ONE.normalize(),
    ];
    out.push(Vec3::new(0.0, 0.6, 0.8));
    out.push(Vec3::new(-0.48, 0.6, -0.64));
    out
}

/// Vectors of every stress scale in every stress direction, plus mixed magnitudes.
pub fn stress_vectors() -> Vec<Vec3> {
    let mut out = Vec::new();
    for d in stress_directions() {
        for s in STRESS_SCALES {
            out.push(d * s);
        }
    }
    out.push(Vec3::new(1e20, 1e-20, 1.0));
    out.push(Vec3::new(-3e38, 1e-40, 0.0));
    out.push(Vec3::new(1e-40, -1e-40, 1e-40));
    // The ordinary path's domain edges, a step inside and a step outside: lengths 2^-50 and
    // 2^-63 (where dot(v, v) stops being a normal f32), components 2^60 and the clamp 2^63.
    for edge in ORDINARY_EDGES {
        for d in [
            Vec3::X,
            Vec3::new(-0.6, 0.0, 0.8),
            Vec3::splat(3f32.sqrt().recip()),
        ] {
            out.push(d * edge);
        }
    }
    out
}

/// Lengths and magnitudes at the ordinary path's edges, a binade inside and outside each:
/// 2^-50 (the domain's shortest vector), 2^-63 (dot(v, v) leaves the normal range), 2^60 (its
/// largest coordinate), 2^63 (the clamp).
pub const ORDINARY_EDGES: [f32; 8] = [
    8.881_784e-16,   // 2^-50
    4.440_892e-16,   // 2^-51
    1.084_202_2e-19, // 2^-63
    5.421_011e-20,   // 2^-64
    1.152_921_5e18,  // 2^60
    2.305_843e18,    // 2^61
    9.223_372e18,    // 2^63
    1.844_674_4e19,  // 2^64
];

/// Pairs (n, l) that are parallel, antiparallel, perpendicular, grazing from either side (by
/// 1e-3 and 1e-7 rad) and behind.
pub fn stress_pairs() -> Vec<(Vec3, Vec3)> {
    let mut out = Vec::new();
    for n in stress_directions() {
        let t = n.any_orthonormal_vector();
        out.push((n, n));
        out.push((n, -n));
        out.push((n, t));
        for eps in [1e-3f32, 1e-7, -1e-3, -1e-7] {
            out.push((n, (t + eps * n).normalize()));
        }
        out.push((n, (-n + 0.3 * t).normalize()));
    }
    out
}

/// Model matrices: singular (a zero scale on each axis, rank 1, zero), mirrored, anisotropy up to
/// 1e6, and uniform scales from 1e-19 to 1e19, each under two rotations.
pub fn stress_matrices() -> Vec<Mat3> {
    let rotations = [
        DMat3::IDENTITY,
        DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.9),
    ];
    let mut diagonals = vec![
        DVec3::new(0.0, 1.0, 1.0),
        DVec3::new(1.0, 0.0, 1.0),
        DVec3::new(1.0, 1.0, 0.0),
        DVec3::new(1.0, 0.0, 0.0),
        DVec3::ZERO,
        DVec3::new(-1.0, 1.0, 1.0),
        DVec3::new(-1.0, -1.0, -1.0),
        DVec3::new(1.0, 1e-2, 1e-4),
        DVec3::new(1.0, 1e-3, 1e-6),
        DVec3::new(-1.0, 1e-3, 1e-6),
        DVec3::new(1e3, 1.0, 1e-3),
    ];
    for e in [-19, -15, -13, -10, -5, 0, 5, 10, 12, 13, 15, 19] {
        diagonals.push(DVec3::splat(10f64.powi(e)));
        diagonals.push(DVec3::new(-1.0, 1.0, 1.0) * 10f64.powi(e));
    }
    // The ordinary path's scales, 2^-20 to 2^20, a binade inside and outside each end, and its
    // clamp of the entries, 2^40.
    for e in [-21, -20, 20, 21, 40, 41] {
        diagonals.push(DVec3::splat(2f64.powi(e)));
        diagonals.push(DVec3::new(-1.0, 1.0, 1.0) * 2f64.powi(e));
    }
    let mut out = Vec::new();
    for r in rotations {
        for d in &diagonals {
            out.push((r * DMat3::from_diagonal(*d) * r.transpose()).as_mat3());
        }
    }
    out
}

/// Grid points at radii 0, 1e-40, 1e-30, 1e-20, 1e-10, either side of 0.1, on the lecture's
/// grid, and far out, in two directions.
pub fn stress_ripple_points() -> Vec<glam::Vec2> {
    let radii = [
        0.0f32, 1e-40, 1e-30, 1e-20, 1e-10, 1e-3, 0.099_999, 0.1, 0.100_001, 1.0, 3.3, 5.0, 1e3,
        1e6, 1e20,
    ];
    let mut out = Vec::new();
    for r in radii {
        out.push(glam::Vec2::new(r, 0.0));
        out.push(glam::Vec2::new(-0.6 * r, 0.8 * r));
    }
    out
}

/// Times for the ripple's phase, out to 1e7 s.
pub const STRESS_TIMES: [f64; 7] = [0.0, 0.3, 1.0, 1e3, 1e5, 1e6, 1e7];
