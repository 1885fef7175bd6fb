use glam::{Mat3, Vec3};

use super::vector::normalize_zero_bounded;
use super::{BVec3, Bounded, FLUSH, sum};
use crate::reference::power_of_two_scale;
use crate::variant::{NormalTransform, NumericRange};

/// The ordinary path's clamp of the model matrix's entries in `candela::normal`, 2^40.
const MODEL_CLAMP: f64 = 1_099_511_627_776.0;

/// `normal_matrix(M)` on the numeric path `range`, column by column: three cross products, the
/// determinant `dot(m2, m0 x m1)`, and its sign. Where the determinant's sign is within its error
/// of either side, the whole matrix may come out negated, and the bound says so. The value is
/// the path's own scale of the result: `sign(det M) cof(M)` on the ordinary path (the twin),
/// that times `4^k` on the full-range path ([`crate::reference::full_range_scale`]). On the ordinary
/// path an entry beyond the clamp (2^40) leaves nothing promised but finiteness.
pub fn normal_matrix(model: Mat3, range: NumericRange) -> [BVec3; 3] {
    let largest = model
        .abs()
        .to_cols_array()
        .iter()
        .fold(0.0f32, |m, x| m.max(*x));
    // The power-of-two scaling is exact but for entries it pushes below 2^-126 (flushed).
    let scale = match range {
        NumericRange::Full => power_of_two_scale(f64::from(largest)),
        NumericRange::Ordinary => 1.0,
    };
    let clamped = range == NumericRange::Ordinary && f64::from(largest) > MODEL_CLAMP;
    let [m0, m1, m2] = [model.x_axis, model.y_axis, model.z_axis].map(|c| {
        BVec3::input(c).map(|x| Bounded {
            value: x.value * scale,
            error: x.error * scale + FLUSH,
        })
    });
    let columns = [m1.cross(m2), m2.cross(m0), m0.cross(m1)];
    let det = m2.dot(columns[2]);
    let flip = if model.as_dmat3().determinant() < 0.0 {
        -1.0
    } else {
        1.0
    };
    let uncertain = det.lo() < 0.0 && det.hi() >= 0.0;
    columns.map(|c| {
        c.map(|x| {
            let extra = if clamped {
                f64::INFINITY
            } else if uncertain {
                2.0 * x.value.abs()
            } else {
                0.0
            };
            Bounded {
                value: flip * x.value,
                error: x.error + extra,
            }
        })
    })
}

/// `transform_normal(N, n) = normalize_or_zero(N n)`: each row a three-term dot product.
pub fn transform_normal(normal_matrix: Mat3, normal: Vec3, range: NumericRange) -> BVec3 {
    let n = BVec3::input(normal);
    let columns = [
        normal_matrix.x_axis,
        normal_matrix.y_axis,
        normal_matrix.z_axis,
    ]
    .map(BVec3::input);
    let product = BVec3(std::array::from_fn(|row| {
        let terms: [super::Bounded; 3] = std::array::from_fn(|j| columns[j].0[row] * n.0[j]);
        sum(&terms)
    }));
    normalize_zero_bounded(product, range)
}

/// `world_normal(M, N, n)` under the defs of `transform`: each row a three-term dot product of
/// the matrix's entries with n, the matrix exact (`M`, `N`) or bounded (the cofactor of the
/// complete model, at the scale of `range`'s path); `n` itself, exactly, without a transform.
pub fn world_normal(
    transform: NormalTransform,
    model: Mat3,
    cpu_normal: Mat3,
    normal: Vec3,
    range: NumericRange,
) -> BVec3 {
    let exact = |m: Mat3| [m.x_axis, m.y_axis, m.z_axis].map(BVec3::input);
    let columns = match transform {
        NormalTransform::None => return BVec3::input(normal),
        NormalTransform::Rigid => exact(model),
        NormalTransform::CpuMatrix => exact(cpu_normal),
        NormalTransform::Cofactor => normal_matrix(model, range),
    };
    let n = BVec3::input(normal);
    BVec3(std::array::from_fn(|row| {
        let terms: [super::Bounded; 3] = std::array::from_fn(|j| columns[j].0[row] * n.0[j]);
        sum(&terms)
    }))
}
