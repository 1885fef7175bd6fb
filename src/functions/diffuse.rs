//! `candela::diffuse` (`wgsl/diffuse.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// Lambert's cosine law, `max(dot(n, l), 0)`. Twin of `candela::diffuse::lambert`.
    pub fn lambert(normal: DVec3, light_dir: DVec3) -> f64 {
        normal.dot(light_dir).max(0.0)
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::{BVec3, Bounded};

    /// `lambert(normal, light_dir) = max(dot(n, l), 0)`: the dot product's `γ(3) Σ|n_i l_i|`; the
    /// max is exact and cannot increase the error.
    pub fn lambert(normal: Vec3, light_dir: Vec3) -> Bounded {
        lambert_bounded(BVec3::input(normal), BVec3::input(light_dir))
    }

    pub(crate) fn lambert_bounded(normal: BVec3, light_dir: BVec3) -> Bounded {
        normal.dot(light_dir).max_const(0.0)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::diffuse`: lambert.

    use glam::Vec3;

    use crate::verify::cases::one;
    use crate::verify::sample::{stress_pairs, unit};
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
        ]
    }

    fn stress_lambert() -> Vec<(Vec3, Vec3)> {
        let mut out = stress_pairs();
        out.push((Vec3::ZERO, Vec3::ZERO));
        out
    }
}
