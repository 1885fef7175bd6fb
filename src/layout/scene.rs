//! The pipeline shaders' uniforms (`candela::scene`) as uniform-buffer bytes.

use std::f64::consts::{PI, TAU};

use glam::{Mat3, Mat4, Vec3};

use super::declare::uniform;

uniform! {
    /// The WGSL `candela::scene::Camera`: `view_proj` at byte 0, `view` at 64, `position` at
    /// 128; 144 bytes.
    pub struct Camera;
    /// Twin of [`Camera`] in f64.
    pub struct DCamera;
    {
        /// `projection * view`.
        view_proj: Mat4,
        /// The view matrix (a rotation and a translation).
        view: Mat4,
        /// The camera's world-space position.
        position: Vec3,
    }
}

uniform! {
    /// The WGSL `candela::scene::Model`: `model` at byte 0, `normal_matrix` at 64 (three
    /// columns, each on 16 bytes); 112 bytes.
    pub struct Model;
    {
        /// The model matrix.
        model: Mat4,
        /// The normal matrix, `transpose(inverse(mat3(model)))`.
        normal_matrix: Mat3,
    }
}

uniform! {
    /// The WGSL `candela::scene::Wave`: `phase` at byte 0; 4 bytes.
    pub struct Wave;
    {
        /// The angle 2t reduced to [-pi, pi], from [`phase`].
        phase: f32,
    }
}

impl Camera {
    /// A camera at `position` with the given view and projection matrices.
    pub fn new(view: Mat4, projection: Mat4, position: Vec3) -> Self {
        Self {
            view_proj: projection * view,
            view,
            position,
        }
    }
}

impl Camera {
    /// The same camera with `view_proj` and `view` replaced as they are.
    pub fn with_matrices(mut self, view_proj: Mat4, view: Mat4) -> Self {
        self.view_proj = view_proj;
        self.view = view;
        self
    }
}

impl Wave {
    /// The wave at time `t` seconds.
    pub fn at(t: f64) -> Self {
        Self { phase: phase(t) }
    }
}

/// The ripple's phase uniform: the angle `2t` reduced to [-pi, pi] in f64
/// ([`phase_angle`]) and rounded to f32.
///
/// An f32 time inside the shader loses the phase by itself (ulp(1e5 s) is 8 ms, an error of
/// 8e-3 in the height); reduced in f64 the phase is good to f32 rounding for any t below about
/// 1e15 s.
///
/// ```
/// assert_eq!(candela::phase(0.0), 0.0);
/// assert!((candela::phase(1e5) - candela::phase_angle(1e5) as f32).abs() == 0.0);
/// ```
pub fn phase(t: f64) -> f32 {
    phase_angle(t) as f32
}

/// `2t mod 2 pi`, in [-pi, pi], in f64: the exact phase that [`phase`] rounds to f32.
pub fn phase_angle(t: f64) -> f64 {
    // rem_euclid is exact in f64; so is the doubling.
    let a = (2.0 * t).rem_euclid(TAU);
    if a > PI { a - TAU } else { a }
}
