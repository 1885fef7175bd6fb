//! `candela::light` (`wgsl/light.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    use glam::DVec3;

    use crate::defs::Lobe;
    use crate::reference::{DMaterial, lambert};

    /// `light_ambient * m.ambient + light_diffuse * diff * m.diffuse + light_specular * spec *
    /// m.specular` with `diff = lambert(n, l)` and `spec = phong(n, l, v, m.shininess)` where
    /// `diff > 0`, 0 elsewhere; the directions are taken as given. Twin of
    /// `candela::light::shade_from` without defs.
    pub fn shade_from(
        material: DMaterial,
        light_ambient: DVec3,
        light_diffuse: DVec3,
        light_specular: DVec3,
        normal: DVec3,
        light_dir: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let intensities = [light_ambient, light_diffuse, light_specular];
        shade_from_with(
            Lobe::Phong,
            material,
            intensities,
            normal,
            light_dir,
            view_dir,
        )
    }

    /// [`shade_from`] with the given lobe, the intensities as (ambient, diffuse, specular).
    pub(crate) fn shade_from_with(
        lobe: Lobe,
        material: DMaterial,
        [ambient, diffuse, specular]: [DVec3; 3],
        normal: DVec3,
        light_dir: DVec3,
        view_dir: DVec3,
    ) -> DVec3 {
        let diff = lambert(normal, light_dir);
        let spec = if diff > 0.0 {
            lobe.twin(normal, light_dir, view_dir, material.shininess)
        } else {
            0.0
        };
        ambient * material.ambient
            + diffuse * (diff * material.diffuse)
            + specular * (spec * material.specular)
    }
}

pub mod bound {
    use crate::defs::Lobe;
    use glam::Vec3;

    use crate::Material;
    use crate::accuracy::{BVec3, Bounded, sum};
    use crate::defs::NumericRange;
    use crate::functions::diffuse::bound::lambert_bounded;

    /// `shade_from(material, a, d, s, n, l, v)`: Lambert, the lobe (dropped where `diff == 0`, which
    /// may go either way where the cosine is within its error of 0, unless n or l is exactly 0), the intensity products, and
    /// per channel a three-term sum in any order (γ(2)). The directions are taken as given.
    // The WGSL function's arguments in its order, then the numeric path.
    #[allow(clippy::too_many_arguments)]
    pub fn shade_from(
        material: &Material,
        light_ambient: Vec3,
        light_diffuse: Vec3,
        light_specular: Vec3,
        normal: Vec3,
        light_dir: Vec3,
        view_dir: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        let intensities = [light_ambient, light_diffuse, light_specular].map(BVec3::input);
        shade_from_bounded(
            Lobe::Phong,
            material,
            intensities,
            BVec3::input(normal),
            BVec3::input(light_dir),
            BVec3::input(view_dir),
            range,
        )
    }

