//! The pipeline shaders' uniforms (`candela::scene`) as uniform-buffer bytes.

use std::f64::consts::{PI, TAU};

use glam::{Mat3, Mat4, Vec3};

/// The WGSL `candela::scene::Camera`: `view_proj` at byte 0, `view` at 64, `position` at 128;
/// 144 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Camera {
    /// `projection * view`, column-major.
    pub view_proj: [[f32; 4]; 4],
    /// The view matrix (a rotation and a translation), column-major.
    pub view: [[f32; 4]; 4],
    /// The camera's world-space position.
    pub position: [f32; 3],
    /// vec3's 16-byte alignment.
    pub _pad0: f32,
}

/// The WGSL `candela::scene::Model`: `model` at byte 0, `normal_matrix` at 64 (three columns
/// padded to 16 bytes); 112 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Model {
    /// The model matrix, column-major.
    pub model: [[f32; 4]; 4],
    /// The normal matrix's columns, each padded to 16 bytes (the fourth float is unused).
    pub normal_matrix: [[f32; 4]; 3],
}

/// The WGSL `candela::scene::Wave`: `phase` at byte 0; 4 bytes.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Wave {
    /// The angle 2t reduced to [-pi, pi], from [`phase`].
    pub phase: f32,
}

impl Camera {
    /// A camera at `position` with the given view and projection matrices.
    pub fn new(view: Mat4, projection: Mat4, position: Vec3) -> Self {
        Self {
            view_proj: (projection * view).to_cols_array_2d(),
            view: view.to_cols_array_2d(),
            position: position.into(),
            _pad0: 0.0,
        }
    }
}

impl Camera {
    /// The same camera with `view_proj` and `view` replaced as they are.
    pub fn with_matrices(mut self, view_proj: Mat4, view: Mat4) -> Self {
        self.view_proj = view_proj.to_cols_array_2d();
        self.view = view.to_cols_array_2d();
        self
    }
}

impl Model {
    /// The normal matrix as it was uploaded (f32), without the padding: the `N` that
    /// `candela::normal::world_normal` multiplies by under `CANDELA_NORMALS_CPU_MATRIX`.
    pub fn normal_mat3(&self) -> Mat3 {
        let [a, b, c] = self.normal_matrix.map(|col| Vec3::from_slice(&col[..3]));
        Mat3::from_cols(a, b, c)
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
