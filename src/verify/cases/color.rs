//! `candela::color`: reflected.

use super::{call, flat, three};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::verify::sample::color;
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![Case {
        call: call("candela::color::reflected", &[Vec3, Vec3], Vec3),
        domain: "light in [-1, 2), surface in [0, 1)",
        rule: "* correctly rounded",
        sample: |rng, _| {
            flat(&[
                &color(rng, -1.0, 2.0).to_array(),
                &color(rng, 0.0, 1.0).to_array(),
            ])
        },
        edges: || {
            let coral = [1.0, 0.5, 0.31];
            vec![
                flat(&[&[1.0, 1.0, 1.0], &coral]),
                flat(&[&[0.0, 1.0, 0.0], &coral]),
                flat(&[&[0.33, 0.42, 0.18], &coral]),
            ]
        },
        stress: stress_two_colors,
        check: |a, g, _| {
            let (light, surface) = (a.vec3(), a.vec3());
            three(
                g,
                reference::reflected(light.as_dvec3(), surface.as_dvec3()),
                accuracy::reflected(light, surface),
            )
        },
    }]
}

fn stress_two_colors() -> Vec<Vec<f32>> {
    let surfaces = [[1.0, 0.5, 0.31], [0.0; 3], [1.0; 3]];
    let lights = [[-1.0, 0.5, -0.2], [1e20, -1e20, 1e-20], [1e-40, 0.0, 3e38]];
    // Surfaces reflect at most all of the light: the products stay within f32's range.
    lights
        .iter()
        .flat_map(|l| surfaces.iter().map(move |s| flat(&[l, s])))
        .collect()
}
