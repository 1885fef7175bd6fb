//! `candela::directional`: directional_incidence, directional_light.

use glam::Vec3;
use rand::Rng;

use super::light::{coral, near_mirror};
use super::{NORMALIZE, call, flat, four_scaled, packed, strukt, three_scaled};
use crate::gpu::ArgType;
use crate::layout::DirectionalLight;
use crate::verify::Case;
use crate::verify::sample::{
    STRESS_SHININESS, directional_light, material, stress_pairs, stress_vectors, unit,
};
use crate::{Material, accuracy, reference};

pub(super) fn light_type() -> ArgType {
    strukt("candela::directional::DirectionalLight")
}

pub(super) fn cases() -> Vec<Case> {
    use ArgType::{Vec3 as V3, Vec4 as V4};
    vec![
        Case {
            call: call(
                "candela::directional::directional_incidence",
                &[light_type()],
                V4,
            ),
            domain: "directions of length 0.1..10, stress directions 0 to 3e38",
            rule: NORMALIZE,
            sample: |rng, _| packed(&light_type(), &directional_light(rng)),
            edges: || {
                [Vec3::new(-0.2, -1.0, -0.3), Vec3::ZERO, Vec3::NEG_Y]
                    .map(|d| packed(&light_type(), &with_direction(d)))
                    .to_vec()
            },
            stress: || {
                stress_vectors()
                    .into_iter()
                    .map(|d| packed(&light_type(), &with_direction(d)))
                    .collect()
            },
            check: |a, g, range| {
                let light: DirectionalLight = a.uniform();
                four_scaled(
                    g,
                    reference::directional_incidence(light.into()),
                    accuracy::directional_incidence(&light, range),
                )
            },
        },
        Case {
            call: call(
                "candela::directional::directional_light",
                &[ArgType::material(), light_type(), V3, V3],
                V3,
            ),
            domain: "colours in [0, 1), intensities in [-1, 1), unit n and v (half near the mirror direction), directions of length 0.1..10",
            rule: "normalize's rule for the direction, then shade_from's",
            sample: |rng, _| {
                let m = material(rng);
                let light = directional_light(rng);
                let n = if rng.random_bool(0.02) {
                    Vec3::ZERO
                } else {
                    unit(rng)
                };
                let l = -Vec3::from(light.direction).normalize();
                let v = near_mirror(rng, n, l);
                args(&m, &light, n, v)
            },
            edges: || {
                let (m, z) = (coral(), Vec3::Z);
                let sun = with_direction(Vec3::new(-0.2, -1.0, -0.3));
                vec![
                    args(&m, &sun, Vec3::Y, z),
                    args(&m, &with_direction(Vec3::ZERO), z, z),
                    args(&m, &with_direction(-z), z, z),
                    args(&m, &with_direction(z), z, z),
                    args(&m, &sun, Vec3::ZERO, z),
                    args(&m, &sun, Vec3::Y, Vec3::ZERO),
                ]
            },
            stress: || {
                let mut out = Vec::new();
                for (n, l) in stress_pairs() {
                    let light = with_direction(-l);
                    for v in [n, l, -l, Vec3::ZERO] {
                        for s in STRESS_SHININESS {
                            let m = Material {
                                shininess: s,
                                ..coral()
                            };
                            out.push(args(&m, &light, n, v));
                        }
                    }
                }
                for d in stress_vectors() {
                    out.push(args(&coral(), &with_direction(d), Vec3::Y, Vec3::Z));
                }
                out
            },
            check: |a, g, range| {
                let (m, light): (Material, DirectionalLight) = (a.material(), a.uniform());
                let (n, v) = (a.vec3(), a.vec3());
                three_scaled(
                    g,
                    reference::directional_light(
                        m.into(),
                        light.into(),
                        n.as_dvec3(),
                        v.as_dvec3(),
                    ),
                    accuracy::directional_light(&m, &light, n, v, range),
                )
            },
        },
    ]
}

/// A white light (0.2, 0.5, 1) shining along `direction`.
pub(super) fn with_direction(direction: Vec3) -> DirectionalLight {
    DirectionalLight {
        direction: direction.into(),
        ambient: [0.2; 3],
        diffuse: [0.5; 3],
        specular: [1.0; 3],
        ..Default::default()
    }
}

fn args(m: &Material, light: &DirectionalLight, n: Vec3, v: Vec3) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), m),
        &packed(&light_type(), light),
        &n.to_array(),
        &v.to_array(),
    ])
}
