//! `candela::pbr_light_list` (`wgsl/pbr_light_list.wgsl`) on the Rust side: the f64 twin of
//! each of its functions ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its
//! GPU cases.

pub mod twin {
    use glam::DVec3;

    use crate::defs::PbrTerms;
    use crate::reference::{
        DLightList, DPackedLight, DPbrMaterial, LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT,
        normalize_or_zero, pbr_directional_light_with, pbr_point_light_with, pbr_spot_light_with,
    };

    /// The kind's `candela::pbr` light, zero for an unknown kind. Twin of
    /// `candela::pbr_light_list::pbr_packed_light`.
    pub fn pbr_packed_light(
        material: DPbrMaterial,
        light: DPackedLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        pbr_packed_light_with(
            PbrTerms::COMPLETE,
            material,
            light,
            normal,
            frag_pos,
            view_dir,
        )
    }

    /// [`pbr_packed_light`] as composed for `terms`.
    pub fn pbr_packed_light_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        light: DPackedLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        match light.kind {
            LIGHT_DIRECTIONAL => {
                pbr_directional_light_with(terms, material, light.directional(), normal, view_dir)
            }
            LIGHT_POINT => {
                pbr_point_light_with(terms, material, light.point(), normal, frag_pos, view_dir)
            }
            LIGHT_SPOT => {
                pbr_spot_light_with(terms, material, light.spot(), normal, frag_pos, view_dir)
            }
            _ => DVec3::ZERO,
        }
    }

    /// `m.emissive + list.ambient * m.base_color` plus the contributions of lights
    /// `first..first + count`, cut to the list. Twin of
    /// `candela::pbr_light_list::pbr_shade_light_range` without defs, the buffer passed as
    /// `list`.
    pub fn pbr_shade_light_range(
        material: DPbrMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        first: u32,
        count: u32,
        list: &DLightList,
    ) -> DVec3 {
        pbr_shade_light_range_with(
            PbrTerms::COMPLETE,
            material,
            normal,
            frag_pos,
            view_pos,
            first,
            count,
            list,
        )
    }

    /// [`pbr_shade_light_range`] as composed for `terms` (a variant's term defs and
    /// `CANDELA_MULTISCATTER`); without `ambient` the scene's ambient term is zero too.
    #[allow(clippy::too_many_arguments)]
    pub fn pbr_shade_light_range_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        first: u32,
        count: u32,
        list: &DLightList,
    ) -> DVec3 {
        let norm = normalize_or_zero(normal);
        let view_dir = normalize_or_zero(view_pos - frag_pos);
        let begin = (first as usize).min(list.lights.len());
        let end = begin + (count as usize).min(list.lights.len() - begin);
        let mut color = material.emissive;
        if terms.ambient {
            color += list.ambient * material.base_color;
        }
        for light in &list.lights[begin..end] {
            color += pbr_packed_light_with(terms, material, *light, norm, frag_pos, view_dir);
        }
        color
    }

    /// [`pbr_shade_light_range`] over the whole list. Twin of
    /// `candela::pbr_light_list::pbr_shade_light_list` without defs.
    pub fn pbr_shade_light_list(
        material: DPbrMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        list: &DLightList,
    ) -> DVec3 {
        pbr_shade_light_range(material, normal, frag_pos, view_pos, 0, u32::MAX, list)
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
    use crate::layout::{LightList, PackedLight, PbrMaterial};
    use crate::reference::{LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT};

    /// `pbr_packed_light(material, light, n, frag, v)`: the kind's light's bound
    /// ([`crate::accuracy::pbr_directional_light`], [`crate::accuracy::pbr_point_light`],
    /// [`crate::accuracy::pbr_spot_light`]); exactly 0 for an unknown kind.
    pub fn pbr_packed_light(
        material: &PbrMaterial,
        light: &PackedLight,
        normal: Vec3,
        frag_pos: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        pbr_packed_light_bounded(
            material,
            light,
            BVec3::input(normal),
            BVec3::input(frag_pos),
            BVec3::input(view_dir),
            range,
        )
    }

    fn pbr_packed_light_bounded(
        material: &PbrMaterial,
        light: &PackedLight,
        normal: BVec3,
        frag: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        match light.kind {
            LIGHT_DIRECTIONAL => pbr_directional_light_bounded(
                material,
                &light.directional(),
                normal,
                view_dir,
                range,
            ),
            LIGHT_POINT => {
                pbr_point_light_bounded(material, &light.point(), normal, frag, view_dir, range)
            }
            LIGHT_SPOT => {
                pbr_spot_light_bounded(material, &light.spot(), normal, frag, view_dir, range)
            }
            _ => BVec3::exact(glam::DVec3::ZERO),
        }
    }

    /// `pbr_shade_light_range(material, n, frag, view, first, count)` over `list`: the normal
    /// and the view direction by candela::vector::direction_to's rule, once; each light's
    /// [`pbr_packed_light`] bound; per channel the sum of the emission, the ambient term and
    /// the run's, in any order.
    #[allow(clippy::too_many_arguments)]
    pub fn pbr_shade_light_range(
        material: &PbrMaterial,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        first: u32,
        count: u32,
        list: &LightList,
        range: NumericRange,
    ) -> BVec3 {
        let norm = normalize_zero_bounded(BVec3::input(normal), range);
        let view_dir = direction_to_bounded(BVec3::input(view_pos), BVec3::input(frag_pos), range);
        let frag = BVec3::input(frag_pos);
        let colour = |v: Vec3| BVec3::input(v);
        let len = list.lights.len();
        let begin = (first as usize).min(len);
        let end = begin + (count as usize).min(len - begin);
        let mut terms = vec![
            colour(material.emissive),
            colour(list.ambient).zip(colour(material.base_color), |a, b| a * b),
        ];
        for light in &list.lights[begin..end] {
            terms.push(pbr_packed_light_bounded(
                material, light, norm, frag, view_dir, range,
            ));
        }
        sum_terms(&terms)
    }

    /// `pbr_shade_light_list(material, n, frag, view)` over `list`: [`pbr_shade_light_range`]
    /// of every light.
    pub fn pbr_shade_light_list(
        material: &PbrMaterial,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        list: &LightList,
        range: NumericRange,
    ) -> BVec3 {
        pbr_shade_light_range(
            material,
            normal,
            frag_pos,
            view_pos,
            0,
            u32::MAX,
            list,
            range,
        )
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::pbr_light_list`: pbr_packed_light, pbr_shade_light_range,
    //! pbr_shade_light_list, over the lists of candela::light_list's cases bound where the
    //! module reads them, @group(2) @binding(0), as a storage buffer.

    use glam::Vec3;
    use rand::Rng;

    use crate::functions::light::cases::near_mirror;
    use crate::functions::light_list::cases::{GATHER, range_list, scene_list, with_list};
    use crate::functions::pbr::cases::{edge_materials, pbr_material, stress_materials};
    use crate::layout::PackedLight;
    use crate::verify::cases::three_scaled;
    use crate::verify::sample::{point, uniform, unit};
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::pbr_light_list::pbr_packed_light",
                domain: "materials as for candela::pbr::pbr_shade_from; the lights of candela::light_list's range list (every kind, degenerate and unknown ones), unit n and v",
                rule: "the kind's candela::pbr light rule; exact 0 for an unknown kind",
                sample: |rng, _| {
                    let lights = &range_list().lights;
                    let light: PackedLight = lights[rng.random_range(0..lights.len())];
                    let frag = point(rng, 10.0);
                    let n = unit(rng);
                    let l = (light.position - frag).normalize_or_zero();
                    (pbr_material(rng), light, n, frag, near_mirror(rng, n, l))
                },
                edges: || {
                    let lights = &range_list().lights;
                    let mut out = Vec::new();
                    for m in edge_materials().into_iter().step_by(3) {
                        for light in &lights[1024..] {
                            for n in [Vec3::Z, Vec3::ZERO] {
                                out.push((m, *light, n, GATHER, Vec3::Z));
                            }
                        }
                    }
                    out
                },
                stress: || {
                    let lights = &range_list().lights;
                    let mut out = Vec::new();
                    for (i, m) in stress_materials().into_iter().enumerate() {
                        for light in &lights[1024..] {
                            let v = if i % 2 == 0 { Vec3::Z } else { Vec3::ZERO };
                            out.push((m, *light, Vec3::Y, GATHER, v));
                        }
                    }
                    out
                },
                check: |(m, light, n, frag, v), g, range| {
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_packed_light(m.into(), light.into(), d(n), d(frag), d(v)),
                        accuracy::pbr_packed_light(&m, &light, n, frag, v, range),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::pbr_light_list::pbr_shade_light_range",
                domain: "candela::light_list's range list (1024 random lights and its degenerate ones); runs of 0 to 8 lights from anywhere in it, materials as for candela::pbr::pbr_shade_from, points in [-10, 10)^3",
                rule: "normalize's rule twice, each light's pbr_packed_light rule, sum of 2 + n terms γ(n + 1) in any order",
                sample: |rng, _| {
                    let len = range_list().lights.len() as u32;
                    let first = rng.random_range(0..len + 4);
                    let count = rng.random_range(0..=8);
                    let normal = unit(rng) * uniform(rng, 0.1, 10.0);
                    (pbr_material(rng), normal, point(rng, 10.0), point(rng, 10.0), first, count)
                },
                edges: || {
                    let len = range_list().lights.len() as u32;
                    let (frag, eye) = (GATHER, GATHER + Vec3::new(0.0, 0.0, 4.0));
                    let runs = [
                        (0, 0),
                        (0, u32::MAX),
                        (1024, len - 1024),
                        (len, 5),
                        (len - 1, 5),
                        (u32::MAX, u32::MAX),
                    ];
                    let mut out = Vec::new();
                    for m in edge_materials().into_iter().step_by(6) {
                        for (first, count) in runs {
                            out.push((m, Vec3::Z, frag, eye, first, count));
                        }
                        out.push((m, Vec3::ZERO, frag, eye, 1024, 8));
                        out.push((m, Vec3::Z, frag, frag, 1024, 8));
                    }
                    out
                },
                stress: || {
                    let len = range_list().lights.len() as u32;
                    let materials = stress_materials();
                    let mut out = Vec::new();
                    for first in 1024..len {
                        let m = materials[first as usize % materials.len()];
                        for (normal, eye) in [(Vec3::Z, GATHER + Vec3::Y), (Vec3::ZERO, GATHER)] {
                            out.push((m, normal, GATHER, eye, first, 1));
                        }
                    }
                    out
                },
                check: |(m, n, frag, view, first, count), g, range| {
                    let list = range_list();
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_shade_light_range(
                            m.into(),
                            d(n),
                            d(frag),
                            d(view),
                            first,
                            count,
                            &list.into(),
                        ),
                        accuracy::pbr_shade_light_range(&m, n, frag, view, first, count, list, range),
                    )
                },
            }
            .case()
            .with_call(|call| with_list(call, range_list())),
            Declaration {
                function: "candela::pbr_light_list::pbr_shade_light_list",
                domain: "candela::light_list's scene list (8 lights: two of each kind, two degenerate); materials as for candela::pbr::pbr_shade_from, normals of length 0.1..10, points in [-10, 10)^3",
                rule: "as for pbr_shade_light_range over the whole list",
                sample: |rng, _| {
                    let normal = unit(rng) * uniform(rng, 0.1, 10.0);
                    (pbr_material(rng), normal, point(rng, 10.0), point(rng, 10.0))
                },
                edges: || {
                    let eye = Vec3::new(0.0, 0.0, 4.0);
                    let mut out = Vec::new();
                    for m in edge_materials() {
                        out.push((m, Vec3::Z, Vec3::ZERO, eye));
                        out.push((m, Vec3::ZERO, Vec3::ZERO, eye));
                        out.push((m, Vec3::Z, GATHER, GATHER));
                    }
                    out
                },
                stress: || {
                    let mut out = Vec::new();
                    for scale in [0.0f32, 1e-20, 1.0, 1e20] {
                        let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
                        for normal in [Vec3::Z, Vec3::ZERO, Vec3::new(0.0, 1.0, 2.0) * 1e30] {
                            for m in stress_materials() {
                                out.push((m, normal, frag, frag + Vec3::Y * scale));
                            }
                        }
                    }
                    out
                },
                check: |(m, n, frag, view), g, range| {
                    let list = scene_list();
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_shade_light_list(m.into(), d(n), d(frag), d(view), &list.into()),
                        accuracy::pbr_shade_light_list(&m, n, frag, view, list, range),
                    )
                },
            }
            .case()
            .with_call(|call| with_list(call, scene_list())),
        ]
    }
}
