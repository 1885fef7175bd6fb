//! `candela::point` on the GPU against its twins, the lecture's light as the point light without
//! a falloff, and the documented values where the light is at the fragment or 1e20 away.

mod common;

use candela::reference::{self, DLight, DMaterial, DPointLight};
use glam::{DVec3, DVec4};

fn lamp(attenuation: DVec3, range: f64) -> DPointLight {
    DPointLight {
        position: DVec3::new(1.2, 1.0, 2.0),
        range,
        attenuation,
        ambient: DVec3::splat(0.2),
        diffuse: DVec3::splat(0.5),
        specular: DVec3::ONE,
    }
}

fn coral() -> DMaterial {
    DMaterial {
        ambient: DVec3::new(1.0, 0.5, 0.31),
        diffuse: DVec3::new(1.0, 0.5, 0.31),
        specular: DVec3::splat(0.5),
        shininess: 32.0,
    }
}

#[test]
fn without_a_falloff_it_is_the_lectures_light() {
    let light = lamp(DVec3::X, 0.0);
    let lecture = DLight {
        position: light.position,
        ambient: light.ambient,
        diffuse: light.diffuse,
        specular: light.specular,
    };
    for (n, frag, eye) in [
        (
            DVec3::Z,
            DVec3::new(0.0, 0.0, 0.5),
            DVec3::new(0.0, 0.0, 3.0),
        ),
        (
            DVec3::Y,
            DVec3::new(0.4, 0.5, -0.1),
            DVec3::new(-2.0, 1.0, 1.0),
        ),
    ] {
        let view = (eye - frag).normalize();
        let point = reference::point_light(coral(), light, n, frag, view);
        let shade = reference::shade(coral(), lecture, n, frag, eye);
        assert!(
            (point - shade).abs().max_element() < 1e-14,
            "{point} vs {shade}"
        );
    }
}

#[test]
fn each_term_fades_by_the_falloff() {
    let k = DVec3::new(1.0, 0.09, 0.032);
    let light = lamp(k, 0.0);
    let frag = DVec3::new(0.0, 0.0, 0.5);
    let d = (light.position - frag).length();
    let incidence = reference::point_incidence(light, frag);
    assert!((incidence.w - 1.0 / (1.0 + 0.09 * d + 0.032 * d * d)).abs() < 1e-15);
    let unfaded = reference::point_light(coral(), lamp(DVec3::X, 0.0), DVec3::Z, frag, DVec3::Z);
    let faded = reference::point_light(coral(), light, DVec3::Z, frag, DVec3::Z);
    assert!((faded - incidence.w * unfaded).abs().max_element() < 1e-15);
}

#[test]
fn at_the_fragment_and_1e20_away_the_values_are_the_documented_ones() {
    let lecture = lamp(DVec3::new(1.0, 0.09, 0.032), 0.0);
    let inverse_square = lamp(DVec3::Z, 0.0);
    let at = lecture.position;
    // At the fragment: no direction, the falloff at d = 0 (1 / Kc, or the cap 2^40).
    assert_eq!(
        reference::point_incidence(lecture, at),
        DVec4::new(0.0, 0.0, 0.0, 1.0)
    );
    assert_eq!(
        reference::point_incidence(inverse_square, at).w,
        1.0 / reference::MIN_DENOMINATOR
    );
    let ambient = reference::point_light(coral(), lecture, DVec3::Z, at, DVec3::Z);
    assert_eq!(ambient, lecture.ambient * coral().ambient);
    // On the GPU, the same, and finite 1e20 away (where the falloff counts d as 2^42).
    let call = common::call("candela::point::point_incidence");
    let gpu_light = |l: DPointLight| {
        let l = candela::layout::PointLight::from(l);
        let mut v = l.position.to_array().to_vec();
        v.push(l.range);
        v.extend_from_slice(&l.attenuation.to_array());
        for x in [l.ambient, l.diffuse, l.specular] {
            v.extend_from_slice(&x.to_array());
        }
        v
    };
    let far = DPointLight {
        position: DVec3::new(1e20, -1e20, 1e20),
        ..lecture
    };
    let mut inputs = Vec::new();
    for (light, frag) in [(lecture, at), (inverse_square, at), (far, -far.position)] {
        inputs.extend(gpu_light(light));
        inputs.extend(frag.as_vec3().to_array());
    }
    let out = common::run(&call, &inputs);
    assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    assert_eq!(out[..4], [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(
        out[4..8],
        [0.0, 0.0, 0.0, (1.0 / reference::MIN_DENOMINATOR) as f32]
    );
    let expected = reference::point_incidence(far, -far.position);
    assert!(
        (out[11] as f64 - expected.w).abs() <= 1e-6 * expected.w,
        "{} vs {}",
        out[11],
        expected.w
    );
    // Past 2^63 a component apart the direction counts as zero on the ordinary path: the light is
    // far past attenuation's 2^42, where only its falloff (the twin's, above) is left to matter.
    assert_eq!(out[8..11], [0.0, 0.0, 0.0]);
}
