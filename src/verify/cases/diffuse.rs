//! `candela::diffuse`: lambert.

use super::{call, flat, one};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::verify::sample::{stress_pairs, unit};
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![Case {
        call: call("candela::diffuse::lambert", &[Vec3, Vec3], F32),
        domain: "unit normal and light direction",
        rule: "dot γ(3) Σ|n_i l_i|; max exact",
        sample: |rng, _| flat(&[&unit(rng).to_array(), &unit(rng).to_array()]),
        edges: || {
            vec![
                vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
                vec![0.0, 0.0, 1.0, 0.0, 0.0, -1.0],
                vec![0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
                vec![0.0, 0.0, 1.0, 0.0, 0.6, 0.8],
            ]
        },
        stress: stress_lambert,
        check: |a, g, _| {
            let (n, l) = (a.vec3(), a.vec3());
            one(
                g,
                reference::lambert(n.as_dvec3(), l.as_dvec3()),
                accuracy::lambert(n, l),
            )
        },
    }]
}

fn stress_lambert() -> Vec<Vec<f32>> {
    let mut out: Vec<Vec<f32>> = stress_pairs()
        .iter()
        .map(|(n, l)| flat(&[&n.to_array(), &l.to_array()]))
        .collect();
    out.push(vec![0.0; 6]);
    out
}