    /// [`shade_from`] for computed directions and intensities given as (ambient, diffuse,
    /// specular); `lobe` picks Blinn-Phong's lobe (`CANDELA_BLINN_PHONG`). Terms a variant leaves
    /// out are passed as a material with that colour zero.
    pub(crate) fn shade_from_bounded(
        lobe: Lobe,
        material: &Material,
        [ambient, diffuse, specular]: [BVec3; 3],
        normal: BVec3,
        light_dir: BVec3,
        view_dir: BVec3,
        range: NumericRange,
    ) -> BVec3 {
        let colour = |v: Vec3| BVec3::input(v);
        let cosine = normal.dot(light_dir);
        let diff = lambert_bounded(normal, light_dir);
        let specular_of = || lobe.bounded(normal, light_dir, view_dir, material.shininess, range);
        let spec = if cosine.value > 0.0 {
            specular_of()
        } else {
            Bounded::exact(0.0)
        };
        // A dot product with an exactly zero vector (a normalize's fallback) is exactly 0: then
        // diff > 0 is certainly false, whatever the flush allowance of the cosine's bound says.
        let zero = |v: &BVec3| v.0.iter().all(|c| c.value == 0.0 && c.error == 0.0);
        let certain = zero(&normal) || zero(&light_dir);
        let spec = if cosine.sign_uncertain() && !certain {
            spec.with_error(specular_of().hi().abs())
        } else {
            spec
        };
        let a = ambient.zip(colour(material.ambient), |x, y| x * y);
        let d = diffuse.zip(colour(material.diffuse).scale(diff), |x, y| x * y);
        let s = specular.zip(colour(material.specular).scale(spec), |x, y| x * y);
        BVec3(std::array::from_fn(|i| sum(&[a.0[i], d.0[i], s.0[i]])))
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::light`: shade_from, the three terms of one light from a direction.

    use glam::Vec3;
    use rand::Rng;
    use rand::rngs::StdRng;

    use crate::verify::cases::three_scaled;
    use crate::verify::sample::{
        STRESS_SHININESS, intensities, log_uniform, material, stress_pairs, unit,
    };
    use crate::verify::{Case, Declaration};
    use crate::{Material, accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![Declaration {
        function: "candela::light::shade_from",
        domain: "colours in [0, 1), intensities in [-1, 1), unit n, l, v (half of the v near the mirror direction, some zero)",
        rule: "Lambert, Phong, products u, sum of 3 terms γ(2) in any order",
        sample: |rng, _| {
            let m = material(rng);
            let [a, d, s] = intensities(rng);
            let n = if rng.random_bool(0.02) {
                Vec3::ZERO
            } else {
                unit(rng)
            };
            let l = unit(rng);
            let v = near_mirror(rng, n, l);
            shade_from_args(&m, [a, d, s], n, l, v)
        },
        edges: || {
            let m = coral();
            let white = [Vec3::splat(0.2), Vec3::splat(0.5), Vec3::ONE];
            let (z, s, c) = (Vec3::Z, 0.6f32, 0.8f32);
            let l = Vec3::new(0.0, s, c);
            vec![
                shade_from_args(&m, white, z, l, Vec3::new(0.0, -s, c)),
                shade_from_args(&m, white, z, Vec3::ZERO, z),
                shade_from_args(&m, white, Vec3::ZERO, l, z),
                shade_from_args(&m, white, z, l, Vec3::ZERO),
                shade_from_args(&m, white, z, -l, z),
                shade_from_args(&m, white, z, z, z),
            ]
        },
        stress: || {
            let mut out = Vec::new();
            for (i, (n, l)) in stress_pairs().into_iter().enumerate() {
                let n64 = n.as_dvec3();
                let mirror = (-l.as_dvec3() + 2.0 * n64.dot(l.as_dvec3()) * n64).as_vec3();
                for v in [mirror, n, l, -l, Vec3::ZERO] {
                    for (k, s) in STRESS_SHININESS.into_iter().enumerate() {
                        let sign = if (i + k) % 2 == 0 { 1.0 } else { -1.0 };
                        let m = Material {
                            shininess: s,
                            ..coral()
                        };
                        let light = [
                            Vec3::splat(0.2 * sign),
                            Vec3::new(0.5, -0.5, 0.5) * sign,
                            Vec3::ONE,
                        ];
                        out.push(shade_from_args(&m, light, n, l, v));
                    }
                }
            }
            out
        },
        check: |(m, la, ld, ls, n, l, v), g, range| {
            let d = |x: Vec3| x.as_dvec3();
            three_scaled(
                g,
                reference::shade_from(m.into(), d(la), d(ld), d(ls), d(n), d(l), d(v)),
                accuracy::shade_from(&m, la, ld, ls, n, l, v, range),
            )
        },
    }.case()]
    }

    /// The lecture's coral material with a shininess of 32.
    pub(crate) fn coral() -> Material {
        Material::new(
            Vec3::new(1.0, 0.5, 0.31),
            Vec3::new(1.0, 0.5, 0.31),
            Vec3::splat(0.5),
            32.0,
        )
    }

    /// A view direction: half of the time near the mirror of `l` about `n`, else random.
    pub(crate) fn near_mirror(rng: &mut StdRng, n: Vec3, l: Vec3) -> Vec3 {
        if rng.random_bool(0.5) {
            let (n64, l64) = (n.as_dvec3(), l.as_dvec3());
            let mirror = -l64 + 2.0 * n64.dot(l64) * n64;
            let jitter = unit(rng).as_dvec3() * log_uniform(rng, 1e-4, 0.5);
            let v = mirror + jitter;
            if v.length() > 1e-6 {
                return v.normalize().as_vec3();
            }
        }
        unit(rng)
    }

    /// shade_from's arguments: the material, the light's three intensities, n, l and v.
    type ShadeFromArgs = (Material, Vec3, Vec3, Vec3, Vec3, Vec3, Vec3);

    fn shade_from_args(
        m: &Material,
        [a, d, s]: [Vec3; 3],
        n: Vec3,
        l: Vec3,
        v: Vec3,
    ) -> ShadeFromArgs {
        (*m, a, d, s, n, l, v)
    }
}
