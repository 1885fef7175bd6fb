//! `candela::diffuse` (`wgsl/diffuse.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// Lambert's cosine law, `max(dot(n, l), 0)`. Twin of `candela::diffuse::lambert`.
    pub fn lambert(normal: DVec3, light_dir: DVec3) -> f64 {
        normal.dot(light_dir).max(0.0)
    }

    /// Burley's diffuse BRDF, `(1 + (f90 - 1) (1 - n.l)^5) (1 + (f90 - 1) (1 - n.v)^5) / pi` with
    /// `f90 = 0.5 + 2 alpha (l.h)^2` and every input clamped to [0, 1]. Twin of
    /// `candela::diffuse::burley`.
    pub fn burley(n_dot_v: f64, n_dot_l: f64, l_dot_h: f64, roughness: f64) -> f64 {
        let [nv, nl, lh, a] = [n_dot_v, n_dot_l, l_dot_h, roughness].map(|x| x.clamp(0.0, 1.0));
        let f90 = 0.5 + 2.0 * a * lh * lh;
        let scatter = |c: f64| 1.0 + (f90 - 1.0) * (1.0 - c).powi(5);
        scatter(nl) * scatter(nv) / std::f64::consts::PI
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::order::clamp;
    use crate::accuracy::{BVec3, Bounded};

    /// `lambert(normal, light_dir) = max(dot(n, l), 0)`: the dot product's `γ(3) Σ|n_i l_i|`; the
    /// max is exact and cannot increase the error.
    pub fn lambert(normal: Vec3, light_dir: Vec3) -> Bounded {
        lambert_bounded(BVec3::input(normal), BVec3::input(light_dir))
    }

    pub(crate) fn lambert_bounded(normal: BVec3, light_dir: BVec3) -> Bounded {
        normal.dot(light_dir).max_const(0.0)
    }

    /// `burley(n.v, n.l, l.h, alpha)`: the clamps exact; `2 a (l.h)^2 - 0.5` three products and
    /// a difference, each `(1 - c)^5` a difference, two squarings and a product, each factor a
    /// product and a sum, and the final two products and the constant's rounding: u each.
    pub fn burley(n_dot_v: f32, n_dot_l: f32, l_dot_h: f32, roughness: f32) -> Bounded {
        let [nv, nl, lh, a] = [n_dot_v, n_dot_l, l_dot_h, roughness].map(Bounded::input);
        burley_bounded(nv, nl, lh, a)
    }

    /// [`burley`] of computed arguments.
    pub(crate) fn burley_bounded(
        n_dot_v: Bounded,
        n_dot_l: Bounded,
        l_dot_h: Bounded,
        roughness: Bounded,
    ) -> Bounded {
        let [nv, nl, lh, a] = [n_dot_v, n_dot_l, l_dot_h, roughness].map(|x| clamp(x, 0.0, 1.0));
        let f90_minus_1 = Bounded::exact(2.0) * a * lh * lh - Bounded::exact(0.5);
        let scatter = |c: Bounded| {
            let m = Bounded::exact(1.0) - c;
            let m2 = m * m;
            Bounded::exact(1.0) + f90_minus_1 * (m2 * m2 * m)
        };
        scatter(nl) * scatter(nv) * Bounded::constant(std::f64::consts::FRAC_1_PI)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::diffuse`: lambert, burley.

    use glam::Vec3;

    use crate::verify::cases::one;
    use crate::verify::sample::{
        STRESS_COSINES, STRESS_ROUGHNESS, cosine, roughness, stress_pairs, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::diffuse::lambert",
                domain: "unit normal and light direction",
                rule: "dot γ(3) Σ|n_i l_i|; max exact",
                sample: |rng, _| (unit(rng), unit(rng)),
                edges: || {
                    vec![
                        (Vec3::Z, Vec3::Z),
                        (Vec3::Z, Vec3::NEG_Z),
                        (Vec3::Z, Vec3::X),
                        (Vec3::Z, Vec3::new(0.0, 0.6, 0.8)),
                    ]
                },
                stress: stress_lambert,
                check: |(n, l), g, _| {
                    one(
                        g,
                        reference::lambert(n.as_dvec3(), l.as_dvec3()),
                        accuracy::lambert(n, l),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::diffuse::burley",
                domain: "n.v, n.l and l.h in [0, 1] (a quarter near each end), alpha = p^2 for p in [0.045, 1]",
                rule: "f90 - 1, the two fifth powers (two squarings and a product), the factors and their product, u each; 1/pi rounded",
                sample: |rng, _| (cosine(rng), cosine(rng), cosine(rng), roughness(rng)),
                edges: || {
                    let mut edges = Vec::new();
                    for (v, l, h) in [(1.0, 1.0, 1.0), (0.0, 0.0, 0.0), (0.0, 1.0, 0.5), (0.5, 0.5, 1.0)] {
                        for a in [0.0, 0.002025, 0.25, 1.0] {
                            edges.push((v, l, h, a));
                        }
                    }
                    edges
                },
                stress: || {
                    let mut stress = Vec::new();
                    for &v in &STRESS_COSINES {
                        for &l in &[0.0, 1e-20, 0.5, 1.0, -1.0, 1e20] {
                            for &h in &[0.0, 0.5, 1.0, 2.0] {
                                for a in STRESS_ROUGHNESS {
                                    stress.push((v, l, h, a));
                                }
                            }
                        }
                    }
                    stress
                },
                check: |(v, l, h, a), g, _| {
                    one(
                        g,
                        reference::burley(f64::from(v), f64::from(l), f64::from(h), f64::from(a)),
                        accuracy::burley(v, l, h, a),
                    )
                },
            }
            .case(),
        ]
    }

    fn stress_lambert() -> Vec<(Vec3, Vec3)> {
        let mut out = stress_pairs();
        out.push((Vec3::ZERO, Vec3::ZERO));
        out
    }
}
