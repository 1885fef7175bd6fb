//! `candela::microfacet` (`wgsl/microfacet.wgsl`) on the Rust side: the f64 twin of each of its
//! functions ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use std::f64::consts::PI;

    use glam::DVec3;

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

    /// GGX of the vectors, `D = alpha^2 / (pi max(s + (c alpha)^2, 2^-40)^2)` with
    /// `c = clamp(n.h, 0, 1)`, `s = |n x h|^2` where `n.h > 0` and 1 elsewhere, alpha clamped to
    /// [0, 1]. Twin of `candela::microfacet::distribution_ggx_cross`.
    pub fn distribution_ggx_cross(normal: DVec3, h: DVec3, roughness: f64) -> f64 {
        let n_dot_h = normal.dot(h);
        let c = n_dot_h.clamp(0.0, 1.0);
        let sin2 = if n_dot_h > 0.0 {
            normal.cross(h).length_squared()
        } else {
            1.0
        };
        let a = roughness.clamp(0.0, 1.0);
        let d = (sin2 + (c * a) * (c * a)).max(MICROFACET_MIN_DENOMINATOR);
        a * a / (PI * d * d)
    }

    /// Separable Smith-GGX with `1 / (4 n.v n.l)` folded in,
    /// `V = 1 / max((n.v + sqrt(a^2 + (1 - a^2) (n.v)^2)) (n.l + sqrt(a^2 + (1 - a^2) (n.l)^2)), 2^-40)`,
    /// the cosines and alpha clamped to [0, 1], each square root's argument at least 2^-126.
    /// Twin of `candela::microfacet::visibility_smith_ggx_separable`.
    pub fn visibility_smith_ggx_separable(n_dot_v: f64, n_dot_l: f64, roughness: f64) -> f64 {
        let nv = n_dot_v.clamp(0.0, 1.0);
        let nl = n_dot_l.clamp(0.0, 1.0);
        let a2 = roughness.clamp(0.0, 1.0).powi(2);
        let g = |c: f64| c + (c * c * (1.0 - a2) + a2).max(MIN_NORMAL).sqrt();
        1.0 / (g(nv) * g(nl)).max(MICROFACET_MIN_DENOMINATOR)
    }

    /// Hammon's approximation, `V = 0.5 / max(2 n.l n.v (1 - a) + (n.l + n.v) a, 2^-40)`, the
    /// cosines and alpha clamped to [0, 1] (Filament's fast form is the same polynomial). Twin of `candela::microfacet::visibility_hammon`.
    pub fn visibility_hammon(n_dot_v: f64, n_dot_l: f64, roughness: f64) -> f64 {
        let nv = n_dot_v.clamp(0.0, 1.0);
        let nl = n_dot_l.clamp(0.0, 1.0);
        let a = roughness.clamp(0.0, 1.0);
        let d = 2.0 * nl * nv * (1.0 - a) + (nl + nv) * a;
        0.5 / d.max(MICROFACET_MIN_DENOMINATOR)
    }

    /// The coefficients of [`specular_albedo`]'s fit, as the f32 values the shader holds: the
    /// bump `b0..b3`, then `c10..c13`, `c20..c23`, `c30..c33`.
    pub const SPECULAR_ALBEDO_FIT: [f32; 16] = [
        0.42692035,
        -2.8914986,
        8.296237,
        -5.7123394,
        0.055695597,
        -0.78943914,
        1.665737,
        -1.2120972,
        1.5322028,
        0.33562884,
        -1.41198,
        1.8028617,
        -0.035833497,
        -1.9917462,
        2.7194524,
        -1.799832,
    ];

    /// The fit of the lobe's directional albedo,
    /// `E = 1 - t (1 - t) sum_j b_j t^j - t sum_i alpha^i sum_j c_ij mu^j`,
    /// `t = mu / (mu + alpha / 2)`, mu clamped to [0, 1], alpha to [0.045^2, 1], E to [0.25, 1].
    /// Twin of `candela::microfacet::specular_albedo` (the fit is the function; how near it is
    /// to the integral is checked in `tests/furnace.rs`).
    pub fn specular_albedo(n_dot_v: f64, roughness: f64) -> f64 {
        let mu = n_dot_v.clamp(0.0, 1.0);
        let min = f64::from(0.045f32 * 0.045f32);
        let a = roughness.clamp(min, 1.0);
        let t = mu / (mu + 0.5 * a);
        let c = SPECULAR_ALBEDO_FIT.map(f64::from);
        let cubic = |k: &[f64], x: f64| k[0] + x * (k[1] + x * (k[2] + x * k[3]));
        let bump = t * (1.0 - t) * cubic(&c[0..4], t);
        let (c1, c2, c3) = (
            cubic(&c[4..8], mu),
            cubic(&c[8..12], mu),
            cubic(&c[12..16], mu),
        );
        let rough = t * a * (c1 + a * (c2 + a * c3));
        (1.0 - bump - rough).clamp(0.25, 1.0)
    }

    /// `1 + f0 (1 / E - 1)` with E clamped to [0.25, 1]. Twin of
    /// `candela::microfacet::energy_compensation`.
    pub fn energy_compensation(f0: DVec3, albedo: f64) -> DVec3 {
        let e = albedo.clamp(0.25, 1.0);
        DVec3::ONE + f0 * (1.0 / e - 1.0)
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

    use glam::Vec3;

    use crate::accuracy::order::{clamp, div_by_max, select, sqrt_of_max};
    use crate::accuracy::{BVec3, Bounded};
    use crate::reference::{
        MICROFACET_MIN_DENOMINATOR, MIN_NORMAL, MIN_PERCEPTUAL_ROUGHNESS, SPECULAR_ALBEDO_FIT,
    };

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
        distribution_ggx_bounded(Bounded::input(n_dot_h), Bounded::input(roughness))
    }

    /// [`distribution_ggx`] of computed arguments.
    pub(crate) fn distribution_ggx_bounded(n_dot_h: Bounded, roughness: Bounded) -> Bounded {
        let c = clamp(n_dot_h, 0.0, 1.0);
        let a = clamp(roughness, 0.0, 1.0);
        if a.value == 0.0 && a.error == 0.0 {
            return Bounded::exact(0.0);
        }
        let ca = c * a;
        let denominator = (Bounded::exact(1.0) - c * c) + ca * ca;
        let k = div_by_max(a, denominator, MICROFACET_MIN_DENOMINATOR);
        k * k * Bounded::constant(FRAC_1_PI)
    }

    /// `distribution_ggx_cross(n, h, alpha)`: n.h (dot γ(3)) and its clamp; `|n x h|^2` (each
    /// component two products and a difference, then a dot, u each), the select covering 1 where
    /// the sign of n.h is within its error; then as [`distribution_ggx`].
    pub fn distribution_ggx_cross(normal: Vec3, h: Vec3, roughness: f32) -> Bounded {
        distribution_ggx_cross_bounded(
            BVec3::input(normal),
            BVec3::input(h),
            Bounded::input(roughness),
        )
    }

    /// [`distribution_ggx_cross`] of computed arguments.
    pub(crate) fn distribution_ggx_cross_bounded(
        normal: BVec3,
        h: BVec3,
        roughness: Bounded,
    ) -> Bounded {
        let n_dot_h = normal.dot(h);
        let c = clamp(n_dot_h, 0.0, 1.0);
        let n_cross_h = normal.cross(h);
        let sin2 = if n_dot_h.value > 0.0 {
            select(
                n_cross_h.dot(n_cross_h),
                Bounded::exact(1.0),
                n_dot_h.lo() <= 0.0,
            )
        } else {
            select(
                Bounded::exact(1.0),
                n_cross_h.dot(n_cross_h),
                n_dot_h.hi() > 0.0,
            )
        };
        let a = clamp(roughness, 0.0, 1.0);
        if a.value == 0.0 && a.error == 0.0 {
            return Bounded::exact(0.0);
        }
        let ca = c * a;
        let k = div_by_max(a, sin2 + ca * ca, MICROFACET_MIN_DENOMINATOR);
        k * k * Bounded::constant(FRAC_1_PI)
    }

    /// `visibility_smith_ggx_separable(n.v, n.l, alpha)`: the clamps exact; `a2` and `1 - a2`
    /// u each; each factor's square root as [`visibility_smith_ggx`]'s and its sum with the
    /// cosine u; the product u; `1 / max(., 2^-40)` 2.5 ULP.
    pub fn visibility_smith_ggx_separable(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> Bounded {
        let nv = clamp(Bounded::input(n_dot_v), 0.0, 1.0);
        let nl = clamp(Bounded::input(n_dot_l), 0.0, 1.0);
        let a = clamp(Bounded::input(roughness), 0.0, 1.0);
        let a2 = a * a;
        let one_minus_a2 = Bounded::exact(1.0) - a2;
        let g = |c: Bounded| c + sqrt_of_max(c * c * one_minus_a2 + a2, MIN_NORMAL);
        div_by_max(
            Bounded::exact(1.0),
            g(nv) * g(nl),
            MICROFACET_MIN_DENOMINATOR,
        )
    }

    /// `visibility_hammon(n.v, n.l, alpha)`: the clamps exact; `2 n.l n.v` (the doubling exact)
    /// and `n.l + n.v` u each; `mix` as `x (1 - a) + y a`, u a step; `0.5 / max(., 2^-40)`
    /// 2.5 ULP.
    pub fn visibility_hammon(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> Bounded {
        let nv = clamp(Bounded::input(n_dot_v), 0.0, 1.0);
        let nl = clamp(Bounded::input(n_dot_l), 0.0, 1.0);
        let a = clamp(Bounded::input(roughness), 0.0, 1.0);
        let product = Bounded::exact(2.0) * nl * nv;
        let mixed = product * (Bounded::exact(1.0) - a) + (nl + nv) * a;
        div_by_max(Bounded::exact(0.5), mixed, MICROFACET_MIN_DENOMINATOR)
    }

    /// `specular_albedo(n.v, alpha)`: the clamps exact (the smallest alpha is the product of two
    /// f32 0.045s, rounded: its own u); `0.5 a` exact and the sum u, `t` 2.5 ULP; each cubic by
    /// Horner's rule (a product and a sum a step, u each, the coefficients exact f32 values);
    /// the products and differences u each; the final clamp exact.
    pub fn specular_albedo(n_dot_v: f32, roughness: f32) -> Bounded {
        specular_albedo_bounded(Bounded::input(n_dot_v), Bounded::input(roughness))
    }

    /// [`specular_albedo`] of computed arguments.
    pub(crate) fn specular_albedo_bounded(n_dot_v: Bounded, roughness: Bounded) -> Bounded {
        let mu = clamp(n_dot_v, 0.0, 1.0);
        let min = f64::from(0.045f32 * 0.045f32);
        let a = clamp(roughness, min, 1.0);
        let t = mu / (mu + Bounded::exact(0.5) * a);
        let c = SPECULAR_ALBEDO_FIT.map(|k| Bounded::exact(f64::from(k)));
        let cubic = |k: &[Bounded], x: Bounded| k[0] + x * (k[1] + x * (k[2] + x * k[3]));
        let one = Bounded::exact(1.0);
        let bump = t * (one - t) * cubic(&c[0..4], t);
        let (c1, c2, c3) = (
            cubic(&c[4..8], mu),
            cubic(&c[8..12], mu),
            cubic(&c[12..16], mu),
        );
        let rough = t * a * (c1 + a * (c2 + a * c3));
        clamp(one - bump - rough, 0.25, 1.0)
    }

    /// `energy_compensation(f0, E)`: the clamp exact, `1 / e` 2.5 ULP, then per channel `mix`'s
    /// inherited `1 (1 - f0) + (1 / e) f0`: the difference, the products and the sum u each.
    pub fn energy_compensation(f0: Vec3, albedo: f32) -> BVec3 {
        energy_compensation_bounded(BVec3::input(f0), Bounded::input(albedo))
    }

    /// [`energy_compensation`] of computed arguments.
    pub(crate) fn energy_compensation_bounded(f0: BVec3, albedo: Bounded) -> BVec3 {
        let one = Bounded::exact(1.0);
        let e = clamp(albedo, 0.25, 1.0);
        let inverse = one / e;
        f0.map(|f| one * (one - f) + inverse * f)
    }

    /// `visibility_smith_ggx(n.v, n.l, alpha)`: the clamps exact; `a2 = a a` and `1 - a2`
    /// rounded; each `c c (1 - a2) + a2` two products and a sum (u each), its square root by
    /// `1 / inverseSqrt` (2 ULP, then 2.5 ULP) over every argument the max allows; the products
    /// with the other cosine and their sum u each; `0.5 / max(., 2^-40)` 2.5 ULP.
    pub fn visibility_smith_ggx(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> Bounded {
        visibility_smith_ggx_bounded(
            Bounded::input(n_dot_v),
            Bounded::input(n_dot_l),
            Bounded::input(roughness),
        )
    }

    /// [`visibility_smith_ggx`] of computed arguments.
    pub(crate) fn visibility_smith_ggx_bounded(
        n_dot_v: Bounded,
        n_dot_l: Bounded,
        roughness: Bounded,
    ) -> Bounded {
        let nv = clamp(n_dot_v, 0.0, 1.0);
        let nl = clamp(n_dot_l, 0.0, 1.0);
        let a = clamp(roughness, 0.0, 1.0);
        let a2 = a * a;
        let one_minus_a2 = Bounded::exact(1.0) - a2;
        let lambda = |c: Bounded| sqrt_of_max(c * c * one_minus_a2 + a2, MIN_NORMAL);
        let denominator = nl * lambda(nv) + nv * lambda(nl);
        div_by_max(Bounded::exact(0.5), denominator, MICROFACET_MIN_DENOMINATOR)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::microfacet`: roughness_from_perceptual, distribution_ggx,
    //! distribution_ggx_cross, visibility_smith_ggx and its separable and Hammon forms,
    //! specular_albedo, energy_compensation.

    use glam::Vec3;
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::verify::cases::{one, one_scaled, three_scaled};
    use crate::verify::sample::{
        STRESS_COSINES, STRESS_ROUGHNESS, color, cosine, log_uniform, roughness, stress_pairs,
        uniform, unit,
    };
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
                stress: cosine_roughness_stress,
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
                function: "candela::microfacet::distribution_ggx_cross",
                domain: "unit n, h within 1e-6..1.5 rad of n (a quarter within 1e-3), alpha = p^2 for p in [0.045, 1]",
                rule: "dot γ(3), cross and its squared length u each, select covering both sides where n.h's sign is uncertain, then distribution_ggx's",
                sample: |rng, _| {
                    let n = unit(rng);
                    let angle = if rng.random_bool(0.25) {
                        log_uniform(rng, 1e-6, 1e-3)
                    } else {
                        log_uniform(rng, 1e-6, 1.5)
                    };
                    (n, tilted(rng, n, angle), roughness(rng))
                },
                edges: || {
                    let (s, c) = (0.6f32, 0.8f32);
                    let mut edges = Vec::new();
                    for h in [Vec3::Z, Vec3::new(0.0, s, c), Vec3::X, Vec3::NEG_Z, Vec3::ZERO] {
                        for a in [0.0, 0.002025, 0.25, 1.0] {
                            edges.push((Vec3::Z, h, a));
                            edges.push((Vec3::ZERO, h, a));
                        }
                    }
                    edges
                },
                stress: || {
                    let mut stress = Vec::new();
                    for (n, h) in stress_pairs() {
                        for a in STRESS_ROUGHNESS {
                            stress.push((n, h, a));
                        }
                    }
                    stress
                },
                check: |(n, h, a), g, _| {
                    one_scaled(
                        g,
                        reference::distribution_ggx_cross(n.as_dvec3(), h.as_dvec3(), f64::from(a)),
                        accuracy::distribution_ggx_cross(n, h, a),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::visibility_smith_ggx_separable",
                domain: "n.v and n.l in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "products and sums u, sqrt as 1 / inverseSqrt (2 then 2.5 ULP), quotient 2.5 ULP over the floored denominator",
                sample: |rng, _| (cosine(rng), cosine(rng), roughness(rng)),
                edges: visibility_edges,
                stress: visibility_stress,
                check: |(v, l, a), g, _| {
                    one_scaled(
                        g,
                        reference::visibility_smith_ggx_separable(f64::from(v), f64::from(l), f64::from(a)),
                        accuracy::visibility_smith_ggx_separable(v, l, a),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::visibility_hammon",
                domain: "n.v and n.l in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "products and sums u, mix as x (1 - a) + y a, quotient 2.5 ULP over the floored denominator",
                sample: |rng, _| (cosine(rng), cosine(rng), roughness(rng)),
                edges: visibility_edges,
                stress: visibility_stress,
                check: |(v, l, a), g, _| {
                    one_scaled(
                        g,
                        reference::visibility_hammon(f64::from(v), f64::from(l), f64::from(a)),
                        accuracy::visibility_hammon(v, l, a),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::specular_albedo",
                domain: "n.v in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "clamps exact, t 2.5 ULP, Horner's rule u a step, products and differences u",
                sample: |rng, _| (cosine(rng), roughness(rng)),
                edges: || {
                    let mut edges = Vec::new();
                    for c in [0.0, 0.002, 0.1, 0.5, 1.0] {
                        for a in [0.0, 0.002025, 0.25, 1.0] {
                            edges.push((c, a));
                        }
                    }
                    edges
                },
                stress: cosine_roughness_stress,
                check: |(c, a), g, _| {
                    one(
                        g,
                        reference::specular_albedo(f64::from(c), f64::from(a)),
                        accuracy::specular_albedo(c, a),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::energy_compensation",
                domain: "f0 in [0, 1)^3, albedo in [0, 1.25)",
                rule: "clamp exact, 1 / e 2.5 ULP, mix as 1 (1 - f0) + (1 / e) f0: difference, products and sum u",
                sample: |rng, _| (color(rng, 0.0, 1.0), uniform(rng, 0.0, 1.25)),
                edges: || {
                    let mut edges = Vec::new();
                    for f0 in [Vec3::ZERO, Vec3::splat(0.04), Vec3::ONE] {
                        for e in [0.0, 0.25, 0.307, 0.5, 1.0] {
                            edges.push((f0, e));
                        }
                    }
                    edges
                },
                stress: || {
                    let mut stress = Vec::new();
                    for f in [0.0, 1e-40, 1.0, -1.0, 1e20] {
                        for e in [1e-40, -1.0, 0.25, 2.0, 1e20, 3e38] {
                            stress.push((Vec3::splat(f), e));
                        }
                    }
                    stress
                },
                check: |(f0, e), g, _| {
                    three_scaled(
                        g,
                        reference::energy_compensation(f0.as_dvec3(), f64::from(e)),
                        accuracy::energy_compensation(f0, e),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::microfacet::visibility_smith_ggx",
                domain: "n.v and n.l in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "products and sums u, sqrt as 1 / inverseSqrt (2 then 2.5 ULP), quotient 2.5 ULP over the floored denominator",
                sample: |rng, _| (cosine(rng), cosine(rng), roughness(rng)),
                edges: visibility_edges,
                stress: visibility_stress,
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

    /// The visibility forms' edges: head-on, grazing on either side or both, and between, at
    /// roughness 0 (a mirror), the clamp's smallest, a quarter and 1.
    fn visibility_edges() -> Vec<(f32, f32, f32)> {
        let mut edges = Vec::new();
        for (v, l) in [(1.0, 1.0), (0.0, 1.0), (1.0, 0.0), (0.0, 0.0), (0.5, 0.25)] {
            for a in [0.0, 0.002025, 0.25, 1.0] {
                edges.push((v, l, a));
            }
        }
        edges
    }

    /// Every stress cosine at every stress roughness.
    fn cosine_roughness_stress() -> Vec<(f32, f32)> {
        STRESS_COSINES
            .iter()
            .flat_map(|&c| STRESS_ROUGHNESS.map(|a| (c, a)))
            .collect()
    }

    /// Every pair of stress cosines at every stress roughness.
    fn visibility_stress() -> Vec<(f32, f32, f32)> {
        let mut stress = Vec::new();
        for &v in &STRESS_COSINES {
            for &l in &STRESS_COSINES {
                for a in STRESS_ROUGHNESS {
                    stress.push((v, l, a));
                }
            }
        }
        stress
    }

    /// A unit vector `angle` radians from the unit vector `n`, about a random axis.
    fn tilted(rng: &mut StdRng, n: Vec3, angle: f64) -> Vec3 {
        let n = n.as_dvec3();
        let axis = n
            .cross(unit(rng).as_dvec3())
            .normalize_or(n.any_orthonormal_vector());
        (n * angle.cos() + axis * angle.sin()).normalize().as_vec3()
    }
}
