//! `candela::attenuation` on the GPU against its twin (the lecture family's rational falloff, the
//! range window, the inverse square), and the documented values at degenerate inputs.

mod common;

use candela::reference::{self, MAX_DISTANCE, MIN_DENOMINATOR};
use glam::DVec3;

#[test]
fn the_twin_is_the_lecture_familys_formula_inside_the_clamps() {
    // LearnOpenGL's distance-50 row at d = 10: 1 / (1 + 0.9 + 3.2).
    let k = DVec3::new(1.0, 0.09, 0.032);
    assert!((reference::attenuation(k, 10.0) - 1.0 / 5.1).abs() < 1e-15);
    // The light at the fragment: 1 / Kc, and the cap where Kc = 0.
    assert_eq!(reference::attenuation(k, 0.0), 1.0);
    assert_eq!(reference::attenuation(DVec3::Z, 0.0), 1.0 / MIN_DENOMINATOR);
    // All coefficients 0, or negative: no fade.
    assert_eq!(reference::attenuation(DVec3::ZERO, 3.0), 1.0);
    assert_eq!(reference::attenuation(-DVec3::ONE, 3.0), 1.0);
    // A negative one counts as 0, a negative distance as 0, 1e20 as 2^42.
    assert_eq!(reference::attenuation(DVec3::new(1.0, -5.0, 0.0), 2.0), 1.0);
    assert_eq!(reference::attenuation(k, -1.0), 1.0);
    assert_eq!(
        reference::attenuation(k, 1e20),
        reference::attenuation(k, MAX_DISTANCE)
    );
}

#[test]
fn the_window_ends_the_light_smoothly_at_its_range() {
    let r = 10.0;
    assert_eq!(reference::range_window(0.0, r), 1.0);
    assert_eq!(reference::range_window(r, r), 0.0);
    assert_eq!(reference::range_window(2.0 * r, r), 0.0);
    // Zero slope at the range: the window's value a step before it is second order in the step.
    let h = 1e-4;
    assert!(reference::range_window(r - h, r) < 20.0 * (h / r).powi(2));
    // No range, or a negative one: no window.
    assert_eq!(reference::range_window(1e20, 0.0), 1.0);
    assert_eq!(reference::range_window(3.0, -2.0), 1.0);
    // The inverse square with a range is the window over d^2.
    let d: f64 = 3.0;
    assert!(
        (reference::inverse_square(d, r) - reference::range_window(d, r) / (d * d)).abs() < 1e-15
    );
}

#[test]
fn degenerate_inputs_give_the_documented_values_on_the_gpu() {
    let att = common::call("candela::attenuation::attenuation");
    let inputs = [
        [0.0f32, 0.0, 0.0, 3.0],  // all coefficients 0: 1
        [-1.0, -2.0, -3.0, 3.0],  // negative: 1
        [0.0, 0.0, 1.0, 0.0],     // d = 0 without Kc: 2^40
        [1.0, 0.09, 0.032, 0.0],  // d = 0: 1 / Kc
        [1.0, 0.0, 0.0, 1e20],    // no fade at any distance
        [0.0, 0.0, 1.0, 1e20],    // 1 / (2^42)^2
        [3e38, 3e38, 3e38, 3e38], // every input huge: finite
    ];
    let out = common::run(&att, &inputs.concat());
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    assert_eq!(&out[..2], &[1.0, 1.0]);
    assert_eq!(out[2], 1.0 / MIN_DENOMINATOR as f32);
    assert_eq!(out[3], 1.0);
    assert_eq!(out[4], 1.0);
    assert!(out[5] > 0.0 && out[5] < 1e-24, "{}", out[5]);
    let window = common::call("candela::attenuation::range_window");
    let out = common::run(
        &window,
        &[
            0.0, 10.0, 10.0, 10.0, 1e20, 0.0, 1e20, 1e-40, 3e38, 3e38, 5.0, -1.0,
        ],
    );
    assert_eq!(out[..3], [1.0, 0.0, 1.0]);
    assert!(
        out[3] == 0.0 || out[3] == 1.0,
        "a subnormal range: {}",
        out[3]
    );
    // d = 3e38 counts as 2^42 and the range as 2^126: far inside the window. A negative range
    // is none.
    assert_eq!(out[4..], [1.0, 1.0]);
}
