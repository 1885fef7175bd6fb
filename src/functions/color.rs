//! `candela::color` (`wgsl/color.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    /// The perceived colour, `light * surface` per channel. Twin of `candela::color::reflected`.
    pub fn reflected(light: DVec3, surface: DVec3) -> DVec3 {
        light * surface
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::BVec3;

    /// `reflected(light, surface)`: one rounded product per channel.
    pub fn reflected(light: Vec3, surface: Vec3) -> BVec3 {
        BVec3::input(light).zip(BVec3::input(surface), |a, b| a * b)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::color`: reflected.

    use glam::Vec3;

    use crate::verify::cases::three;
    use crate::verify::sample::color;
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::color::reflected",
                domain: "light in [-1, 2), surface in [0, 1)",
                rule: "* correctly rounded",
                sample: |rng, _| (color(rng, -1.0, 2.0), color(rng, 0.0, 1.0)),
                edges: || {
                    let coral = Vec3::new(1.0, 0.5, 0.31);
                    vec![
                        (Vec3::ONE, coral),
                        (Vec3::Y, coral),
                        (Vec3::new(0.33, 0.42, 0.18), coral),
                    ]
                },
                stress: stress_two_colors,
                check: |(light, surface), g, _| {
                    three(
                        g,
                        reference::reflected(light.as_dvec3(), surface.as_dvec3()),
                        accuracy::reflected(light, surface),
                    )
                },
            }
            .case(),
        ]
    }

    fn stress_two_colors() -> Vec<(Vec3, Vec3)> {
        let surfaces = [Vec3::new(1.0, 0.5, 0.31), Vec3::ZERO, Vec3::ONE];
        let lights = [
            Vec3::new(-1.0, 0.5, -0.2),
            Vec3::new(1e20, -1e20, 1e-20),
            Vec3::new(1e-40, 0.0, 3e38),
        ];
        // Surfaces reflect at most all of the light: the products stay within f32's range.
        lights
            .iter()
            .flat_map(|&l| surfaces.iter().map(move |&s| (l, s)))
            .collect()
    }
}
