//! `candela::normal`: normal_matrix, transform_normal, world_normal.

use glam::Mat3;

use super::{call, flat, three};
use crate::gpu::ArgType;
use crate::variant::{NormalTransform, NumericRange};
use crate::verify::sample::{
    model_matrix, push_mat, push3, stress_directions, stress_matrices, unit,
};
use crate::verify::{Case, Measure};
use crate::{accuracy, reference};

/// The factor by which `range`'s path scales `normal_matrix(M)` over its twin: 1 on the ordinary
/// path, the exact `4^k` of the full-range path's power-of-two scaling.
fn path_scale(model: Mat3, range: NumericRange) -> f64 {
    match range {
        NumericRange::Ordinary => 1.0,
        NumericRange::Full => reference::full_range_scale(model.as_dmat3()),
    }
}

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![
        Case {
            call: call("candela::normal::normal_matrix", &[Mat3x3], Mat3x3),
            domain: "R1 diag(s) R2, |s_i| in 1e-3..1e3, half mirrored",
            rule: "cross products by their formula (2 products + 1 difference), det γ(3); sign may flip only within det's bound; errors relative to the largest entry",
            sample: |rng, _| {
                let mut out = Vec::new();
                push_mat(&mut out, model_matrix(rng));
                out
            },
            edges: || {
                let diag = |x: f32, y: f32, z: f32| {
                    Mat3::from_diagonal(glam::Vec3::new(x, y, z))
                        .to_cols_array()
                        .to_vec()
                };
                vec![
                    diag(1.0, 1.0, 1.0),
                    diag(1.0, 1.0, 0.0),
                    diag(-1.0, 1.0, 1.0),
                    diag(2.0, 0.5, 4.0),
                    diag(0.0, 0.0, 0.0),
                    diag(1e19, 1e19, 1e19),
                    diag(1e-19, 1e-19, 1e-19),
                ]
            },
            stress: stress_normal_matrix,
            check: |a, g, range| {
                let m = a.mat3();
                let twin =
                    (reference::normal_matrix(m.as_dmat3()) * path_scale(m, range)).to_cols_array();
                let bound = accuracy::normal_matrix(m, range);
                let errors: Vec<f64> = bound.iter().flat_map(|c| c.error().to_array()).collect();
                let values: Vec<f64> = bound.iter().flat_map(|c| c.value().to_array()).collect();
                // Relative to the largest entry: the cofactors of scale-s models scale as s^2.
                let scale = twin.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                Measure::compare_scaled(g, &twin, &errors, &values, scale)
            },
        },
        Case {
            call: call("candela::normal::transform_normal", &[Mat3x3, Vec3], Vec3),
            domain: "N = normal_matrix(M) of random models (f32), unit normals",
            rule: "3-term dot products γ(3), then normalize's rule",
            sample: |rng, _| {
                let n = reference::normal_matrix(model_matrix(rng).as_dmat3()).as_mat3();
                let mut out = Vec::new();
                push_mat(&mut out, n);
                push3(&mut out, unit(rng));
                out
            },
            edges: || {
                let flat_sheet =
                    Mat3::from_diagonal(glam::Vec3::new(0.0, 0.0, 1.0)).to_cols_array();
                vec![
                    flat(&[&flat_sheet, &[1.0, 0.0, 0.0]]),
                    flat(&[&flat_sheet, &[0.0, 0.6, 0.8]]),
                    flat(&[&Mat3::IDENTITY.to_cols_array(), &[0.0, 0.0, 0.0]]),
                ]
            },
            stress: stress_transform_normal,
            check: |a, g, range| {
                let (n, v) = (a.mat3(), a.vec3());
                three(
                    g,
                    reference::transform_normal(n.as_dmat3(), v.as_dvec3()),
                    accuracy::transform_normal(n, v, range),
                )
            },
        },
        Case {
            call: call(
                "candela::normal::world_normal",
                &[Mat3x3, Mat3x3, Vec3],
                Vec3,
            ),
            domain: "random models M (as for normal_matrix), N = normal_matrix(M) in f32, unit normals",
            rule: "the cofactor's bound, then 3-term dot products γ(3); relative to |normal_matrix(M) n|",
            sample: |rng, _| {
                let m = model_matrix(rng);
                let n = reference::normal_matrix(m.as_dmat3()).as_mat3();
                let mut out = Vec::new();
                push_mat(&mut out, m);
                push_mat(&mut out, n);
                push3(&mut out, unit(rng));
                out
            },
            edges: || {
                let id = Mat3::IDENTITY.to_cols_array();
                let flat_sheet =
                    Mat3::from_diagonal(glam::Vec3::new(1.0, 1.0, 0.0)).to_cols_array();
                vec![
                    flat(&[&id, &id, &[0.0, 0.0, 1.0]]),
                    flat(&[&flat_sheet, &id, &[0.0, 0.0, 1.0]]),
                    flat(&[&flat_sheet, &id, &[1.0, 0.0, 0.0]]),
                ]
            },
            stress: stress_world_normal,
            check: |a, g, range| {
                let (m, n, v) = (a.mat3(), a.mat3(), a.vec3());
                let cofactor = NormalTransform::Cofactor;
                let twin =
                    reference::world_normal(cofactor, m.as_dmat3(), n.as_dmat3(), v.as_dvec3());
                let bound = accuracy::world_normal(cofactor, m, n, v, range);
                let twin = twin * path_scale(m, range);
                Measure::compare_scaled(
                    g,
                    &twin.to_array(),
                    &bound.error().to_array(),
                    &bound.value().to_array(),
                    twin.length(),
                )
            },
        },
    ]
}

fn stress_normal_matrix() -> Vec<Vec<f32>> {
    stress_matrices()
        .iter()
        .map(|m| m.to_cols_array().to_vec())
        .collect()
}

fn stress_transform_normal() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for m in stress_matrices() {
        let n = reference::normal_matrix(m.as_dmat3()).as_mat3();
        for d in stress_directions() {
            out.push(flat(&[&n.to_cols_array(), &d.to_array()]));
        }
    }
    out
}

fn stress_world_normal() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for m in stress_matrices() {
        for d in stress_directions() {
            out.push(flat(&[
                &m.to_cols_array(),
                &Mat3::IDENTITY.to_cols_array(),
                &d.to_array(),
            ]));
        }
    }
    out
}
