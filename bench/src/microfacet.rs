//! The microfacet groups: the visibility forms, the two arrangements of GGX and the Fresnel
//! forms on the time-error plane, each against the f64 twin of the exact formula (the
//! height-correlated Smith visibility; GGX of the given vectors; the exact dielectric Fresnel).

use glam::DVec3;
use rand::{Rng, SeedableRng, rngs::StdRng};

use super::groups::{
    GroupSpec, Input, Role, Truth, VariantSpec, all_elements, floor, scene_setting, variant,
};
use super::stats::Unit;
use candela::reference;

/// `bench/wgsl/microfacet.wgsl`.
pub const MICROFACET: &str = include_str!("../wgsl/microfacet.wgsl");

/// A cosine as the lobe meets them: uniform, or within 1e-3 of either end.
fn cosine(rng: &mut StdRng) -> f32 {
    match rng.random_range(0..4) {
        0 => rng.random_range(0.0..1e-3),
        1 => rng.random_range(0.999..1.0),
        _ => rng.random_range(0.0..1.0),
    }
}

/// A GGX roughness from a perceptual one uniform in [0.045, 1].
fn roughness(rng: &mut StdRng) -> f32 {
    let p: f64 = rng.random_range(0.045..1.0);
    (p * p) as f32
}

/// `n` elements of (n.v, n.l, alpha).
pub(crate) fn cosines(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n)
        .flat_map(|_| [cosine(&mut rng), cosine(&mut rng), roughness(&mut rng)])
        .collect()
}

/// `n` elements of (n, h, alpha): a random unit normal and a half vector at an angle
/// log-uniform in [1e-4, 1.5] radians from it, so that the peak of every roughness is sampled.
pub(crate) fn half_vectors(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(7 * n);
    while out.len() < 7 * n {
        let v = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if !(0.01..=1.0).contains(&v.length_squared()) {
            continue;
        }
        let normal = v.normalize();
        let angle = 1e-4 * (1.5e4f64).powf(rng.random_range(0.0..1.0));
        let axis = normal.any_orthonormal_pair().0;
        let h = normal * angle.cos() + axis * angle.sin();
        out.extend(normal.as_vec3().to_array());
        out.extend(h.as_vec3().to_array());
        out.push(roughness(&mut rng));
    }
    out
}

/// `n` elements of (cos theta, eta, 0): cosines as the lobe meets them, the relative index of
/// refraction uniform in [1.2, 2] (water to diamond's neighbours), and a third float so the
/// kernels read three.
pub(crate) fn incidences(n: usize, seed: u64) -> Vec<f32> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n)
        .flat_map(|_| [cosine(&mut rng), rng.random_range(1.2..2.0), 0.0])
        .collect()
}

/// The exact value of an element of a microfacet group.
pub(crate) fn exact(truth: Truth, c: &[f32]) -> Vec<f64> {
    let x = |i: usize| f64::from(c[i]);
    match truth {
        Truth::Visibility => vec![reference::visibility_smith_ggx(x(0), x(1), x(2))],
        Truth::Distribution => {
            let n = DVec3::new(x(0), x(1), x(2));
            let h = DVec3::new(x(3), x(4), x(5));
            // The f32 vectors are unit only to their rounding: D of their directions.
            vec![reference::distribution_ggx_cross(
                n.normalize(),
                h.normalize(),
                x(6),
            )]
        }
        Truth::Fresnel => vec![reference::fresnel_dielectric(x(0), x(1))],
        _ => Vec::new(),
    }
}

fn form(
    key: &'static str,
    name: &'static str,
    defs: &'static [&'static str],
    role: Role,
    truth: Truth,
    about: &'static str,
) -> VariantSpec {
    VariantSpec {
        role,
        defs,
        about,
        ..variant(key, name, truth)
    }
}

