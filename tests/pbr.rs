//! `candela::pbr`: the `PbrMaterial` bytes against naga's layouter; the twins against Filament's
//! published shading model ("Physically Based Rendering in Filament", section 4: the
//! metallic-roughness parametrisation of 4.8, the standard model's `BRDF` listing of 4.6 with
//! Burley's diffuse of 4.5), written out here from the document, to f64 rounding; GGX from the
//! cross product against GGX from the cosine; and the textbook landmarks.

mod common;

use std::f64::consts::PI;

use candela::defs::{Lobe, PbrTerms};
use candela::layout::{DPbrMaterial, PbrMaterial};
use candela::reference;
use candela::variant::Variant;
use glam::{DVec3, Vec3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

const LAYOUT_SHADER: &str = "#import candela::pbr::PbrMaterial
@group(0) @binding(0) var<uniform> material: PbrMaterial;
@fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(material.base_color + material.emissive, material.metallic + material.perceptual_roughness + material.reflectance); }";

#[test]
fn pbr_material_bytes_match_naga_layout() {
    common::assert_layout(
        LAYOUT_SHADER,
        "PbrMaterial",
        encase_layout!(
            PbrMaterial: base_color,
            metallic,
            emissive,
            perceptual_roughness,
            reflectance
        ),
    );
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).abs().max_element() <= 1e-12 * a.abs().max(b.abs()).max_element().max(1e-300)
}

fn unit(rng: &mut StdRng) -> DVec3 {
    loop {
        let v = DVec3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if (0.01..=1.0).contains(&v.length_squared()) {
            return v.normalize();
        }
    }
}

fn material(rng: &mut StdRng) -> DPbrMaterial {
    // Used in f64, or through the f32 layout, whose twin then holds the rounded members.
    DPbrMaterial {
        base_color: DVec3::new(
            rng.random_range(0.0..1.0),
            rng.random_range(0.0..1.0),
            rng.random_range(0.0..1.0),
        ),
        metallic: rng.random_range(0.0..1.0),
        emissive: DVec3::ZERO,
        perceptual_roughness: rng.random_range(0.045..1.0),
        reflectance: rng.random_range(0.0..1.0),
    }
}

/// Filament's standard model for one light, from the document: `BRDF(v, l)` of listing 4.6
/// with `Fd_Burley` (4.5), the parametrisation of 4.8 (`f0 = 0.16 reflectance^2 (1 -
/// metallic) + baseColor metallic`, `diffuseColor = (1 - metallic) baseColor`, `roughness =
/// perceptualRoughness^2`), times `NoL` and the light's colour (4.7.1's `Lout = f(v, l) E`).
fn filament(m: &DPbrMaterial, radiance: DVec3, n: DVec3, l: DVec3, v: DVec3) -> DVec3 {
    let h = (v + l).normalize();
    let no_v = n.dot(v).clamp(0.0, 1.0);
    let no_l = n.dot(l).clamp(0.0, 1.0);
    let no_h = n.dot(h).clamp(0.0, 1.0);
    let lo_h = l.dot(h).clamp(0.0, 1.0);
    let roughness = m.perceptual_roughness * m.perceptual_roughness;
    let f0 = DVec3::splat(0.16 * m.reflectance * m.reflectance * (1.0 - m.metallic))
        + m.base_color * m.metallic;
    let diffuse_color = (1.0 - m.metallic) * m.base_color;
    // D_GGX, with 1 - NoH^2 as |n x h|^2 (the document's half-float form).
    let a = no_h * roughness;
    let k = roughness / (n.cross(h).length_squared() + a * a);
    let d = k * k / PI;
    // V_SmithGGXCorrelated.
    let a2 = roughness * roughness;
    let ggxv = no_l * (no_v * no_v * (1.0 - a2) + a2).sqrt();
    let ggxl = no_v * (no_l * no_l * (1.0 - a2) + a2).sqrt();
    let vis = 0.5 / (ggxv + ggxl);
    // F_Schlick with f90 = 1.
    let f = f0 + (DVec3::ONE - f0) * (1.0 - lo_h).powi(5);
    // Fd_Burley.
    let f90 = 0.5 + 2.0 * roughness * lo_h * lo_h;
    let scatter = |c: f64| 1.0 + (f90 - 1.0) * (1.0 - c).powi(5);
    let fd = scatter(no_l) * scatter(no_v) / PI;
    (d * vis * f + diffuse_color * fd) * no_l * radiance
}

