//! `candela::light`: shade_from, the three terms of one light from a direction.

use glam::Vec3;
use rand::Rng;
use rand::rngs::StdRng;

use super::{call, flat, packed, three_scaled};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::verify::sample::{
    STRESS_SHININESS, intensities, log_uniform, material, stress_pairs, unit,
};
use crate::{Material, accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::Vec3 as V3;
    let args = [ArgType::material(), V3, V3, V3, V3, V3, V3];
    vec![Case {
        call: call("candela::light::shade_from", &args, V3),
        domain: "colours in [0, 1), intensities in [-1, 1), unit n, l, v (half of the v near the mirror direction, some zero)",
        rule: "Lambert, Phong, products u, sum of 3 terms γ(2) in any order",
        sample: |rng, _| {
            let m = material(rng);
            let [a, d, s] = intensities(rng);
            let n = if rng.random_bool(0.02) {
                Vec3::ZERO
            } else {
                unit(rng)
            };
            let l = unit(rng);
            let v = near_mirror(rng, n, l);
            shade_from_args(&m, [a, d, s], n, l, v)
        },
        edges: || {
            let m = coral();
            let white = [Vec3::splat(0.2), Vec3::splat(0.5), Vec3::ONE];
            let (z, s, c) = (Vec3::Z, 0.6f32, 0.8f32);
            let l = Vec3::new(0.0, s, c);
            vec![
                shade_from_args(&m, white, z, l, Vec3::new(0.0, -s, c)),
                shade_from_args(&m, white, z, Vec3::ZERO, z),
                shade_from_args(&m, white, Vec3::ZERO, l, z),
                shade_from_args(&m, white, z, l, Vec3::ZERO),
                shade_from_args(&m, white, z, -l, z),
                shade_from_args(&m, white, z, z, z),
            ]
        },
        stress: || {
            let mut out = Vec::new();
            for (i, (n, l)) in stress_pairs().into_iter().enumerate() {
                let n64 = n.as_dvec3();
                let mirror = (-l.as_dvec3() + 2.0 * n64.dot(l.as_dvec3()) * n64).as_vec3();
                for v in [mirror, n, l, -l, Vec3::ZERO] {
                    for (k, s) in STRESS_SHININESS.into_iter().enumerate() {
                        let sign = if (i + k) % 2 == 0 { 1.0 } else { -1.0 };
                        let m = Material {
                            shininess: s,
                            ..coral()
                        };
                        let light = [
                            Vec3::splat(0.2 * sign),
                            Vec3::new(0.5, -0.5, 0.5) * sign,
                            Vec3::ONE,
                        ];
                        out.push(shade_from_args(&m, light, n, l, v));
                    }
                }
            }
            out
        },
        check: |a, g, range| {
            let m = a.material();
            let (la, ld, ls) = (a.vec3(), a.vec3(), a.vec3());
            let (n, l, v) = (a.vec3(), a.vec3(), a.vec3());
            let d = |x: Vec3| x.as_dvec3();
            three_scaled(
                g,
                reference::shade_from(m.into(), d(la), d(ld), d(ls), d(n), d(l), d(v)),
                accuracy::shade_from(&m, la, ld, ls, n, l, v, range),
            )
        },
    }]
}

/// The lecture's coral material with a shininess of 32.
pub(super) fn coral() -> Material {
    Material::new(
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::splat(0.5),
        32.0,
    )
}

/// A view direction: half of the time near the mirror of `l` about `n`, else random.
pub(super) fn near_mirror(rng: &mut StdRng, n: Vec3, l: Vec3) -> Vec3 {
    if rng.random_bool(0.5) {
        let (n64, l64) = (n.as_dvec3(), l.as_dvec3());
        let mirror = -l64 + 2.0 * n64.dot(l64) * n64;
        let jitter = unit(rng).as_dvec3() * log_uniform(rng, 1e-4, 0.5);
        let v = mirror + jitter;
        if v.length() > 1e-6 {
            return v.normalize().as_vec3();
        }
    }
    unit(rng)
}

fn shade_from_args(m: &Material, [a, d, s]: [Vec3; 3], n: Vec3, l: Vec3, v: Vec3) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), m),
        &a.to_array(),
        &d.to_array(),
        &s.to_array(),
        &n.to_array(),
        &l.to_array(),
        &v.to_array(),
    ])
}