/// The visibility group.
pub(crate) fn visibility_group() -> GroupSpec {
    let v = Truth::Visibility;
    GroupSpec {
        key: "visibility",
        title: "Visibility forms",
        about: "The Smith-GGX visibility V (with 1 / (4 n.v n.l) folded in) at random (n.v, \
                n.l, alpha): cosines uniform in [0, 1] with a quarter within 1e-3 of each end, \
                alpha the square of a perceptual roughness uniform in [0.045, 1]. Every form \
                is measured against the f64 height-correlated form, the physically right one: \
                the separable form's and Hammon's error is mostly their approximation's, not \
                f32's. Relative error.",
        file: "microfacet.wgsl",
        source: MICROFACET,
        input: Input::Cosines,
        unit: Unit::Relative,
        front: true,
        elements: all_elements,
        settings: scene_setting(),
        variants: vec![
            form(
                "correlated",
                "height-correlated (candela)",
                &[],
                Role::Default,
                v,
                "candela::microfacet::visibility_smith_ggx: clamps, the square roots' \
                 arguments and the denominator floored",
            ),
            form(
                "separable",
                "separable",
                &["BENCH_SEPARABLE"],
                Role::Alternative,
                v,
                "visibility_smith_ggx_separable: G1(v) G1(l), LearnOpenGL's GeometrySmith with \
                 GGX's own G1",
            ),
            form(
                "hammon",
                "Hammon (Filament's fast form)",
                &["BENCH_HAMMON"],
                Role::Alternative,
                v,
                "visibility_hammon: 0.5 / mix(2 n.l n.v, n.l + n.v, alpha), no square root",
            ),
            form(
                "hand",
                "height-correlated by hand",
                &["BENCH_VISIBILITY_HAND"],
                Role::ArithmeticFloor,
                v,
                "the same formula without clamps or floors",
            ),
            floor(),
        ],
        comparisons: vec![],
    }
}

/// The Fresnel group.
pub(crate) fn fresnel_group() -> GroupSpec {
    let f = Truth::Fresnel;
    GroupSpec {
        key: "fresnel",
        title: "Fresnel forms",
        about: "A dielectric's reflectance at random (cos theta, eta): cosines uniform in [0, 1] \
                with a quarter within 1e-3 of each end, eta uniform in [1.2, 2], against the \
                f64 exact unpolarized Fresnel reflectance: the exact form, Schlick's with f0 \
                from eta (whose error is mostly the approximation's, largest near grazing), and \
                Schlick's by hand with pow. Relative error.",
        file: "microfacet.wgsl",
        source: MICROFACET,
        input: Input::Incidences,
        unit: Unit::Relative,
        front: true,
        elements: all_elements,
        settings: scene_setting(),
        variants: vec![
            form(
                "schlick",
                "Schlick (candela::pbr)",
                &["BENCH_FRESNEL", "BENCH_SCHLICK"],
                Role::Default,
                f,
                "candela::fresnel::fresnel_schlick, two squarings and a product for (1 - c)^5",
            ),
            form(
                "exact",
                "exact dielectric",
                &["BENCH_FRESNEL"],
                Role::Alternative,
                f,
                "candela::fresnel::fresnel_dielectric: a square root and two quotients",
            ),
            form(
                "hand",
                "Schlick by hand",
                &["BENCH_FRESNEL", "BENCH_SCHLICK_HAND"],
                Role::ArithmeticFloor,
                f,
                "f0 + (1 - f0) pow(1 - c, 5), no clamp",
            ),
            floor(),
        ],
        comparisons: vec![],
    }
}

/// The distribution group.
pub(crate) fn distribution_group() -> GroupSpec {
    let d = Truth::Distribution;
    GroupSpec {
        key: "distribution",
        title: "GGX arrangements",
        about: "The GGX distribution D at a random unit normal and a half vector 1e-4 to 1.5 \
                radians from it (log-uniform, so the peak of every roughness is sampled), alpha \
                the square of a perceptual roughness uniform in [0.045, 1], against the f64 D \
                of the same vectors. From the cross product (1 - (n.h)^2 as |n x h|^2, what \
                candela::pbr uses), from the cosine (Filament's k-form of n.h: its 1 - (n.h)^2 \
                cancels near the peak), and the textbook quotient by hand. Relative error.",
        file: "microfacet.wgsl",
        source: MICROFACET,
        input: Input::HalfVectors,
        unit: Unit::Relative,
        front: true,
        elements: all_elements,
        settings: scene_setting(),
        variants: vec![
            form(
                "cross",
                "from n x h (candela::pbr)",
                &["BENCH_DISTRIBUTION"],
                Role::Default,
                d,
                "candela::microfacet::distribution_ggx_cross",
            ),
            form(
                "cosine",
                "from n.h",
                &["BENCH_DISTRIBUTION", "BENCH_GGX_COSINE"],
                Role::Alternative,
                d,
                "candela::microfacet::distribution_ggx(dot(n, h), alpha)",
            ),
            form(
                "textbook",
                "textbook by hand",
                &["BENCH_DISTRIBUTION", "BENCH_GGX_HAND"],
                Role::ArithmeticFloor,
                d,
                "alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), no guards",
            ),
            floor(),
        ],
        comparisons: vec![],
    }
}
