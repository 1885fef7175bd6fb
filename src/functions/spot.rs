//! `candela::spot` (`wgsl/spot.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::DSpotLight;
    use glam::{DVec3, DVec4};

    use crate::defs::Lobe;
    use crate::functions::light::twin::shade_from_with;
    use crate::reference::{
        DMaterial, DPointLight, MIN_NORMAL, normalize_or_zero, point_incidence,
    };

    impl DSpotLight {
        pub(crate) fn intensities(&self) -> [DVec3; 3] {
            [self.ambient, self.diffuse, self.specular]
        }

        /// The point light with the same position, range, attenuation and intensities.
        pub fn point(&self) -> DPointLight {
            DPointLight {
                position: self.position,
                range: self.range,
                attenuation: self.attenuation,
                ambient: self.ambient,
                diffuse: self.diffuse,
                specular: self.specular,
            }
        }
    }

    /// `smoothstep(cos_outer, cos_inner, cos_theta)` where `cos_inner - cos_outer >= 2^-126`, else
    /// the hard edge: 1 where `cos_theta >= cos_outer`, 0 elsewhere. Twin of
    /// `candela::spot::spot_cone`.
    pub fn spot_cone(cos_theta: f64, cos_inner: f64, cos_outer: f64) -> f64 {
        let epsilon = cos_inner - cos_outer;
        if epsilon >= MIN_NORMAL {
            let t = (cos_theta - cos_outer).clamp(0.0, epsilon) / epsilon;
            t * t * (3.0 - 2.0 * t)
        } else if cos_theta >= cos_outer {
            1.0
        } else {
            0.0
        }
    }

    /// The point light's incidence with its falloff times
    /// `spot_cone(dot(l, normalize_or_zero(-direction)), cos_inner, cos_outer)`. Twin of
    /// `candela::spot::spot_incidence`.
    pub fn spot_incidence(light: DSpotLight, frag_pos: DVec3) -> DVec4 {
        let incidence = point_incidence(light.point(), frag_pos);
        let light_dir = incidence.truncate();
        let cos_theta = light_dir.dot(normalize_or_zero(-light.direction));
        light_dir.extend(incidence.w * spot_cone(cos_theta, light.cos_inner, light.cos_outer))
    }

    /// The incidence's strength times `shade_from` with the light's intensities. Twin of
    /// `candela::spot::spot_light` without defs.
    pub fn spot_light(
        material: DMaterial,
        light: DSpotLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        spot_light_with(Lobe::Phong, material, light, normal, frag_pos, view_dir)
    }

    pub(crate) fn spot_light_with(
        lobe: Lobe,
        material: DMaterial,
        light: DSpotLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let incidence = spot_incidence(light, frag_pos);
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
    use crate::accuracy::order::{clamp, min, select};
    use crate::accuracy::{BVec3, Bounded};
    use crate::defs::NumericRange;
    use crate::functions::light::bound::shade_from_bounded;
    use crate::functions::point::bound::point_incidence_bounded;
    use crate::functions::vector::bound::normalize_zero_bounded;
    use crate::layout::{PointLight, SpotLight};
    use crate::reference::MIN_NORMAL;

    /// `spot_cone(theta, phi, gamma)`: `epsilon = phi - gamma` and `theta - gamma` rounded, the
    /// clamps exact, the quotient 2.5 ULP, `t t (3 - 2 t)` step by step (at most 1 off, as the
    /// result lies in [0, 1]). The hard edge is exact unless theta may lie on either side of gamma;
    /// the choice between the edges follows epsilon's exact value (rounding keeps it on its side of
    /// 2^-126) unless a cosine is subnormal.
    pub fn spot_cone(cos_theta: f32, cos_inner: f32, cos_outer: f32) -> Bounded {
        spot_cone_bounded(Bounded::input(cos_theta), cos_inner, cos_outer)
    }

    pub(crate) fn spot_cone_bounded(cos_theta: Bounded, cos_inner: f32, cos_outer: f32) -> Bounded {
        let (inner, outer) = (Bounded::input(cos_inner), Bounded::input(cos_outer));
        let epsilon = inner - outer;
        // Interval clamps, not max_const: outside the outer cone x is exactly 0 on any conforming
        // GPU, and the cone then multiplies a falloff of up to 2^40.
        let x = min(
            clamp(cos_theta - outer, 0.0, f64::INFINITY),
            clamp(epsilon, 0.0, f64::INFINITY),
        );
        let t = x / epsilon.max_const(MIN_NORMAL);
        let smooth = t * t * (Bounded::exact(3.0) - t * 2.0);
        // The result of smoothstep's formula on a t the shader keeps in [0, 1].
        let smooth = Bounded::exact(smooth.value).with_error(
            smooth
                .error
                .min(smooth.value.max(1.0 - smooth.value) + 1e-6),
        );
        let inside = cos_theta.value >= outer.value;
        let hard = Bounded::exact(if inside { 1.0 } else { 0.0 });
        let hard_uncertain = cos_theta.lo() < outer.hi() && cos_theta.hi() >= outer.lo();
        let hard = select(
            hard,
            Bounded::exact(if inside { 0.0 } else { 1.0 }),
            hard_uncertain,
        );
        // Rounding keeps epsilon on its side of 2^-126 (a representable threshold), and a
        // difference below it is 0 or flushed, below it either way: only a subnormal cosine, which
        // may itself be flushed, can move epsilon across.
        let edge_uncertain = inner.error > 0.0 || outer.error > 0.0;
        if epsilon.value >= MIN_NORMAL {
            select(smooth, hard, edge_uncertain)
        } else {
            select(hard, smooth, edge_uncertain)
        }
    }

    /// `spot_incidence(light, frag)`: [`crate::accuracy::point_incidence`], the axis by normalize's rule, the
    /// cosine (γ(3)), [`spot_cone`] and its product with the falloff. As `[x, y, z, w]`.
    pub fn spot_incidence(light: &SpotLight, frag_pos: Vec3, range: NumericRange) -> [Bounded; 4] {
        let (dir, w) = spot_incidence_bounded(light, BVec3::input(frag_pos), range);
        [dir.0[0], dir.0[1], dir.0[2], w]
    }

    pub(crate) fn spot_incidence_bounded(
        light: &SpotLight,
        frag_pos: BVec3,
        range: NumericRange,
    ) -> (BVec3, Bounded) {
        let point = PointLight {
            position: light.position,
            range: light.range,
            attenuation: light.attenuation,
            ambient: light.ambient,
            diffuse: light.diffuse,
            specular: light.specular,
        };
        let (dir, falloff) = point_incidence_bounded(&point, frag_pos, range);
        let axis = normalize_zero_bounded(-BVec3::input(light.direction), range);
        let cone = spot_cone_bounded(dir.dot(axis), light.cos_inner, light.cos_outer);
        (dir, falloff * clamp(cone, 0.0, 1.0))
    }

    /// `spot_light(material, light, n, frag, v)`: the incidence, [`crate::accuracy::shade_from`] and its
    /// product with the strength.
    pub fn spot_light(
        material: &Material,
        light: &SpotLight,
        normal: Vec3,
        frag_pos: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        spot_light_bounded(
            Lobe::Phong,
            material,
            light,
            BVec3::input(normal),
            BVec3::input(frag_pos),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn spot_light_bounded(
        lobe: Lobe,
        material: &Material,
        light: &SpotLight,
        normal: BVec3,
        frag_pos: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        let (dir, w) = spot_incidence_bounded(light, frag_pos, range);
        let intensities = [light.ambient, light.diffuse, light.specular].map(BVec3::input);
        shade_from_bounded(lobe, material, intensities, normal, dir, view_dir, range).scale(w)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::spot`: spot_cone, spot_incidence, spot_light.

    use glam::Vec3;
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::functions::light::cases::{coral, near_mirror};
    use crate::functions::point::cases::stress_lights;
    use crate::layout::{PointLight, SpotLight};
    use crate::verify::cases::{four_scaled, one_scaled, three_scaled};
    use crate::verify::sample::{
        STRESS_SHININESS, material, point, spot_light, stress_cones, stress_vectors, uniform, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{Material, accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::spot::spot_cone",
            domain: "inner half-angles 0..35 degrees, outer up to 25 degrees wider (some equal), theta over both cones and beyond",
            rule: "epsilon and theta - gamma u, clamps exact, quotient 2.5 ULP, t t (3 - 2t) u each; the hard edge exact",
            sample: |rng, _| {
                let inner = uniform(rng, 0.0, 0.6);
                let outer = if rng.random_bool(0.1) {
                    inner
                } else {
                    inner + uniform(rng, 0.0, 0.45)
                };
                let theta = uniform(rng, 0.0, 1.3 * f64::from(outer) + 0.01);
                let c = |a: f32| f64::from(a).cos() as f32;
                (c(theta), c(inner), c(outer))
            },
            edges: || {
                let c = |deg: f64| deg.to_radians().cos() as f32;
                let (phi, gamma) = (c(12.5), c(17.5));
                vec![
                    (1.0, phi, gamma),
                    (phi, phi, gamma),
                    (gamma, phi, gamma),
                    (c(15.0), phi, gamma),
                    (c(20.0), phi, gamma),
                    (c(15.0), gamma, phi),
                    (c(15.0), phi, phi),
                    (-1.0, -1.0, -1.0),
                    (0.0, 1.0, 1.0),
                ]
            },
            stress: || {
                let mut out = Vec::new();
                for (inner, outer) in stress_cones() {
                    for theta in [
                        -1.0f32, -0.5, 0.0, 1e-30, outer, inner, 0.5, 0.9, 0.999_999, 1.0,
                    ] {
                        out.push((theta, inner, outer));
                        out.push((f32::from_bits(theta.to_bits() ^ 1), inner, outer));
                    }
                }
                out
            },
            check: |(theta, phi, gamma), g, _| {
                let d = f64::from;
                one_scaled(
                    g,
                    reference::spot_cone(d(theta), d(phi), d(gamma)),
                    accuracy::spot_cone(theta, phi, gamma),
                )
            },
        }.case(),
        Declaration {
            function: "candela::spot::spot_incidence",
            domain: "spotlights in [-10, 10)^3 aimed near the fragment, cones as for spot_cone, falloffs as for point_incidence",
            rule: "point_incidence's rule, the axis by normalize's rule, dot γ(3), spot_cone's rule, product u",
            sample: |rng, _| {
                let (light, frag) = spot_and_fragment(rng);
                incidence_args(&light, frag)
            },
            edges: || {
                edge_spots()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            stress: || {
                stress_spots()
                    .into_iter()
                    .map(|(light, frag)| incidence_args(&light, frag))
                    .collect()
            },
            check: |(light, frag), g, range| {
                four_scaled(
                    g,
                    reference::spot_incidence(light.into(), frag.as_dvec3()),
                    accuracy::spot_incidence(&light, frag, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::spot::spot_light",
            domain: "as for spot_incidence, colours in [0, 1), intensities in [-1, 1), unit n and v (half near the mirror direction)",
            rule: "spot_incidence's rule, shade_from's, and their product u",
            sample: |rng, _| {
                let m = material(rng);
                let (light, frag) = spot_and_fragment(rng);
                let n = unit(rng);
                let l = (light.position - frag).normalize_or_zero();
                args(&m, &light, n, frag, near_mirror(rng, n, l))
            },
            edges: || {
                edge_spots()
                    .into_iter()
                    .flat_map(|(light, frag)| {
                        [Vec3::Z, Vec3::ZERO].map(|n| args(&coral(), &light, n, frag, Vec3::Z))
                    })
                    .collect()
            },
            stress: || {
                let mut out = Vec::new();
                for (i, (light, frag)) in stress_spots().into_iter().enumerate() {
                    let l = (light.position - frag).normalize_or_zero();
                    let n = if l == Vec3::ZERO { Vec3::Z } else { l };
                    let m = Material {
                        shininess: STRESS_SHININESS[i % STRESS_SHININESS.len()],
                        ..coral()
                    };
                    out.push(args(&m, &light, n, frag, -l));
                    out.push(args(&m, &light, n, frag, n));
                }
                out
            },
            check: |(m, light, n, frag, v), g, range| {
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::spot_light(m.into(), light.into(), d(n), d(frag), d(v)),
                    accuracy::spot_light(&m, &light, n, frag, v, range),
                )
            },
        }.case(),
    ]
    }

    /// A spotlight and a fragment it is roughly aimed at.
    pub(crate) fn spot_and_fragment(rng: &mut StdRng) -> (SpotLight, Vec3) {
        let frag = point(rng, 10.0);
        (spot_light(rng, frag), frag)
    }

    /// A spotlight from the point light `p` with the given axis and cone cosines.
    pub(crate) fn spot_from(
        p: &PointLight,
        direction: Vec3,
        (cos_inner, cos_outer): (f32, f32),
    ) -> SpotLight {
        SpotLight {
            position: p.position,
            range: p.range,
            direction,
            cos_inner,
            attenuation: p.attenuation,
            cos_outer,
            ambient: p.ambient,
            diffuse: p.diffuse,
            specular: p.specular,
        }
    }

    /// LearnOpenGL's flashlight at the camera, the fragment on the axis, between the cones and
    /// outside; the light at the fragment; a zero axis; every stress cone.
    fn edge_spots() -> Vec<(SpotLight, Vec3)> {
        let lamp = PointLight {
            position: [0.0, 0.0, 3.0].into(),
            attenuation: [1.0, 0.09, 0.032].into(),
            ambient: [0.1; 3].into(),
            diffuse: [0.8; 3].into(),
            specular: [1.0; 3].into(),
            ..Default::default()
        };
        let c = |deg: f64| deg.to_radians().cos() as f32;
        let torch = spot_from(&lamp, Vec3::NEG_Z, (c(12.5), c(17.5)));
        let at_angle = |deg: f64| {
            let r = deg.to_radians();
            Vec3::new((3.0 * r.tan()) as f32, 0.0, 0.0)
        };
        let mut out = vec![
            (torch, Vec3::ZERO),
            (torch, at_angle(15.0)),
            (torch, at_angle(30.0)),
            (torch, lamp.position),
            (spot_from(&lamp, Vec3::ZERO, (c(12.5), c(17.5))), Vec3::ZERO),
        ];
        for cone in stress_cones() {
            for frag in [Vec3::ZERO, at_angle(15.0), at_angle(89.0)] {
                out.push((spot_from(&lamp, Vec3::NEG_Z, cone), frag));
            }
        }
        out
    }

    /// The point light's stress set with cones and axes of every stress kind.
    fn stress_spots() -> Vec<(SpotLight, Vec3)> {
        let cones = stress_cones();
        let axes = stress_vectors();
        stress_lights()
            .into_iter()
            .enumerate()
            .map(|(i, (p, frag))| {
                let towards = frag - p.position;
                let axis = if i % 3 == 0 {
                    towards
                } else {
                    axes[i % axes.len()]
                };
                (spot_from(&p, axis, cones[i % cones.len()]), frag)
            })
            .collect()
    }

    fn incidence_args(light: &SpotLight, frag: Vec3) -> (SpotLight, Vec3) {
        (*light, frag)
    }

    /// spot_light's arguments: the material, the light, n, the fragment and v.
    type LightArgs = (Material, SpotLight, Vec3, Vec3, Vec3);

    fn args(m: &Material, light: &SpotLight, n: Vec3, frag: Vec3, v: Vec3) -> LightArgs {
        (*m, *light, n, frag, v)
    }
}