#[test]
fn the_shade_is_filaments_standard_model() {
    let mut rng = StdRng::seed_from_u64(20);
    let mut checked = 0;
    while checked < 100_000 {
        let (n, l, v) = (unit(&mut rng), unit(&mut rng), unit(&mut rng));
        if n.dot(l) <= 0.0 || n.dot(v) <= 0.0 {
            continue;
        }
        let m = material(&mut rng);
        let radiance = DVec3::new(1.0, 2.0, 0.5);
        let ours = reference::pbr_shade_from(m, DVec3::ZERO, radiance, n, l, v);
        let theirs = filament(&m, radiance, n, l, v);
        assert!(
            close(ours, theirs),
            "{m:?} n {n} l {l} v {v}: {ours} against {theirs}"
        );
        checked += 1;
    }
}

#[test]
fn f0_and_the_diffuse_colour_follow_the_metallic_roughness_parametrisation() {
    let gold = DVec3::new(1.0, 0.766, 0.336);
    let dielectric = DPbrMaterial {
        base_color: gold,
        metallic: 0.0,
        emissive: DVec3::ZERO,
        perceptual_roughness: 0.5,
        reflectance: 0.5,
    };
    // A dielectric of reflectance 0.5 reflects 4% head-on, and its base colour diffusely.
    assert!(close(reference::pbr_f0(dielectric), DVec3::splat(0.04)));
    assert_eq!(reference::pbr_diffuse_color(dielectric), gold);
    // A metal reflects its base colour and has no diffuse lobe.
    let metal = DPbrMaterial {
        metallic: 1.0,
        ..dielectric
    };
    assert_eq!(reference::pbr_f0(metal), gold);
    assert_eq!(reference::pbr_diffuse_color(metal), DVec3::ZERO);
    // Out-of-range members are clamped, not extrapolated.
    let wild = DPbrMaterial {
        metallic: 2.0,
        reflectance: -1.0,
        ..dielectric
    };
    assert_eq!(reference::pbr_f0(wild), gold);
    assert_eq!(
        reference::pbr_f0(DPbrMaterial {
            metallic: -1.0,
            reflectance: 3.0,
            ..dielectric
        }),
        DVec3::splat(0.16)
    );
}

#[test]
fn ggx_from_the_cross_product_is_ggx_from_the_cosine() {
    let mut rng = StdRng::seed_from_u64(21);
    for _ in 0..100_000 {
        let (n, h) = (unit(&mut rng), unit(&mut rng));
        let alpha = reference::roughness_from_perceptual(rng.random_range(0.0..1.0));
        let cross = reference::distribution_ggx_cross(n, h, alpha);
        let cosine = reference::distribution_ggx(n.dot(h), alpha);
        assert!(
            (cross - cosine).abs() <= 1e-9 * cosine,
            "n {n} h {h} alpha {alpha}: {cross} against {cosine}"
        );
    }
    // Below the surface and for a zero half vector, the value at n.h = 0: alpha^2 / pi.
    for h in [DVec3::NEG_Z, DVec3::ZERO, DVec3::new(0.6, 0.0, -0.8)] {
        let d = reference::distribution_ggx_cross(DVec3::Z, h, 0.25);
        assert!((d - 0.0625 / PI).abs() <= 1e-15, "h {h}: {d}");
    }
}

