//! `candela::scene`: the pipeline uniforms' bytes against naga's layouter, the CPU normal matrix,
//! and `lit` on the GPU against its twin (the sweep; view space is in tests/variant.rs).

mod common;

use candela::layout::{Camera, Model, Wave};
use glam::{DMat3, DVec3, Mat4, Vec3};

const LAYOUT_SHADER: &str = "#import candela::scene::{Camera, Model, Wave}
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> model: Model;
@group(0) @binding(2) var<uniform> wave: Wave;
@vertex fn vs() -> @builtin(position) vec4<f32> {
    return camera.view_proj * camera.view * model.model * vec4<f32>(model.normal_matrix[0] + camera.position, wave.phase);
}";

#[test]
fn camera_bytes_match_naga_layout() {
    common::assert_layout(
        LAYOUT_SHADER,
        "Camera",
        encase_layout!(Camera: view_proj, view, position),
    );
}

#[test]
fn model_bytes_match_naga_layout() {
    common::assert_layout(
        LAYOUT_SHADER,
        "Model",
        encase_layout!(Model: model, normal_matrix),
    );
}

#[test]
fn wave_bytes_match_naga_layout() {
    common::assert_layout(LAYOUT_SHADER, "Wave", encase_layout!(Wave: phase));
}

#[test]
fn the_cpu_normal_matrix_is_the_inverse_transpose_in_direction_and_finite_when_singular() {
    let m = Mat4::from_scale(Vec3::new(2.0, 0.5, 4.0)) * Mat4::from_rotation_z(0.3);
    let model = Model::new(m);
    let n = model.normal_matrix.as_dmat3();
    let inverse_transpose = DMat3::from_mat4(m.as_dmat4()).inverse().transpose();
    for v in [DVec3::X, DVec3::Y, DVec3::Z, DVec3::new(1.0, -2.0, 0.5)] {
        let a = (n * v).normalize();
        let b = (inverse_transpose * v).normalize();
        assert!((a - b).length() < 1e-6, "{a} vs {b}");
    }
    // Scaled to its largest entry: in range for any scale.
    let largest = model
        .normal_matrix
        .to_cols_array()
        .iter()
        .fold(0.0f32, |m, x| m.max(x.abs()));
    assert_eq!(largest, 1.0);
    let tiny = Model::new(Mat4::from_scale(Vec3::splat(1e-19)));
    assert!(tiny.normal_matrix.is_finite());
    let flat = Model::new(Mat4::from_scale(Vec3::new(1.0, 1.0, 0.0)));
    assert_eq!(flat.normal_matrix.z_axis.z, 1.0);
    assert!(flat.normal_matrix.is_finite());
}

#[test]
fn wave_holds_the_phase() {
    assert_eq!(Wave::at(0.25).phase, candela::phase(0.25));
}
