//! `candela::diffuse::lambert` on the GPU against its twin (dot product γ(3) Σ|n_i l_i|).

mod common;

use glam::DVec3;

#[test]
fn lambert_is_the_clamped_cosine() {
    use candela::reference::lambert;
    assert_eq!(lambert(DVec3::Z, DVec3::Z), 1.0);
    assert_eq!(lambert(DVec3::Z, -DVec3::Z), 0.0);
    assert_eq!(lambert(DVec3::Z, DVec3::X), 0.0);
    let l = DVec3::new(0.0, 1.0, 1.0).normalize();
    assert!((lambert(DVec3::Z, l) - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
}
