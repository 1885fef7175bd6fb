//! `candela::point` (`wgsl/point.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::DPointLight;
    use glam::{DVec3, DVec4};

    use crate::defs::Lobe;
    use crate::functions::light::twin::shade_from_with;
    use crate::reference::{DMaterial, attenuation, normalize_or_zero, range_window};

    impl DPointLight {
        pub(crate) fn intensities(&self) -> [DVec3; 3] {
            [self.ambient, self.diffuse, self.specular]
        }
    }

    /// `(normalize_or_zero(p - frag), attenuation(k, d) * range_window(d, range))` with
    /// `d = |p - frag|`. Twin of `candela::point::point_incidence`.
    pub fn point_incidence(light: DPointLight, frag_pos: DVec3) -> DVec4 {
        let to_light = light.position - frag_pos;
        let d = to_light.length();
        let falloff = attenuation(light.attenuation, d) * range_window(d, light.range);
        normalize_or_zero(to_light).extend(falloff)
    }

    /// The falloff times `shade_from` with the light's intensities. Twin of
    /// `candela::point::point_light` without defs.
    pub fn point_light(
        material: DMaterial,
        light: DPointLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        point_light_with(Lobe::Phong, material, light, normal, frag_pos, view_dir)
    }

    pub(crate) fn point_light_with(
        lobe: Lobe,
        material: DMaterial,
        light: DPointLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let incidence = point_incidence(light, frag_pos);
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
    use crate::accuracy::{BVec3, Bounded, U, ULP, gamma};
    use crate::defs::NumericRange;
    use crate::functions::attenuation::bound::{attenuation_bounded, range_window_bounded};
    use crate::functions::light::bound::shade_from_bounded;
    use crate::functions::vector::bound::{ORDINARY_CLAMP, halved, normalize_zero_bounded};
    use crate::layout::PointLight;
    use crate::reference::MAX_DISTANCE;

    /// `point_incidence(light, frag)`: the halved difference (exact halving, a rounded
    /// subtraction), normalize's rule, `d = 2 dot(c, normalize(c))` (normalize's rule, γ(3)), then
    /// [`crate::accuracy::attenuation`] and [`crate::accuracy::range_window`] of that d and their product. Where no
    /// component of h can reach 2^42 the clamp leaves c = h; where one may, the true and the
    /// computed distance are both beyond 2^42, which attenuation's clamp settles d at exactly. As
    /// `[x, y, z, w]`.
    pub fn point_incidence(
        light: &PointLight,
        frag_pos: Vec3,
        range: NumericRange,
    ) -> [Bounded; 4] {
        let (dir, w) = point_incidence_bounded(light, BVec3::input(frag_pos), range);
        [dir.0[0], dir.0[1], dir.0[2], w]
    }

    pub(crate) fn point_incidence_bounded(
        light: &PointLight,
        frag_pos: BVec3,
        range: NumericRange,
    ) -> (BVec3, Bounded) {
        let position = BVec3::input(light.position);
        let (dir, distance) = match range {
            NumericRange::Ordinary => ordinary_incidence(position - frag_pos),
            NumericRange::Full => {
                let h = halved(position) - halved(frag_pos);
                let dir = normalize_zero_bounded(h, range);
                let may_clamp = h.0.iter().any(|c| c.value.abs() + c.error >= MAX_DISTANCE);
                // Unclamped, c is h, and normalize(c) the light's direction itself.
                let distance = if may_clamp {
                    Bounded::exact(MAX_DISTANCE)
                } else {
                    h.dot(dir) * 2.0
                };
                (dir, distance)
            }
        };
        let k = BVec3::input(light.attenuation);
        let falloff =
            attenuation_bounded(k, distance) * range_window_bounded(distance, light.range);
        (dir, falloff)
    }

    /// The ordinary path's direction and distance from the difference `c` (with its error):
    /// `w s` by normalize's rule, and `d = q s` with `q = dot(w, w)` and `s = inverseSqrt(max(q,
    /// 2^-126))`: `|c| (1 + γ(3))^(1/2) (1 + 2 ULP)(1 + u)`, and where q may fall below 2^-126 or its
    /// squares be flushed, within 2^-61 of it. Where a component may reach the clamp, both the true
    /// and the computed distance are past 2^42, where attenuation's clamp makes them equal.
    fn ordinary_incidence(c: BVec3) -> (BVec3, Bounded) {
        let dir = normalize_zero_bounded(c, NumericRange::Ordinary);
        if (c.value().abs() + c.error()).max_element() >= ORDINARY_CLAMP {
            return (dir, Bounded::exact(MAX_DISTANCE));
        }
        let length = c.value().length();
        let own = length * (gamma(3) / 2.0 + 2.0 * ULP + U);
        // sqrt(3 2^-126) from flushed squares, and 2^-63 from the max: below 2^-61 together.
        let tiny = 2.0f64.powi(-61);
        (
            dir,
            Bounded::exact(length).with_error(c.error_norm() + own + tiny),
        )
    }

    /// `point_light(material, light, n, frag, v)`: the incidence, [`crate::accuracy::shade_from`] and its
    /// product with the falloff.
    pub fn point_light(
        material: &Material,
        light: &PointLight,
        normal: Vec3,
        frag_pos: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        point_light_bounded(
            Lobe::Phong,
            material,
            light,
            BVec3::input(normal),
            BVec3::input(frag_pos),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn point_light_bounded(
        lobe: Lobe,
        material: &Material,
        light: &PointLight,
        normal: BVec3,
        frag_pos: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        let (dir, w) = point_incidence_bounded(light, frag_pos, range);
        let intensities = [light.ambient, light.diffuse, light.specular].map(BVec3::input);
        shade_from_bounded(lobe, material, intensities, normal, dir, view_dir, range).scale(w)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::point`: point_incidence, point_light.

    use glam::Vec3;
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::functions::light::cases::{coral, near_mirror};
    use crate::layout::PointLight;
    use crate::verify::cases::{four_scaled, three_scaled};
    use crate::verify::sample::{
        STRESS_SHININESS, log_uniform, material, point, point_light, stress_falloffs, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{Material, accuracy, reference};

    /// The rule of point_incidence, shared by the lights that use it.
    pub(crate) const INCIDENCE: &str = "the difference u (full range: of the halved points), normalize's rule, d = q s (γ(3)/2 + 2 ULP + u; full range: 2 dot, γ(3)), then attenuation's and range_window's rules and their product u";

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::point::point_incidence",
            domain: "lights and fragments in [-10, 10)^3 (some within 1e-6..1e-1 of the light), LearnOpenGL's falloffs, the inverse square with a range, random ones",
            rule: INCIDENCE,
            sample: |rng, _| {
                let (light, frag) = light_and_fragment(rng);
                incidence_args(&light, frag)
            },
            edges: || {
                edge_lights()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            stress: || {
                stress_lights()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            check: |(light, frag), g, range| {
                four_scaled(
                    g,
                    reference::point_incidence(light.into(), frag.as_dvec3()),
                    accuracy::point_incidence(&light, frag, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::point::point_light",
            domain: "as for point_incidence, colours in [0, 1), intensities in [-1, 1), unit n and v (half near the mirror direction)",
            rule: "point_incidence's rule, shade_from's, and their product u",
            sample: |rng, _| {
                let m = material(rng);
                let (light, frag) = light_and_fragment(rng);
                let n = unit(rng);
                let l = (light.position - frag).normalize_or_zero();
                args(&m, &light, n, frag, near_mirror(rng, n, l))
            },
            edges: || {
                edge_lights()
                    .into_iter()
                    .flat_map(|(light, frag)| {
                        [Vec3::Z, Vec3::ZERO, -Vec3::Z]
                            .map(|n| args(&coral(), &light, n, frag, Vec3::Z))
                    })
                    .collect()
            },
            stress: || {
                let mut out = Vec::new();
                for (i, (light, frag)) in stress_lights().into_iter().enumerate() {
                    let l = (light.position - frag).normalize_or_zero();
                    let n = if l == Vec3::ZERO { Vec3::Z } else { l };
                    let shininess = STRESS_SHININESS[i % STRESS_SHININESS.len()];
                    let m = Material {
                        shininess,
                        ..coral()
                    };
                    for v in [n, -l, Vec3::ZERO] {
                        out.push(args(&m, &light, n, frag, v));
                    }
                }
                out
            },
            check: |(m, light, n, frag, v), g, range| {
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::point_light(m.into(), light.into(), d(n), d(frag), d(v)),
                    accuracy::point_light(&m, &light, n, frag, v, range),
                )
            },
        }.case(),
    ]
    }

    /// A random point light and a fragment: anywhere in the box, or (one in ten) very near it.
    pub(crate) fn light_and_fragment(rng: &mut StdRng) -> (PointLight, Vec3) {
        let light = point_light(rng);
        let frag = if rng.random_bool(0.1) {
            light.position + unit(rng) * log_uniform(rng, 1e-6, 0.1) as f32
        } else {
            point(rng, 10.0)
        };
        (light, frag)
    }

    /// A white light (0.2, 0.5, 1) at `position` with the falloff `(k, range)`.
    pub(crate) fn at(position: Vec3, (k, range): ([f32; 3], f32)) -> PointLight {
        PointLight {
            position,
            range,
            attenuation: k.into(),
            ambient: [0.2; 3].into(),
            diffuse: [0.5; 3].into(),
            specular: [1.0; 3].into(),
        }
    }

    /// The light at the fragment, 1e20 away, with every coefficient 0, negative ones, a negative
    /// range, and the lecture's lamp.
    fn edge_lights() -> Vec<(PointLight, Vec3)> {
        let lamp = Vec3::new(1.2, 1.0, 2.0);
        let frag = Vec3::new(0.0, 0.0, 0.5);
        let lecture = ([1.0, 0.09, 0.032], 0.0);
        vec![
            (at(lamp, lecture), frag),
            (at(lamp, lecture), lamp),
            (at(lamp, ([0.0, 0.0, 1.0], 0.0)), lamp),
            (at(Vec3::new(1e20, 0.0, 0.0), lecture), frag),
            (
                at(Vec3::splat(1e20), ([0.0, 0.0, 1.0], 5.0)),
                Vec3::splat(-1e20),
            ),
            (at(lamp, ([0.0; 3], 0.0)), frag),
            (at(lamp, ([-1.0, -1.0, -1.0], 0.0)), frag),
            (at(lamp, ([1.0, 0.0, 0.0], -1.0)), frag),
            (at(lamp, ([0.0, 0.0, 1.0], 2.0)), frag),
        ]
    }

    /// Fragments at scales 1e-20 to 1e20 with the light at the fragment, a scale away, 1e20 away
    /// and at the opposite end of the f32 range, each with every stress falloff.
    pub(crate) fn stress_lights() -> Vec<(PointLight, Vec3)> {
        let mut out = Vec::new();
        let dir = Vec3::new(0.0, 0.6, 0.8);
        for scale in [1e-20f32, 1e-10, 1.0, 1e10, 1e20] {
            let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
            let positions = [
                frag,
                frag + dir * scale,
                frag + dir * 1e20,
                Vec3::new(-3e38, 3e38, 0.0),
            ];
            for position in positions {
                for falloff in stress_falloffs() {
                    out.push((at(position, falloff), frag));
                }
            }
        }
        out
    }

    fn incidence_args(light: &PointLight, frag: Vec3) -> (PointLight, Vec3) {
        (*light, frag)
    }

    /// point_light's arguments: the material, the light, n, the fragment and v.
    type LightArgs = (Material, PointLight, Vec3, Vec3, Vec3);

    fn args(m: &Material, light: &PointLight, n: Vec3, frag: Vec3, v: Vec3) -> LightArgs {
        (*m, *light, n, frag, v)
    }
}
