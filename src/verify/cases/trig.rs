//! `candela::trig`: sine, cosine.

use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use rand::Rng;
use rand::rngs::StdRng;

use super::{call, one};
use crate::gpu::ArgType;
use crate::verify::Case;
use crate::verify::sample::{log_uniform, uniform};
use crate::{accuracy, reference};

const DOMAIN: &str = "x in [-pi, pi] (the f32s up to f32(pi), just above pi), uniform and |x| log-uniform from 1e-30";
const RULE: &str = "fold exact (Sterbenz) but its low part, u; Horner on magnitudes, each of P's 10 operations u; P's truncation (f32 minimax, < 5e-9)";

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![
        Case {
            call: call("candela::trig::sine", &[F32], F32),
            domain: DOMAIN,
            rule: RULE,
            sample: |rng, _| angle(rng),
            edges,
            stress,
            check: |a, g, _| {
                let x = a.f32();
                one(g, reference::sine(f64::from(x)), accuracy::sine(x))
            },
        },
        Case {
            call: call("candela::trig::cosine", &[F32], F32),
            domain: DOMAIN,
            rule: RULE,
            sample: |rng, _| angle(rng),
            edges,
            stress,
            check: |a, g, _| {
                let x = a.f32();
                one(g, reference::cosine(f64::from(x)), accuracy::cosine(x))
            },
        },
    ]
}

fn angle(rng: &mut StdRng) -> Vec<f32> {
    let x = if rng.random_bool(0.7) {
        uniform(rng, -std::f64::consts::PI, std::f64::consts::PI)
    } else {
        let m = log_uniform(rng, 1e-30, std::f64::consts::PI) as f32;
        if rng.random_bool(0.5) { m } else { -m }
    };
    vec![x]
}

/// The largest f32 below pi: `candela::surface::wrap_angle`'s clamp.
const PI_BELOW: f32 = 3.141_592_5;

fn edges() -> Vec<Vec<f32>> {
    [
        0.0, -0.0, FRAC_PI_4, -FRAC_PI_4, FRAC_PI_2, -FRAC_PI_2, PI, -PI, PI_BELOW, -PI_BELOW, 1.0,
        2.0, 3.0, 1e-20, 1e-40, -1e-45,
    ]
    .iter()
    .map(|&x| vec![x])
    .collect()
}

/// Where the arithmetic changes: four ULP either side of pi/4 (where cosine's subtraction
/// becomes exact) and pi/2 (where sine folds), the eight f32s up to pi; where the cubic term
/// drops below half an ULP (6e-4); tiny, smallest normal and subnormal angles.
fn stress() -> Vec<Vec<f32>> {
    let mut xs = Vec::new();
    for centre in [FRAC_PI_4, FRAC_PI_2] {
        xs.extend((0..=8).map(|k| f32::from_bits(centre.to_bits() - 4 + k)));
    }
    xs.extend((0..8).map(|k| f32::from_bits(PI.to_bits() - k)));
    xs.extend([
        f32::MIN_POSITIVE,
        f32::MIN_POSITIVE / 2.0,
        1e-38,
        1e-30,
        1e-10,
        1e-5,
        6e-4,
        0.1,
    ]);
    xs.iter().flat_map(|&x| [vec![x], vec![-x]]).collect()
}
