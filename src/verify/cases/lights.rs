//! `candela::lights`: shade_lights, composed for one directional light, two point lights and
//! one spotlight.

use glam::Vec3;
use rand::Rng;
use rand::rngs::StdRng;

use super::directional::with_direction;
use super::light::coral;
use super::point::{at, stress_lights};
use super::spot::spot_from;
use super::{call, flat, packed, three_scaled};
use crate::gpu::ArgType;
use crate::layout::Lights;
use crate::lights::LightCounts;
use crate::variant::{LightLayout, Variant};
use crate::verify::Case;
use crate::verify::sample::{
    STRESS_SHININESS, color, directional_light, material, point, point_light, spot_light,
    stress_cones, stress_vectors, uniform, unit,
};
use crate::{Material, accuracy, reference};

/// The counts the case composes `candela::lights` for.
pub const COUNTS: LightCounts = LightCounts {
    directional: 1,
    point: 2,
    spot: 1,
};

/// The variant of [`COUNTS`] with every term: its [`Variant::light_defs`] compose the case.
pub fn variant() -> Variant {
    Variant {
        lights: LightLayout::Specialised(COUNTS),
        ..Variant::COMPLETE
    }
}

fn lights_type() -> ArgType {
    let path = "candela::lights::Lights";
    ArgType::candela_struct_with_defs(path, &variant().light_defs()).unwrap_or_else(|_| {
        ArgType::Struct {
            path: path.to_string(),
            fields: Vec::new(),
        }
    })
}

pub(super) fn cases() -> Vec<Case> {
    use ArgType::Vec3 as V3;
    let args = [ArgType::material(), lights_type(), V3, V3, V3];
    vec![Case {
        call: call("candela::lights::shade_lights", &args, V3).with_defs(variant().light_defs()),
        domain: "composed for 1 directional, 2 point and 1 spot light, each as its own function's domain; a scene ambient in [-0.1, 0.1); normals of length 0.1..10, points in [-10, 10)^3",
        rule: "normalize's rule twice, each light's own rule, sum of 1 + 4 terms γ(4) in any order",
        sample: |rng, _| {
            let frag = point(rng, 10.0);
            let lights = random_lights(rng, frag);
            let normal = if rng.random_bool(0.02) {
                Vec3::ZERO
            } else {
                unit(rng) * uniform(rng, 0.1, 10.0)
            };
            shade_args(&material(rng), &lights, normal, frag, point(rng, 10.0))
        },
        edges: || {
            let frag = Vec3::new(0.0, 0.0, 0.5);
            let eye = Vec3::new(0.0, 0.0, 3.0);
            let lights = lecture_lights(frag);
            let mut at_lamp = lights.clone();
            at_lamp.point[0].position = frag.into();
            vec![
                shade_args(&coral(), &lights, Vec3::Z, frag, eye),
                shade_args(&coral(), &lights, Vec3::ZERO, frag, eye),
                shade_args(&coral(), &lights, Vec3::Z, frag, frag),
                shade_args(&coral(), &at_lamp, Vec3::Z, frag, eye),
                shade_args(&coral(), &lights, -Vec3::Z, frag, eye),
                shade_args(
                    &coral(),
                    &lights,
                    Vec3::Z,
                    Vec3::splat(1e20),
                    Vec3::splat(-1e20),
                ),
            ]
        },
        stress: || {
            let cones = stress_cones();
            let axes = stress_vectors();
            let points = stress_lights();
            let mut out = Vec::new();
            for (i, pair) in points.chunks(2).enumerate() {
                let frag = pair[0].1;
                let spot = spot_from(&pair[1].0, axes[i % axes.len()], cones[i % cones.len()]);
                let lights = Lights {
                    ambient: [0.05; 3],
                    directional: vec![with_direction(axes[(i + 3) % axes.len()])],
                    point: vec![pair[0].0, pair[1].0],
                    spot: vec![spot],
                };
                let m = Material {
                    shininess: STRESS_SHININESS[i % STRESS_SHININESS.len()],
                    ..coral()
                };
                for (normal, eye) in [
                    (Vec3::Z, frag + Vec3::Y),
                    (Vec3::ZERO, frag),
                    (Vec3::Z * 1e30, -frag),
                ] {
                    out.push(shade_args(&m, &lights, normal, frag, eye));
                }
            }
            out
        },
        check: |a, g, range| {
            let m = a.material();
            let lights = Lights::from_bytes(COUNTS, &a.struct_bytes()).unwrap_or_default();
            let (n, frag, view) = (a.vec3(), a.vec3(), a.vec3());
            let d = |x: Vec3| x.as_dvec3();
            three_scaled(
                g,
                reference::shade_lights(m.into(), &(&lights).into(), d(n), d(frag), d(view)),
                accuracy::shade_lights(&m, &lights, n, frag, view, range),
            )
        },
    }]
}

/// Random lights of [`COUNTS`], the spotlight aimed near `frag`.
pub(super) fn random_lights(rng: &mut StdRng, frag: Vec3) -> Lights {
    Lights {
        ambient: color(rng, -0.1, 0.1).into(),
        directional: vec![directional_light(rng)],
        point: vec![point_light(rng), point_light(rng)],
        spot: vec![spot_light(rng, frag)],
    }
}

/// LearnOpenGL's multiple-lights scene in small: the sun, two lamps and a torch aimed at `frag`.
pub(super) fn lecture_lights(frag: Vec3) -> Lights {
    let c = |deg: f64| deg.to_radians().cos() as f32;
    let lecture = ([1.0, 0.09, 0.032], 0.0);
    let torch = at(Vec3::new(0.0, 0.0, 3.0), lecture);
    Lights {
        ambient: [0.0; 3],
        directional: vec![with_direction(Vec3::new(-0.2, -1.0, -0.3))],
        point: vec![
            at(Vec3::new(0.7, 0.2, 2.0), lecture),
            at(Vec3::new(2.3, -3.3, -4.0), ([0.0, 0.0, 1.0], 20.0)),
        ],
        spot: vec![spot_from(
            &torch,
            frag - Vec3::new(0.0, 0.0, 3.0),
            (c(12.5), c(15.0)),
        )],
    }
}

fn shade_args(m: &Material, lights: &Lights, normal: Vec3, frag: Vec3, view: Vec3) -> Vec<f32> {
    let lights = lights_type().pack(&lights.to_bytes()).unwrap_or_default();
    flat(&[
        &packed(&ArgType::material(), m),
        &lights,
        &normal.to_array(),
        &frag.to_array(),
        &view.to_array(),
    ])
}
