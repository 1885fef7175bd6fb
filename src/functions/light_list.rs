//! `candela::light_list` (`wgsl/light_list.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::{DLightList, DPackedLight};
    use glam::{DVec3, DVec4};

    use crate::defs::Lobe;
    use crate::defs::Terms;
    use crate::functions::light::twin::shade_from_with;
    use crate::reference::{
        DDirectionalLight, DMaterial, DPointLight, DSpotLight, directional_incidence,
        normalize_or_zero, point_incidence, spot_incidence,
    };

    /// `PackedLight.kind` of a directional light (`LIGHT_DIRECTIONAL` in `candela::light_list`).
    pub use crate::defs::{LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT};

    impl DPackedLight {
        /// The light as a spotlight (all of its members).
        pub fn spot(&self) -> DSpotLight {
            DSpotLight {
                position: self.position,
                range: self.range,
                direction: self.direction,
                cos_inner: self.cos_inner,
                attenuation: self.attenuation,
                cos_outer: self.cos_outer,
                ambient: self.ambient,
                diffuse: self.diffuse,
                specular: self.specular,
            }
        }

        /// The light as a point light.
        pub fn point(&self) -> DPointLight {
            self.spot().point()
        }

        /// The light as a directional light.
        pub fn directional(&self) -> DDirectionalLight {
            DDirectionalLight {
                direction: self.direction,
                ambient: self.ambient,
                diffuse: self.diffuse,
                specular: self.specular,
            }
        }
    }

    /// The kind's incidence, (0, 0, 0, 0) for an unknown kind. Twin of
    /// `candela::light_list::packed_incidence`.
    pub fn packed_incidence(light: DPackedLight, frag_pos: DVec3) -> DVec4 {
        match light.kind {
            LIGHT_DIRECTIONAL => directional_incidence(light.directional()),
            LIGHT_POINT => point_incidence(light.point(), frag_pos),
            LIGHT_SPOT => spot_incidence(light.spot(), frag_pos),
            _ => DVec4::ZERO,
        }
    }

    /// The incidence's strength times `shade_from` with the light's intensities. Twin of
    /// `candela::light_list::packed_light` without defs.
    pub fn packed_light(
        material: DMaterial,
        light: DPackedLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        packed_light_with(Lobe::Phong, material, light, normal, frag_pos, view_dir)
    }

    fn packed_light_with(
        lobe: Lobe,
        material: DMaterial,
        light: DPackedLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let incidence = packed_incidence(light, frag_pos);
        let intensities = [light.ambient, light.diffuse, light.specular];
        incidence.w
            * shade_from_with(
                lobe,
                material,
                intensities,
                normal,
                incidence.truncate(),
                view_dir,
            )
    }

    /// `list.ambient * m.ambient` plus the contributions of lights `first..first + count`, cut to
    /// the list. Twin of `candela::light_list::shade_light_range` without defs, the module's buffer
    /// passed as `list`.
    pub fn shade_light_range(
        material: DMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        first: u32,
        count: u32,
        list: &DLightList,
    ) -> DVec3 {
        shade_light_range_with(
            Terms::COMPLETE,
            material,
            normal,
            frag_pos,
            view_pos,
            first,
            count,
            list,
        )
    }

    /// `candela::light_list::shade_light_range` as composed for `terms` (a variant's term defs).
    #[allow(clippy::too_many_arguments)]
    pub fn shade_light_range_with(
        terms: Terms,
        material: DMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        first: u32,
        count: u32,
        list: &DLightList,
    ) -> DVec3 {
        let (lobe, material) = terms.apply(material);
        let norm = normalize_or_zero(normal);
        let view_dir = normalize_or_zero(view_pos - frag_pos);
        let begin = (first as usize).min(list.lights.len());
        let end = begin + (count as usize).min(list.lights.len() - begin);
        let mut color = list.ambient * material.ambient;
        for light in &list.lights[begin..end] {
            color += packed_light_with(lobe, material, *light, norm, frag_pos, view_dir);
        }
        color
    }

    /// [`shade_light_range`] over the whole list. Twin of `candela::light_list::shade_light_list`
    /// without defs.
    pub fn shade_light_list(
        material: DMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
        list: &DLightList,
    ) -> DVec3 {
        shade_light_range(material, normal, frag_pos, view_pos, 0, u32::MAX, list)
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::Material;
    use crate::accuracy::{BVec3, Bounded};
    use crate::defs::NumericRange;
    use crate::defs::{Lobe, Terms};
    use crate::functions::directional::bound::{
        directional_incidence_bounded, directional_light_bounded,
    };
    use crate::functions::lights::bound::{sum_terms, with_terms};
    use crate::functions::point::bound::{point_incidence_bounded, point_light_bounded};
    use crate::functions::spot::bound::{spot_incidence_bounded, spot_light_bounded};
    use crate::functions::vector::bound::{direction_to_bounded, normalize_zero_bounded};
    use crate::layout::{LightList, PackedLight};
    use crate::reference::{LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT};

    /// `packed_incidence(light, frag)`: the kind's own bound ([`crate::accuracy::directional_incidence`],
    /// [`crate::accuracy::point_incidence`], [`crate::accuracy::spot_incidence`]); exactly 0 for an unknown kind. As
    /// `[x, y, z, w]`.
    pub fn packed_incidence(
        light: &PackedLight,
        frag_pos: Vec3,
        range: NumericRange,
    ) -> [Bounded; 4] {
        let frag = BVec3::input(frag_pos);
        let (dir, w) = match light.kind {
            LIGHT_DIRECTIONAL => directional_incidence_bounded(&light.directional(), range),
            LIGHT_POINT => point_incidence_bounded(&light.point(), frag, range),
            LIGHT_SPOT => spot_incidence_bounded(&light.spot(), frag, range),
            _ => (BVec3::exact(glam::DVec3::ZERO), Bounded::exact(0.0)),
        };
        [dir.0[0], dir.0[1], dir.0[2], w]
    }

    /// `packed_light(material, light, n, frag, v)`: the kind's light's bound
    /// ([`crate::accuracy::directional_light`], [`crate::accuracy::point_light`], [`crate::accuracy::spot_light`]; the same
    /// operations in the same order); exactly 0 for an unknown kind.
    pub fn packed_light(
        material: &Material,
        light: &PackedLight,
        normal: Vec3,
        frag_pos: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        packed_light_bounded(
            Lobe::Phong,
            material,
            light,
            BVec3::input(normal),
            BVec3::input(frag_pos),
            BVec3::input(view_dir),
            range,
        )
    }

    pub(crate) fn packed_light_bounded(
        lobe: Lobe,
        material: &Material,
        light: &PackedLight,
        normal: BVec3,
        frag_pos: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        match light.kind {
            LIGHT_DIRECTIONAL => directional_light_bounded(
                lobe,
                material,
                &light.directional(),
                normal,
                view_dir,
                range,
            ),
            LIGHT_POINT => point_light_bounded(
                lobe,
                material,
                &light.point(),
                normal,
                frag_pos,
                view_dir,
                range,
            ),
            LIGHT_SPOT => spot_light_bounded(
                lobe,
                material,
                &light.spot(),
                normal,
                frag_pos,
                view_dir,
                range,
            ),
            _ => BVec3::exact(glam::DVec3::ZERO),
        }
    }

    /// `shade_light_range(material, n, frag, view, first, count)` over `list` (the module's buffer):
    /// the normal and the view direction by candela::vector::direction_to's rule, once; each light's
    /// [`packed_light`] bound; per channel the sum of the ambient term and the run's, in any order.
    // The WGSL function's arguments in its order, then the numeric path.
    #[allow(clippy::too_many_arguments)]
    pub fn shade_light_range(
        material: &Material,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        first: u32,
        count: u32,
        list: &LightList,
        range: NumericRange,
    ) -> BVec3 {
        shade_light_range_lobe(
            Lobe::Phong,
            material,
            normal,
            frag_pos,
            view_pos,
            first,
            count,
            list,
            range,
        )
    }

    /// [`shade_light_range`] as composed for `terms` (see [`crate::accuracy::shade_lights_with`]).
    #[allow(clippy::too_many_arguments)]
    pub fn shade_light_range_with(
        terms: Terms,
        material: &Material,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        first: u32,
        count: u32,
        list: &LightList,
        range: NumericRange,
    ) -> BVec3 {
        let (lobe, material) = with_terms(terms, material);
        shade_light_range_lobe(
            lobe, &material, normal, frag_pos, view_pos, first, count, list, range,
        )
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn shade_light_range_lobe(
        lobe: Lobe,
        material: &Material,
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
        let mut terms = vec![colour(list.ambient).zip(colour(material.ambient), |a, b| a * b)];
        for light in &list.lights[begin..end] {
            terms.push(packed_light_bounded(
                lobe, material, light, norm, frag, view_dir, range,
            ));
        }
        sum_terms(&terms)
    }

    /// `shade_light_list(material, n, frag, view)` over `list`: [`shade_light_range`] of every light.
    pub fn shade_light_list(
        material: &Material,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        list: &LightList,
        range: NumericRange,
    ) -> BVec3 {
        shade_light_range(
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
    //! `candela::light_list`: packed_incidence, packed_light, shade_light_range, shade_light_list.
    //! The last two read the module's buffer: the cases bind a list of their own at its default
    //! place, @group(2) @binding(0), as a storage buffer.

    use std::sync::OnceLock;

    use glam::Vec3;
    use rand::rngs::StdRng;
    use rand::{Rng, SeedableRng};

    use crate::functions::directional::cases::with_direction;
    use crate::functions::light::cases::{coral, near_mirror};
    use crate::functions::point::cases::{at, stress_lights};
    use crate::functions::spot::cases::spot_from;
    use crate::gpu::{Binding, Call};
    use crate::layout::{LightList, PackedLight};
    use crate::verify::cases::{four_scaled, three_scaled};
    use crate::verify::sample::{
        STRESS_SHININESS, directional_light, material, point, point_light, spot_light,
        stress_cones, stress_vectors, uniform, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{Material, accuracy, reference};

    /// A light of a random kind near `frag` (one in fifty of an unknown kind, which gives nothing).
    fn random_light(rng: &mut StdRng, frag: Vec3) -> PackedLight {
        match rng.random_range(0..50) {
            0 => PackedLight {
                kind: 7,
                ..point_light(rng).into()
            },
            k if k % 3 == 0 => directional_light(rng).into(),
            k if k % 3 == 1 => point_light(rng).into(),
            _ => spot_light(rng, frag).into(),
        }
    }

    /// Every kind in its degenerate forms: a zero direction, the light at `frag`, a light 1e20 away,
    /// every stress falloff and cone, and unknown kinds.
    fn degenerate_lights(frag: Vec3) -> Vec<PackedLight> {
        let mut out: Vec<PackedLight> = vec![
            with_direction(Vec3::ZERO).into(),
            with_direction(Vec3::new(3e38, -3e38, 1.0)).into(),
            at(frag, ([1.0, 0.09, 0.032], 0.0)).into(),
            at(frag, ([0.0, 0.0, 1.0], 0.0)).into(),
            at(frag + Vec3::new(1e20, 0.0, 0.0), ([0.0, 0.0, 1.0], 0.0)).into(),
            PackedLight {
                kind: 3,
                ..at(frag, ([1.0, 0.0, 0.0], 0.0)).into()
            },
            PackedLight {
                kind: u32::MAX,
                ..with_direction(Vec3::Y).into()
            },
        ];
        for (k, range) in crate::verify::sample::stress_falloffs() {
            out.push(at(frag + Vec3::new(0.0, 1.0, 1.0), (k, range)).into());
        }
        let lamp = at(frag + Vec3::new(0.0, 0.0, 3.0), ([1.0, 0.09, 0.032], 0.0));
        for cone in stress_cones() {
            out.push(spot_from(&lamp, Vec3::NEG_Z, cone).into());
            out.push(spot_from(&lamp, Vec3::ZERO, cone).into());
        }
        out
    }

    /// The point the degenerate lights of the lists gather around.
    pub(crate) const GATHER: Vec3 = Vec3::new(0.5, -0.25, 1.0);

    /// shade_light_range's list: 1024 lights of random kinds, then the degenerate ones.
    pub fn range_list() -> &'static LightList {
        static LIST: OnceLock<LightList> = OnceLock::new();
        LIST.get_or_init(|| {
            let mut rng = StdRng::seed_from_u64(1024);
            let mut lights: Vec<PackedLight> = (0..1024)
                .map(|_| {
                    let frag = point(&mut rng, 10.0);
                    random_light(&mut rng, frag)
                })
                .collect();
            lights.extend(degenerate_lights(GATHER));
            LightList {
                ambient: [0.02, 0.03, 0.04].into(),
                lights,
            }
        })
    }

    /// shade_light_list's list: a scene of eight lights, two of each kind and two degenerate.
    pub fn scene_list() -> &'static LightList {
        static LIST: OnceLock<LightList> = OnceLock::new();
        LIST.get_or_init(|| {
            let mut rng = StdRng::seed_from_u64(8);
            let frag = Vec3::ZERO;
            let mut lights: Vec<PackedLight> = vec![
                directional_light(&mut rng).into(),
                directional_light(&mut rng).into(),
                point_light(&mut rng).into(),
                point_light(&mut rng).into(),
                spot_light(&mut rng, frag).into(),
                spot_light(&mut rng, frag).into(),
            ];
            let degenerate = degenerate_lights(GATHER);
            lights.extend([degenerate[0], degenerate[2]]);
            LightList {
                ambient: [0.05, 0.05, 0.05].into(),
                lights,
            }
        })
    }

    /// The call with `list` bound where `candela::light_list` reads it without defs.
    pub(crate) fn with_list(call: Call, list: &LightList) -> Call {
        call.with_binding(Binding {
            group: 2,
            binding: 0,
            uniform: false,
            bytes: list.storage_bytes(),
        })
    }

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::light_list::packed_incidence",
            domain: "lights of every kind (and unknown ones) as their own functions' domains",
            rule: "the kind's incidence rule; exact 0 for an unknown kind",
            sample: |rng, _| {
                let frag = point(rng, 10.0);
                incidence_args(&random_light(rng, frag), frag)
            },
            edges: || {
                degenerate_lights(GATHER)
                    .iter()
                    .map(|l| incidence_args(l, GATHER))
                    .collect()
            },
            stress: || {
                stress_packed()
                    .into_iter()
                    .map(|(l, frag)| incidence_args(&l, frag))
                    .collect()
            },
            check: |(light, frag), g, range| {
                four_scaled(
                    g,
                    reference::packed_incidence(light.into(), frag.as_dvec3()),
                    accuracy::packed_incidence(&light, frag, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::light_list::packed_light",
            domain: "as for packed_incidence, colours in [0, 1), unit n and v",
            rule: "the kind's light rule; exact 0 for an unknown kind",
            sample: |rng, _| {
                let frag = point(rng, 10.0);
                let light = random_light(rng, frag);
                let n = unit(rng);
                let l = (light.position - frag).normalize_or_zero();
                light_args(&material(rng), &light, n, frag, near_mirror(rng, n, l))
            },
            edges: || {
                degenerate_lights(GATHER)
                    .iter()
                    .flat_map(|l| {
                        [Vec3::Z, Vec3::ZERO].map(|n| light_args(&coral(), l, n, GATHER, Vec3::Z))
                    })
                    .collect()
            },
            stress: || {
                stress_packed()
                    .into_iter()
                    .enumerate()
                    .map(|(i, (l, frag))| {
                        let m = Material {
                            shininess: STRESS_SHININESS[i % STRESS_SHININESS.len()],
                            ..coral()
                        };
                        light_args(&m, &l, Vec3::Y, frag, Vec3::Z)
                    })
                    .collect()
            },
            check: |(m, light, n, frag, v), g, range| {
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::packed_light(m.into(), light.into(), d(n), d(frag), d(v)),
                    accuracy::packed_light(&m, &light, n, frag, v, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::light_list::shade_light_range",
            domain: "a list of 1024 lights of random kinds and its degenerate ones; runs of 0 to 8 lights from anywhere in it, points in [-10, 10)^3",
            rule: "normalize's rule twice, each light's packed_light rule, sum of 1 + n terms γ(n) in any order",
            sample: |rng, _| {
                let len = range_list().lights.len() as u32;
                let first = rng.random_range(0..len + 4);
                let count = rng.random_range(0..=8);
                let normal = unit(rng) * uniform(rng, 0.1, 10.0);
                let m = material(rng);
                range_args_of(&m, normal, point(rng, 10.0), point(rng, 10.0), first, count)
            },
            edges: || {
                let len = range_list().lights.len() as u32;
                let (frag, eye) = (GATHER, GATHER + Vec3::new(0.0, 0.0, 4.0));
                let runs = [
                    (0, 0),
                    (0, 1024),
                    (0, u32::MAX),
                    (1024, len - 1024),
                    (len, 5),
                    (len - 1, 5),
                    (u32::MAX, u32::MAX),
                    (17, 0),
                ];
                let mut out: Vec<RangeArgs> = runs
                    .iter()
                    .map(|&(first, count)| {
                        range_args_of(&coral(), Vec3::Z, frag, eye, first, count)
                    })
                    .collect();
                out.push(range_args_of(&coral(), Vec3::ZERO, frag, eye, 1024, 8));
                out.push(range_args_of(&coral(), Vec3::Z, frag, frag, 1024, 8));
                out
            },
            stress: || {
                let len = range_list().lights.len() as u32;
                let mut out = Vec::new();
                for first in 1024..len {
                    for (normal, eye) in [(Vec3::Z, GATHER + Vec3::Y), (Vec3::ZERO, GATHER)] {
                        out.push(range_args_of(&coral(), normal, GATHER, eye, first, 1));
                    }
                }
                for scale in [1e-20f32, 1.0, 1e20] {
                    let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
                    out.push(range_args_of(&coral(), Vec3::Z, frag, -frag, 0, 64));
                }
                out
            },
            check: |(m, n, frag, view, first, count), g, range| {
                let list = range_list();
                let d = |x: Vec3| x.as_dvec3();
                three_scaled(
                    g,
                    reference::shade_light_range(
                        m.into(),
                        d(n),
                        d(frag),
                        d(view),
                        first,
                        count,
                        &list.into(),
                    ),
                    accuracy::shade_light_range(&m, n, frag, view, first, count, list, range),
                )
            },
        }
        .case()
        .with_call(|call| with_list(call, range_list())),
        Declaration {
            function: "candela::light_list::shade_light_list",
            domain: "a list of 8 lights (two of each kind, two degenerate) and a scene ambient; colours in [0, 1), normals of length 0.1..10, points in [-10, 10)^3",
            rule: "as for shade_light_range over the whole list",
            sample: |rng, _| {
                let normal = unit(rng) * uniform(rng, 0.1, 10.0);
                let m = material(rng);
                sum_args_of(&m, normal, point(rng, 10.0), point(rng, 10.0))
            },
            edges: || {
                let eye = Vec3::new(0.0, 0.0, 4.0);
                vec![
                    sum_args_of(&coral(), Vec3::Z, Vec3::ZERO, eye),
                    sum_args_of(&coral(), Vec3::ZERO, Vec3::ZERO, eye),
                    sum_args_of(&coral(), Vec3::Z, GATHER, GATHER),
                    sum_args_of(&coral(), Vec3::Z, Vec3::splat(1e20), Vec3::splat(-1e20)),
                ]
            },
            stress: || {
                let mut out = Vec::new();
                for scale in [0.0f32, 1e-20, 1e-10, 1.0, 1e10, 1e20] {
                    let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
                    for normal in [
                        Vec3::Z,
                        Vec3::ZERO,
                        Vec3::Z * 1e-30,
                        Vec3::new(0.0, 1.0, 2.0) * 1e30,
                    ] {
                        for (k, shininess) in STRESS_SHININESS.into_iter().enumerate() {
                            let m = Material {
                                shininess,
                                ..coral()
                            };
                            let eye = if k % 2 == 0 {
                                frag
                            } else {
                                frag + Vec3::Y * scale
                            };
                            out.push(sum_args_of(&m, normal, frag, eye));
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
                    reference::shade_light_list(m.into(), d(n), d(frag), d(view), &list.into()),
                    accuracy::shade_light_list(&m, n, frag, view, list, range),
                )
            },
        }
        .case()
        .with_call(|call| with_list(call, scene_list())),
    ]
    }

    /// Every point light of the stress set as each kind.
    fn stress_packed() -> Vec<(PackedLight, Vec3)> {
        let cones = stress_cones();
        let axes = stress_vectors();
        let mut out = Vec::new();
        for (i, (p, frag)) in stress_lights().into_iter().enumerate() {
            out.push((p.into(), frag));
            let axis = axes[i % axes.len()];
            out.push((spot_from(&p, axis, cones[i % cones.len()]).into(), frag));
            out.push((with_direction(axis).into(), frag));
        }
        out
    }

    fn incidence_args(light: &PackedLight, frag: Vec3) -> (PackedLight, Vec3) {
        (*light, frag)
    }

    /// packed_light's arguments: the material, the light, n, the fragment and v.
    type LightArgs = (Material, PackedLight, Vec3, Vec3, Vec3);

    fn light_args(m: &Material, light: &PackedLight, n: Vec3, frag: Vec3, v: Vec3) -> LightArgs {
        (*m, *light, n, frag, v)
    }

    /// shade_light_list's arguments: the material, the normal, the fragment and the viewer.
    type SumArgs = (Material, Vec3, Vec3, Vec3);

    fn sum_args_of(m: &Material, normal: Vec3, frag: Vec3, view: Vec3) -> SumArgs {
        (*m, normal, frag, view)
    }

    /// shade_light_range's arguments: shade_light_list's, the first light and the count.
    type RangeArgs = (Material, Vec3, Vec3, Vec3, u32, u32);

    fn range_args_of(
        m: &Material,
        normal: Vec3,
        frag: Vec3,
        view: Vec3,
        first: u32,
        count: u32,
    ) -> RangeArgs {
        (*m, normal, frag, view, first, count)
    }
}
