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
