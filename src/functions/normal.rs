//! `candela::normal` (`wgsl/normal.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::{DMat3, DVec3};

    use crate::defs::NormalTransform;
    use crate::functions::vector::twin::power_of_two_scale;
    use crate::reference::normalize_or_zero;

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

    // The layout's constructor sits with the twin it computes the normal matrix with, so the
    // layouts depend on nothing above them.
    impl crate::layout::Model {
        /// A model matrix and its normal matrix, computed in f64 on the CPU as
        /// [`normal_matrix`] (`|det M| (M^-1)^T`, finite for singular M) and rounded to f32.
        /// The scale of the normal matrix does not matter (shaders normalize), so it is divided by its
        /// largest entry to stay in f32's range.
        pub fn new(model: glam::Mat4) -> Self {
            let n = normal_matrix(glam::DMat3::from_mat4(model.as_dmat4()));
            let largest = n.to_cols_array().iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let n = if largest > 0.0 {
                n * (1.0 / largest)
            } else {
                n
            };
            Self {
                model,
                normal_matrix: n.as_mat3(),
            }
        }
    }
}

pub mod bound {
    use glam::{Mat3, Vec3};

    use crate::accuracy::{BVec3, Bounded, FLUSH, sum};
    use crate::defs::{NormalTransform, NumericRange};
    use crate::functions::vector::bound::normalize_zero_bounded;
    use crate::reference::power_of_two_scale;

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
            let terms: [crate::accuracy::Bounded; 3] =
                std::array::from_fn(|j| columns[j].0[row] * n.0[j]);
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
            let terms: [crate::accuracy::Bounded; 3] =
                std::array::from_fn(|j| columns[j].0[row] * n.0[j]);
            sum(&terms)
        }))
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::normal`: normal_matrix, transform_normal, world_normal.

    use glam::{Mat3, Vec3};

    use crate::defs::{NormalTransform, NumericRange};
    use crate::verify::cases::three;
    use crate::verify::sample::{model_matrix, stress_directions, stress_matrices, unit};
    use crate::verify::{Case, Declaration, Measure};
    use crate::{accuracy, reference};

    /// The factor by which `range`'s path scales `normal_matrix(M)` over its twin: 1 on the ordinary
    /// path, the exact `4^k` of the full-range path's power-of-two scaling.
    fn path_scale(model: Mat3, range: NumericRange) -> f64 {
        match range {
            NumericRange::Ordinary => 1.0,
            NumericRange::Full => reference::full_range_scale(model.as_dmat3()),
        }
    }

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::normal::normal_matrix",
            domain: "R1 diag(s) R2, |s_i| in 1e-3..1e3, half mirrored",
            rule: "cross products by their formula (2 products + 1 difference), det γ(3); sign may flip only within det's bound; errors relative to the largest entry",
            sample: |rng, _| (model_matrix(rng),),
            edges: || {
                let diag = |x: f32, y: f32, z: f32| (Mat3::from_diagonal(Vec3::new(x, y, z)),);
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
            check: |(m,), g: Mat3, range| {
                let twin =
                    (reference::normal_matrix(m.as_dmat3()) * path_scale(m, range)).to_cols_array();
                let bound = accuracy::normal_matrix(m, range);
                let errors: Vec<f64> = bound.iter().flat_map(|c| c.error().to_array()).collect();
                let values: Vec<f64> = bound.iter().flat_map(|c| c.value().to_array()).collect();
                // Relative to the largest entry: the cofactors of scale-s models scale as s^2.
                let scale = twin.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                Measure::compare_scaled(&g.to_cols_array(), &twin, &errors, &values, scale)
            },
        }.case(),
        Declaration {
            function: "candela::normal::transform_normal",
            domain: "N = normal_matrix(M) of random models (f32), unit normals",
            rule: "3-term dot products γ(3), then normalize's rule",
            sample: |rng, _| {
                let n = reference::normal_matrix(model_matrix(rng).as_dmat3()).as_mat3();
                (n, unit(rng))
            },
            edges: || {
                let flat_sheet = Mat3::from_diagonal(Vec3::Z);
                vec![
                    (flat_sheet, Vec3::X),
                    (flat_sheet, Vec3::new(0.0, 0.6, 0.8)),
                    (Mat3::IDENTITY, Vec3::ZERO),
                ]
            },
            stress: stress_transform_normal,
            check: |(n, v), g, range| {
                three(
                    g,
                    reference::transform_normal(n.as_dmat3(), v.as_dvec3()),
                    accuracy::transform_normal(n, v, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::normal::world_normal",
            domain: "random models M (as for normal_matrix), N = normal_matrix(M) in f32, unit normals",
            rule: "the cofactor's bound, then 3-term dot products γ(3); relative to |normal_matrix(M) n|",
            sample: |rng, _| {
                let m = model_matrix(rng);
                let n = reference::normal_matrix(m.as_dmat3()).as_mat3();
                (m, n, unit(rng))
            },
            edges: || {
                let id = Mat3::IDENTITY;
                let flat_sheet = Mat3::from_diagonal(Vec3::new(1.0, 1.0, 0.0));
                vec![
                    (id, id, Vec3::Z),
                    (flat_sheet, id, Vec3::Z),
                    (flat_sheet, id, Vec3::X),
                ]
            },
            stress: stress_world_normal,
            check: |(m, n, v), g: Vec3, range| {
                let cofactor = NormalTransform::Cofactor;
                let twin =
                    reference::world_normal(cofactor, m.as_dmat3(), n.as_dmat3(), v.as_dvec3());
                let bound = accuracy::world_normal(cofactor, m, n, v, range);
                let twin = twin * path_scale(m, range);
                Measure::compare_scaled(
                    &g.to_array(),
                    &twin.to_array(),
                    &bound.error().to_array(),
                    &bound.value().to_array(),
                    twin.length(),
                )
            },
        }.case(),
    ]
    }

    fn stress_normal_matrix() -> Vec<(Mat3,)> {
        stress_matrices().into_iter().map(|m| (m,)).collect()
    }

    fn stress_transform_normal() -> Vec<(Mat3, Vec3)> {
        let mut out = Vec::new();
        for m in stress_matrices() {
            let n = reference::normal_matrix(m.as_dmat3()).as_mat3();
            for d in stress_directions() {
                out.push((n, d));
            }
        }
        out
    }

    fn stress_world_normal() -> Vec<(Mat3, Mat3, Vec3)> {
        let mut out = Vec::new();
        for m in stress_matrices() {
            for d in stress_directions() {
                out.push((m, Mat3::IDENTITY, d));
            }
        }
        out
    }
}
