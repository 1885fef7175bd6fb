//! `candela::normal` on the GPU against its twins (cross products by their formula, the
//! determinant γ(3), the sign flipping only within the determinant's bound), and the lecture's
//! property: normals stay perpendicular to transformed tangents and point outward.

mod common;

use candela::accuracy::BVec3;
use candela::gpu::{ArgType, Call};
use candela::variant::NumericRange;
use glam::{DMat3, DVec3, Mat3, Vec3};
use rand::{Rng, SeedableRng};

/// Random `R1 diag(s) R2` with scales up to 1e3 either way, half of them mirrored.
fn model(rng: &mut rand::rngs::StdRng) -> Mat3 {
    let axis = |rng: &mut rand::rngs::StdRng| {
        DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        )
        .normalize()
    };
    let mut rotation = || DMat3::from_axis_angle(axis(rng), rng.random_range(0.0..6.3));
    let (r1, r2) = (rotation(), rotation());
    let mut s = DVec3::new(
        10f64.powf(rng.random_range(-3.0..3.0)),
        10f64.powf(rng.random_range(-3.0..3.0)),
        10f64.powf(rng.random_range(-3.0..3.0)),
    );
    if rng.random_bool(0.5) {
        s.y = -s.y;
    }
    (r1 * DMat3::from_diagonal(s) * r2).as_mat3()
}

#[test]
fn transformed_normals_stay_perpendicular_and_outward_under_scales_rotations_and_mirrors() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let count = 20_000;
    let mut cases = Vec::new();
    for _ in 0..count {
        let m = model(&mut rng);
        let n = Vec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        )
        .normalize();
        // A tangent of n: any vector perpendicular to it.
        let t = n.as_dvec3().any_orthonormal_vector();
        cases.push((m, n, t));
    }
    // The shader computes both: normal_matrix(M), then transform_normal.
    let pairs: Vec<(Mat3, Vec3)> = cases.iter().map(|(m, n, _)| (*m, *n)).collect();
    let (_, normals) = gpu_normals(&pairs, NumericRange::Ordinary);
    let mut worst = 0.0f64;
    let mut sign_unknown = 0;
    for (i, (m, n, t)) in cases.iter().enumerate() {
        let out = Vec3::from_slice(&normals[3 * i..3 * i + 3]).as_dvec3();
        let m = m.as_dmat3();
        let mt = (m * *t).normalize();
        let mn = m * n.as_dvec3();
        assert!((out.length() - 1.0).abs() < 1e-5, "not unit: {out}");
        // The cofactor columns and the determinant with their WGSL bounds.
        let [m0, m1, m2] = [m.x_axis, m.y_axis, m.z_axis].map(|c| BVec3::input(c.as_vec3()));
        let columns = [m1.cross(m2), m2.cross(m0), m0.cross(m1)];
        let det = m2.dot(columns[2]);
        // Outward: the transformed normal keeps the side the geometry's n maps to, wherever f32
        // can tell the determinant's sign. At anisotropy near 1e6 it cannot (the numerics notes
        // measured flips there); the bound of normal_matrix allows for them.
        // Outward means n'.(M n) > 0, which the algebra gives as 1 / (|N n| |M n|) after
        // normalizing: as small as 1 / anisotropy. So the check is that n' lies on the side of
        // the exact (f64) inverse-transpose normal.
        let exact_outward = (m.inverse().transpose() * n.as_dvec3()).normalize();
        assert!(exact_outward.dot(mn) > 0.0);
        if det.lo() > 0.0 || det.hi() < 0.0 {
            assert!(
                out.dot(exact_outward) > 0.0,
                "flipped: M = {m}, n = {n}, got {out}"
            );
        } else {
            sign_unknown += 1;
        }
        // Perpendicular to the transformed tangent (whatever the sign), within the angle WGSL's
        // rules allow: the entries' bounds move N n by at most |E|_F, the product N n is three dot
        // products (γ(3) |N| |n|), and normalize costs a few u.
        let e_frobenius = columns
            .iter()
            .map(|c| c.error().length_squared())
            .sum::<f64>()
            .sqrt();
        // The cofactor of M itself; the shader's is of 2^k M, the same up to an exact factor that
        // the ratio below does not see.
        let exact = DMat3::from_cols(columns[0].value(), columns[1].value(), columns[2].value());
        let abs_n = DMat3::from_cols(exact.x_axis.abs(), exact.y_axis.abs(), exact.z_axis.abs())
            * n.as_dvec3().abs();
        let nn = (exact * n.as_dvec3()).length();
        let bound = (e_frobenius + candela::accuracy::gamma(3) * abs_n.length()) / nn
            + 8.0 * candela::accuracy::U;
        let cos = out.dot(mt).abs();
        worst = worst.max(cos / bound);
        assert!(
            cos <= bound,
            "not perpendicular: |n'.Mt| = {cos:e}, bound {bound:e}, M = {m}"
        );
    }
    eprintln!(
        "worst |n'.Mt| / bound: {worst:.3}; determinant sign not resolved by f32 in {sign_unknown} of {count}"
    );
    // The sample's anisotropy reaches 1e6; f32 resolves the sign for all but a few percent.
    assert!(sign_unknown < count / 20, "{sign_unknown}");
}

