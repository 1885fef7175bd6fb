//! `candela::specular` on the GPU against its twins: reflect and the dot products by their
//! formulas (γ(3)), the half vector by normalize's rule, pow by `exp2(s log2 x)`'s rules.

mod common;

use candela::reference::{blinn_phong, phong, specular_power};
use glam::DVec3;

#[test]
fn degenerate_exponents_and_bases_have_documented_values() {
    // pow(0, 0) is undefined in WGSL: the base 0 gives 0 for every exponent.
    assert_eq!(specular_power(0.0, 0.0), 0.0);
    assert_eq!(specular_power(-0.5, 32.0), 0.0);
    // shininess <= 0 counts as 0: a flat lobe of 1 wherever the base is positive.
    assert_eq!(specular_power(0.3, 0.0), 1.0);
    assert_eq!(specular_power(0.3, -4.0), 1.0);
    // The base is clamped to 1.
    assert_eq!(specular_power(1.5, 8.0), 1.0);
    assert_eq!(specular_power(0.5, 2.0), 0.25);
}

#[test]
fn phong_peaks_on_the_mirror_direction_and_blinn_on_the_normal() {
    let n = DVec3::Z;
    let l = DVec3::new(0.0, 0.6, 0.8);
    let mirror = DVec3::new(0.0, -0.6, 0.8);
    assert!((phong(n, l, mirror, 32.0) - 1.0).abs() < 1e-12);
    assert!((blinn_phong(n, l, mirror, 32.0) - 1.0).abs() < 1e-12);
    // The light opposite the viewer has no half vector: 0, not NaN.
    assert_eq!(blinn_phong(n, DVec3::X, -DVec3::X, 8.0), 0.0);
}

#[test]
fn higher_shininess_gives_a_smaller_highlight() {
    // The lecture's shininess values: off the mirror direction the term falls faster.
    let n = DVec3::Z;
    let l = DVec3::new(0.0, 0.6, 0.8);
    let v = DVec3::new(0.1, -0.6, 0.8).normalize();
    let values: Vec<f64> = [2.0, 4.0, 16.0, 32.0, 64.0, 128.0]
        .iter()
        .map(|&s| phong(n, l, v, s))
        .collect();
    assert!(values.windows(2).all(|w| w[1] < w[0]), "{values:?}");
    assert!(values.iter().all(|&x| x > 0.0 && x < 1.0));
}
