//! `candela::light_list`: packed_incidence, packed_light, shade_light_range, shade_light_list.
//! The last two read the module's buffer: the cases bind a list of their own at its default
//! place, @group(2) @binding(0), as a storage buffer.

use std::sync::OnceLock;

use glam::Vec3;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use super::directional::with_direction;
use super::light::{coral, near_mirror};
use super::point::{at, stress_lights};
use super::spot::spot_from;
use super::{call, flat, four_scaled, packed, strukt, three_scaled};
use crate::gpu::{ArgType, Binding, Call};
use crate::layout::{LightList, PackedLight};
use crate::verify::Case;
use crate::verify::sample::{
    STRESS_SHININESS, directional_light, material, point, point_light, spot_light, stress_cones,
    stress_vectors, uniform, unit,
};
use crate::{Material, accuracy, reference};

fn light_type() -> ArgType {
    strukt("candela::light_list::PackedLight")
}

/// A light of a random kind near `frag` (one in fifty of an unknown kind, which gives nothing).
fn random_light(rng: &mut StdRng, frag: Vec3) -> PackedLight {
    match rng.random_range(0..50) {
        0 => PackedLight {
            kind: 7,
            ..point_light(rng).into()
        },
        k if k % 3 == 0 => directional_light(rng).into(),
        k if k % 3 == 1 => point_light(rng).into(),
        _ => spot_light(rng, frag).into(),
    }
}

/// Every kind in its degenerate forms: a zero direction, the light at `frag`, a light 1e20 away,
/// every stress falloff and cone, and unknown kinds.
fn degenerate_lights(frag: Vec3) -> Vec<PackedLight> {
    let mut out: Vec<PackedLight> = vec![
        with_direction(Vec3::ZERO).into(),
        with_direction(Vec3::new(3e38, -3e38, 1.0)).into(),
        at(frag, ([1.0, 0.09, 0.032], 0.0)).into(),
        at(frag, ([0.0, 0.0, 1.0], 0.0)).into(),
        at(frag + Vec3::new(1e20, 0.0, 0.0), ([0.0, 0.0, 1.0], 0.0)).into(),
        PackedLight {
            kind: 3,
            ..at(frag, ([1.0, 0.0, 0.0], 0.0)).into()
        },
        PackedLight {
            kind: u32::MAX,
            ..with_direction(Vec3::Y).into()
        },
    ];
    for (k, range) in crate::verify::sample::stress_falloffs() {
        out.push(at(frag + Vec3::new(0.0, 1.0, 1.0), (k, range)).into());
    }
    let lamp = at(frag + Vec3::new(0.0, 0.0, 3.0), ([1.0, 0.09, 0.032], 0.0));
    for cone in stress_cones() {
        out.push(spot_from(&lamp, Vec3::NEG_Z, cone).into());
        out.push(spot_from(&lamp, Vec3::ZERO, cone).into());
    }
    out
}

/// The point the degenerate lights of the lists gather around.
const GATHER: Vec3 = Vec3::new(0.5, -0.25, 1.0);

/// shade_light_range's list: 1024 lights of random kinds, then the degenerate ones.
pub fn range_list() -> &'static LightList {
    static LIST: OnceLock<LightList> = OnceLock::new();
    LIST.get_or_init(|| {
        let mut rng = StdRng::seed_from_u64(1024);
        let mut lights: Vec<PackedLight> = (0..1024)
            .map(|_| {
                let frag = point(&mut rng, 10.0);
                random_light(&mut rng, frag)
            })
            .collect();
        lights.extend(degenerate_lights(GATHER));
        LightList {
            ambient: [0.02, 0.03, 0.04],
            lights,
        }
    })
}

/// shade_light_list's list: a scene of eight lights, two of each kind and two degenerate.
pub fn scene_list() -> &'static LightList {
    static LIST: OnceLock<LightList> = OnceLock::new();
    LIST.get_or_init(|| {
        let mut rng = StdRng::seed_from_u64(8);
        let frag = Vec3::ZERO;
        let mut lights: Vec<PackedLight> = vec![
            directional_light(&mut rng).into(),
            directional_light(&mut rng).into(),
            point_light(&mut rng).into(),
            point_light(&mut rng).into(),
            spot_light(&mut rng, frag).into(),
            spot_light(&mut rng, frag).into(),
        ];
        let degenerate = degenerate_lights(GATHER);
        lights.extend([degenerate[0], degenerate[2]]);
        LightList {
            ambient: [0.05, 0.05, 0.05],
            lights,
        }
    })
}

/// The call with `list` bound where `candela::light_list` reads it without defs.
fn with_list(call: Call, list: &LightList) -> Call {
    call.with_binding(Binding {
        group: 2,
        binding: 0,
        uniform: false,
        bytes: list.storage_bytes(),
    })
}

