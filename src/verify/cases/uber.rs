//! `candela::uber`: shade_uber.

use rand::Rng;

use super::phong::{scene_edges, scene_sample, shade_args, stress_scenes};
use super::{call, flat, three};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![Case {
        call: call(
            "candela::uber::shade_uber",
            &[ArgType::material(), ArgType::light(), Vec3, Vec3, Vec3, U32],
            Vec3,
        ),
        domain: "as for shade, flags 0..16",
        rule: "as for shade, with the switched-off terms' colours zero",
        sample: |rng, _| {
            let mut args = shade_args(&scene_sample(rng));
            args.push(f32::from_bits(rng.random_range(0..16)));
            args
        },
        edges: || {
            scene_edges()
                .iter()
                .flat_map(|s| {
                    [0u32, 7, 15, 12].map(|f| flat(&[&shade_args(s), &[f32::from_bits(f)]]))
                })
                .collect()
        },
        stress: stress_uber,
        check: |a, g, range| {
            let (m, l, n, p, v) = (a.material(), a.light(), a.vec3(), a.vec3(), a.vec3());
            let flags = a.u32();
            let (n64, p64, v64) = (n.as_dvec3(), p.as_dvec3(), v.as_dvec3());
            three(
                g,
                reference::shade_uber(m.into(), l.into(), n64, p64, v64, flags),
                accuracy::shade_uber(&m, &l, n, p, v, flags, range),
            )
        },
    }]
}

fn stress_uber() -> Vec<Vec<f32>> {
    stress_scenes()
        .iter()
        .enumerate()
        .map(|(i, s)| flat(&[&shade_args(s), &[f32::from_bits((i % 16) as u32)]]))
        .collect()
}
