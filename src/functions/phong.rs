//! `candela::phong` (`wgsl/phong.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    use crate::defs::{Lobe, Terms};
    use crate::reference::{DLight, DMaterial, lambert, normalize_or_zero};

    /// The lecture's final model:
    /// `light.ambient * material.ambient + light.diffuse * diff * material.diffuse
    ///  + light.specular * spec * material.specular`, with `diff = lambert(n, l)`,
    /// `spec = phong(n, l, v, material.shininess)` where `diff > 0` and 0 elsewhere, and n, l, v
    /// normalized (zero where undefined). Twin of `candela::phong::shade` without defs.
    pub fn shade(
        material: DMaterial,
        light: DLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        light.ambient * material.ambient + direct_light(material, light, normal, frag_pos, view_pos)
    }

    /// [`shade`] without its ambient term. Twin of `candela::phong::direct_light` without defs.
    pub fn direct_light(
        material: DMaterial,
        light: DLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        direct_light_lobe(Lobe::Phong, material, light, normal, frag_pos, view_pos)
    }

    /// [`shade`] with Blinn-Phong's specular term: the twin of `candela::phong::shade` under
    /// `CANDELA_BLINN_PHONG`.
    pub fn shade_blinn_phong(
        material: DMaterial,
        light: DLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        let blinn = Terms {
            specular: Some(Lobe::BlinnPhong),
            ..Terms::COMPLETE
        };
        shade_with(blinn, material, light, normal, frag_pos, view_pos)
    }

    /// `candela::phong::shade` as a shader composes it for `terms` (the term and lobe defs of
    /// [`crate::variant::Variant::defs`], or the uber-shader's flags): each term left out is zero,
    /// and the specular lobe is the terms' (Phong's or Blinn-Phong's). With [`Terms::COMPLETE`] this
    /// is [`shade`]. The one twin of every specialised variant, used by the render probe, the variant
    /// tests and the benchmark alike (`variant.terms()`). Where a variant shades per vertex,
    /// evaluate it at the vertices and interpolate the colour.
    pub fn shade_with(
        terms: Terms,
        material: DMaterial,
        light: DLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        let (lobe, material) = terms.apply(material);
        light.ambient * material.ambient
            + direct_light_lobe(lobe, material, light, normal, frag_pos, view_pos)
    }

    fn direct_light_lobe(
        lobe: Lobe,
        material: DMaterial,
        light: DLight,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        let norm = normalize_or_zero(normal);
        let light_dir = normalize_or_zero(light.position - frag_pos);
        let view_dir = normalize_or_zero(view_pos - frag_pos);
        let diff = lambert(norm, light_dir);
        let spec = if diff > 0.0 {
            lobe.twin(norm, light_dir, view_dir, material.shininess)
        } else {
            0.0
        };
        light.diffuse * (diff * material.diffuse) + light.specular * (spec * material.specular)
    }

    impl Terms {
        /// The lobe these terms shade with and `material` with the colours of the terms they leave
        /// out zero: the complete model then computes what the specialised shader does.
        pub fn apply(self, mut material: DMaterial) -> (Lobe, DMaterial) {
            if !self.ambient {
                material.ambient = DVec3::ZERO;
            }
            if !self.diffuse {
                material.diffuse = DVec3::ZERO;
            }
            if self.specular.is_none() {
                material.specular = DVec3::ZERO;
            }
            (self.specular.unwrap_or(Lobe::Phong), material)
        }
    }
}

pub mod bound {
    use glam::Vec3;

    use crate::accuracy::{BVec3, Bounded, sum};
    use crate::defs::Lobe;
    use crate::defs::NumericRange;
    use crate::functions::diffuse::bound::lambert_bounded;
    use crate::functions::vector::bound::{direction_to_bounded, normalize_zero_bounded};
    use crate::{Light, Material};

    /// `shade(material, light, normal, frag_pos, view_pos)`: the three normalized directions, Lambert,
    /// Phong (dropped where `diff == 0`, which may go either way where the cosine is within its error
    /// of 0), and per channel a three-term sum in any order.
    pub fn shade(
        material: &Material,
        light: &Light,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        shade_lobe(
            Lobe::Phong,
            material,
            light,
            normal,
            frag_pos,
            view_pos,
            range,
        )
    }

    /// [`shade`] under `CANDELA_BLINN_PHONG`.
    pub fn shade_blinn_phong(
        material: &Material,
        light: &Light,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        shade_lobe(
            Lobe::BlinnPhong,
            material,
            light,
            normal,
            frag_pos,
            view_pos,
            range,
        )
    }

    /// `direct_light(...)`: [`shade`] without the ambient term.
    pub fn direct_light(
        material: &Material,
        light: &Light,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        let terms = terms(
            Lobe::Phong,
            material,
            light,
            normal,
            frag_pos,
            view_pos,
            range,
        );
        BVec3(std::array::from_fn(|i| {
            sum(&[terms[1].0[i], terms[2].0[i]])
        }))
    }