#[test]
fn head_on_the_shade_is_the_lobes_peak_and_lambert() {
    // n = l = v: h = n, D = 1 / (pi alpha^2), V = 1 / 4, F = f0, Burley = 1 / pi.
    let m = DPbrMaterial {
        base_color: DVec3::new(0.8, 0.4, 0.2),
        metallic: 0.25,
        emissive: DVec3::ZERO,
        perceptual_roughness: 0.5,
        reflectance: 0.5,
    };
    let alpha = 0.25;
    let f0 = reference::pbr_f0(m);
    let expected = f0 / (4.0 * PI * alpha * alpha) + reference::pbr_diffuse_color(m) / PI;
    let z = DVec3::Z;
    let got = reference::pbr_shade_from(m, DVec3::ZERO, DVec3::ONE, z, z, z);
    assert!(close(got, expected), "{got} against {expected}");
}

#[test]
fn degenerate_geometry_gives_finite_values_on_the_gpu() {
    // Back faces, grazing light, the light at the fragment (l = 0), the camera at the fragment
    // (v = 0), v = -l (h = 0), a zero normal; roughness 0 and 1, metallic 0 and 1, black.
    let call = common::call("candela::pbr::pbr_shade_from");
    let materials = [
        PbrMaterial::new(Vec3::ZERO, 0.0, 0.0),
        PbrMaterial::new(Vec3::ONE, 1.0, 0.0),
        PbrMaterial::new(Vec3::ONE, 1.0, 1.0),
        PbrMaterial::new(Vec3::new(0.5, 0.2, 0.1), 0.0, 1.0),
    ];
    let z = Vec3::Z;
    let l = Vec3::new(0.0, 0.6, 0.8);
    let geometry = [
        (z, l, Vec3::new(0.0, -0.6, -0.8)),
        (z, Vec3::X, z),
        (z, Vec3::ZERO, z),
        (z, l, Vec3::ZERO),
        (z, l, -l),
        (Vec3::ZERO, l, z),
        (z, -z, -z),
        (z, Vec3::X, Vec3::NEG_X),
    ];
    let mut inputs = Vec::new();
    for m in materials {
        for (n, l, v) in geometry {
            inputs.extend(
                call.args[0]
                    .pack(&m.to_bytes())
                    .expect("PbrMaterial's floats"),
            );
            for v in [Vec3::splat(0.03), Vec3::ONE, n, l, v] {
                inputs.extend(v.to_array());
            }
        }
    }
    let out = common::run(&call, &inputs);
    assert_eq!(out.len(), 3 * materials.len() * geometry.len());
    for (i, x) in out.iter().enumerate() {
        assert!(x.is_finite() && *x >= 0.0, "element {}: {x}", i / 3);
    }
}

/// A case of `pbr_shade_from`: material, ambient, radiance, normal, light and view direction.
type ShadeCase = (PbrMaterial, Vec3, Vec3, Vec3, Vec3, Vec3);

