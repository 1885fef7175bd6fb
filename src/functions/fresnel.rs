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
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::order::clamp;
    use crate::accuracy::{BVec3, Bounded};

    /// `fresnel_schlick(f0, f90, v.h)`: the clamp exact; `1 - v.h`, two squarings and a
    /// product (u each); per channel `f90 - f0`, its product with the power and the sum u
    /// each.
    pub fn fresnel_schlick(f0: Vec3, f90: f32, v_dot_h: f32) -> BVec3 {
        let m = Bounded::exact(1.0) - clamp(Bounded::input(v_dot_h), 0.0, 1.0);
        let m2 = m * m;
        let m5 = m2 * m2 * m;
        let f90 = Bounded::input(f90);
        BVec3::input(f0).map(|f0| f0 + (f90 - f0) * m5)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::fresnel`: fresnel_schlick.

    use glam::Vec3;

    use crate::verify::cases::three_scaled;
    use crate::verify::sample::{STRESS_COSINES, color, cosine, uniform};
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
        ]
    }
}
