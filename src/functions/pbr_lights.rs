//! `candela::pbr_lights` (`wgsl/pbr_lights.wgsl`) on the Rust side: the f64 twin of each of its
//! functions ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    use crate::defs::PbrTerms;
    use crate::reference::{
        DLights, DPbrMaterial, normalize_or_zero, pbr_directional_light_with, pbr_point_light_with,
        pbr_spot_light_with,
    };

    /// `m.emissive + lights.ambient * m.base_color` plus every light's contribution, with the
    /// normal and the view direction normalized once (zero where undefined). Twin of
    /// `candela::pbr_lights::pbr_shade_lights` without term defs, composed for `lights`'
    /// counts; `lights` is candela::lights' uniform, which the twin takes last.
    pub fn pbr_shade_lights(
        material: DPbrMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        lights: &DLights,
    ) -> DVec3 {
        pbr_shade_lights_with(
            PbrTerms::COMPLETE,
            material,
            normal,
            frag_pos,
            view_pos,
            lights,
        )
    }

    /// [`pbr_shade_lights`] as composed for `terms` (a variant's term defs and
    /// `CANDELA_MULTISCATTER`, [`crate::variant::Variant::light_defs`]); without `ambient` the
    /// scene's ambient term is zero too.
    pub fn pbr_shade_lights_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        lights: &DLights,
    ) -> DVec3 {
        let norm = normalize_or_zero(normal);
        let view_dir = normalize_or_zero(view_pos - frag_pos);
        let mut color = material.emissive;
        if terms.ambient {
            color += lights.ambient * material.base_color;
        }
        for light in &lights.directional {
            color += pbr_directional_light_with(terms, material, *light, norm, view_dir);
        }
        for light in &lights.point {
            color += pbr_point_light_with(terms, material, *light, norm, frag_pos, view_dir);
        }
        for light in &lights.spot {
            color += pbr_spot_light_with(terms, material, *light, norm, frag_pos, view_dir);
        }
        color
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::BVec3;
    use crate::defs::NumericRange;
    use crate::functions::lights::bound::sum_terms;
    use crate::functions::pbr::bound::{
        pbr_directional_light_bounded, pbr_point_light_bounded, pbr_spot_light_bounded,
    };
    use crate::functions::vector::bound::{direction_to_bounded, normalize_zero_bounded};
    use crate::layout::{Lights, PbrMaterial};

    /// `pbr_shade_lights(material, n, frag, view)` over the uniform `lights`: the normal and the
    /// view direction by candela::vector::direction_to's rule, once; each light's bound
    /// ([`crate::accuracy::pbr_directional_light`], [`crate::accuracy::pbr_point_light`],
    /// [`crate::accuracy::pbr_spot_light`]); per channel the sum of the emission, the ambient
    /// term and every light's, `2 + n` terms in any order (γ(n + 1)).
    pub fn pbr_shade_lights(
        material: &PbrMaterial,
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
        let mut terms = vec![
            colour(material.emissive),
            colour(lights.ambient).zip(colour(material.base_color), |a, b| a * b),
        ];
        for light in &lights.directional {
            terms.push(pbr_directional_light_bounded(
                material, light, norm, view_dir, range,
            ));
        }
        for light in &lights.point {
            terms.push(pbr_point_light_bounded(
                material, light, norm, frag, view_dir, range,
            ));
        }
        for light in &lights.spot {
            terms.push(pbr_spot_light_bounded(
                material, light, norm, frag, view_dir, range,
            ));
        }
        sum_terms(&terms)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::pbr_lights`: pbr_shade_lights, composed for two directional lights, four point
    //! lights and two spotlights, over the scene of candela::lights' case bound as its uniform.

    use glam::Vec3;
    use rand::Rng;

    use crate::functions::lights::cases::{scene, variant, with_scene};
    use crate::functions::pbr::cases::{edge_materials, pbr_material, stress_materials};
    use crate::functions::point::cases::stress_lights;
    use crate::layout::PbrMaterial;
    use crate::verify::cases::three_scaled;
    use crate::verify::sample::{point, stress_vectors, uniform, unit};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![Declaration {
            function: "candela::pbr_lights::pbr_shade_lights",
            domain: "composed for 2 directional, 4 point and 2 spot lights: candela::lights' case scene as the uniform; materials as for candela::pbr::pbr_shade_from, normals of length 0.1..10, points in [-10, 10)^3",
            rule: "normalize's rule (the normal), direction_to's (the view direction), each light's own rule, sum of 2 + 8 terms γ(9) in any order",
            sample: |rng, _| {
                let normal = if rng.random_bool(0.02) {
                    Vec3::ZERO
                } else {
                    unit(rng) * uniform(rng, 0.1, 10.0)
                };
                (pbr_material(rng), normal, point(rng, 10.0), point(rng, 10.0))
            },
            edges: || {
                let lights = scene();
                let eye = Vec3::new(0.0, 0.0, 3.0);
                let mut out = Vec::new();
                for m in edge_materials().into_iter().step_by(2) {
                    out.push((m, Vec3::Z, Vec3::ZERO, eye));
                    out.push((m, Vec3::ZERO, Vec3::ZERO, eye));
                    out.push((m, Vec3::Z, eye, eye));
                    out.push((m, Vec3::NEG_Z, Vec3::ZERO, eye));
                    for p in lights.point.iter().map(|l| l.position) {
                        out.push((m, Vec3::Z, p, eye));
                    }
                }
                out
            },
            stress: || {
                let axes = stress_vectors();
                let materials = stress_materials();
                let mut out: Vec<(PbrMaterial, Vec3, Vec3, Vec3)> = Vec::new();
                for (i, (_, frag)) in stress_lights().into_iter().enumerate() {
                    let m = materials[i % materials.len()];
                    let axis = axes[i % axes.len()];
                    for (normal, eye) in [(Vec3::Z, frag + Vec3::Y), (Vec3::ZERO, frag), (axis, -frag)] {
                        out.push((m, normal, frag, eye));
                    }
                }
                out
            },
            check: |(m, n, frag, view), g, range| {
                let d = |x: Vec3| x.as_dvec3();
                let lights = scene();
                three_scaled(
                    g,
                    reference::pbr_shade_lights(m.into(), d(n), d(frag), d(view), &lights.into()),
                    accuracy::pbr_shade_lights(&m, n, frag, view, lights, range),
                )
            },
        }
        .case()
        .with_call(|call| with_scene(call.with_defs(variant().light_defs())))]
    }
}
