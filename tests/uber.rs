//! `candela::uber::shade_uber`, the run-time-switched baseline, on the GPU against its twin (the
//! complete model's bound with the switched-off colours zero). tests/variant.rs checks it against
//! the specialised variants.

mod common;

#[test]
fn flags_switch_terms_off_in_the_twin() {
    use candela::reference::{self, DLight, DMaterial};
    use glam::DVec3;
    let m = DMaterial {
        ambient: DVec3::splat(0.2),
        diffuse: DVec3::splat(0.5),
        specular: DVec3::ONE,
        shininess: 8.0,
    };
    let l = DLight {
        position: DVec3::new(0.0, 1.0, 1.0),
        ambient: DVec3::ONE,
        diffuse: DVec3::ONE,
        specular: DVec3::ONE,
    };
    let (n, p, e) = (DVec3::Z, DVec3::ZERO, DVec3::new(0.0, -1.0, 1.0));
    let all = reference::UBER_AMBIENT | reference::UBER_DIFFUSE | reference::UBER_SPECULAR;
    assert_eq!(
        reference::shade_uber(m, l, n, p, e, all),
        reference::shade(m, l, n, p, e)
    );
    assert_eq!(
        reference::shade_uber(m, l, n, p, e, reference::UBER_AMBIENT),
        l.ambient * m.ambient
    );
    assert_eq!(reference::shade_uber(m, l, n, p, e, 0), DVec3::ZERO);
    let blinn = reference::shade_uber(m, l, n, p, e, all | reference::UBER_BLINN_PHONG);
    assert_eq!(blinn, reference::shade_blinn_phong(m, l, n, p, e));
}
