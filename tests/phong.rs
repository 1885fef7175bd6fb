//! `candela::phong::shade` on the GPU against its twin (three normalizations, Lambert, Phong and a
//! three-term sum in any order, each by its WGSL rule), and its documented degenerate values.

mod common;

use candela::reference::{self, DLight, DMaterial};
use glam::DVec3;

fn coral() -> (DMaterial, DLight) {
    let stage = candela::stages::basic_lighting(
        candela::stages::CORAL,
        DVec3::ONE,
        candela::stages::LIGHT_POS,
    );
    (stage.material, stage.light)
}

#[test]
fn degenerate_geometry_leaves_the_ambient_term() {
    let (m, l) = coral();
    let ambient = l.ambient * m.ambient;
    let front = DVec3::new(0.0, 0.0, 0.5);
    let eye = DVec3::new(0.0, 0.0, 3.0);
    // The light at the fragment, a zero normal: no direction, no diffuse, no specular.
    assert_eq!(reference::shade(m, l, DVec3::Z, l.position, eye), ambient);
    assert_eq!(reference::shade(m, l, DVec3::ZERO, front, eye), ambient);
    // The camera at the fragment: no view direction, so no highlight; diffuse remains.
    let diff = reference::lambert(DVec3::Z, (l.position - front).normalize());
    let expected = ambient + l.diffuse * diff * m.diffuse;
    assert!(
        (reference::shade(m, l, DVec3::Z, front, front) - expected)
            .abs()
            .max_element()
            < 1e-15
    );
}

#[test]
fn a_light_behind_the_surface_puts_no_highlight_on_it() {
    let (m, l) = coral();
    // The normal faces away from the light; the viewer sits on the mirror of the light.
    let n = -DVec3::Z;
    let frag = DVec3::ZERO;
    let light = DLight {
        position: DVec3::new(0.0, 1.0, 1.0),
        ..l
    };
    let eye = DVec3::new(0.0, -1.0, 1.0);
    let lecture_spec = reference::phong(
        n,
        (light.position - frag).normalize(),
        (eye - frag).normalize(),
        m.shininess,
    );
    assert!(
        lecture_spec > 0.5,
        "the lecture's formula lights it: {lecture_spec}"
    );
    assert_eq!(
        reference::shade(m, light, n, frag, eye),
        light.ambient * m.ambient
    );
}

#[test]
fn shade_on_the_gpu_is_finite_for_degenerate_and_huge_inputs() {
    let (m, l) = coral();
    let (gm, gl) = (candela::Material::from(m), candela::Light::from(l));
    let mut inputs = Vec::new();
    let mut push = |normal: [f32; 3], frag: [f32; 3], view: [f32; 3]| {
        inputs.extend_from_slice(&gm.ambient.to_array());
        inputs.extend_from_slice(&gm.diffuse.to_array());
        inputs.extend_from_slice(&gm.specular.to_array());
        inputs.push(gm.shininess);
        for v in [
            gl.position.to_array(),
            gl.ambient.to_array(),
            gl.diffuse.to_array(),
            gl.specular.to_array(),
            normal,
            frag,
            view,
        ] {
            inputs.extend_from_slice(&v);
        }
    };
    push([0.0; 3], [0.0; 3], [0.0; 3]);
    push(
        [0.0, 0.0, 1.0],
        gl.position.to_array(),
        gl.position.to_array(),
    );
    push([1e-30, 0.0, 1e-30], [1e20, 1e20, -1e20], [-1e20, 0.0, 1e20]);
    push([3e38, 3e38, 3e38], [-1e-20, 1e-20, 0.0], [1e-20, 0.0, 0.0]);
    let call = common::call("candela::phong::shade");
    let out = common::run(&call, &inputs);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    let ambient = (l.ambient * m.ambient).as_vec3();
    for got in [&out[0..3], &out[3..6]] {
        assert!(
            (glam::Vec3::from_slice(got) - ambient).abs().max_element() < 1e-6,
            "{got:?} vs {ambient}"
        );
    }
}
