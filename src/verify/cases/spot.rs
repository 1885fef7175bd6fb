//! `candela::spot`: spot_cone, spot_incidence, spot_light.

use glam::Vec3;
use rand::Rng;
use rand::rngs::StdRng;

use super::light::{coral, near_mirror};
use super::point::stress_lights;
use super::{call, flat, four_scaled, one_scaled, packed, strukt, three_scaled};
use crate::gpu::ArgType;
use crate::layout::{PointLight, SpotLight};
use crate::verify::Case;
use crate::verify::sample::{
    STRESS_SHININESS, material, point, spot_light, stress_cones, stress_vectors, uniform, unit,
};
use crate::{Material, accuracy, reference};

pub(super) fn light_type() -> ArgType {
    strukt("candela::spot::SpotLight")
}

pub(super) fn cases() -> Vec<Case> {
    use ArgType::{F32, Vec3 as V3, Vec4 as V4};
    vec![
        Case {
            call: call("candela::spot::spot_cone", &[F32, F32, F32], F32),
            domain: "inner half-angles 0..35 degrees, outer up to 25 degrees wider (some equal), theta over both cones and beyond",
            rule: "epsilon and theta - gamma u, clamps exact, quotient 2.5 ULP, t t (3 - 2t) u each; the hard edge exact",
            sample: |rng, _| {
                let inner = uniform(rng, 0.0, 0.6);
                let outer = if rng.random_bool(0.1) {
                    inner
                } else {
                    inner + uniform(rng, 0.0, 0.45)
                };
                let theta = uniform(rng, 0.0, 1.3 * f64::from(outer) + 0.01);
                let c = |a: f32| f64::from(a).cos() as f32;
                vec![c(theta), c(inner), c(outer)]
            },
            edges: || {
                let c = |deg: f64| deg.to_radians().cos() as f32;
                let (phi, gamma) = (c(12.5), c(17.5));
                vec![
                    vec![1.0, phi, gamma],
                    vec![phi, phi, gamma],
                    vec![gamma, phi, gamma],
                    vec![c(15.0), phi, gamma],
                    vec![c(20.0), phi, gamma],
                    vec![c(15.0), gamma, phi],
                    vec![c(15.0), phi, phi],
                    vec![-1.0, -1.0, -1.0],
                    vec![0.0, 1.0, 1.0],
                ]
            },
            stress: || {
                let mut out = Vec::new();
                for (inner, outer) in stress_cones() {
                    for theta in [
                        -1.0f32, -0.5, 0.0, 1e-30, outer, inner, 0.5, 0.9, 0.999_999, 1.0,
                    ] {
                        out.push(vec![theta, inner, outer]);
                        out.push(vec![f32::from_bits(theta.to_bits() ^ 1), inner, outer]);
                    }
                }
                out
            },
            check: |a, g, _| {
                let (theta, phi, gamma) = (a.f32(), a.f32(), a.f32());
                let d = f64::from;
                one_scaled(
                    g,
                    reference::spot_cone(d(theta), d(phi), d(gamma)),
                    accuracy::spot_cone(theta, phi, gamma),
                )
            },
        },
        Case {
            call: call("candela::spot::spot_incidence", &[light_type(), V3], V4),
            domain: "spotlights in [-10, 10)^3 aimed near the fragment, cones as for spot_cone, falloffs as for point_incidence",
            rule: "point_incidence's rule, the axis by normalize's rule, dot γ(3), spot_cone's rule, product u",
            sample: |rng, _| {
                let (light, frag) = spot_and_fragment(rng);
                incidence_args(&light, frag)
            },
            edges: || {
                edge_spots()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            stress: || {
                stress_spots()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            check: |a, g, range| {
                let (light, frag): (SpotLight, Vec3) = (a.uniform(), a.vec3());
                four_scaled(
                    g,
                    reference::spot_incidence(light.into(), frag.as_dvec3()),
                    accuracy::spot_incidence(&light, frag, range),
                )
            },
        },
        Case {
            call: call(
                "candela::spot::spot_light",
                &[ArgType::material(), light_type(), V3, V3, V3],
                V3,
            ),
            domain: "as for spot_incidence, colours in [0, 1), intensities in [-1, 1), unit n and v (half near the mirror direction)",
            rule: "spot_incidence's rule, shade_from's, and their product u",
            sample: |rng, _| {
                let m = material(rng);
                let (light, frag) = spot_and_fragment(rng);
                let n = unit(rng);
                let l = (Vec3::from(light.position) - frag).normalize_or_zero();
                args(&m, &light, n, frag, near_mirror(rng, n, l))
            },
            edges: || {
                edge_spots()
                    .into_iter()
                    .flat_map(|(light, frag)| {
                        [Vec3::Z, Vec3::ZERO].map(|n| args(&coral(), &light, n, frag, Vec3::Z))
                    })
                    .collect()
            },
            stress: || {
                let mut out = Vec::new();
                for (i, (light, frag)) in stress_spots().into_iter().enumerate() {
                    let l = (Vec3::from(light.position) - frag).normalize_or_zero();
                    let n = if l == Vec3::ZERO { Vec3::Z } else { l };
                    let m = Material {
                        shininess: STRESS_SHININESS[i % STRESS_SHININESS.len()],
                        ..coral()
                    };
                    out.push(args(&m, &light, n, frag, -l));
                    out.push(args(&m, &light, n, frag, n));
                }
                out
            },
            check: |a, g, range| {
                let (m, light): (Material, SpotLight) = (a.material(), a.uniform());
                let (n, frag, v) = (a.vec3(), a.vec3(), a.vec3());
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::spot_light(m.into(), light.into(), d(n), d(frag), d(v)),
                    accuracy::spot_light(&m, &light, n, frag, v, range),
                )
            },
        },
    ]
}

/// A spotlight and a fragment it is roughly aimed at.
pub(super) fn spot_and_fragment(rng: &mut StdRng) -> (SpotLight, Vec3) {
    let frag = point(rng, 10.0);
    (spot_light(rng, frag), frag)
}

/// A spotlight from the point light `p` with the given axis and cone cosines.
pub(super) fn spot_from(
    p: &PointLight,
    direction: Vec3,
    (cos_inner, cos_outer): (f32, f32),
) -> SpotLight {
    SpotLight {
        position: p.position,
        range: p.range,
        direction: direction.into(),
        cos_inner,
        attenuation: p.attenuation,
        cos_outer,
        ambient: p.ambient,
        diffuse: p.diffuse,
        specular: p.specular,
        ..Default::default()
    }
}

/// LearnOpenGL's flashlight at the camera, the fragment on the axis, between the cones and
/// outside; the light at the fragment; a zero axis; every stress cone.
fn edge_spots() -> Vec<(SpotLight, Vec3)> {
    let lamp = PointLight {
        position: [0.0, 0.0, 3.0],
        attenuation: [1.0, 0.09, 0.032],
        ambient: [0.1; 3],
        diffuse: [0.8; 3],
        specular: [1.0; 3],
        ..Default::default()
    };
    let c = |deg: f64| deg.to_radians().cos() as f32;
    let torch = spot_from(&lamp, Vec3::NEG_Z, (c(12.5), c(17.5)));
    let at_angle = |deg: f64| {
        let r = deg.to_radians();
        Vec3::new((3.0 * r.tan()) as f32, 0.0, 0.0)
    };
    let mut out = vec![
        (torch, Vec3::ZERO),
        (torch, at_angle(15.0)),
        (torch, at_angle(30.0)),
        (torch, Vec3::from(lamp.position)),
        (spot_from(&lamp, Vec3::ZERO, (c(12.5), c(17.5))), Vec3::ZERO),
    ];
    for cone in stress_cones() {
        for frag in [Vec3::ZERO, at_angle(15.0), at_angle(89.0)] {
            out.push((spot_from(&lamp, Vec3::NEG_Z, cone), frag));
        }
    }
    out
}

/// The point light's stress set with cones and axes of every stress kind.
fn stress_spots() -> Vec<(SpotLight, Vec3)> {
    let cones = stress_cones();
    let axes = stress_vectors();
    stress_lights()
        .into_iter()
        .enumerate()
        .map(|(i, (p, frag))| {
            let towards = frag - Vec3::from(p.position);
            let axis = if i % 3 == 0 {
                towards
            } else {
                axes[i % axes.len()]
            };
            (spot_from(&p, axis, cones[i % cones.len()]), frag)
        })
        .collect()
}

fn incidence_args(light: &SpotLight, frag: Vec3) -> Vec<f32> {
    flat(&[&packed(&light_type(), light), &frag.to_array()])
}

fn args(m: &Material, light: &SpotLight, n: Vec3, frag: Vec3, v: Vec3) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), m),
        &packed(&light_type(), light),
        &n.to_array(),
        &frag.to_array(),
        &v.to_array(),
    ])
}
