//! `candela::ambient`: ambient.

use super::{call, flat, three};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::verify::sample::{STRESS_SCALES, color, uniform};
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![Case {
        call: call("candela::ambient::ambient", &[F32, Vec3], Vec3),
        domain: "strength in [0, 1), light colour in [-1, 2)",
        rule: "* correctly rounded",
        sample: |rng, _| flat(&[&[uniform(rng, 0.0, 1.0)], &color(rng, -1.0, 2.0).to_array()]),
        edges: || vec![vec![0.1, 1.0, 1.0, 1.0], vec![0.0, 1.0, 0.5, 0.31]],
        stress: stress_ambient,
        check: |a, g, _| {
            let (strength, light) = (a.f32(), a.vec3());
            three(
                g,
                reference::ambient(f64::from(strength), light.as_dvec3()),
                accuracy::ambient(strength, light),
            )
        },
    }]
}

fn stress_ambient() -> Vec<Vec<f32>> {
    // Strengths and colours whose products stay within f32's range (beyond it any product
    // overflows).
    let colors = [[-1.0, 0.5, -0.2], [1.0, 1.0, 1.0], [1e-20, -1e-20, 0.0]];
    STRESS_SCALES
        .iter()
        .flat_map(|&s| {
            colors
                .iter()
                .flat_map(move |c| [flat(&[&[s], c]), flat(&[&[-s], c])])
        })
        .collect()
}
