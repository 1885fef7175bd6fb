//! The naive formulas (bench/wgsl/baselines/naive.wgsl) fail where the numerics notes say, on the
//! GPU, and candela's stable formulations do not: the improvement is shown, not claimed.

// The workspace's test helpers, shared with the library's tests.
#[path = "../../tests/common/mod.rs"]
mod common;

use candela::gpu::{ArgType, Call};
use candela::variant::NumericRange;
use glam::{DMat3, DVec3, Mat3, Vec2, Vec3};

fn naive() -> &'static candela::gpu::Gpu {
    let gpu = common::gpu();
    static ADDED: std::sync::Once = std::sync::Once::new();
    ADDED.call_once(|| {
        gpu.add_module("naive.wgsl", candela_bench::baselines::NAIVE)
            .unwrap()
    });
    gpu
}

fn run(function: &str, args: &[ArgType], ret: ArgType, inputs: &[f32]) -> Vec<f32> {
    run_with(NumericRange::Ordinary, function, args, ret, inputs)
}

/// [`run`] with candela's modules composed for the numeric path `range`.
fn run_with(
    range: NumericRange,
    function: &str,
    args: &[ArgType],
    ret: ArgType,
    inputs: &[f32],
) -> Vec<f32> {
    let gpu = naive();
    let call = Call::new(function, args.iter().cloned(), ret).with_defs(range.defs());
    let kernel = gpu.kernel(&call).unwrap();
    kernel.run(gpu, inputs).unwrap()
}

/// The normal of `n` under `M = s R` by each method, as unit vectors (NaN where not finite).
fn normals(range: NumericRange, function: &str, matrices: &[Mat3], n: Vec3) -> Vec<DVec3> {
    let inputs: Vec<f32> = matrices.iter().flat_map(|m| m.to_cols_array()).collect();
    let out = run_with(
        range,
        function,
        &[ArgType::Mat3x3],
        ArgType::Mat3x3,
        &inputs,
    );
    out.chunks(9)
        .map(|c| {
            let v = Mat3::from_cols_slice(c).as_dmat3() * n.as_dvec3();
            if v.is_finite() && v.length() > 0.0 {
                v.normalize()
            } else {
                DVec3::NAN
            }
        })
        .collect()
}

#[test]
fn inverse_transpose_fails_outside_its_scale_range_and_the_cofactor_does_not() {
    let rotation = DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 2.0).normalize(), 0.7);
    let n = Vec3::new(0.0, 0.6, 0.8);
    let scales = [1e-19, 1e-15, 1e-13, 1e-6, 1.0, 1e6, 1e12, 1e13, 1e15, 1e19];
    let matrices: Vec<Mat3> = scales.iter().map(|&s| (rotation * s).as_mat3()).collect();
    let cofactor = "candela::normal::normal_matrix";
    let ours = normals(NumericRange::Full, cofactor, &matrices, n);
    let ordinary = normals(NumericRange::Ordinary, cofactor, &matrices, n);
    let theirs = normals(
        NumericRange::Ordinary,
        "baselines::naive::inverse_transpose",
        &matrices,
        n,
    );
    let exact = (rotation * n.as_dvec3()).normalize();
    for (i, &s) in scales.iter().enumerate() {
        let ok = |v: DVec3| v.is_finite() && (v - exact).length() < 1e-5;
        assert!(
            ok(ours[i]),
            "full-range cofactor at scale {s:e}: {}",
            ours[i]
        );
        // The ordinary path: right for its scales (2^-20 to 2^20), finite for all.
        let ordinary_scale = (1e-6..=1e6).contains(&s);
        assert!(
            ok(ordinary[i]) || !ordinary_scale,
            "ordinary cofactor at scale {s:e}: {}",
            ordinary[i]
        );
        // The numerics notes: inverse-transpose works only for s in about [2e-13, 7e12].
        let inside = (2e-13..=7e12).contains(&s);
        assert_eq!(
            ok(theirs[i]),
            inside,
            "inverse-transpose at scale {s:e}: {}",
            theirs[i]
        );
    }
}

#[test]
fn the_lectures_ripple_normal_is_nan_at_the_origin_and_ours_is_up() {
    let p = [Vec2::ZERO, Vec2::new(1e-30, 0.0)];
    let t = 0.4f32;
    let inputs: Vec<f32> = p.iter().flat_map(|p| [p.x, p.y, t]).collect();
    let theirs = run(
        "baselines::naive::ripple_normal",
        &[ArgType::Vec2, ArgType::F32],
        ArgType::Vec3,
        &inputs,
    );
    assert!(
        !theirs[0].is_finite(),
        "0/0 at r = 0 gave {:?}",
        &theirs[..3]
    );
    let phase = candela::phase(f64::from(t));
    let inputs: Vec<f32> = p.iter().flat_map(|p| [p.x, p.y, phase]).collect();
    let ours = run(
        "candela::surface::ripple_normal",
        &[ArgType::Vec2, ArgType::F32],
        ArgType::Vec3,
        &inputs,
    );
    assert_eq!(&ours[..3], &[0.0, 0.0, 1.0]);
    assert!(ours.iter().all(|x| x.is_finite()));
}

