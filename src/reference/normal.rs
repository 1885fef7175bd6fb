use glam::{DMat3, DVec3};

use super::normalize_or_zero;
use super::vector::power_of_two_scale;
use crate::variant::NormalTransform;

/// `sign(det M) cof(M) = |det M| (M^-1)^T`, with the cofactor matrix
/// `cof(M) = [m1 x m2, m2 x m0, m0 x m1]` (columns) and sign(0) = +1: the ordinary path's
/// result. Under `CANDELA_FULL_RANGE` the shader scales M by a power of two 2^k first, which
/// multiplies this by [`full_range_scale`] (`4^k`). Twin of `candela::normal::normal_matrix`.
pub fn normal_matrix(model: DMat3) -> DMat3 {
    let [m0, m1, m2] = [model.x_axis, model.y_axis, model.z_axis];
    let cofactor = DMat3::from_cols(m1.cross(m2), m2.cross(m0), m0.cross(m1));
    if model.determinant() < 0.0 {
        -cofactor
    } else {
        cofactor
    }
}

/// `4^k`, the factor by which the full-range path's `normal_matrix(M)` exceeds
/// [`normal_matrix`]: `S = 2^k M` with the power of two that brings M's largest entry into
/// [0.5, 1) (1 where the largest entry is below 2^-126).
pub fn full_range_scale(model: DMat3) -> f64 {
    let largest = model
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, x| m.max(x.abs()));
    power_of_two_scale(largest).powi(2)
}

/// `normalize(N n)`, or zero where `N n` vanishes. Twin of `candela::normal::transform_normal`.
pub fn transform_normal(normal_matrix: DMat3, normal: DVec3) -> DVec3 {
    normalize_or_zero(normal_matrix * normal)
}

/// The world-space normal, not normalized, as `candela::normal::world_normal` computes it under
/// the defs of `transform` ([`crate::variant::Variant::defs`]):
///
/// | transform | def | result |
/// |---|---|---|
/// | `Cofactor` | none (the complete model) | `normal_matrix(M) n` |
/// | `CpuMatrix` | `CANDELA_NORMALS_CPU_MATRIX` | `N n`, N the CPU's normal matrix |
/// | `Rigid` | `CANDELA_NORMALS_RIGID` | `M n` |
/// | `None` | `CANDELA_NORMALS_NONE` | `n` |
///
/// The four agree in direction for the matrices each is meant for. Twin of
/// `candela::normal::world_normal`, the transform in front as the def that selects it.
pub fn world_normal(
    transform: NormalTransform,
    model: DMat3,
    cpu_normal: DMat3,
    normal: DVec3,
) -> DVec3 {
    match transform {
        NormalTransform::None => normal,
        NormalTransform::Rigid => model * normal,
        NormalTransform::CpuMatrix => cpu_normal * normal,
        NormalTransform::Cofactor => normal_matrix(model) * normal,
    }
}