pub(super) fn cases() -> Vec<Case> {
    use ArgType::{U32, Vec3 as V3, Vec4 as V4};
    let sum_args = [ArgType::material(), V3, V3, V3];
    let range_args = [ArgType::material(), V3, V3, V3, U32, U32];
    vec![
        Case {
            call: call(
                "candela::light_list::packed_incidence",
                &[light_type(), V3],
                V4,
            ),
            domain: "lights of every kind (and unknown ones) as their own functions' domains",
            rule: "the kind's incidence rule; exact 0 for an unknown kind",
            sample: |rng, _| {
                let frag = point(rng, 10.0);
                incidence_args(&random_light(rng, frag), frag)
            },
            edges: || {
                degenerate_lights(GATHER)
                    .iter()
                    .map(|l| incidence_args(l, GATHER))
                    .collect()
            },
            stress: || {
                stress_packed()
                    .into_iter()
                    .map(|(l, frag)| incidence_args(&l, frag))
                    .collect()
            },
            check: |a, g, range| {
                let (light, frag): (PackedLight, Vec3) = (a.uniform(), a.vec3());
                four_scaled(
                    g,
                    reference::packed_incidence(light.into(), frag.as_dvec3()),
                    accuracy::packed_incidence(&light, frag, range),
                )
            },
        },
        Case {
            call: call(
                "candela::light_list::packed_light",
                &[ArgType::material(), light_type(), V3, V3, V3],
                V3,
            ),
            domain: "as for packed_incidence, colours in [0, 1), unit n and v",
            rule: "the kind's light rule; exact 0 for an unknown kind",
            sample: |rng, _| {
                let frag = point(rng, 10.0);
                let light = random_light(rng, frag);
                let n = unit(rng);
                let l = (Vec3::from(light.position) - frag).normalize_or_zero();
                light_args(&material(rng), &light, n, frag, near_mirror(rng, n, l))
            },
            edges: || {
                degenerate_lights(GATHER)
                    .iter()
                    .flat_map(|l| {
                        [Vec3::Z, Vec3::ZERO].map(|n| light_args(&coral(), l, n, GATHER, Vec3::Z))
                    })
                    .collect()
            },
            stress: || {
                stress_packed()
                    .into_iter()
                    .enumerate()
                    .map(|(i, (l, frag))| {
                        let m = Material {
                            shininess: STRESS_SHININESS[i % STRESS_SHININESS.len()],
                            ..coral()
                        };
                        light_args(&m, &l, Vec3::Y, frag, Vec3::Z)
                    })
                    .collect()
            },
            check: |a, g, range| {
                let (m, light): (Material, PackedLight) = (a.material(), a.uniform());
                let (n, frag, v) = (a.vec3(), a.vec3(), a.vec3());
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::packed_light(m.into(), light.into(), d(n), d(frag), d(v)),
                    accuracy::packed_light(&m, &light, n, frag, v, range),
                )
            },
        },
        Case {
            call: with_list(
                call("candela::light_list::shade_light_range", &range_args, V3),
                range_list(),
            ),
            domain: "a list of 1024 lights of random kinds and its degenerate ones; runs of 0 to 8 lights from anywhere in it, points in [-10, 10)^3",
            rule: "normalize's rule twice, each light's packed_light rule, sum of 1 + n terms γ(n) in any order",
            sample: |rng, _| {
                let len = range_list().lights.len() as u32;
                let first = rng.random_range(0..len + 4);
                let count = rng.random_range(0..=8);
                let normal = unit(rng) * uniform(rng, 0.1, 10.0);
                let m = material(rng);
                range_args_of(&m, normal, point(rng, 10.0), point(rng, 10.0), first, count)
            },
            edges: || {
                let len = range_list().lights.len() as u32;
                let (frag, eye) = (GATHER, GATHER + Vec3::new(0.0, 0.0, 4.0));
                let runs = [
                    (0, 0),
                    (0, 1024),
                    (0, u32::MAX),
                    (1024, len - 1024),
                    (len, 5),
                    (len - 1, 5),
                    (u32::MAX, u32::MAX),
                    (17, 0),
                ];
                let mut out: Vec<Vec<f32>> = runs
                    .iter()
                    .map(|&(first, count)| {
                        range_args_of(&coral(), Vec3::Z, frag, eye, first, count)
                    })
                    .collect();
                out.push(range_args_of(&coral(), Vec3::ZERO, frag, eye, 1024, 8));
                out.push(range_args_of(&coral(), Vec3::Z, frag, frag, 1024, 8));
                out
            },
            stress: || {
                let len = range_list().lights.len() as u32;
                let mut out = Vec::new();
                for first in 1024..len {
                    for (normal, eye) in [(Vec3::Z, GATHER + Vec3::Y), (Vec3::ZERO, GATHER)] {
                        out.push(range_args_of(&coral(), normal, GATHER, eye, first, 1));
                    }
                }
                for scale in [1e-20f32, 1.0, 1e20] {
                    let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
                    out.push(range_args_of(&coral(), Vec3::Z, frag, -frag, 0, 64));
                }
                out
            },
            check: |a, g, range| {
                let m = a.material();
                let (n, frag, view) = (a.vec3(), a.vec3(), a.vec3());
                let (first, count) = (a.u32(), a.u32());
                let list = range_list();
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::shade_light_range(
                        m.into(),
                        d(n),
                        d(frag),
                        d(view),
                        first,
                        count,
                        &list.into(),
                    ),
                    accuracy::shade_light_range(&m, n, frag, view, first, count, list, range),
                )
            },
        },
        Case {
            call: with_list(
                call("candela::light_list::shade_light_list", &sum_args, V3),
                scene_list(),
            ),
            domain: "a list of 8 lights (two of each kind, two degenerate) and a scene ambient; colours in [0, 1), normals of length 0.1..10, points in [-10, 10)^3",
            rule: "as for shade_light_range over the whole list",
            sample: |rng, _| {
                let normal = unit(rng) * uniform(rng, 0.1, 10.0);
                let m = material(rng);
                sum_args_of(&m, normal, point(rng, 10.0), point(rng, 10.0))
            },
            edges: || {
                let eye = Vec3::new(0.0, 0.0, 4.0);
                vec![
                    sum_args_of(&coral(), Vec3::Z, Vec3::ZERO, eye),
                    sum_args_of(&coral(), Vec3::ZERO, Vec3::ZERO, eye),
                    sum_args_of(&coral(), Vec3::Z, GATHER, GATHER),
                    sum_args_of(&coral(), Vec3::Z, Vec3::splat(1e20), Vec3::splat(-1e20)),
                ]
            },
            stress: || {
                let mut out = Vec::new();
                for scale in [0.0f32, 1e-20, 1e-10, 1.0, 1e10, 1e20] {
                    let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
                    for normal in [
                        Vec3::Z,
                        Vec3::ZERO,
                        Vec3::Z * 1e-30,
                        Vec3::new(0.0, 1.0, 2.0) * 1e30,
                    ] {
                        for (k, shininess) in STRESS_SHININESS.into_iter().enumerate() {
                            let m = Material {
                                shininess,
                                ..coral()
                            };
                            let eye = if k % 2 == 0 {
                                frag
                            } else {
                                frag + Vec3::Y * scale
                            };
                            out.push(sum_args_of(&m, normal, frag, eye));
                        }
                    }
                }
                out
            },
            check: |a, g, range| {
                let m = a.material();
                let (n, frag, view) = (a.vec3(), a.vec3(), a.vec3());
                let list = scene_list();
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::shade_light_list(m.into(), d(n), d(frag), d(view), &list.into()),
                    accuracy::shade_light_list(&m, n, frag, view, list, range),
                )
            },
        },
    ]
}