    pub(crate) fn shade_lobe(
        lobe: Lobe,
        material: &Material,
        light: &Light,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        let [ambient, diffuse, specular] =
            terms(lobe, material, light, normal, frag_pos, view_pos, range);
        BVec3(std::array::from_fn(|i| {
            sum(&[ambient.0[i], diffuse.0[i], specular.0[i]])
        }))
    }

    /// The ambient, diffuse and specular terms with their bounds.
    fn terms(
        lobe: Lobe,
        material: &Material,
        light: &Light,
        normal: Vec3,
        frag_pos: Vec3,
        view_pos: Vec3,
        range: NumericRange,
    ) -> [BVec3; 3] {
        let geometry = Geometry {
            light_pos: BVec3::input(light.position),
            normal: BVec3::input(normal),
            frag_pos: BVec3::input(frag_pos),
            view_pos: BVec3::input(view_pos),
        };
        terms_bounded(lobe, material, light, &geometry, range)
    }

    /// The points and the normal `shade` sees, each with its own bound (computed upstream, as in
    /// view space).
    pub(crate) struct Geometry {
        pub light_pos: BVec3,
        pub normal: BVec3,
        pub frag_pos: BVec3,
        pub view_pos: BVec3,
    }

    /// The three terms for computed geometry; `lobe` picks the lobe.
    pub(crate) fn terms_bounded(
        lobe: Lobe,
        material: &Material,
        light: &Light,
        g: &Geometry,
        range: NumericRange,
    ) -> [BVec3; 3] {
        let input = |v: Vec3| BVec3::input(v);
        let norm = normalize_zero_bounded(g.normal, range);
        let light_dir = direction_to_bounded(g.light_pos, g.frag_pos, range);
        let view_dir = direction_to_bounded(g.view_pos, g.frag_pos, range);
        let cosine = norm.dot(light_dir);
        let diff = lambert_bounded(norm, light_dir);
        let specular_of = || lobe.bounded(norm, light_dir, view_dir, material.shininess, range);
        let spec = if cosine.value > 0.0 {
            specular_of()
        } else {
            Bounded::exact(0.0)
        };
        let spec = if cosine.sign_uncertain() {
            spec.with_error(specular_of().hi().abs())
        } else {
            spec
        };
        let ambient = input(light.ambient).zip(input(material.ambient), |a, b| a * b);
        let diffuse = input(light.diffuse).zip(input(material.diffuse).scale(diff), |a, b| a * b);
        let specular =
            input(light.specular).zip(input(material.specular).scale(spec), |a, b| a * b);
        [ambient, diffuse, specular]
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::phong`: shade, direct_light; and the scenes (material, light, normal, fragment,
    //! viewer) that `candela::scene` and `candela::uber` take too.

    use glam::{DVec3, Vec3};
    use rand::rngs::StdRng;

    use crate::verify::cases::three;
    use crate::verify::sample::{STRESS_SHININESS, color, point, shininess, uniform, unit};
    use crate::verify::{Case, Declaration};
    use crate::{Light, Material, accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
        Declaration {
            function: "candela::phong::shade",
            domain: "colours in [0, 1), light intensities in [-1, 1), points in [-10, 10)^3, normals of length 0.1..10",
            rule: "normalize's rule thrice, Lambert, Phong, sum of 3 terms γ(2) in any order",
            sample: |rng, _| shade_args(&scene_sample(rng)),
            edges: || scene_edges().iter().map(shade_args).collect(),
            stress: || stress_scenes().iter().map(shade_args).collect(),
            check: |(m, l, n, p, v), g, range| {
                let (n64, p64, v64) = (n.as_dvec3(), p.as_dvec3(), v.as_dvec3());
                three(
                    g,
                    reference::shade(m.into(), l.into(), n64, p64, v64),
                    accuracy::shade(&m, &l, n, p, v, range),
                )
            },
        }.case(),
        Declaration {
            function: "candela::phong::direct_light",
            domain: "as for shade",
            rule: "as for shade, without the ambient term",
            sample: |rng, _| shade_args(&scene_sample(rng)),
            edges: || scene_edges().iter().map(shade_args).collect(),
            stress: || stress_scenes().iter().map(shade_args).collect(),
            check: |(m, l, n, p, v), g, range| {
                let (n64, p64, v64) = (n.as_dvec3(), p.as_dvec3(), v.as_dvec3());
                three(
                    g,
                    reference::direct_light(m.into(), l.into(), n64, p64, v64),
                    accuracy::direct_light(&m, &l, n, p, v, range),
                )
            },
        }.case(),
    ]
    }

    /// What shade takes: a material and a light, a normal, the fragment's position and the viewer's.
    pub(crate) struct Scene {
        pub(crate) material: Material,
        pub(crate) light: Light,
        pub(crate) normal: Vec3,
        pub(crate) frag: Vec3,
        pub(crate) view: Vec3,
    }

    /// shade's arguments: material, light, normal, fragment position and viewer position.
    pub(crate) type ShadeArgs = (Material, Light, Vec3, Vec3, Vec3);

    /// shade's arguments (material, light, normal, frag, view).
    pub(crate) fn shade_args(scene: &Scene) -> ShadeArgs {
        (
            scene.material,
            scene.light,
            scene.normal,
            scene.frag,
            scene.view,
        )
    }

    pub(crate) fn scene_sample(rng: &mut StdRng) -> Scene {
        let material = Material::new(
            color(rng, 0.0, 1.0),
            color(rng, 0.0, 1.0),
            color(rng, 0.0, 1.0),
            shininess(rng),
        );
        let light = Light::new(
            point(rng, 10.0),
            color(rng, -1.0, 1.0),
            color(rng, -1.0, 1.0),
            color(rng, 0.0, 1.0),
        );
        let normal = unit(rng) * uniform(rng, 0.1, 10.0);
        // Struct fields are evaluated in the order written: the fragment draws before the viewer.
        Scene {
            material,
            light,
            normal,
            frag: point(rng, 10.0),
            view: point(rng, 10.0),
        }
    }

    pub(crate) fn scene_edges() -> Vec<Scene> {
        let coral = crate::stages::basic_lighting(
            crate::stages::CORAL,
            DVec3::ONE,
            crate::stages::LIGHT_POS,
        );
        let (material, light) = coral.gpu();
        let at = |normal: Vec3, frag: Vec3, view: Vec3| Scene {
            material,
            light,
            normal,
            frag,
            view,
        };
        let z = Vec3::Z;
        let front = Vec3::new(0.0, 0.0, 0.5);
        let eye = Vec3::new(0.0, 0.0, 3.0);
        vec![
            // The lit face of the lecture's cube, seen from the front.
            at(z, front, eye),
            // The light exactly at the fragment: no direction, ambient only.
            at(z, light.position, eye),
            // The camera exactly at the fragment.
            at(z, front, front),
            // A zero normal.
            at(Vec3::ZERO, front, eye),
            // The light behind the surface, the viewer behind it too: no highlight.
            at(-z, front, eye),
            // Coordinates of 1e20.
            at(
                z,
                Vec3::new(1e20, -1e20, 1e20),
                Vec3::new(-1e20, 1e20, 3e20),
            ),
        ]
    }

    /// Scenes at every scale from 1e-20 to 1e20: the light and camera in front, the light at the
    /// fragment, the camera at the fragment, the light opposite the viewer (l = -v), the light behind;
    /// normals of zero, tiny and huge length; every stress shininess; negative light colours.
    pub(crate) fn stress_scenes() -> Vec<Scene> {
        let mut out = Vec::new();
        let dirs = [Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.0, -0.6, 0.8)];
        // 1e-20 to 1e20, and the ordinary path's edges a little inside and outside: points 2^-49 and
        // 2^-52 apart, coordinates near 2^59 and 2^62.
        let edges = [-49, -52, 59, 62].map(|e| 2f32.powi(e));
        for scale in [1e-20f32, 1e-10, 1.0, 1e10, 1e20].into_iter().chain(edges) {
            let frag = Vec3::new(0.3, -0.2, 0.1) * scale;
            let configurations = [
                (frag + dirs[0] * scale, frag + dirs[1] * scale * 2.0),
                (frag, frag + dirs[1] * scale),
                (frag + dirs[0] * scale, frag),
                (frag + dirs[0] * scale, frag - dirs[0] * scale),
                (frag - dirs[0] * scale, frag + dirs[1] * scale),
            ];
            for (i, (light_pos, eye)) in configurations.into_iter().enumerate() {
                for normal in [
                    Vec3::Z,
                    Vec3::ZERO,
                    Vec3::Z * 1e-30,
                    Vec3::new(0.0, 1.0, 2.0) * 1e30,
                ] {
                    for (k, shine) in STRESS_SHININESS.into_iter().enumerate() {
                        let material = Material::new(
                            Vec3::new(1.0, 0.5, 0.31),
                            Vec3::new(1.0, 0.5, 0.31),
                            Vec3::splat(0.5),
                            shine,
                        );
                        let sign = if (i + k) % 2 == 0 { 1.0 } else { -1.0 };
                        let light = Light::new(
                            light_pos,
                            Vec3::splat(0.2 * sign),
                            Vec3::new(0.5, -0.5, 0.5) * sign,
                            Vec3::ONE,
                        );
                        out.push(Scene {
                            material,
                            light,
                            normal,
                            frag,
                            view: eye,
                        });
                    }
                }
            }
        }
        out
    }
}
