//! `candela::phong`: shade, direct_light; and the scenes (material, light, normal, fragment,
//! viewer) that `candela::scene` and `candela::uber` take too.

use glam::{DVec3, Vec3};
use rand::rngs::StdRng;

use super::{call, flat, packed, three};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::verify::sample::{STRESS_SHININESS, color, point, shininess, uniform, unit};
use crate::{Light, Material, accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    let args = [ArgType::material(), ArgType::light(), Vec3, Vec3, Vec3];
    vec![
        Case {
            call: call("candela::phong::shade", &args, Vec3),
            domain: "colours in [0, 1), light intensities in [-1, 1), points in [-10, 10)^3, normals of length 0.1..10",
            rule: "normalize's rule thrice, Lambert, Phong, sum of 3 terms γ(2) in any order",
            sample: |rng, _| shade_args(&scene_sample(rng)),
            edges: || scene_edges().iter().map(shade_args).collect(),
            stress: || stress_scenes().iter().map(shade_args).collect(),
            check: |a, g, range| {
                let (m, l, n, p, v) = (a.material(), a.light(), a.vec3(), a.vec3(), a.vec3());
                let (n64, p64, v64) = (n.as_dvec3(), p.as_dvec3(), v.as_dvec3());
                three(
                    g,
                    reference::shade(m.into(), l.into(), n64, p64, v64),
                    accuracy::shade(&m, &l, n, p, v, range),
                )
            },
        },
        Case {
            call: call("candela::phong::direct_light", &args, Vec3),
            domain: "as for shade",
            rule: "as for shade, without the ambient term",
            sample: |rng, _| shade_args(&scene_sample(rng)),
            edges: || scene_edges().iter().map(shade_args).collect(),
            stress: || stress_scenes().iter().map(shade_args).collect(),
            check: |a, g, range| {
                let (m, l, n, p, v) = (a.material(), a.light(), a.vec3(), a.vec3(), a.vec3());
                let (n64, p64, v64) = (n.as_dvec3(), p.as_dvec3(), v.as_dvec3());
                three(
                    g,
                    reference::direct_light(m.into(), l.into(), n64, p64, v64),
                    accuracy::direct_light(&m, &l, n, p, v, range),
                )
            },
        },
    ]
}

/// What shade takes: a material and a light, a normal, the fragment's position and the viewer's.
pub(super) struct Scene {
    pub(super) material: Material,
    pub(super) light: Light,
    pub(super) normal: Vec3,
    pub(super) frag: Vec3,
    pub(super) view: Vec3,
}

/// shade's arguments (material, light, normal, frag, view).
pub(super) fn shade_args(scene: &Scene) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), &scene.material),
        &packed(&ArgType::light(), &scene.light),
        &scene.normal.to_array(),
        &scene.frag.to_array(),
        &scene.view.to_array(),
    ])
}

pub(super) fn scene_sample(rng: &mut StdRng) -> Scene {
    let material = Material::new(
        color(rng, 0.0, 1.0),
        color(rng, 0.0, 1.0),
        color(rng, 0.0, 1.0),
        shininess(rng),
    );
    let light = Light::new(
        point(rng, 10.0),
        color(rng, -1.0, 1.0),
        color(rng, -1.0, 1.0),
        color(rng, 0.0, 1.0),
    );
    let normal = unit(rng) * uniform(rng, 0.1, 10.0);
    // Struct fields are evaluated in the order written: the fragment draws before the viewer.
    Scene {
        material,
        light,
        normal,
        frag: point(rng, 10.0),
        view: point(rng, 10.0),
    }
}

pub(super) fn scene_edges() -> Vec<Scene> {
    let coral =
        crate::stages::basic_lighting(crate::stages::CORAL, DVec3::ONE, crate::stages::LIGHT_POS);
    let (material, light) = coral.gpu();
    let at = |normal: Vec3, frag: Vec3, view: Vec3| Scene {
        material,
        light,
        normal,
        frag,
        view,
    };
    let z = Vec3::Z;
    let front = Vec3::new(0.0, 0.0, 0.5);
    let eye = Vec3::new(0.0, 0.0, 3.0);
    vec![
        // The lit face of the lecture's cube, seen from the front.
        at(z, front, eye),
        // The light exactly at the fragment: no direction, ambient only.
        at(z, Vec3::from(light.position), eye),
        // The camera exactly at the fragment.
        at(z, front, front),
        // A zero normal.
        at(Vec3::ZERO, front, eye),
        // The light behind the surface, the viewer behind it too: no highlight.
        at(-z, front, eye),
        // Coordinates of 1e20.
        at(
            z,
            Vec3::new(1e20, -1e20, 1e20),
            Vec3::new(-1e20, 1e20, 3e20),
        ),
    ]
}

/// Scenes at every scale from 1e-20 to 1e20: the light and camera in front, the light at the
/// fragment, the camera at the fragment, the light opposite the viewer (l = -v), the light behind;
/// normals of zero, tiny and huge length; every stress shininess; negative light colours.
pub(super) fn stress_scenes() -> Vec<Scene> {
    let mut out = Vec::new();
    let dirs = [Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.0, -0.6, 0.8)];
    // 1e-20 to 1e20, and the ordinary path's edges a little inside and outside: points 2^-49 and
    // 2^-52 apart, coordinates near 2^59 and 2^62.
    let edges = [-49, -52, 59, 62].map(|e| 2f32.powi(e));
    for scale in [1e-20f32, 1e-10, 1.0, 1e10, 1e20].into_iter().chain(edges) {
        let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
        let configurations = [
            (frag + dirs[0] * scale, frag + dirs[1] * scale * 2.0),
            (frag, frag + dirs[1] * scale),
            (frag + dirs[0] * scale, frag),
            (frag + dirs[0] * scale, frag - dirs[0] * scale),
            (frag - dirs[0] * scale, frag + dirs[1] * scale),
        ];
        for (i, (light_pos, eye)) in configurations.into_iter().enumerate() {
            for normal in [
                Vec3::Z,
                Vec3::ZERO,
                Vec3::Z * 1e-30,
                Vec3::new(0.0, 1.0, 2.0) * 1e30,
            ] {
                for (k, shine) in STRESS_SHININESS.into_iter().enumerate() {
                    let material = Material::new(
                        Vec3::new(1.0, 0.5, 0.31),
                        Vec3::new(1.0, 0.5, 0.31),
                        Vec3::splat(0.5),
                        shine,
                    );
                    let sign = if (i + k) % 2 == 0 { 1.0 } else { -1.0 };
                    let light = Light::new(
                        light_pos,
                        Vec3::splat(0.2 * sign),
                        Vec3::new(0.5, -0.5, 0.5) * sign,
                        Vec3::ONE,
                    );
                    out.push(Scene {
                        material,
                        light,
                        normal,
                        frag,
                        view: eye,
                    });
                }
            }
        }
    }
    out
}
