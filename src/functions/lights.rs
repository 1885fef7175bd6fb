//! `candela::lights` (`wgsl/lights.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::DLights;
    use glam::DVec3;

    use crate::defs::Terms;
    use crate::functions::directional::twin::directional_light_with;
    use crate::functions::point::twin::point_light_with;
    use crate::functions::spot::twin::spot_light_with;
    use crate::reference::{DMaterial, normalize_or_zero};

    /// `lights.ambient * m.ambient` plus every light's contribution, with the normal and the view
    /// direction normalized once (zero where undefined). Twin of `candela::lights::shade_lights`
    /// without term defs, composed for `lights`' counts; `lights` is the module's uniform, which
    /// the twin takes last, as [`crate::reference::shade_light_list`] takes the list.
    pub fn shade_lights(
        material: DMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        lights: &DLights,
    ) -> DVec3 {
        shade_lights_with(
            Terms::COMPLETE,
            material,
            normal,
            frag_pos,
            view_pos,
            lights,
        )
    }

    /// `candela::lights::shade_lights` as composed for `terms` (a variant's term defs,
    /// [`crate::variant::Variant::light_defs`]): each term left out is zero, the lobe is the terms'.
    pub fn shade_lights_with(
        terms: Terms,
        material: DMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        lights: &DLights,
    ) -> DVec3 {
        let (lobe, material) = terms.apply(material);
        let norm = normalize_or_zero(normal);
        let view_dir = normalize_or_zero(view_pos - frag_pos);
        let mut color = lights.ambient * material.ambient;
        for light in &lights.directional {
            color += directional_light_with(lobe, material, *light, norm, view_dir);
        }
        for light in &lights.point {
            color += point_light_with(lobe, material, *light, norm, frag_pos, view_dir);
        }
        for light in &lights.spot {
            color += spot_light_with(lobe, material, *light, norm, frag_pos, view_dir);
        }
        color
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::Material;
    use crate::accuracy::{BVec3, sum};
    use crate::defs::NumericRange;
    use crate::defs::{Lobe, Terms};
    use crate::functions::directional::bound::directional_light_bounded;
    use crate::functions::point::bound::point_light_bounded;
    use crate::functions::spot::bound::spot_light_bounded;
    use crate::functions::vector::bound::{direction_to_bounded, normalize_zero_bounded};
    use crate::layout::Lights;

    /// `shade_lights(material, n, frag, view)` over the uniform `lights`, composed for `lights`' counts: the normal and
    /// the view direction by candela::vector::direction_to's rule, once; each light's bound
    /// ([`crate::accuracy::directional_light`], [`crate::accuracy::point_light`], [`crate::accuracy::spot_light`]); and per channel
    /// the sum of the ambient term and every light's, `1 + n` terms in any order (γ(n)).
    pub fn shade_lights(
        material: &Material,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        lights: &Lights,
        range: NumericRange,
    ) -> BVec3 {
        shade_lights_lobe(
            Lobe::Phong,
            material,
            normal,
            frag_pos,
            view_pos,
            lights,
            range,
        )
    }

    /// [`shade_lights`] with Blinn-Phong's lobe where `lobe` (terms a variant leaves out are
    /// passed as a material with that colour zero).
    pub(crate) fn shade_lights_lobe(
        lobe: Lobe,
        material: &Material,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        lights: &Lights,
        range: NumericRange,
    ) -> BVec3 {
        let norm = normalize_zero_bounded(BVec3::input(normal), range);
        let view_dir = direction_to_bounded(BVec3::input(view_pos), BVec3::input(frag_pos), range);
        let frag = BVec3::input(frag_pos);
        let colour = |v: Vec3| BVec3::input(v);
        let mut terms = vec![colour(lights.ambient).zip(colour(material.ambient), |a, b| a * b)];
        for light in &lights.directional {
            terms.push(directional_light_bounded(
                lobe, material, light, norm, view_dir, range,
            ));
        }
        for light in &lights.point {
            terms.push(point_light_bounded(
                lobe, material, light, norm, frag, view_dir, range,
            ));
        }
        for light in &lights.spot {
            terms.push(spot_light_bounded(
                lobe, material, light, norm, frag, view_dir, range,
            ));
        }
        sum_terms(&terms)
    }

    /// Per channel, the sum of every term in any order.
    pub(crate) fn sum_terms(terms: &[BVec3]) -> BVec3 {
        BVec3(std::array::from_fn(|i| {
            let channel: Vec<_> = terms.iter().map(|t| t.0[i]).collect();
            sum(&channel)
        }))
    }

    /// [`shade_lights`] as composed for `terms` (a variant's term defs): the terms left out as zero
    /// colours (their products are then exactly zero, as the code that is not compiled), its lobe.
    pub fn shade_lights_with(
        terms: Terms,
        material: &Material,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        lights: &Lights,
        range: NumericRange,
    ) -> BVec3 {
        let (lobe, material) = with_terms(terms, material);
        shade_lights_lobe(lobe, &material, normal, frag_pos, view_pos, lights, range)
    }

    /// The lobe `terms` shade with, and the material with the colours of the terms they leave out
    /// zero.
    pub(crate) fn with_terms(terms: Terms, material: &Material) -> (Lobe, Material) {
        let mut material = *material;
        if !terms.ambient {
            material.ambient = [0.0; 3].into();
        }
        if !terms.diffuse {
            material.diffuse = [0.0; 3].into();
        }
        if terms.specular.is_none() {
            material.specular = [0.0; 3].into();
        }
        (terms.specular.unwrap_or(Lobe::Phong), material)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::lights`: shade_lights, composed for two directional lights, four point lights and
    //! two spotlights, over one scene bound as the module's uniform.

    use std::sync::OnceLock;

    use glam::Vec3;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    use crate::functions::directional::cases::with_direction;
    use crate::functions::light::cases::coral;
    use crate::functions::point::cases::{at, stress_lights};
    use crate::functions::spot::cases::spot_from;
    use crate::gpu::{Binding, Call};
    use crate::layout::Lights;
    use crate::lights::LightCounts;
    use crate::variant::{LightLayout, Variant};
    use crate::verify::cases::three_scaled;
    use crate::verify::sample::{
        STRESS_SHININESS, color, directional_light, material, point, point_light, spot_light,
        stress_vectors, uniform, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{Material, accuracy, reference};

    /// The counts the case composes `candela::lights` for.
    pub const COUNTS: LightCounts = LightCounts {
        directional: 2,
        point: 4,
        spot: 2,
    };

    /// The variant of [`COUNTS`] with every term: its [`Variant::light_defs`] compose the case.
    pub fn variant() -> Variant {
        Variant {
            lights: LightLayout::Specialised(COUNTS),
            ..Variant::COMPLETE
        }
    }

    /// The case's scene, bound as the module's uniform: LearnOpenGL's multiple lights in small (the
    /// sun, two lamps, a torch aimed at the origin) and one random light of each kind, each as its
    /// own function's domain.
    pub fn scene() -> &'static Lights {
        static SCENE: OnceLock<Lights> = OnceLock::new();
        SCENE.get_or_init(|| {
            let mut rng = StdRng::seed_from_u64(8);
            let mut lights = lecture_lights(Vec3::ZERO);
            lights.ambient = color(&mut rng, -0.1, 0.1);
            lights.directional.push(directional_light(&mut rng));
            lights.point.push(point_light(&mut rng));
            lights.point.push(point_light(&mut rng));
            lights.spot.push(spot_light(&mut rng, Vec3::ZERO));
            lights
        })
    }

    /// The call with [`scene`] bound where `candela::lights` reads it without defs.
    pub(crate) fn with_scene(call: Call) -> Call {
        call.with_binding(Binding {
            group: 2,
            binding: 0,
            uniform: true,
            bytes: scene().to_bytes(),
        })
    }

    pub(crate) fn cases() -> Vec<Case> {
        vec![Declaration {
        function: "candela::lights::shade_lights",
        domain: "composed for 2 directional, 4 point and 2 spot lights: one scene bound as the module's uniform (the lecture's sun, lamps and torch, and a random light of each kind as its own function's domain, a scene ambient in [-0.1, 0.1)); normals of length 0.1..10, points in [-10, 10)^3",
        rule: "normalize's rule (the normal), direction_to's (the view direction), each light's own rule, sum of 1 + 8 terms γ(8) in any order",
        sample: |rng, _| {
            let normal = if rng.random_bool(0.02) {
                Vec3::ZERO
            } else {
                unit(rng) * uniform(rng, 0.1, 10.0)
            };
            shade_args(&material(rng), normal, point(rng, 10.0), point(rng, 10.0))
        },
        edges: || {
            let lights = scene();
            let eye = Vec3::new(0.0, 0.0, 3.0);
            let mut out = vec![
                shade_args(&coral(), Vec3::Z, Vec3::ZERO, eye),
                shade_args(&coral(), Vec3::ZERO, Vec3::ZERO, eye),
                shade_args(&coral(), Vec3::Z, eye, eye),
                shade_args(&coral(), -Vec3::Z, Vec3::ZERO, eye),
                shade_args(&coral(), Vec3::Z, Vec3::splat(1e20), Vec3::splat(-1e20)),
            ];
            // Each light at the fragment, and the torch's own axis.
            for p in lights.point.iter().map(|l| l.position) {
                out.push(shade_args(&coral(), Vec3::Z, p, eye));
            }
            for l in &lights.spot {
                let (p, d) = (l.position, l.direction);
                out.push(shade_args(&coral(), Vec3::Z, p, eye));
                out.push(shade_args(&coral(), -d, p + d, eye));
            }
            out
        },
        stress: || {
            let axes = stress_vectors();
            let mut out = Vec::new();
            for (i, (_, frag)) in stress_lights().into_iter().enumerate() {
                let m = Material {
                    shininess: STRESS_SHININESS[i % STRESS_SHININESS.len()],
                    ..coral()
                };
                let axis = axes[i % axes.len()];
                for (normal, eye) in [(Vec3::Z, frag + Vec3::Y), (Vec3::ZERO, frag), (axis, -frag)]
                {
                    out.push(shade_args(&m, normal, frag, eye));
                }
            }
            for v in axes {
                out.push(shade_args(&coral(), v, v, -v));
            }
            out
        },
        check: |(m, n, frag, view), g, range| {
            let d = |x: Vec3| x.as_dvec3();
            let lights = scene();
            three_scaled(
                g,
                reference::shade_lights(m.into(), d(n), d(frag), d(view), &lights.into()),
                accuracy::shade_lights(&m, n, frag, view, lights, range),
            )
        },
    }
    .case()
    .with_call(|call| with_scene(call.with_defs(variant().light_defs())))]
    }

    /// LearnOpenGL's multiple-lights scene in small: the sun, two lamps and a torch aimed at `frag`.
    fn lecture_lights(frag: Vec3) -> Lights {
        let c = |deg: f64| deg.to_radians().cos() as f32;
        let lecture = ([1.0, 0.09, 0.032], 0.0);
        let torch = at(Vec3::new(0.0, 0.0, 3.0), lecture);
        Lights {
            ambient: [0.0; 3].into(),
            directional: vec![with_direction(Vec3::new(-0.2, -1.0, -0.3))],
            point: vec![
                at(Vec3::new(0.7, 0.2, 2.0), lecture),
                at(Vec3::new(2.3, -3.3, -4.0), ([0.0, 0.0, 1.0], 20.0)),
            ],
            spot: vec![spot_from(
                &torch,
                frag - Vec3::new(0.0, 0.0, 3.0),
                (c(12.5), c(15.0)),
            )],
        }
    }

    fn shade_args(
        m: &Material,
        normal: Vec3,
        frag: Vec3,
        view: Vec3,
    ) -> (Material, Vec3, Vec3, Vec3) {
        (*m, normal, frag, view)
    }
}
