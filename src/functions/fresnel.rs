//! `candela::fresnel` (`wgsl/fresnel.wgsl`) on the Rust side: the f64 twin of each of its
//! functions ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// Schlick's Fresnel, `f0 + (f90 - f0) (1 - v.h)^5` with v.h clamped to [0, 1]. Twin of
    /// `candela::fresnel::fresnel_schlick`.
    pub fn fresnel_schlick(f0: DVec3, f90: f64, v_dot_h: f64) -> DVec3 {
        let m = 1.0 - v_dot_h.clamp(0.0, 1.0);
        f0 + (DVec3::splat(f90) - f0) * m.powi(5)
    }

    /// The exact unpolarized dielectric Fresnel, with `c = min(|cos_theta|, 1)`, eta clamped to
    /// [2^-20, 2^20], `g = sqrt(max(eta^2 - 1 + c^2, 2^-126))`:
    /// `1/2 ((g - c) / (g + c))^2 (1 + ((c (g + c) - 1) / (c (g - c) + 1))^2)`, and 1 under total
    /// internal reflection (`eta^2 - 1 + c^2 <= 0`). Twin of `candela::fresnel::fresnel_dielectric`.
    pub fn fresnel_dielectric(cos_theta: f64, eta: f64) -> f64 {
        let c = cos_theta.abs().min(1.0);
        let n = eta.clamp(MIN_ETA, MAX_ETA);
        let g2 = n * n - 1.0 + c * c;
        if g2 <= 0.0 {
            return 1.0;
        }
        let g = g2.max(crate::reference::MIN_NORMAL).sqrt();
        let a = (g - c) / (g + c);
        let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
        0.5 * a * a * (1.0 + b * b)
    }

    /// The smallest relative index `fresnel_dielectric` takes, 2^-20.
    pub const MIN_ETA: f64 = 1.0 / 1_048_576.0;
    /// The largest relative index `fresnel_dielectric` takes, 2^20.
    pub const MAX_ETA: f64 = 1_048_576.0;
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::order::{clamp, select, sqrt_of_max};
    use crate::accuracy::{BVec3, Bounded, sum};
    use crate::reference::{MAX_ETA, MIN_ETA, MIN_NORMAL};

    /// `fresnel_schlick(f0, f90, v.h)`: the clamp exact; `1 - v.h`, two squarings and a
    /// product (u each); per channel `f90 - f0`, its product with the power and the sum u
    /// each.
    pub fn fresnel_schlick(f0: Vec3, f90: f32, v_dot_h: f32) -> BVec3 {
        fresnel_schlick_bounded(
            BVec3::input(f0),
            Bounded::input(f90),
            Bounded::input(v_dot_h),
        )
    }

    /// [`fresnel_schlick`] of computed arguments.
    pub(crate) fn fresnel_schlick_bounded(f0: BVec3, f90: Bounded, v_dot_h: Bounded) -> BVec3 {
        let m = Bounded::exact(1.0) - clamp(v_dot_h, 0.0, 1.0);
        let m2 = m * m;
        let m5 = m2 * m2 * m;
        f0.map(|f0| f0 + (f90 - f0) * m5)
    }

    /// `fresnel_dielectric(cos_theta, eta)`: the clamps exact; `eta^2 - 1 + c^2` two products
    /// and a sum of three (γ(2)); g by sqrt's rule (1 / inverseSqrt) over every argument the max
    /// allows; the two quotients' sums, differences and products u each and the quotients
    /// 2.5 ULP; then three products and a sum. Where the sign of `eta^2 - 1 + c^2` is within its
    /// error, the select may take either side.
    pub fn fresnel_dielectric(cos_theta: f32, eta: f32) -> Bounded {
        let c = clamp(Bounded::input(cos_theta.abs()), 0.0, 1.0);
        let n = clamp(Bounded::input(eta), MIN_ETA, MAX_ETA);
        let g2 = sum(&[n * n, Bounded::exact(-1.0), c * c]);
        let g = sqrt_of_max(g2, MIN_NORMAL);
        let a = (g - c) / (g + c);
        let b = (c * (g + c) - Bounded::exact(1.0)) / (c * (g - c) + Bounded::exact(1.0));
        let reflected = Bounded::exact(0.5) * a * a * (Bounded::exact(1.0) + b * b);
        let total = Bounded::exact(1.0);
        let uncertain = g2.lo() <= 0.0 && g2.hi() > 0.0;
        if g2.value <= 0.0 {
            select(total, reflected, uncertain)
        } else {
            select(reflected, total, uncertain)
        }
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::fresnel`: fresnel_schlick, fresnel_dielectric.

    use glam::Vec3;
    use rand::Rng;

    use crate::verify::cases::{one, three_scaled};
    use crate::verify::sample::{STRESS_COSINES, color, cosine, log_uniform, uniform};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::fresnel::fresnel_schlick",
                domain: "f0 in [0, 1) per channel, f90 in [0, 1), v.h in [0, 1] (a quarter near each end)",
                rule: "1 - v.h, two squarings, a product, then f90 - f0, a product and a sum, u each",
                sample: |rng, _| (color(rng, 0.0, 1.0), uniform(rng, 0.0, 1.0), cosine(rng)),
                edges: || {
                    let (dielectric, gold) = (Vec3::splat(0.04), Vec3::new(1.0, 0.782, 0.344));
                    let mut edges = Vec::new();
                    for f0 in [Vec3::ZERO, dielectric, gold, Vec3::ONE] {
                        for (f90, vh) in [(1.0, 1.0), (1.0, 0.0), (1.0, 0.5), (0.0, 0.0)] {
                            edges.push((f0, f90, vh));
                        }
                    }
                    edges
                },
                stress: || {
                    let f0s = [Vec3::ZERO, Vec3::ONE, Vec3::new(1e-40, 1e20, -1.0)];
                    let mut stress = Vec::new();
                    for f0 in f0s {
                        for f90 in [0.0, 1.0, 1e-40, -1.0, 1e20] {
                            for vh in STRESS_COSINES {
                                stress.push((f0, f90, vh));
                            }
                        }
                    }
                    stress
                },
                check: |(f0, f90, vh), g, _| {
                    three_scaled(
                        g,
                        reference::fresnel_schlick(f0.as_dvec3(), f64::from(f90), f64::from(vh)),
                        accuracy::fresnel_schlick(f0, f90, vh),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::fresnel::fresnel_dielectric",
                domain: "cos_theta in [-1, 1] (a quarter near 0 and 1 each), eta log-uniform in [1/3, 3] (total internal reflection below 1)",
                rule: "eta^2 - 1 + c^2 γ(2), sqrt as 1 / inverseSqrt, sums, products u and quotients 2.5 ULP; the select either way where the sign is within the error",
                sample: |rng, _| {
                    let c = cosine(rng);
                    let sign = if rng.random_bool(0.25) { -1.0 } else { 1.0 };
                    (sign * c, log_uniform(rng, 1.0 / 3.0, 3.0) as f32)
                },
                edges: || {
                    vec![
                        (1.0, 1.5),
                        (0.0, 1.5),
                        (0.5, 1.0),
                        (0.5, 0.5),
                        (1.0, 1.0 / 1.5),
                        (-0.8, 1.33),
                        (0.2, 0.9),
                    ]
                },
                stress: || {
                    let cosines = [0.0, 1e-40, 1e-20, 0.5, 1.0, -1.0, 2.0, 1e20];
                    let etas = [0.0, -1.0, 1e-40, 1e-7, 0.5, 1.0, 1.5, 1e7, 1e20];
                    cosines
                        .iter()
                        .flat_map(|&c| etas.map(|n| (c, n)))
                        .collect()
                },
                check: |(c, n), g, _| {
                    one(
                        g,
                        reference::fresnel_dielectric(f64::from(c), f64::from(n)),
                        accuracy::fresnel_dielectric(c, n),
                    )
                },
            }
            .case(),
        ]
    }
}
