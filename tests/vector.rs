//! `candela::vector` on the GPU against `candela::reference`, within the bound of
//! `candela::accuracy` (dot γ(3), inverseSqrt 2 ULP, products correctly rounded; the power-of-two
//! scaling exact).

mod common;

use candela::gpu::{ArgType, Call};
use candela::variant::NumericRange;

#[test]
fn full_range_normalize_works_where_naive_normalize_overflows_or_underflows() {
    let call = Call::new(
        "candela::vector::normalize_or_zero",
        [ArgType::Vec3],
        ArgType::Vec3,
    )
    .with_defs(NumericRange::Full.defs());
    let inputs = [
        3e38f32, 2e38, 0.0, 1e-25, 1e-25, 0.0, 0.0, 0.0, 0.0, 1e-40, 0.0, 0.0,
    ];
    let out = common::run(&call, &inputs);
    let s = std::f32::consts::FRAC_1_SQRT_2;
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    // (3e38, 2e38, 0) / |.| and (1e-25, 1e-25, 0) / |.|: dot() of either would overflow or vanish.
    let first = glam::Vec3::from_slice(&out[0..3]);
    assert!(
        (first - glam::Vec3::new(0.83205029, 0.5547002, 0.0))
            .abs()
            .max_element()
            < 1e-6,
        "{first}"
    );
    assert!(
        (out[3] - s).abs() < 1e-6 && (out[4] - s).abs() < 1e-6,
        "{out:?}"
    );
    // Zero and subnormal vectors count as zero.
    assert_eq!(&out[6..12], &[0.0; 6]);
    // The ordinary path: finite for all four, 0 for 0.
    let ordinary = common::run(&call.clone().with_defs(Vec::new()), &inputs);
    assert!(ordinary.iter().all(|x| x.is_finite()), "{ordinary:?}");
    assert_eq!(&ordinary[6..9], &[0.0; 3]);
}
