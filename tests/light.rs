//! `candela::light::shade_from` on the GPU against its twin, and the same colour as
//! `candela::phong::shade` where the direction is the point light's.

mod common;

use candela::reference::{self, DLight, DMaterial};
use glam::DVec3;
use rand::{Rng, SeedableRng};

fn random_scene(rng: &mut rand::rngs::StdRng) -> (DMaterial, DLight, DVec3, DVec3, DVec3) {
    let mut v = |lo: f64, hi: f64| {
        DVec3::new(
            rng.random_range(lo..hi),
            rng.random_range(lo..hi),
            rng.random_range(lo..hi),
        )
    };
    let material = DMaterial {
        ambient: v(0.0, 1.0),
        diffuse: v(0.0, 1.0),
        specular: v(0.0, 1.0),
        shininess: 32.0,
    };
    let light = DLight {
        position: v(-10.0, 10.0),
        ambient: v(-1.0, 1.0),
        diffuse: v(-1.0, 1.0),
        specular: v(0.0, 1.0),
    };
    (
        material,
        light,
        v(-1.0, 1.0),
        v(-10.0, 10.0),
        v(-10.0, 10.0),
    )
}

#[test]
fn a_point_lights_direction_gives_the_lectures_model() {
    let mut rng = rand::rngs::StdRng::seed_from_u64(3);
    for _ in 0..10_000 {
        let (m, l, n, p, v) = random_scene(&mut rng);
        let from = reference::shade_from(
            m,
            l.ambient,
            l.diffuse,
            l.specular,
            reference::normalize_or_zero(n),
            reference::normalize_or_zero(l.position - p),
            reference::normalize_or_zero(v - p),
        );
        let lecture = reference::shade(m, l, n, p, v);
        assert!(
            (from - lecture).abs().max_element() < 1e-12,
            "{from} vs {lecture}"
        );
    }
}

#[test]
fn zero_directions_leave_the_ambient_term_on_the_gpu() {
    let call = common::call("candela::light::shade_from");
    let m = candela::Material::new(
        glam::Vec3::ONE,
        glam::Vec3::splat(0.5),
        glam::Vec3::ONE,
        0.0,
    );
    let mut inputs = Vec::new();
    for (n, l, v) in [
        ([0.0f32; 3], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [0.0; 3], [0.0, 0.0, 1.0]),
        ([0.0; 3], [0.0; 3], [0.0; 3]),
    ] {
        inputs.extend_from_slice(&m.ambient.to_array());
        inputs.extend_from_slice(&m.diffuse.to_array());
        inputs.extend_from_slice(&m.specular.to_array());
        inputs.push(m.shininess);
        for x in [[0.25f32; 3], [1.0; 3], [1.0; 3], n, l, v] {
            inputs.extend_from_slice(&x);
        }
    }
    let out = common::run(&call, &inputs);
    assert_eq!(
        out, [0.25f32; 9],
        "shininess 0 and no direction: no pow(0, 0)"
    );
}