/// `pbr_shade_from` composed for `terms` (the defs of a physically based variant with them)
/// on the GPU at `count` random materials and lit, viewed directions; each channel within the
/// bound of its twin for the same terms. The cases and the GPU's results, three a case.
fn shade_terms_on_the_gpu(terms: PbrTerms, count: usize, seed: u64) -> (Vec<ShadeCase>, Vec<f32>) {
    let variant = Variant {
        ambient: terms.ambient,
        diffuse: terms.diffuse,
        specular: terms.specular.then_some(Lobe::Phong),
        pbr: true,
        multiscatter: terms.multiscatter,
        ..Variant::COMPLETE
    };
    assert_eq!(variant.pbr_terms(), terms);
    let call = common::call("candela::pbr::pbr_shade_from").with_defs(variant.light_defs());
    let mut rng = StdRng::seed_from_u64(seed);
    let mut cases = Vec::new();
    let mut inputs = Vec::new();
    while cases.len() < count {
        let (n, l, v) = (unit(&mut rng), unit(&mut rng), unit(&mut rng));
        if n.dot(l) <= 0.0 || n.dot(v) <= 0.0 {
            continue;
        }
        let m: PbrMaterial = material(&mut rng).into();
        let (n, l, v) = (n.as_vec3(), l.as_vec3(), v.as_vec3());
        let (ambient, radiance) = (Vec3::new(0.03, 0.05, 0.02), Vec3::new(1.0, 2.0, 0.5));
        inputs.extend(
            call.args[0]
                .pack(&m.to_bytes())
                .expect("PbrMaterial's floats"),
        );
        for x in [ambient, radiance, n, l, v] {
            inputs.extend(x.to_array());
        }
        cases.push((m, ambient, radiance, n, l, v));
    }
    let out = common::run(&call, &inputs);
    for (i, &(m, ambient, radiance, n, l, v)) in cases.iter().enumerate() {
        let d = |x: Vec3| x.as_dvec3();
        let twin = reference::pbr_shade_from_with(
            terms,
            m.into(),
            d(ambient),
            d(radiance),
            d(n),
            d(l),
            d(v),
        );
        let bound = candela::accuracy::pbr_shade_from_with(
            terms,
            &m,
            ambient,
            radiance,
            n,
            l,
            v,
            candela::defs::NumericRange::Ordinary,
        );
        for c in 0..3 {
            let gpu = f64::from(out[3 * i + c]);
            let error = (gpu - twin[c]).abs();
            assert!(
                error <= bound.0[c].error + 4.0 * f64::EPSILON * twin[c].abs(),
                "{terms:?} {m:?} n {n} l {l} v {v}: channel {c} is {gpu}, the twin {} (bound {})",
                twin[c],
                bound.0[c].error
            );
        }
    }
    (cases, out)
}

#[test]
fn multiple_scattering_compensation_on_the_gpu_keeps_its_twin_within_the_bound() {
    // pbr_shade_from composed with CANDELA_MULTISCATTER, at random materials and directions,
    // against its twin with the compensation, within the bound with the compensation.
    let (cases, _) = shade_terms_on_the_gpu(PbrTerms::MULTISCATTER, 20_000, 22);
    let mut gained = 0usize;
    for &(m, ambient, radiance, n, l, v) in &cases {
        let [a, r, n, l, v] = [ambient, radiance, n, l, v].map(|x| x.as_dvec3());
        let twin = reference::pbr_shade_from_with(PbrTerms::MULTISCATTER, m.into(), a, r, n, l, v);
        let plain = reference::pbr_shade_from(m.into(), a, r, n, l, v);
        for c in 0..3 {
            // The compensation only adds light, never takes it away.
            assert!(twin[c] >= plain[c] - 1e-12 * plain[c].abs());
        }
        gained += usize::from(twin.max_element() > plain.max_element());
    }
    // Every material here reflects something head-on (f0 > 0), so the lobe gains wherever it
    // is lit at all.
    assert!(
        gained > cases.len() * 9 / 10,
        "the compensation added light to only {gained} of {} cases",
        cases.len()
    );
}

#[test]
fn each_term_combination_on_the_gpu_keeps_its_twin_within_the_bound() {
    // Every combination a physically based variant can compose: the three terms in or out, the
    // compensation with the specular term. A term left out is zero in the twin, so a def that
    // left it in (or out) where the variant says otherwise lands outside the bound.
    let mut combinations = 0;
    for bits in 0..16u32 {
        let terms = PbrTerms {
            ambient: bits & 1 != 0,
            diffuse: bits & 2 != 0,
            specular: bits & 4 != 0,
            multiscatter: bits & 8 != 0,
        };
        if terms.multiscatter && !terms.specular {
            continue;
        }
        let (cases, out) = shade_terms_on_the_gpu(terms, 2_000, 40 + u64::from(bits));
        if !(terms.ambient || terms.diffuse || terms.specular) {
            assert!(
                out.iter().all(|&x| x == 0.0),
                "nothing composed is exactly zero"
            );
        }
        assert_eq!(out.len(), 3 * cases.len());
        combinations += 1;
    }
    assert_eq!(combinations, 12);
}
