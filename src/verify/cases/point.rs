//! `candela::point`: point_incidence, point_light.

use glam::Vec3;
use rand::Rng;
use rand::rngs::StdRng;

use super::light::{coral, near_mirror};
use super::{call, flat, four_scaled, packed, strukt, three_scaled};
use crate::gpu::ArgType;
use crate::layout::PointLight;
use crate::verify::Case;
use crate::verify::sample::{
    STRESS_SHININESS, log_uniform, material, point, point_light, stress_falloffs, unit,
};
use crate::{Material, accuracy, reference};

pub(super) fn light_type() -> ArgType {
    strukt("candela::point::PointLight")
}

/// The rule of point_incidence, shared by the lights that use it.
pub(super) const INCIDENCE: &str = "the difference u (full range: of the halved points), normalize's rule, d = q s (γ(3)/2 + 2 ULP + u; full range: 2 dot, γ(3)), then attenuation's and range_window's rules and their product u";

pub(super) fn cases() -> Vec<Case> {
    use ArgType::{Vec3 as V3, Vec4 as V4};
    vec![
        Case {
            call: call("candela::point::point_incidence", &[light_type(), V3], V4),
            domain: "lights and fragments in [-10, 10)^3 (some within 1e-6..1e-1 of the light), LearnOpenGL's falloffs, the inverse square with a range, random ones",
            rule: INCIDENCE,
            sample: |rng, _| {
                let (light, frag) = light_and_fragment(rng);
                incidence_args(&light, frag)
            },
            edges: || {
                edge_lights()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            stress: || {
                stress_lights()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            check: |a, g, range| {
                let (light, frag): (PointLight, Vec3) = (a.uniform(), a.vec3());
                four_scaled(
                    g,
                    reference::point_incidence(light.into(), frag.as_dvec3()),
                    accuracy::point_incidence(&light, frag, range),
                )
            },
        },
        Case {
            call: call(
                "candela::point::point_light",
                &[ArgType::material(), light_type(), V3, V3, V3],
                V3,
            ),
            domain: "as for point_incidence, colours in [0, 1), intensities in [-1, 1), unit n and v (half near the mirror direction)",
            rule: "point_incidence's rule, shade_from's, and their product u",
            sample: |rng, _| {
                let m = material(rng);
                let (light, frag) = light_and_fragment(rng);
                let n = unit(rng);
                let l = (Vec3::from(light.position) - frag).normalize_or_zero();
                args(&m, &light, n, frag, near_mirror(rng, n, l))
            },
            edges: || {
                edge_lights()
                    .into_iter()
                    .flat_map(|(light, frag)| {
                        [Vec3::Z, Vec3::ZERO, -Vec3::Z]
                            .map(|n| args(&coral(), &light, n, frag, Vec3::Z))
                    })
                    .collect()
            },
            stress: || {
                let mut out = Vec::new();
                for (i, (light, frag)) in stress_lights().into_iter().enumerate() {
                    let l = (Vec3::from(light.position) - frag).normalize_or_zero();
                    let n = if l == Vec3::ZERO { Vec3::Z } else { l };
                    let shininess = STRESS_SHININESS[i % STRESS_SHININESS.len()];
                    let m = Material {
                        shininess,
                        ..coral()
                    };
                    for v in [n, -l, Vec3::ZERO] {
                        out.push(args(&m, &light, n, frag, v));
                    }
                }
                out
            },
            check: |a, g, range| {
                let (m, light): (Material, PointLight) = (a.material(), a.uniform());
                let (n, frag, v) = (a.vec3(), a.vec3(), a.vec3());
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::point_light(m.into(), light.into(), d(n), d(frag), d(v)),
                    accuracy::point_light(&m, &light, n, frag, v, range),
                )
            },
        },
    ]
}

/// A random point light and a fragment: anywhere in the box, or (one in ten) very near it.
pub(super) fn light_and_fragment(rng: &mut StdRng) -> (PointLight, Vec3) {
    let light = point_light(rng);
    let frag = if rng.random_bool(0.1) {
        Vec3::from(light.position) + unit(rng) * log_uniform(rng, 1e-6, 0.1) as f32
    } else {
        point(rng, 10.0)
    };
    (light, frag)
}

/// A white light (0.2, 0.5, 1) at `position` with the falloff `(k, range)`.
pub(super) fn at(position: Vec3, (k, range): ([f32; 3], f32)) -> PointLight {
    PointLight {
        position: position.into(),
        range,
        attenuation: k,
        ambient: [0.2; 3],
        diffuse: [0.5; 3],
        specular: [1.0; 3],
        ..Default::default()
    }
}

/// The light at the fragment, 1e20 away, with every coefficient 0, negative ones, a negative
/// range, and the lecture's lamp.
fn edge_lights() -> Vec<(PointLight, Vec3)> {
    let lamp = Vec3::new(1.2, 1.0, 2.0);
    let frag = Vec3::new(0.0, 0.0, 0.5);
    let lecture = ([1.0, 0.09, 0.032], 0.0);
    vec![
        (at(lamp, lecture), frag),
        (at(lamp, lecture), lamp),
        (at(lamp, ([0.0, 0.0, 1.0], 0.0)), lamp),
        (at(Vec3::new(1e20, 0.0, 0.0), lecture), frag),
        (
            at(Vec3::splat(1e20), ([0.0, 0.0, 1.0], 5.0)),
            Vec3::splat(-1e20),
        ),
        (at(lamp, ([0.0; 3], 0.0)), frag),
        (at(lamp, ([-1.0, -1.0, -1.0], 0.0)), frag),
        (at(lamp, ([1.0, 0.0, 0.0], -1.0)), frag),
        (at(lamp, ([0.0, 0.0, 1.0], 2.0)), frag),
    ]
}

/// Fragments at scales 1e-20 to 1e20 with the light at the fragment, a scale away, 1e20 away
/// and at the opposite end of the f32 range, each with every stress falloff.
pub(super) fn stress_lights() -> Vec<(PointLight, Vec3)> {
    let mut out = Vec::new();
    let dir = Vec3::new(0.0, 0.6, 0.8);
    for scale in [1e-20f32, 1e-10, 1.0, 1e10, 1e20] {
        let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
        let positions = [
            frag,
            frag + dir * scale,
            frag + dir * 1e20,
            Vec3::new(-3e38, 3e38, 0.0),
        ];
        for position in positions {
            for falloff in stress_falloffs() {
                out.push((at(position, falloff), frag));
            }
        }
    }
    out
}

fn incidence_args(light: &PointLight, frag: Vec3) -> Vec<f32> {
    flat(&[&packed(&light_type(), light), &frag.to_array()])
}

fn args(m: &Material, light: &PointLight, n: Vec3, frag: Vec3, v: Vec3) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), m),
        &packed(&light_type(), light),
        &n.to_array(),
        &frag.to_array(),
        &v.to_array(),
    ])
}