/// Every point light of the stress set as each kind.
fn stress_packed() -> Vec<(PackedLight, Vec3)> {
    let cones = stress_cones();
    let axes = stress_vectors();
    let mut out = Vec::new();
    for (i, (p, frag)) in stress_lights().into_iter().enumerate() {
        out.push((p.into(), frag));
        let axis = axes[i % axes.len()];
        out.push((spot_from(&p, axis, cones[i % cones.len()]).into(), frag));
        out.push((with_direction(axis).into(), frag));
    }
    out
}

fn incidence_args(light: &PackedLight, frag: Vec3) -> Vec<f32> {
    flat(&[&packed(&light_type(), light), &frag.to_array()])
}

fn light_args(m: &Material, light: &PackedLight, n: Vec3, frag: Vec3, v: Vec3) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), m),
        &packed(&light_type(), light),
        &n.to_array(),
        &frag.to_array(),
        &v.to_array(),
    ])
}

fn sum_args_of(m: &Material, normal: Vec3, frag: Vec3, view: Vec3) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), m),
        &normal.to_array(),
        &frag.to_array(),
        &view.to_array(),
    ])
}

fn range_args_of(
    m: &Material,
    normal: Vec3,
    frag: Vec3,
    view: Vec3,
    first: u32,
    count: u32,
) -> Vec<f32> {
    flat(&[
        &sum_args_of(m, normal, frag, view),
        &[f32::from_bits(first), f32::from_bits(count)],
    ])
}
