//! `candela::microfacet` (`wgsl/microfacet.wgsl`) on the Rust side: the f64 twin of each of its
//! functions ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use std::f64::consts::PI;

    use crate::reference::MIN_NORMAL;

    /// The smallest perceptual roughness (`MIN_PERCEPTUAL_ROUGHNESS` in `candela::microfacet`,
    /// Filament's 0.045, as the f32 the shader holds): the GGX roughness is at least its
    /// square, 0.002025.
    pub const MIN_PERCEPTUAL_ROUGHNESS: f64 = 0.045f32 as f64;

    /// The floor of every denominator of `candela::microfacet`, 2^-40 (`MIN_DENOMINATOR`).
    pub const MICROFACET_MIN_DENOMINATOR: f64 = 1.0 / 1_099_511_627_776.0;

    /// `alpha = clamp(perceptual, MIN_PERCEPTUAL_ROUGHNESS, 1)^2`. Twin of
    /// `candela::microfacet::roughness_from_perceptual`.
    pub fn roughness_from_perceptual(perceptual: f64) -> f64 {
        let p = perceptual.clamp(MIN_PERCEPTUAL_ROUGHNESS, 1.0);
        p * p
    }

    /// GGX, `D = alpha^2 / (pi max((n.h)^2 (alpha^2 - 1) + 1, 2^-40)^2)`, with n.h and alpha
    /// clamped to [0, 1]. Twin of `candela::microfacet::distribution_ggx`. The denominator is
    /// evaluated as `(1 - c)(1 + c) + (c alpha)^2`, the same value without the cancellation
    /// that costs the textbook arrangement digits in f64 too near the peak.
    pub fn distribution_ggx(n_dot_h: f64, roughness: f64) -> f64 {
        let c = n_dot_h.clamp(0.0, 1.0);
        let a = roughness.clamp(0.0, 1.0);
        let d = ((1.0 - c) * (1.0 + c) + (c * a) * (c * a)).max(MICROFACET_MIN_DENOMINATOR);
        a * a / (PI * d * d)
    }

    /// Height-correlated Smith-GGX with `1 / (4 n.v n.l)` folded in,
    /// `V = 0.5 / max(n.l sqrt((n.v)^2 (1 - a^2) + a^2) + n.v sqrt((n.l)^2 (1 - a^2) + a^2), 2^-40)`,
    /// with the cosines and alpha clamped to [0, 1] and each square root's argument at least
    /// 2^-126. Twin of `candela::microfacet::visibility_smith_ggx`.
    pub fn visibility_smith_ggx(n_dot_v: f64, n_dot_l: f64, roughness: f64) -> f64 {
        let nv = n_dot_v.clamp(0.0, 1.0);
        let nl = n_dot_l.clamp(0.0, 1.0);
        let a2 = roughness.clamp(0.0, 1.0).powi(2);
        let lambda = |c: f64| (c * c * (1.0 - a2) + a2).max(MIN_NORMAL).sqrt();
        0.5 / (nl * lambda(nv) + nv * lambda(nl)).max(MICROFACET_MIN_DENOMINATOR)
    }
}

pub mod bound {
    use std::f64::consts::FRAC_1_PI;

    use crate::accuracy::Bounded;
    use crate::accuracy::order::{clamp, div_by_max, sqrt_of_max};
    use crate::reference::{MICROFACET_MIN_DENOMINATOR, MIN_NORMAL, MIN_PERCEPTUAL_ROUGHNESS};

    /// `roughness_from_perceptual(p)`: the clamp exact, one rounded square.
    pub fn roughness_from_perceptual(perceptual: f32) -> Bounded {
        let p = clamp(Bounded::input(perceptual), MIN_PERCEPTUAL_ROUGHNESS, 1.0);
        p * p
    }

    /// `distribution_ggx(n.h, alpha)` as the shader computes it: the clamps exact; `c c`,
    /// `c a`, `(c a)^2`, `1 - c c` and their sum rounded (u each); `k = a / max(., 2^-40)` 2.5 ULP
    /// over every denominator the max allows; `k k / pi` two more products and the constant's
    /// rounding. A zero alpha gives exactly 0.
    pub fn distribution_ggx(n_dot_h: f32, roughness: f32) -> Bounded {
        let c = clamp(Bounded::input(n_dot_h), 0.0, 1.0);
        let a = clamp(Bounded::input(roughness), 0.0, 1.0);
        if a.value == 0.0 && a.error == 0.0 {
            return Bounded::exact(0.0);
        }
        let ca = c * a;
        let denominator = (Bounded::exact(1.0) - c * c) + ca * ca;
        let k = div_by_max(a, denominator, MICROFACET_MIN_DENOMINATOR);
        k * k * Bounded::constant(FRAC_1_PI)
    }