#[test]
fn an_f32_time_loses_the_phase_and_the_f64_phase_does_not() {
    // Points on the lecture's grid at times from 1 s to 1e6 s.
    let points: Vec<Vec2> = (0..200)
        .map(|i| Vec2::new(-5.0 + 0.05 * i as f32, 3.0 - 0.03 * i as f32))
        .collect();
    let mut worst_naive = Vec::new();
    let mut worst_ours = Vec::new();
    for t in [1.0f64 + 1e-3, 1e3 + 0.123, 1e5 + 0.123, 1e6 + 0.123] {
        let naive_in: Vec<f32> = points.iter().flat_map(|p| [p.x, p.y, t as f32]).collect();
        let naive_out = run(
            "baselines::naive::ripple_height",
            &[ArgType::Vec2, ArgType::F32],
            ArgType::F32,
            &naive_in,
        );
        let phase = candela::phase(t);
        let ours_in: Vec<f32> = points.iter().flat_map(|p| [p.x, p.y, phase]).collect();
        let ours_out = run(
            "candela::surface::ripple",
            &[ArgType::Vec2, ArgType::F32],
            ArgType::Vec3,
            &ours_in,
        );
        let exact = |p: &Vec2| (2.0 * p.as_dvec2().length() + 2.0 * t).cos();
        let naive_err = points
            .iter()
            .zip(&naive_out)
            .map(|(p, z)| (f64::from(*z) - exact(p)).abs())
            .fold(0.0, f64::max);
        let ours_err = points
            .iter()
            .enumerate()
            .map(|(i, p)| (f64::from(ours_out[3 * i + 2]) - exact(p)).abs())
            .fold(0.0, f64::max);
        let bound = points
            .iter()
            .zip(ours_in.chunks(3))
            .map(|(p, a)| candela::accuracy::ripple(*p, a[2], NumericRange::Ordinary).0[2].error)
            .fold(0.0, f64::max);
        // Our error stays within WGSL's bound (plus the phase's own f32 rounding) at every t.
        assert!(
            ours_err <= bound + 2.0 * candela::accuracy::ULP,
            "t = {t}: {ours_err:e} > {bound:e}"
        );
        worst_naive.push(naive_err);
        worst_ours.push(ours_err);
    }
    eprintln!("max |dz| naive {worst_naive:?}, ours {worst_ours:?}");
    // The notes: naive f32 t gives 8e-3 at 1e5 s and 6e-2 at 1e6 s; one f32 ulp of t alone
    // (8 ms at 1e5 s) is 1.6e-2 rad of phase.
    assert!(
        worst_naive[2] > 1e-3 && worst_naive[3] > 1e-2,
        "{worst_naive:?}"
    );
}

#[test]
fn the_naive_specular_term_exceeds_the_light_for_negative_exponents_and_ours_is_defined() {
    let n = Vec3::Z;
    let l = Vec3::new(0.0, 0.6, 0.8);
    let mirror = Vec3::new(0.0, -0.6, 0.8);
    // A viewer at the lobe's edge: dot(v, r) = 0.01.
    let edge = (0.01 * mirror + (1.0f32 - 0.0001).sqrt() * Vec3::X).normalize();
    let away = Vec3::new(0.6, 0.0, -0.8);
    let mut inputs = Vec::new();
    for (v, s) in [
        (edge, -1.0f32),
        (mirror, -1.0),
        (away, 0.0),
        (mirror, 0.0),
        (away, -1.0),
    ] {
        inputs.extend(
            n.to_array()
                .into_iter()
                .chain(l.to_array())
                .chain(v.to_array())
                .chain([s]),
        );
    }
    let args = [ArgType::Vec3, ArgType::Vec3, ArgType::Vec3, ArgType::F32];
    let theirs = run("baselines::naive::phong", &args, ArgType::F32, &inputs);
    let ours = run("candela::specular::phong", &args, ArgType::F32, &inputs);
    // pow(0.01, -1) = 100: the naive highlight is a hundred times the light at its edge, and
    // grows without bound towards it (WGSL defines pow for x > 0, so every GPU agrees).
    assert!(theirs[0] > 50.0, "pow(0.01, -1) gave {}", theirs[0]);
    // candela: an exponent <= 0 counts as 0 (1 on the lobe), a base of 0 gives 0.
    assert_eq!(ours, vec![1.0, 1.0, 0.0, 1.0, 0.0]);
    eprintln!(
        "naive pow(0, 0) = {} and pow(0, -1) = {} on this adapter (WGSL leaves both undefined)",
        theirs[2], theirs[4]
    );
}

#[test]
fn naive_normalize_fails_on_zero_and_huge_vectors_and_ours_does_not() {
    let inputs = [0.0f32, 0.0, 0.0, 3e19, 4e19, 0.0, 3e-25, 4e-25, 0.0];
    let theirs = run(
        "baselines::naive::normalize3",
        &[ArgType::Vec3],
        ArgType::Vec3,
        &inputs,
    );
    let ours = run_with(
        NumericRange::Full,
        "candela::vector::normalize_or_zero",
        &[ArgType::Vec3],
        ArgType::Vec3,
        &inputs,
    );
    let ordinary = run(
        "candela::vector::normalize_or_zero",
        &[ArgType::Vec3],
        ArgType::Vec3,
        &inputs,
    );
    let unit = |c: &[f32]| (Vec3::from_slice(c) - Vec3::new(0.6, 0.8, 0.0)).length() < 1e-6;
    assert!(
        !theirs[..3].iter().all(|x| x.is_finite()),
        "normalize(0) gave {:?}",
        &theirs[..3]
    );
    assert!(
        !unit(&theirs[3..6]),
        "|v| = 5e19 should overflow dot(): {:?}",
        &theirs[3..6]
    );
    assert!(
        !unit(&theirs[6..9]),
        "|v| = 5e-25 should underflow dot(): {:?}",
        &theirs[6..9]
    );
    assert_eq!(&ours[..3], &[0.0; 3]);
    assert!(unit(&ours[3..6]) && unit(&ours[6..9]), "{ours:?}");
    // The ordinary path: 0 for 0, finite off its domain (5e19 and 5e-25 both are).
    assert_eq!(&ordinary[..3], &[0.0; 3]);
    assert!(ordinary.iter().all(|x| x.is_finite()), "{ordinary:?}");
}
