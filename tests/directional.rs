//! `candela::directional` on the GPU against its twins, and a directional light as the limit of
//! a point light far away along its direction.

mod common;

use candela::reference::{self, DDirectionalLight, DLight, DMaterial};
use glam::DVec3;

fn sun() -> DDirectionalLight {
    DDirectionalLight {
        direction: DVec3::new(-0.2, -1.0, -0.3),
        ambient: DVec3::splat(0.05),
        diffuse: DVec3::splat(0.4),
        specular: DVec3::splat(0.5),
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
fn a_far_point_light_along_the_direction_gives_the_same_colour() {
    let light = sun();
    let frag = DVec3::new(0.3, 0.1, -0.2);
    let n = DVec3::new(0.2, 1.0, 0.4).normalize();
    let eye = DVec3::new(1.0, 3.0, 4.0);
    let far = DLight {
        position: frag - 1e9 * light.direction.normalize(),
        ambient: light.ambient,
        diffuse: light.diffuse,
        specular: light.specular,
    };
    let directional = reference::directional_light(coral(), light, n, (eye - frag).normalize());
    let point = reference::shade(coral(), far, n, frag, eye);
    assert!(
        (directional - point).abs().max_element() < 1e-8,
        "{directional} vs {point}"
    );
}

#[test]
fn a_zero_direction_leaves_the_ambient_term() {
    let light = DDirectionalLight {
        direction: DVec3::ZERO,
        ..sun()
    };
    assert_eq!(
        reference::directional_incidence(light),
        glam::DVec4::new(0.0, 0.0, 0.0, 1.0)
    );
    let c = reference::directional_light(coral(), light, DVec3::Z, DVec3::Z);
    assert_eq!(c, light.ambient * coral().ambient);
    // On the GPU: the same, and the length of the direction does not matter (up to components of
    // 2^63 on the ordinary path: 9e18 here; past it the direction counts as zero, 3e38 below).
    let call = common::call("candela::directional::directional_incidence");
    let out = common::run(
        &call,
        &[
            0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0, -9e18, 0.0, 0.0, 0.0,
            0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -3e38, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
            0.0, 0.0,
        ],
    );
    assert_eq!(
        out,
        [0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    );
}