    /// `visibility_smith_ggx(n.v, n.l, alpha)`: the clamps exact; `a2 = a a` and `1 - a2`
    /// rounded; each `c c (1 - a2) + a2` two products and a sum (u each), its square root by
    /// `1 / inverseSqrt` (2 ULP, then 2.5 ULP) over every argument the max allows; the products
    /// with the other cosine and their sum u each; `0.5 / max(., 2^-40)` 2.5 ULP.
    pub fn visibility_smith_ggx(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> Bounded {
        let nv = clamp(Bounded::input(n_dot_v), 0.0, 1.0);
        let nl = clamp(Bounded::input(n_dot_l), 0.0, 1.0);
        let a = clamp(Bounded::input(roughness), 0.0, 1.0);
        let a2 = a * a;
        let one_minus_a2 = Bounded::exact(1.0) - a2;
        let lambda = |c: Bounded| sqrt_of_max(c * c * one_minus_a2 + a2, MIN_NORMAL);
        let denominator = nl * lambda(nv) + nv * lambda(nl);
        div_by_max(Bounded::exact(0.5), denominator, MICROFACET_MIN_DENOMINATOR)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::microfacet`: roughness_from_perceptual, distribution_ggx, visibility_smith_ggx.

    use crate::verify::cases::{one, one_scaled};
    use crate::verify::sample::{STRESS_COSINES, STRESS_ROUGHNESS, cosine, roughness, uniform};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::microfacet::roughness_from_perceptual",
                domain: "perceptual roughness in [-0.5, 1.5)",
                rule: "clamp exact, square u",
                sample: |rng, _| (uniform(rng, -0.5, 1.5),),
                edges: || vec![(0.0,), (0.045,), (0.5,), (1.0,)],
                stress: || {
                    [-1.0, 1e-40, 1e-20, 2.0, 1e20, 3e38, -3e38]
                        .map(|p| (p,))
                        .to_vec()
                },
                check: |(p,), g, _| {
                    one(
                        g,
                        reference::roughness_from_perceptual(f64::from(p)),
                        accuracy::roughness_from_perceptual(p),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::distribution_ggx",
                domain: "n.h in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "products and sums u, 1 - (n.h)^2 unguarded (it cancels near n.h = 1), quotient 2.5 ULP over the floored denominator, 1/pi rounded",
                sample: |rng, _| (cosine(rng), roughness(rng)),
                edges: || {
                    let mut edges = Vec::new();
                    for c in [0.0, 0.5, 1.0] {
                        for a in [0.0, 0.002025, 0.25, 1.0] {
                            edges.push((c, a));
                        }
                    }
                    edges
                },
                stress: || {
                    STRESS_COSINES
                        .iter()
                        .flat_map(|&c| STRESS_ROUGHNESS.map(|a| (c, a)))
                        .collect()
                },
                check: |(c, a), g, _| {
                    one_scaled(
                        g,
                        reference::distribution_ggx(f64::from(c), f64::from(a)),
                        accuracy::distribution_ggx(c, a),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::visibility_smith_ggx",
                domain: "n.v and n.l in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "products and sums u, sqrt as 1 / inverseSqrt (2 then 2.5 ULP), quotient 2.5 ULP over the floored denominator",
                sample: |rng, _| (cosine(rng), cosine(rng), roughness(rng)),
                edges: || {
                    let mut edges = Vec::new();
                    for (v, l) in [(1.0, 1.0), (0.0, 1.0), (1.0, 0.0), (0.0, 0.0), (0.5, 0.25)] {
                        for a in [0.0, 0.002025, 0.25, 1.0] {
                            edges.push((v, l, a));
                        }
                    }
                    edges
                },
                stress: || {
                    let mut stress = Vec::new();
                    for &v in &STRESS_COSINES {
                        for &l in &STRESS_COSINES {
                            for a in STRESS_ROUGHNESS {
                                stress.push((v, l, a));
                            }
                        }
                    }
                    stress
                },
                check: |(v, l, a), g, _| {
                    one_scaled(
                        g,
                        reference::visibility_smith_ggx(f64::from(v), f64::from(l), f64::from(a)),
                        accuracy::visibility_smith_ggx(v, l, a),
                    )
                },
            }
            .case(),
        ]
    }
}
