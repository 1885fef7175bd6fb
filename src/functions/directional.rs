//! `candela::directional` (`wgsl/directional.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::DDirectionalLight;
    use glam::{DVec3, DVec4};

    use crate::defs::Lobe;
    use crate::functions::light::twin::shade_from_with;
    use crate::reference::{DMaterial, normalize_or_zero};

    impl DDirectionalLight {
        pub(crate) fn intensities(&self) -> [DVec3; 3] {
            [self.ambient, self.diffuse, self.specular]
        }
    }

    /// `(normalize_or_zero(-direction), 1)`. Twin of `candela::directional::directional_incidence`.
    pub fn directional_incidence(light: DDirectionalLight) -> DVec4 {
        normalize_or_zero(-light.direction).extend(1.0)
    }

    /// `shade_from` with the light's intensities from its direction. Twin of
    /// `candela::directional::directional_light` without defs.
    pub fn directional_light(
        material: DMaterial,
        light: DDirectionalLight,
        normal: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        directional_light_with(Lobe::Phong, material, light, normal, view_dir)
    }

    pub(crate) fn directional_light_with(
        lobe: Lobe,
        material: DMaterial,
        light: DDirectionalLight,
        normal: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let incidence = directional_incidence(light);
        incidence.w
            * shade_from_with(
                lobe,
                material,
                light.intensities(),
                normal,
                incidence.truncate(),
                view_dir,
            )
    }
}

pub mod bound {
    use crate::defs::Lobe;
    use glam::Vec3;

    use crate::Material;
    use crate::accuracy::{BVec3, Bounded};
    use crate::defs::NumericRange;
    use crate::functions::light::bound::shade_from_bounded;
    use crate::functions::vector::bound::normalize_zero_bounded;
    use crate::layout::DirectionalLight;

    /// `directional_incidence(light)`: normalize's rule for `-direction`; the strength 1 is exact.
    /// As `[x, y, z, w]`.
    pub fn directional_incidence(light: &DirectionalLight, range: NumericRange) -> [Bounded; 4] {
        let (dir, w) = directional_incidence_bounded(light, range);
        [dir.0[0], dir.0[1], dir.0[2], w]
    }

    pub(crate) fn directional_incidence_bounded(
        light: &DirectionalLight,
        range: NumericRange,
    ) -> (BVec3, Bounded) {
        let direction = -BVec3::input(light.direction);
        (
            normalize_zero_bounded(direction, range),
            Bounded::exact(1.0),
        )
    }

    /// `directional_light(material, light, n, v)`: the incidence, [`crate::accuracy::shade_from`] and its
    /// product with the strength.
    pub fn directional_light(
        material: &Material,
        light: &DirectionalLight,
        normal: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        directional_light_bounded(
            Lobe::Phong,
            material,
            light,
            BVec3::input(normal),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn directional_light_bounded(
        lobe: Lobe,
        material: &Material,
        light: &DirectionalLight,
        normal: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        let (dir, w) = directional_incidence_bounded(light, range);
        let intensities = [light.ambient, light.diffuse, light.specular].map(BVec3::input);
        shade_from_bounded(lobe, material, intensities, normal, dir, view_dir, range).scale(w)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::directional`: directional_incidence, directional_light.

    use glam::Vec3;
    use rand::Rng;

    use crate::functions::light::cases::{coral, near_mirror};
    use crate::layout::DirectionalLight;
    use crate::verify::cases::{NORMALIZE, four_scaled, three_scaled};
    use crate::verify::sample::{
        STRESS_SHININESS, directional_light, material, stress_pairs, stress_vectors, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{Material, accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::directional::directional_incidence",
            domain: "directions of length 0.1..10, stress directions 0 to 3e38",
            rule: NORMALIZE,
            sample: |rng, _| (directional_light(rng),),
            edges: || {
                [Vec3::new(-0.2, -1.0, -0.3), Vec3::ZERO, Vec3::NEG_Y]
                    .map(|d| (with_direction(d),))
                    .to_vec()
            },
            stress: || {
                stress_vectors()
                    .into_iter()
                    .map(|d| (with_direction(d),))
                    .collect()
            },
            check: |(light,), g, range| {
                four_scaled(
                    g,
                    reference::directional_incidence(light.into()),
                    accuracy::directional_incidence(&light, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::directional::directional_light",
            domain: "colours in [0, 1), intensities in [-1, 1), unit n and v (half near the mirror direction), directions of length 0.1..10",
            rule: "normalize's rule for the direction, then shade_from's",
            sample: |rng, _| {
                let m = material(rng);
                let light = directional_light(rng);
                let n = if rng.random_bool(0.02) {
                    Vec3::ZERO
                } else {
                    unit(rng)
                };
                let l = -light.direction.normalize();
                let v = near_mirror(rng, n, l);
                args(&m, &light, n, v)
            },
            edges: || {
                let (m, z) = (coral(), Vec3::Z);
                let sun = with_direction(Vec3::new(-0.2, -1.0, -0.3));
                vec![
                    args(&m, &sun, Vec3::Y, z),
                    args(&m, &with_direction(Vec3::ZERO), z, z),
                    args(&m, &with_direction(-z), z, z),
                    args(&m, &with_direction(z), z, z),
                    args(&m, &sun, Vec3::ZERO, z),
                    args(&m, &sun, Vec3::Y, Vec3::ZERO),
                ]
            },
            stress: || {
                let mut out = Vec::new();
                for (n, l) in stress_pairs() {
                    let light = with_direction(-l);
                    for v in [n, l, -l, Vec3::ZERO] {
                        for s in STRESS_SHININESS {
                            let m = Material {
                                shininess: s,
                                ..coral()
                            };
                            out.push(args(&m, &light, n, v));
                        }
                    }
                }
                for d in stress_vectors() {
                    out.push(args(&coral(), &with_direction(d), Vec3::Y, Vec3::Z));
                }
                out
            },
            check: |(m, light, n, v), g, range| {
                three_scaled(
                    g,
                    reference::directional_light(
                        m.into(),
                        light.into(),
                        n.as_dvec3(),
                        v.as_dvec3(),
                    ),
                    accuracy::directional_light(&m, &light, n, v, range),
                )
            },
        }.case(),
    ]
    }

    /// A white light (0.2, 0.5, 1) shining along `direction`.
    pub(crate) fn with_direction(direction: Vec3) -> DirectionalLight {
        DirectionalLight {
            direction,
            ambient: [0.2; 3].into(),
            diffuse: [0.5; 3].into(),
            specular: [1.0; 3].into(),
        }
    }

    fn args(
        m: &Material,
        light: &DirectionalLight,
        n: Vec3,
        v: Vec3,
    ) -> (Material, DirectionalLight, Vec3, Vec3) {
        (*m, *light, n, v)
    }
}
