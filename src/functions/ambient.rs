//! `candela::ambient` (`wgsl/ambient.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// `ambientStrength * lightColor`. Twin of `candela::ambient::ambient`.
    pub fn ambient(strength: f64, light_color: DVec3) -> DVec3 {
        strength * light_color
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::{BVec3, Bounded};

    /// `ambient(strength, light_color)`: one rounded product per channel.
    pub fn ambient(strength: f32, light_color: Vec3) -> BVec3 {
        BVec3::input(light_color).scale(Bounded::input(strength))
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::ambient`: ambient.

    use glam::Vec3;

    use crate::verify::cases::three;
    use crate::verify::sample::{STRESS_SCALES, color, uniform};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::ambient::ambient",
                domain: "strength in [0, 1), light colour in [-1, 2)",
                rule: "* correctly rounded",
                sample: |rng, _| (uniform(rng, 0.0, 1.0), color(rng, -1.0, 2.0)),
                edges: || vec![(0.1, Vec3::ONE), (0.0, Vec3::new(1.0, 0.5, 0.31))],
                stress: stress_ambient,
                check: |(strength, light), g, _| {
                    three(
                        g,
                        reference::ambient(f64::from(strength), light.as_dvec3()),
                        accuracy::ambient(strength, light),
                    )
                },
            }
            .case(),
        ]
    }

    fn stress_ambient() -> Vec<(f32, Vec3)> {
        // Strengths and colours whose products stay within f32's range (beyond it any product
        // overflows).
        let colors = [
            Vec3::new(-1.0, 0.5, -0.2),
            Vec3::ONE,
            Vec3::new(1e-20, -1e-20, 0.0),
        ];
        STRESS_SCALES
            .iter()
            .flat_map(|&s| colors.iter().flat_map(move |&c| [(s, c), (-s, c)]))
            .collect()
    }
}
