//! `candela::pbr` (`wgsl/pbr.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::DPbrMaterial;
    use glam::DVec3;

    use crate::defs::PbrTerms;
    use crate::reference::{
        DDirectionalLight, DPointLight, DSpotLight, burley, directional_incidence,
        distribution_ggx_cross, energy_compensation, fresnel_schlick, normalize_or_zero,
        point_incidence, roughness_from_perceptual, specular_albedo, spot_incidence,
        visibility_smith_ggx,
    };

    /// `0.16 r^2 (1 - m) + base_color m`, with the metallic m and the reflectance r clamped to
    /// [0, 1]. Twin of `candela::pbr::pbr_f0`.
    pub fn pbr_f0(material: DPbrMaterial) -> DVec3 {
        let m = material.metallic.clamp(0.0, 1.0);
        let r = material.reflectance.clamp(0.0, 1.0);
        DVec3::splat(0.16 * r * r * (1.0 - m)) + material.base_color * m
    }

    /// `base_color (1 - m)`, m clamped to [0, 1]. Twin of `candela::pbr::pbr_diffuse_color`.
    pub fn pbr_diffuse_color(material: DPbrMaterial) -> DVec3 {
        material.base_color * (1.0 - material.metallic.clamp(0.0, 1.0))
    }

    /// `light_ambient base_color + light_radiance (f_d + f_r) n.l` with
    /// `f_d = diffuse_color burley(n.v, n.l, l.h, alpha)` and
    /// `f_r = distribution_ggx_cross(n, h, alpha) V(n.v, n.l, alpha) F(f0, 1, l.h)`, `h = normalize_or_zero(l + v)`,
    /// the cosines clamped to [0, 1] and `alpha = roughness_from_perceptual(roughness)`. Twin
    /// of `candela::pbr::pbr_shade_from` without defs.
    pub fn pbr_shade_from(
        material: DPbrMaterial,
        light_ambient: DVec3,
        light_radiance: DVec3,
        normal: DVec3,
        light_dir: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        pbr_shade_from_with(
            PbrTerms::COMPLETE,
            material,
            light_ambient,
            light_radiance,
            normal,
            light_dir,
            view_dir,
        )
    }

    /// [`pbr_shade_from`] as composed for `terms` (a variant's term defs and
    /// `CANDELA_MULTISCATTER`): each term left out is zero; with `multiscatter`, `f_r` times
    /// `energy_compensation(f0, specular_albedo(n.v, alpha))`.
    pub fn pbr_shade_from_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        light_ambient: DVec3,
        light_radiance: DVec3,
        normal: DVec3,
        light_dir: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let cosine = |a: DVec3, b: DVec3| a.dot(b).clamp(0.0, 1.0);
        let (n_dot_l, n_dot_v) = (cosine(normal, light_dir), cosine(normal, view_dir));
        let h = normalize_or_zero(light_dir + view_dir);
        let l_dot_h = cosine(light_dir, h);
        let alpha = roughness_from_perceptual(material.perceptual_roughness);
        let mut lobes = DVec3::ZERO;
        if terms.diffuse {
            lobes += pbr_diffuse_color(material) * burley(n_dot_v, n_dot_l, l_dot_h, alpha);
        }
        if terms.specular {
            let f0 = pbr_f0(material);
            let mut specular = distribution_ggx_cross(normal, h, alpha)
                * visibility_smith_ggx(n_dot_v, n_dot_l, alpha)
                * fresnel_schlick(f0, 1.0, l_dot_h);
            if terms.multiscatter {
                specular *= energy_compensation(f0, specular_albedo(n_dot_v, alpha));
            }
            lobes += specular;
        }
        let mut color = light_radiance * (lobes * n_dot_l);
        if terms.ambient {
            color += light_ambient * material.base_color;
        }
        color
    }

    /// The incidence's strength times `pbr_shade_from` with the light's ambient and diffuse
    /// members. Twin of `candela::pbr::pbr_directional_light`.
    pub fn pbr_directional_light(
        material: DPbrMaterial,
        light: DDirectionalLight,
        normal: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        pbr_directional_light_with(PbrTerms::COMPLETE, material, light, normal, view_dir)
    }

    /// [`pbr_directional_light`] as composed for `terms`.
    pub fn pbr_directional_light_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        light: DDirectionalLight,
        normal: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        lit_by(
            terms,
            material,
            directional_incidence(light),
            light.ambient,
            light.diffuse,
            normal,
            view_dir,
        )
    }

    /// The falloff times `pbr_shade_from` with the light's ambient and diffuse members. Twin of
    /// `candela::pbr::pbr_point_light`.
    pub fn pbr_point_light(
        material: DPbrMaterial,
        light: DPointLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        pbr_point_light_with(
            PbrTerms::COMPLETE,
            material,
            light,
            normal,
            frag_pos,
            view_dir,
        )
    }

    /// [`pbr_point_light`] as composed for `terms`.
    pub fn pbr_point_light_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        light: DPointLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        lit_by(
            terms,
            material,
            point_incidence(light, frag_pos),
            light.ambient,
            light.diffuse,
            normal,
            view_dir,
        )
    }

    /// The incidence's strength times `pbr_shade_from` with the light's ambient and diffuse
    /// members. Twin of `candela::pbr::pbr_spot_light`.
    pub fn pbr_spot_light(
        material: DPbrMaterial,
        light: DSpotLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        pbr_spot_light_with(
            PbrTerms::COMPLETE,
            material,
            light,
            normal,
            frag_pos,
            view_dir,
        )
    }

    /// [`pbr_spot_light`] as composed for `terms`.
    pub fn pbr_spot_light_with(
        terms: PbrTerms,
        material: DPbrMaterial,
        light: DSpotLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        lit_by(
            terms,
            material,
            spot_incidence(light, frag_pos),
            light.ambient,
            light.diffuse,
            normal,
            view_dir,
        )
    }

    /// `incidence.w` times [`pbr_shade_from_with`] along `incidence.xyz`: each caster's light.
    fn lit_by(
        terms: PbrTerms,
        material: DPbrMaterial,
        incidence: glam::DVec4,
        ambient: DVec3,
        radiance: DVec3,
        normal: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let dir = incidence.truncate();
        incidence.w * pbr_shade_from_with(terms, material, ambient, radiance, normal, dir, view_dir)
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::order::clamp;
    use crate::accuracy::{BVec3, Bounded};
    use crate::defs::NumericRange;
    use crate::defs::PbrTerms;
    use crate::functions::diffuse::bound::burley_bounded;
    use crate::functions::directional::bound::directional_incidence_bounded;
    use crate::functions::fresnel::bound::fresnel_schlick_bounded;
    use crate::functions::microfacet::bound::{
        distribution_ggx_cross_bounded, energy_compensation_bounded, roughness_from_perceptual,
        specular_albedo_bounded, visibility_smith_ggx_bounded,
    };
    use crate::functions::point::bound::point_incidence_bounded;
    use crate::functions::spot::bound::spot_incidence_bounded;
    use crate::functions::vector::bound::normalize_zero_bounded;
    use crate::layout::{DirectionalLight, PbrMaterial, PointLight, SpotLight};

    /// `pbr_f0(material)`: the clamps exact; `0.16 r`, its product with r and with `1 - m` (a
    /// difference) u each, 0.16's rounding; per channel `base m` and the sum u each.
    pub fn pbr_f0(material: &PbrMaterial) -> BVec3 {
        let m = clamp(Bounded::input(material.metallic), 0.0, 1.0);
        let r = clamp(Bounded::input(material.reflectance), 0.0, 1.0);
        let dielectric = Bounded::constant(0.16) * r * r * (Bounded::exact(1.0) - m);
        BVec3::input(material.base_color).map(|b| dielectric + b * m)
    }

    /// `pbr_diffuse_color(material)`: the clamp exact, `1 - m` and the product u each.
    pub fn pbr_diffuse_color(material: &PbrMaterial) -> BVec3 {
        let m = clamp(Bounded::input(material.metallic), 0.0, 1.0);
        BVec3::input(material.base_color).scale(Bounded::exact(1.0) - m)
    }

    /// `pbr_shade_from(material, a, r, n, l, v)` as the shader evaluates it: the four cosines
    /// (dot γ(3), clamp exact) with h by normalize's rule; D by
    /// [`crate::accuracy::distribution_ggx_cross`]'s rule; alpha by
    /// [`crate::accuracy::roughness_from_perceptual`]; Burley's, Smith's and Schlick's
    /// rules of those computed arguments; the products and sums of the two lobes u each; the
    /// radiance's and the ambient term's products and their sum u each. The directions are taken
    /// as given.
    #[allow(clippy::too_many_arguments)]
    pub fn pbr_shade_from(
        material: &PbrMaterial,
        light_ambient: Vec3,
        light_radiance: Vec3,
        normal: Vec3,
        light_dir: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        pbr_shade_from_with(
            PbrTerms::COMPLETE,
            material,
            light_ambient,
            light_radiance,
            normal,
            light_dir,
            view_dir,
            range,
        )
    }

    /// [`pbr_shade_from`] as composed for `terms`: a term left out is exactly zero; with
    /// `multiscatter`, the lobe's product with [`crate::accuracy::energy_compensation`] of
    /// [`crate::accuracy::specular_albedo`] (u).
    #[allow(clippy::too_many_arguments)]
    pub fn pbr_shade_from_with(
        terms: PbrTerms,
        material: &PbrMaterial,
        light_ambient: Vec3,
        light_radiance: Vec3,
        normal: Vec3,
        light_dir: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        pbr_shade_from_bounded(
            terms,
            material,
            [light_ambient, light_radiance].map(BVec3::input),
            BVec3::input(normal),
            BVec3::input(light_dir),
            BVec3::input(view_dir),
            range,
        )
    }

    /// [`pbr_shade_from_with`] of computed directions and intensities (ambient, radiance).
    fn pbr_shade_from_bounded(
        terms: PbrTerms,
        material: &PbrMaterial,
        [ambient, radiance]: [BVec3; 2],
        normal: BVec3,
        light_dir: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        let cosine = |a: BVec3, b: BVec3| clamp(a.dot(b), 0.0, 1.0);
        let (n_dot_l, n_dot_v) = (cosine(normal, light_dir), cosine(normal, view_dir));
        let h = normalize_zero_bounded(light_dir + view_dir, range);
        let l_dot_h = cosine(light_dir, h);
        let alpha = roughness_from_perceptual(material.perceptual_roughness);
        let zero = BVec3::input(Vec3::ZERO);
        let diffuse = if terms.diffuse {
            let fd = burley_bounded(n_dot_v, n_dot_l, l_dot_h, alpha);
            pbr_diffuse_color(material).scale(fd)
        } else {
            zero
        };
        let specular = if terms.specular {
            let dv = distribution_ggx_cross_bounded(normal, h, alpha)
                * visibility_smith_ggx_bounded(n_dot_v, n_dot_l, alpha);
            let f0 = pbr_f0(material);
            let fresnel = fresnel_schlick_bounded(f0, Bounded::exact(1.0), l_dot_h);
            let lobe = fresnel.scale(dv);
            if terms.multiscatter {
                let compensation =
                    energy_compensation_bounded(f0, specular_albedo_bounded(n_dot_v, alpha));
                lobe.zip(compensation, |x, y| x * y)
            } else {
                lobe
            }
        } else {
            zero
        };
        // The shader accumulates both lobes onto an exact zero: the first sum is exact.
        let lobes = diffuse + specular;
        let lit = radiance.zip(lobes.scale(n_dot_l), |x, y| x * y);
        if terms.ambient {
            lit + ambient.zip(BVec3::input(material.base_color), |x, y| x * y)
        } else {
            lit
        }
    }

    /// `pbr_directional_light(material, light, n, v)`: the incidence's rule, [`pbr_shade_from`]'s
    /// and the product with the strength (u).
    pub fn pbr_directional_light(
        material: &PbrMaterial,
        light: &DirectionalLight,
        normal: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        pbr_directional_light_bounded(
            material,
            light,
            BVec3::input(normal),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn pbr_directional_light_bounded(
        material: &PbrMaterial,
        light: &DirectionalLight,
        normal: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        lit_by_bounded(
            material,
            directional_incidence_bounded(light, range),
            [light.ambient, light.diffuse],
            normal,
            view_dir,
            range,
        )
    }

    /// `pbr_point_light(material, light, n, frag, v)`: [`crate::accuracy::point_incidence`]'s
    /// rule, [`pbr_shade_from`]'s and the product with the falloff (u).
    pub fn pbr_point_light(
        material: &PbrMaterial,
        light: &PointLight,
        normal: Vec3,
        frag_pos: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        pbr_point_light_bounded(
            material,
            light,
            BVec3::input(normal),
            BVec3::input(frag_pos),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn pbr_point_light_bounded(
        material: &PbrMaterial,
        light: &PointLight,
        normal: BVec3,
        frag_pos: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        lit_by_bounded(
            material,
            point_incidence_bounded(light, frag_pos, range),
            [light.ambient, light.diffuse],
            normal,
            view_dir,
            range,
        )
    }

    /// `pbr_spot_light(material, light, n, frag, v)`: [`crate::accuracy::spot_incidence`]'s
    /// rule, [`pbr_shade_from`]'s and the product with the strength (u).
    pub fn pbr_spot_light(
        material: &PbrMaterial,
        light: &SpotLight,
        normal: Vec3,
        frag_pos: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        pbr_spot_light_bounded(
            material,
            light,
            BVec3::input(normal),
            BVec3::input(frag_pos),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn pbr_spot_light_bounded(
        material: &PbrMaterial,
        light: &SpotLight,
        normal: BVec3,
        frag_pos: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        lit_by_bounded(
            material,
            spot_incidence_bounded(light, frag_pos, range),
            [light.ambient, light.diffuse],
            normal,
            view_dir,
            range,
        )
    }

    /// The strength `w` times [`pbr_shade_from`]'s bound along `dir`, for `intensities`
    /// (ambient, radiance): each caster's light, the product u.
    fn lit_by_bounded(
        material: &PbrMaterial,
        (dir, w): (BVec3, Bounded),
        intensities: [Vec3; 2],
        normal: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        let intensities = intensities.map(BVec3::input);
        let terms = PbrTerms::COMPLETE;
        pbr_shade_from_bounded(terms, material, intensities, normal, dir, view_dir, range).scale(w)
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::pbr`: pbr_f0, pbr_diffuse_color, pbr_shade_from and one light of each kind.

    use glam::Vec3;
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::functions::directional::cases::with_direction;
    use crate::functions::light::cases::near_mirror;
    use crate::functions::point::cases::{at, light_and_fragment, stress_lights};
    use crate::functions::spot::cases::{spot_and_fragment, spot_from};
    use crate::layout::{DirectionalLight, PbrMaterial, PointLight};
    use crate::verify::cases::three_scaled;
    use crate::verify::sample::{
        STRESS_COSINES, color, directional_light, intensities, stress_cones, stress_pairs,
        stress_vectors, uniform, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{accuracy, reference};

    /// The rule of pbr_shade_from, shared by the lights that use it.
    const SHADE: &str = "dot γ(3) and clamp for each cosine, h by normalize's rule, alpha, Burley, GGX (cross form), Smith and Schlick of those, lobes' products and sums u, radiance and ambient products and sum u";

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::pbr::pbr_f0",
                domain: "base colours in [0, 1), metallic and reflectance in [-0.25, 1.25) (a quarter exactly 0 or 1)",
                rule: "clamps exact, 0.16 rounded, products and sum u",
                sample: |rng, _| (pbr_material(rng),),
                edges: material_edges,
                stress: material_stress,
                check: |(m,), g, _| {
                    three_scaled(
                        g,
                        reference::pbr_f0(m.into()),
                        accuracy::pbr_f0(&m),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::pbr::pbr_diffuse_color",
                domain: "as for pbr_f0",
                rule: "clamp exact, difference and product u",
                sample: |rng, _| (pbr_material(rng),),
                edges: material_edges,
                stress: material_stress,
                check: |(m,), g, _| {
                    three_scaled(
                        g,
                        reference::pbr_diffuse_color(m.into()),
                        accuracy::pbr_diffuse_color(&m),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::pbr::pbr_shade_from",
                domain: "materials as for pbr_f0 with perceptual roughness in [0, 1], ambient in [-0.2, 0.2), radiance in [0, 4), unit n and l, v near the mirror direction half of the time (some below the surface)",
                rule: SHADE,
                sample: |rng, _| {
                    let [ambient, _, _] = intensities(rng);
                    let radiance = color(rng, 0.0, 4.0);
                    let n = unit(rng);
                    let l = unit(rng);
                    let v = near_mirror(rng, n, l);
                    (pbr_material(rng), ambient, radiance, n, l, v)
                },
                edges: || {
                    let (a, r) = (Vec3::splat(0.03), Vec3::ONE);
                    let (s, c) = (0.6f32, 0.8f32);
                    let l = Vec3::new(0.0, s, c);
                    let mirror = Vec3::new(0.0, -s, c);
                    let mut out = Vec::new();
                    for m in edge_materials() {
                        for (n, l, v) in [
                            (Vec3::Z, l, mirror),
                            (Vec3::Z, Vec3::Z, Vec3::Z),
                            (Vec3::Z, Vec3::ZERO, Vec3::Z),
                            (Vec3::ZERO, l, Vec3::Z),
                            (Vec3::Z, l, Vec3::ZERO),
                            (Vec3::Z, -l, Vec3::Z),
                            (Vec3::Z, l, -l),
                            (Vec3::Z, l, -mirror),
                            (Vec3::Z, Vec3::X, Vec3::Z),
                            (Vec3::Z, Vec3::X, Vec3::NEG_X),
                            (Vec3::Z, Vec3::X, Vec3::Y),
                        ] {
                            out.push((m, a, r, n, l, v));
                        }
                    }
                    out
                },
                stress: || {
                    let materials = stress_materials();
                    let mut out = Vec::new();
                    for (i, (n, l)) in stress_pairs().into_iter().enumerate() {
                        let n64 = n.as_dvec3();
                        let mirror = (-l.as_dvec3() + 2.0 * n64.dot(l.as_dvec3()) * n64).as_vec3();
                        for (k, v) in [mirror, n, l, -l, -mirror, Vec3::ZERO].into_iter().enumerate() {
                            let m = materials[(i + k) % materials.len()];
                            out.push((m, Vec3::splat(0.1), Vec3::new(1.0, 2.0, 4.0), n, l, v));
                        }
                    }
                    // Grazing lights and views at every stress cosine.
                    for &c in &STRESS_COSINES {
                        let c = c.clamp(-1.0, 1.0);
                        let s = (1.0 - c * c).max(0.0).sqrt();
                        let d = Vec3::new(s, 0.0, c);
                        for m in materials.iter().step_by(3) {
                            out.push((*m, Vec3::ZERO, Vec3::ONE, Vec3::Z, d, Vec3::Z));
                            out.push((*m, Vec3::ZERO, Vec3::ONE, Vec3::Z, Vec3::Z, d));
                            out.push((*m, Vec3::ZERO, Vec3::ONE, Vec3::Z, d, d * Vec3::new(-1.0, 1.0, 1.0)));
                        }
                    }
                    out
                },
                check: |(m, a, r, n, l, v), g, range| {
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_shade_from(m.into(), d(a), d(r), d(n), d(l), d(v)),
                        accuracy::pbr_shade_from(&m, a, r, n, l, v, range),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::pbr::pbr_directional_light",
                domain: "materials as for pbr_shade_from, directional lights as candela::directional's domain, unit n and v (half near the mirror direction)",
                rule: "directional_incidence's rule, pbr_shade_from's, and their product u",
                sample: |rng, _| {
                    let light = directional_light(rng);
                    let n = unit(rng);
                    let l = (-light.direction).normalize_or_zero();
                    (pbr_material(rng), light, n, near_mirror(rng, n, l))
                },
                edges: || {
                    let mut out = Vec::new();
                    for m in edge_materials() {
                        for light in edge_directionals() {
                            for n in [Vec3::Z, Vec3::ZERO, Vec3::NEG_Z] {
                                out.push((m, light, n, Vec3::Z));
                            }
                        }
                    }
                    out
                },
                stress: || {
                    let materials = stress_materials();
                    stress_vectors()
                        .into_iter()
                        .enumerate()
                        .flat_map(|(i, axis)| {
                            let m = materials[i % materials.len()];
                            let light = with_direction(axis);
                            let l = (-axis).normalize_or_zero();
                            let n = if l == Vec3::ZERO { Vec3::Z } else { l };
                            [n, -l, Vec3::ZERO].map(|v| (m, light, n, v))
                        })
                        .collect()
                },
                check: |(m, light, n, v), g, range| {
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_directional_light(m.into(), light.into(), d(n), d(v)),
                        accuracy::pbr_directional_light(&m, &light, n, v, range),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::pbr::pbr_point_light",
                domain: "materials as for pbr_shade_from, point lights and fragments as candela::point's domain, unit n and v (half near the mirror direction)",
                rule: "point_incidence's rule, pbr_shade_from's, and their product u",
                sample: |rng, _| {
                    let (light, frag) = light_and_fragment(rng);
                    let n = unit(rng);
                    let l = (light.position - frag).normalize_or_zero();
                    (pbr_material(rng), light, n, frag, near_mirror(rng, n, l))
                },
                edges: || {
                    let mut out = Vec::new();
                    for m in edge_materials() {
                        for (light, frag) in edge_points() {
                            for n in [Vec3::Z, Vec3::ZERO, Vec3::NEG_Z] {
                                out.push((m, light, n, frag, Vec3::Z));
                            }
                        }
                    }
                    out
                },
                stress: || {
                    let materials = stress_materials();
                    let mut out = Vec::new();
                    for (i, (light, frag)) in stress_lights().into_iter().enumerate() {
                        let m = materials[i % materials.len()];
                        let (n, views) = facing(light.position, frag);
                        out.extend(views.map(|v| (m, light, n, frag, v)));
                    }
                    out
                },
                check: |(m, light, n, frag, v), g, range| {
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_point_light(m.into(), light.into(), d(n), d(frag), d(v)),
                        accuracy::pbr_point_light(&m, &light, n, frag, v, range),
                    )
                },
            }
            .case(),
            Declaration {
                function: "candela::pbr::pbr_spot_light",
                domain: "materials as for pbr_shade_from, spotlights and fragments as candela::spot's domain, unit n and v (half near the mirror direction)",
                rule: "spot_incidence's rule, pbr_shade_from's, and their product u",
                sample: |rng, _| {
                    let (light, frag) = spot_and_fragment(rng);
                    let n = unit(rng);
                    let l = (light.position - frag).normalize_or_zero();
                    (pbr_material(rng), light, n, frag, near_mirror(rng, n, l))
                },
                edges: || {
                    let lamp = at(Vec3::new(0.0, 0.0, 3.0), ([1.0, 0.09, 0.032], 0.0));
                    let mut out = Vec::new();
                    for m in edge_materials() {
                        for cone in stress_cones() {
                            for axis in [Vec3::NEG_Z, Vec3::ZERO, Vec3::X] {
                                let light = spot_from(&lamp, axis, cone);
                                out.push((m, light, Vec3::Z, Vec3::ZERO, Vec3::Z));
                                out.push((m, light, Vec3::Z, lamp.position, Vec3::Z));
                            }
                        }
                    }
                    out
                },
                stress: || {
                    let materials = stress_materials();
                    let cones = stress_cones();
                    let axes = stress_vectors();
                    let mut out = Vec::new();
                    for (i, (light, frag)) in stress_lights().into_iter().enumerate() {
                        let spot = spot_from(&light, axes[i % axes.len()], cones[i % cones.len()]);
                        let m = materials[i % materials.len()];
                        let (n, views) = facing(light.position, frag);
                        out.extend(views.map(|v| (m, spot, n, frag, v)));
                    }
                    out
                },
                check: |(m, light, n, frag, v), g, range| {
                    let d = |x: Vec3| x.as_dvec3();
                    three_scaled(
                        g,
                        reference::pbr_spot_light(m.into(), light.into(), d(n), d(frag), d(v)),
                        accuracy::pbr_spot_light(&m, &light, n, frag, v, range),
                    )
                },
            }
            .case(),
        ]
    }

    /// A stress light's geometry at `frag`: the normal facing the light at `position` (+z where
    /// the light is at the fragment), and views along it, opposite the light, and zero.
    fn facing(position: Vec3, frag: Vec3) -> (Vec3, [Vec3; 3]) {
        let l = (position - frag).normalize_or_zero();
        let n = if l == Vec3::ZERO { Vec3::Z } else { l };
        (n, [n, -l, Vec3::ZERO])
    }

    /// The edge materials as one-argument cases.
    fn material_edges() -> Vec<(PbrMaterial,)> {
        edge_materials().into_iter().map(|m| (m,)).collect()
    }

    /// The stress materials as one-argument cases.
    fn material_stress() -> Vec<(PbrMaterial,)> {
        stress_materials().into_iter().map(|m| (m,)).collect()
    }

    /// A random metallic-roughness material: base colour and emission in [0, 1), metallic and
    /// reflectance in [-0.25, 1.25) (a quarter of each exactly 0 or 1), perceptual roughness in
    /// [0, 1] (one in ten exactly 0, a mirror, which the clamp settles).
    pub(crate) fn pbr_material(rng: &mut StdRng) -> PbrMaterial {
        let unit_interval = |rng: &mut StdRng| match rng.random_range(0..8) {
            0 => 0.0,
            1 => 1.0,
            _ => uniform(rng, -0.25, 1.25),
        };
        let metallic = unit_interval(rng);
        let reflectance = unit_interval(rng);
        let perceptual_roughness = if rng.random_bool(0.1) {
            0.0
        } else {
            uniform(rng, 0.0, 1.0)
        };
        PbrMaterial {
            base_color: color(rng, 0.0, 1.0),
            metallic,
            emissive: color(rng, 0.0, 1.0),
            perceptual_roughness,
            reflectance,
        }
    }

    /// The edges of a material: metallic 0 and 1, roughness 0, 0.045 and 1, reflectance 0 and
    /// 1 (f0 = 0 and 0.16), a white and a black base colour, and a gold metal.
    pub(crate) fn edge_materials() -> Vec<PbrMaterial> {
        let mut out = Vec::new();
        for base_color in [Vec3::ONE, Vec3::ZERO, Vec3::new(1.0, 0.766, 0.336)] {
            for metallic in [0.0, 1.0] {
                for perceptual_roughness in [0.0, 0.045, 1.0] {
                    for reflectance in [0.0, 0.5, 1.0] {
                        out.push(PbrMaterial {
                            base_color,
                            metallic,
                            emissive: Vec3::ZERO,
                            perceptual_roughness,
                            reflectance,
                        });
                    }
                }
            }
        }
        out
    }

    /// Materials at the numeric edges: subnormal, tiny, negative and huge members.
    pub(crate) fn stress_materials() -> Vec<PbrMaterial> {
        let values = [0.0f32, 1e-40, 1e-20, 0.5, 1.0, -1.0, 2.0, 1e20, -3e38];
        let mut out = Vec::new();
        for (i, &x) in values.iter().enumerate() {
            let y = values[(i + 3) % values.len()];
            let z = values[(i + 5) % values.len()];
            out.push(PbrMaterial {
                base_color: Vec3::new(0.5, 0.25, 1.0),
                metallic: x,
                emissive: Vec3::ZERO,
                perceptual_roughness: y,
                reflectance: z,
            });
        }
        out.push(PbrMaterial {
            base_color: Vec3::new(1e-40, 1e-20, 1.0),
            ..PbrMaterial::new(Vec3::ONE, 1.0, 0.0)
        });
        out
    }

    /// A white directional light (ambient 0.03, radiance 1) in the lecture's and the degenerate
    /// directions.
    fn edge_directionals() -> Vec<DirectionalLight> {
        [
            Vec3::new(-0.2, -1.0, -0.3),
            Vec3::NEG_Z,
            Vec3::X,
            Vec3::ZERO,
            Vec3::new(3e38, -3e38, 1.0),
        ]
        .map(|d| DirectionalLight {
            ambient: Vec3::splat(0.03),
            diffuse: Vec3::ONE,
            ..with_direction(d)
        })
        .to_vec()
    }

    /// The light at the fragment, the inverse square with a range, and the lecture's lamp.
    fn edge_points() -> Vec<(PointLight, Vec3)> {
        let lamp = Vec3::new(1.2, 1.0, 2.0);
        let frag = Vec3::new(0.0, 0.0, 0.5);
        vec![
            (at(lamp, ([1.0, 0.09, 0.032], 0.0)), frag),
            (at(lamp, ([1.0, 0.09, 0.032], 0.0)), lamp),
            (at(lamp, ([0.0, 0.0, 1.0], 0.0)), lamp),
            (at(lamp, ([0.0, 0.0, 1.0], 5.0)), frag),
            (at(Vec3::new(1e20, 0.0, 0.0), ([0.0, 0.0, 1.0], 0.0)), frag),
        ]
    }
}