#[test]
fn a_singular_scale_gives_a_finite_normal_matrix_with_the_flattened_normal() {
    let flat = Mat3::from_diagonal(Vec3::new(1.0, 1.0, 0.0));
    let zero = Mat3::ZERO;
    let inputs: Vec<f32> = [flat, zero]
        .iter()
        .flat_map(|m| m.to_cols_array())
        .collect();
    let out = common::run(
        &Call::new(
            "candela::normal::normal_matrix",
            [ArgType::Mat3x3],
            ArgType::Mat3x3,
        ),
        &inputs,
    );
    assert!(out.iter().all(|x| x.is_finite()));
    // cof(diag(1, 1, 0)) = diag(0, 0, 1) (times the exact power-of-two factor): the sheet's
    // normal is +z.
    let sheet = &out[..9];
    assert!(
        sheet[8] > 0.0 && sheet[..8].iter().all(|&x| x == 0.0),
        "{sheet:?}"
    );
    assert_eq!(&out[9..], &[0.0; 9]);
}

#[test]
fn mirrors_keep_outward_normals_outward() {
    let mirror = DMat3::from_diagonal(DVec3::new(-1.0, 1.0, 1.0));
    let n =
        candela::reference::transform_normal(candela::reference::normal_matrix(mirror), DVec3::X);
    // The face at +x maps to -x; its outward normal must too.
    assert_eq!(n, -DVec3::X);
}

#[test]
fn uniform_scales_across_the_f32_range_keep_normals_outward_even_when_mirrored() {
    // The determinant of s R is s^3: 1e-54 to 1e54, far outside f32. The power-of-two scaling
    // of the full-range path keeps it in range, so the sign (and the mirror) is always resolved.
    uniform_scales_keep_normals_outward(NumericRange::Full, &[-19, -18, -12, -6, 0, 6, 12, 18, 19]);
}

#[test]
fn uniform_scales_of_the_ordinary_domain_keep_normals_outward_even_when_mirrored() {
    // The ordinary path's scales, 2^-20 to 2^20: the determinant s^3 stays a normal f32.
    uniform_scales_keep_normals_outward(NumericRange::Ordinary, &[-6, -3, 0, 3, 6]);
}

fn uniform_scales_keep_normals_outward(range: NumericRange, exponents: &[i32]) {
    let mut cases = Vec::new();
    for &exponent in exponents {
        let s = 10f64.powi(exponent);
        for mirror in [
            DVec3::ONE,
            DVec3::new(-1.0, 1.0, 1.0),
            DVec3::new(-1.0, -1.0, -1.0),
        ] {
            for angle in [0.0, 0.4, 2.1] {
                let m = (DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), angle)
                    * DMat3::from_diagonal(mirror * s))
                .as_mat3();
                for n in [
                    Vec3::X,
                    Vec3::new(0.0, 0.6, 0.8),
                    Vec3::new(-0.48, 0.6, -0.64),
                ] {
                    cases.push((m, n));
                }
            }
        }
    }
    let (matrices, normals) = gpu_normals(&cases, range);
    assert!(
        matrices.iter().all(|x| x.is_finite()),
        "a non-finite normal matrix"
    );
    for (i, (m, n)) in cases.iter().enumerate() {
        let out = Vec3::from_slice(&normals[3 * i..3 * i + 3]).as_dvec3();
        let exact = (m.as_dmat3().inverse().transpose() * n.as_dvec3()).normalize();
        // A rotation's cofactor is the rotation itself: a handful of rounded products and
        // sums (u each) and one normalization, so the normal is within 16 u of exact.
        assert!(
            (out - exact).length() < 16.0 * candela::accuracy::U,
            "M = {m}, n = {n}: {out} vs {exact}"
        );
    }
}

/// The shader's two steps on the GPU: `normal_matrix(M)`, then `transform_normal(N, n)`, for each
/// (M, n); returns the matrices and the normals.
fn gpu_normals(cases: &[(Mat3, Vec3)], range: NumericRange) -> (Vec<f32>, Vec<f32>) {
    let inputs: Vec<f32> = cases.iter().flat_map(|(m, _)| m.to_cols_array()).collect();
    let matrices = common::run(
        &Call::new(
            "candela::normal::normal_matrix",
            [ArgType::Mat3x3],
            ArgType::Mat3x3,
        )
        .with_defs(range.defs()),
        &inputs,
    );
    let mut second = Vec::new();
    for (i, (_, n)) in cases.iter().enumerate() {
        second.extend_from_slice(&matrices[9 * i..9 * i + 9]);
        second.extend_from_slice(&n.to_array());
    }
    let normals = common::run(
        &Call::new(
            "candela::normal::transform_normal",
            [ArgType::Mat3x3, ArgType::Vec3],
            ArgType::Vec3,
        )
        .with_defs(range.defs()),
        &second,
    );
    (matrices, normals)
}
