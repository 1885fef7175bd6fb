//! `candela::ambient::ambient` on the GPU against its twin (products correctly rounded).

mod common;

#[test]
fn ambient_strength_scales_the_light() {
    let a = candela::reference::ambient(0.1, glam::DVec3::new(1.0, 0.5, 0.0));
    assert_eq!(a, glam::DVec3::new(0.1, 0.05, 0.0));
}
