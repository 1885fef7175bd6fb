//! One [`Case`] per public WGSL function.

use glam::{DVec3, Mat3, Vec2, Vec3};
use rand::Rng;
use rand::rngs::StdRng;

use super::sample::{
    STRESS_SCALES, STRESS_SHININESS, STRESS_TIMES, stress_directions, stress_matrices,
    stress_pairs, stress_ripple_points, stress_vectors,
};
use super::sample::{
    color, log_uniform, model_matrix, point, push_mat, push3, shininess, uniform, unit,
};
use super::{Case, Measure};
use crate::accuracy::{self, BVec3, Bounded};
use crate::gpu::{ArgType, Call};
use crate::variant::NormalTransform;
use crate::{Light, Material, reference};

fn v2(a: &[f32], at: usize) -> Vec2 {
    Vec2::new(a[at], a[at + 1])
}

fn v3(a: &[f32], at: usize) -> Vec3 {
    Vec3::new(a[at], a[at + 1], a[at + 2])
}

fn d3(a: &[f32], at: usize) -> DVec3 {
    v3(a, at).as_dvec3()
}

fn m3(a: &[f32], at: usize) -> Mat3 {
    Mat3::from_cols_slice(&a[at..at + 9])
}

fn one(gpu: &[f32], twin: f64, bound: Bounded) -> Measure {
    Measure::compare(gpu, &[twin], &[bound.error], &[bound.value])
}

fn three(gpu: &[f32], twin: DVec3, bound: BVec3) -> Measure {
    Measure::compare(
        gpu,
        &twin.to_array(),
        &bound.error().to_array(),
        &bound.value().to_array(),
    )
}

fn call(function: &str, args: &[ArgType], ret: ArgType) -> Call {
    Call::new(function, args.iter().cloned(), ret)
}

/// A component of magnitude log-uniform in [1e-30, 1e30], either sign, sometimes exactly 0.
fn wide(rng: &mut StdRng) -> f32 {
    if rng.random_bool(0.05) {
        return 0.0;
    }
    let m = log_uniform(rng, 1e-30, 1e30);
    (if rng.random_bool(0.5) { m } else { -m }) as f32
}

/// A random direction scaled by a length log-uniform in [1e-30, 1e30].
fn wide_vector(rng: &mut StdRng) -> Vec3 {
    if rng.random_bool(0.2) {
        return Vec3::new(wide(rng), wide(rng), wide(rng));
    }
    (unit(rng).as_dvec3() * log_uniform(rng, 1e-30, 1e30)).as_vec3()
}

fn flat(parts: &[&[f32]]) -> Vec<f32> {
    parts.concat()
}

const COINCIDENT: &str = "exact (power-of-two scaling), flush 2^-126";
const NORMALIZE: &str = "dot γ(3), inverseSqrt 2 ULP, * u; direction 2|e|/|v|";

/// Every public WGSL function, in module order.
pub fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![
        Case {
            call: call("candela::vector::frexp_scale", &[Vec3], Vec3),
            domain: "components of magnitude 1e-30..1e30 and 0",
            rule: COINCIDENT,
            sample: |rng| wide_vector(rng).to_array().to_vec(),
            edges: || {
                vec![
                    vec![0.0, 0.0, 0.0],
                    vec![3.0e38, -1.0, 0.0],
                    vec![1.0e-40, 0.0, 0.0],
                    vec![f32::MIN_POSITIVE, 1e-45, 0.0],
                    vec![0.5, 0.25, -1.0],
                ]
            },
            stress: stress_one_vector,
            check: |a, g| {
                three(
                    g,
                    reference::frexp_scale(d3(a, 0)),
                    accuracy::frexp_scale(v3(a, 0)),
                )
            },
        },
        Case {
            call: call("candela::vector::normalize_or", &[Vec3, Vec3], Vec3),
            domain: "v of length 1e-30..1e30, fallback a unit vector",
            rule: NORMALIZE,
            sample: |rng| flat(&[&wide_vector(rng).to_array(), &unit(rng).to_array()]),
            edges: || {
                vec![
                    vec![0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
                    vec![1e-40, 0.0, 0.0, 0.0, 1.0, 0.0],
                    vec![1e20, 1e20, -1e20, 0.0, 0.0, 1.0],
                    vec![1e-20, 1e-20, 1e-20, 0.0, 0.0, 1.0],
                    vec![3e38, 3e38, 3e38, 0.0, 0.0, 1.0],
                ]
            },
            stress: stress_normalize_or,
            check: |a, g| {
                three(
                    g,
                    reference::normalize_or(d3(a, 0), d3(a, 3)),
                    accuracy::normalize_or(v3(a, 0), v3(a, 3)),
                )
            },
        },
        Case {
            call: call("candela::vector::normalize_or_zero", &[Vec3], Vec3),
            domain: "v of length 1e-30..1e30",
            rule: NORMALIZE,
            sample: |rng| wide_vector(rng).to_array().to_vec(),
            edges: || vec![vec![0.0; 3], vec![-1e-39, 0.0, 0.0], vec![0.0, 5e37, 0.0]],
            stress: stress_one_vector,
            check: |a, g| {
                three(
                    g,
                    reference::normalize_or_zero(d3(a, 0)),
                    accuracy::normalize_or_zero(v3(a, 0)),
                )
            },
        },
        Case {
            call: call("candela::color::reflected", &[Vec3, Vec3], Vec3),
            domain: "light in [-1, 2), surface in [0, 1)",
            rule: "* correctly rounded",
            sample: |rng| {
                flat(&[
                    &color(rng, -1.0, 2.0).to_array(),
                    &color(rng, 0.0, 1.0).to_array(),
                ])
            },
            edges: || {
                let coral = [1.0, 0.5, 0.31];
                vec![
                    flat(&[&[1.0, 1.0, 1.0], &coral]),
                    flat(&[&[0.0, 1.0, 0.0], &coral]),
                    flat(&[&[0.33, 0.42, 0.18], &coral]),
                ]
            },
            stress: stress_two_colors,
            check: |a, g| {
                three(
                    g,
                    reference::reflected(d3(a, 0), d3(a, 3)),
                    accuracy::reflected(v3(a, 0), v3(a, 3)),
                )
            },
        },
        Case {
            call: call("candela::ambient::ambient", &[F32, Vec3], Vec3),
            domain: "strength in [0, 1), light colour in [-1, 2)",
            rule: "* correctly rounded",
            sample: |rng| flat(&[&[uniform(rng, 0.0, 1.0)], &color(rng, -1.0, 2.0).to_array()]),
            edges: || vec![vec![0.1, 1.0, 1.0, 1.0], vec![0.0, 1.0, 0.5, 0.31]],
            stress: stress_ambient,
            check: |a, g| {
                three(
                    g,
                    reference::ambient(f64::from(a[0]), d3(a, 1)),
                    accuracy::ambient(a[0], v3(a, 1)),
                )
            },
        },
        Case {
            call: call("candela::diffuse::lambert", &[Vec3, Vec3], F32),
            domain: "unit normal and light direction",
            rule: "dot γ(3) Σ|n_i l_i|; max exact",
            sample: |rng| flat(&[&unit(rng).to_array(), &unit(rng).to_array()]),
            edges: || {
                vec![
                    vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
                    vec![0.0, 0.0, 1.0, 0.0, 0.0, -1.0],
                    vec![0.0, 0.0, 1.0, 1.0, 0.0, 0.0],
                    vec![0.0, 0.0, 1.0, 0.0, 0.6, 0.8],
                ]
            },
            stress: stress_lambert,
            check: |a, g| {
                one(
                    g,
                    reference::lambert(d3(a, 0), d3(a, 3)),
                    accuracy::lambert(v3(a, 0), v3(a, 3)),
                )
            },
        },
        Case {
            call: call("candela::specular::specular_power", &[F32, F32], F32),
            domain: "cos in [-0.2, 1], shininess 1..256 and 1e-3..1e4",
            rule: "pow = exp2(s log2 x): log2 2^-21 abs on [0.5, 2] else 3 ULP, exp2 3 + 2|x| ULP",
            sample: |rng| {
                let x = if rng.random_bool(0.5) {
                    uniform(rng, -0.2, 1.0)
                } else {
                    1.0 - log_uniform(rng, 1e-7, 1.0) as f32
                };
                vec![x, shininess(rng)]
            },
            edges: || {
                vec![
                    vec![0.0, 0.0],
                    vec![1.0, 0.0],
                    vec![0.5, 0.0],
                    vec![-1.0, 5.0],
                    vec![1.5, 2.0],
                    vec![0.5, -3.0],
                    vec![1e-30, 128.0],
                    vec![0.9, 1e4],
                    vec![0.999, 1e-4],
                ]
            },
            stress: stress_specular_power,
            check: |a, g| {
                one(
                    g,
                    reference::specular_power(f64::from(a[0]), f64::from(a[1])),
                    accuracy::specular_power(a[0], a[1]),
                )
            },
        },
        Case {
            call: call("candela::specular::phong", &[Vec3, Vec3, Vec3, F32], F32),
            domain: "unit n, l, v (half of the v near the mirror direction), shininess 1e-3..1e4",
            rule: "reflect and dot by their formulas (γ(3)), then pow's rule",
            sample: |rng| phong_sample(rng, false),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g| {
                one(
                    g,
                    reference::phong(d3(a, 0), d3(a, 3), d3(a, 6), f64::from(a[9])),
                    accuracy::phong(v3(a, 0), v3(a, 3), v3(a, 6), a[9]),
                )
            },
        },
        Case {
            call: call(
                "candela::specular::blinn_phong",
                &[Vec3, Vec3, Vec3, F32],
                F32,
            ),
            domain: "unit n, l, v (half of the v near the mirror direction), shininess 1e-3..1e4",
            rule: "half vector by normalize's rule, dot γ(3), then pow's rule",
            sample: |rng| phong_sample(rng, true),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g| {
                one(
                    g,
                    reference::blinn_phong(d3(a, 0), d3(a, 3), d3(a, 6), f64::from(a[9])),
                    accuracy::blinn_phong(v3(a, 0), v3(a, 3), v3(a, 6), a[9]),
                )
            },
        },
        Case {
            call: call("candela::specular::specular", &[Vec3, Vec3, Vec3, F32], F32),
            domain: "as for phong (no defs: specular is phong)",
            rule: "as for phong",
            sample: |rng| phong_sample(rng, false),
            edges: specular_edges,
            stress: stress_specular,
            check: |a, g| {
                one(
                    g,
                    reference::specular(d3(a, 0), d3(a, 3), d3(a, 6), f64::from(a[9])),
                    accuracy::specular(v3(a, 0), v3(a, 3), v3(a, 6), a[9]),
                )
            },
        },
        Case {
            call: call("candela::normal::normal_matrix", &[Mat3x3], Mat3x3),
            domain: "R1 diag(s) R2, |s_i| in 1e-3..1e3, half mirrored",
            rule: "cross products by their formula (2 products + 1 difference), det γ(3); sign may flip only within det's bound; errors relative to the largest entry",
            sample: |rng| {
                let mut out = Vec::new();
                push_mat(&mut out, model_matrix(rng));
                out
            },
            edges: || {
                let diag = |x: f32, y: f32, z: f32| {
                    Mat3::from_diagonal(glam::Vec3::new(x, y, z))
                        .to_cols_array()
                        .to_vec()
                };
                vec![
                    diag(1.0, 1.0, 1.0),
                    diag(1.0, 1.0, 0.0),
                    diag(-1.0, 1.0, 1.0),
                    diag(2.0, 0.5, 4.0),
                    diag(0.0, 0.0, 0.0),
                    diag(1e19, 1e19, 1e19),
                    diag(1e-19, 1e-19, 1e-19),
                ]
            },
            stress: stress_normal_matrix,
            check: |a, g| {
                let twin = reference::normal_matrix(m3(a, 0).as_dmat3()).to_cols_array();
                let bound = accuracy::normal_matrix(m3(a, 0));
                let errors: Vec<f64> = bound.iter().flat_map(|c| c.error().to_array()).collect();
                let values: Vec<f64> = bound.iter().flat_map(|c| c.value().to_array()).collect();
                // Relative to the largest entry: the cofactors of scale-s models scale as s^2.
                let scale = twin.iter().fold(0.0f64, |m, x| m.max(x.abs()));
                Measure::compare_scaled(g, &twin, &errors, &values, scale)
            },
        },
        Case {
            call: call("candela::normal::transform_normal", &[Mat3x3, Vec3], Vec3),
            domain: "N = normal_matrix(M) of random models (f32), unit normals",
            rule: "3-term dot products γ(3), then normalize's rule",
            sample: |rng| {
                let n = reference::normal_matrix(model_matrix(rng).as_dmat3()).as_mat3();
                let mut out = Vec::new();
                push_mat(&mut out, n);
                push3(&mut out, unit(rng));
                out
            },
            edges: || {
                let flat_sheet =
                    Mat3::from_diagonal(glam::Vec3::new(0.0, 0.0, 1.0)).to_cols_array();
                vec![
                    flat(&[&flat_sheet, &[1.0, 0.0, 0.0]]),
                    flat(&[&flat_sheet, &[0.0, 0.6, 0.8]]),
                    flat(&[&Mat3::IDENTITY.to_cols_array(), &[0.0, 0.0, 0.0]]),
                ]
            },
            stress: stress_transform_normal,
            check: |a, g| {
                three(
                    g,
                    reference::transform_normal(m3(a, 0).as_dmat3(), d3(a, 9)),
                    accuracy::transform_normal(m3(a, 0), v3(a, 9)),
                )
            },
        },
        Case {
            call: call(
                "candela::normal::world_normal",
                &[Mat3x3, Mat3x3, Vec3],
                Vec3,
            ),
            domain: "random models M (as for normal_matrix), N = normal_matrix(M) in f32, unit normals",
            rule: "the cofactor's bound, then 3-term dot products γ(3); relative to |normal_matrix(M) n|",
            sample: |rng| {
                let m = model_matrix(rng);
                let n = reference::normal_matrix(m.as_dmat3()).as_mat3();
                let mut out = Vec::new();
                push_mat(&mut out, m);
                push_mat(&mut out, n);
                push3(&mut out, unit(rng));
                out
            },
            edges: || {
                let id = Mat3::IDENTITY.to_cols_array();
                let flat_sheet =
                    Mat3::from_diagonal(glam::Vec3::new(1.0, 1.0, 0.0)).to_cols_array();
                vec![
                    flat(&[&id, &id, &[0.0, 0.0, 1.0]]),
                    flat(&[&flat_sheet, &id, &[0.0, 0.0, 1.0]]),
                    flat(&[&flat_sheet, &id, &[1.0, 0.0, 0.0]]),
                ]
            },
            stress: stress_world_normal,
            check: |a, g| {
                let twin = reference::world_normal(
                    NormalTransform::Cofactor,
                    m3(a, 0).as_dmat3(),
                    m3(a, 9).as_dmat3(),
                    d3(a, 18),
                );
                let bound = accuracy::world_normal(
                    NormalTransform::Cofactor,
                    m3(a, 0),
                    m3(a, 9),
                    v3(a, 18),
                );
                Measure::compare_scaled(
                    g,
                    &twin.to_array(),
                    &bound.error().to_array(),
                    &bound.value().to_array(),
                    twin.length(),
                )
            },
        },
        Case {
            call: call(
                "candela::phong::shade",
                &[ArgType::material(), ArgType::light(), Vec3, Vec3, Vec3],
                Vec3,
            ),
            domain: "colours in [0, 1), light intensities in [-1, 1), points in [-10, 10)^3, normals of length 0.1..10",
            rule: "normalize's rule thrice, Lambert, Phong, sum of 3 terms γ(2) in any order",
            sample: shade_sample,
            edges: shade_edges,
            stress: stress_shade,
            check: |a, g| {
                let (material, light) = (material_at(a, 0), light_at(a, 10));
                three(
                    g,
                    reference::shade(
                        material.into(),
                        light.into(),
                        d3(a, 22),
                        d3(a, 25),
                        d3(a, 28),
                    ),
                    accuracy::shade(&material, &light, v3(a, 22), v3(a, 25), v3(a, 28)),
                )
            },
        },
        Case {
            call: call(
                "candela::phong::direct_light",
                &[ArgType::material(), ArgType::light(), Vec3, Vec3, Vec3],
                Vec3,
            ),
            domain: "as for shade",
            rule: "as for shade, without the ambient term",
            sample: shade_sample,
            edges: shade_edges,
            stress: stress_shade,
            check: |a, g| {
                let (material, light) = (material_at(a, 0), light_at(a, 10));
                three(
                    g,
                    reference::direct_light(
                        material.into(),
                        light.into(),
                        d3(a, 22),
                        d3(a, 25),
                        d3(a, 28),
                    ),
                    accuracy::direct_light(&material, &light, v3(a, 22), v3(a, 25), v3(a, 28)),
                )
            },
        },
        Case {
            call: call(
                "candela::scene::lit",
                &[
                    ArgType::material(),
                    ArgType::light(),
                    ArgType::camera(),
                    Vec3,
                    Vec3,
                ],
                Vec3,
            ),
            domain: "as for shade, the camera looking from a random point at the origin",
            rule: "as for shade (without defs lit is shade in world space)",
            sample: |rng| {
                let shade = shade_sample(rng);
                lit_args(&shade, &camera_at(glam::Vec3::from_slice(&shade[28..31])))
            },
            edges: || {
                shade_edges()
                    .iter()
                    .map(|s| lit_args(s, &camera_at(glam::Vec3::from_slice(&s[28..31]))))
                    .collect()
            },
            stress: stress_lit,
            check: |a, g| {
                let (material, light) = (material_at(a, 0), light_at(a, 10));
                let camera = camera_from(a, 22);
                let twin_camera = reference::Camera {
                    view_proj: glam::Mat4::from_cols_array_2d(&camera.view_proj).as_dmat4(),
                    view: glam::Mat4::from_cols_array_2d(&camera.view).as_dmat4(),
                    position: glam::Vec3::from(camera.position).as_dvec3(),
                };
                three(
                    g,
                    reference::lit(
                        material.into(),
                        light.into(),
                        twin_camera,
                        d3(a, 57),
                        d3(a, 60),
                    ),
                    accuracy::lit(&material, &light, &camera, v3(a, 57), v3(a, 60)),
                )
            },
        },
        Case {
            call: call("candela::surface::wrap_angle", &[F32], F32),
            domain: "x in [-100, 100) and |x| log-uniform up to 1e4; compared modulo 2 pi",
            rule: "Cody-Waite: products and differences u|x|, 2 pi's f32 rounding per multiple",
            sample: |rng| {
                let x = if rng.random_bool(0.5) {
                    uniform(rng, -100.0, 100.0)
                } else {
                    log_uniform(rng, 1e-3, 1e4) as f32
                };
                vec![if rng.random_bool(0.5) { x } else { -x }]
            },
            edges: || {
                use std::f32::consts::PI;
                vec![
                    vec![0.0],
                    vec![PI],
                    vec![-PI],
                    vec![3.0 * PI],
                    vec![1e4],
                    vec![-2.5e4],
                ]
            },
            stress: stress_wrap_angle,
            check: |a, g| {
                let bound = accuracy::wrap_angle(a[0]);
                let twin = reference::wrap_angle(f64::from(a[0]));
                // The same angle can come out as +pi or -pi: compare modulo 2 pi.
                let diff = reference::wrap_angle(f64::from(g[0]) - twin).abs();
                let near = (twin + diff.copysign(f64::from(g[0]) - twin)) as f32;
                Measure::compare(
                    &[if g[0].is_finite() { near } else { g[0] }],
                    &[twin],
                    &[bound.error],
                    &[bound.value],
                )
            },
        },
        Case {
            call: call("candela::surface::ripple", &[Vec2, Vec2], Vec3),
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2, phase of t in [0, 1e4) s",
            rule: "r = dot(q, q/|q|), wrap_angle, sin/cos 2^-11 absolute on [-pi, pi], angle addition",
            sample: |rng| ripple_sample(rng),
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g| {
                three(
                    g,
                    reference::ripple(v2(a, 0).as_dvec2(), v2(a, 2).as_dvec2()),
                    accuracy::ripple(v2(a, 0), v2(a, 2)),
                )
            },
        },
        Case {
            call: call("candela::surface::ripple_normal", &[Vec2, Vec2], Vec3),
            domain: "p in [-5, 5)^2 (the lecture's grid) and [-100, 100)^2, phase of t in [0, 1e4) s",
            rule: "sinc series (truncation) or sin/r (2^-11 / r, 2.5 ULP), gradient, normalize's rule",
            sample: |rng| ripple_sample(rng),
            edges: ripple_edges,
            stress: stress_ripple,
            check: |a, g| {
                three(
                    g,
                    reference::ripple_normal(v2(a, 0).as_dvec2(), v2(a, 2).as_dvec2()),
                    accuracy::ripple_normal(v2(a, 0), v2(a, 2)),
                )
            },
        },
        Case {
            call: call("candela::surface::height_field_normal", &[F32, F32], Vec3),
            domain: "slopes of magnitude 1e-30..1e30, either sign",
            rule: NORMALIZE,
            sample: |rng| vec![wide(rng), wide(rng)],
            edges: || {
                vec![
                    vec![0.0, 0.0],
                    vec![1e30, -1e30],
                    vec![3e38, 0.0],
                    vec![1.0, 0.0],
                ]
            },
            stress: stress_slopes,
            check: |a, g| {
                three(
                    g,
                    reference::height_field_normal(f64::from(a[0]), f64::from(a[1])),
                    accuracy::height_field_normal(a[0], a[1]),
                )
            },
        },
        Case {
            call: call("candela::surface::parametric_normal", &[Vec3, Vec3], Vec3),
            domain: "tangents of length 1e-30..1e30",
            rule: "exact scaling, cross by its formula, then normalize's rule",
            sample: |rng| flat(&[&wide_vector(rng).to_array(), &wide_vector(rng).to_array()]),
            edges: || {
                vec![
                    vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    vec![1.0, 2.0, 3.0, 2.0, 4.0, 6.0],
                    vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0],
                    vec![1e30, 0.0, 0.0, 0.0, 1e30, 0.0],
                    vec![1e-30, 0.0, 0.0, 0.0, 1e-30, 0.0],
                ]
            },
            stress: stress_tangents,
            check: |a, g| {
                three(
                    g,
                    reference::parametric_normal(d3(a, 0), d3(a, 3)),
                    accuracy::parametric_normal(v3(a, 0), v3(a, 3)),
                )
            },
        },
        Case {
            call: call(
                "candela::uber::shade_uber",
                &[ArgType::material(), ArgType::light(), Vec3, Vec3, Vec3, U32],
                Vec3,
            ),
            domain: "as for shade, flags 0..16",
            rule: "as for shade, with the switched-off terms' colours zero",
            sample: |rng| {
                let mut args = shade_sample(rng);
                args.push(f32::from_bits(rng.random_range(0..16)));
                args
            },
            edges: || {
                shade_edges()
                    .into_iter()
                    .flat_map(|s| [0u32, 7, 15, 12].map(|f| flat(&[&s, &[f32::from_bits(f)]])))
                    .collect()
            },
            stress: stress_uber,
            check: |a, g| {
                let (material, light) = (material_at(a, 0), light_at(a, 10));
                let flags = a[31].to_bits();
                three(
                    g,
                    reference::shade_uber(
                        material.into(),
                        light.into(),
                        d3(a, 22),
                        d3(a, 25),
                        d3(a, 28),
                        flags,
                    ),
                    accuracy::shade_uber(&material, &light, v3(a, 22), v3(a, 25), v3(a, 28), flags),
                )
            },
        },
    ]
}

fn phong_sample(rng: &mut StdRng, blinn: bool) -> Vec<f32> {
    let n = unit(rng);
    let l = unit(rng);
    let v = if rng.random_bool(0.5) {
        let n64 = n.as_dvec3();
        let l64 = l.as_dvec3();
        let mirror = if blinn {
            2.0 * n64 * n64.dot(l64) - l64
        } else {
            -l64 + 2.0 * n64.dot(l64) * n64
        };
        let jitter = unit(rng).as_dvec3() * log_uniform(rng, 1e-4, 0.5);
        (mirror + jitter).normalize().as_vec3()
    } else {
        unit(rng)
    };
    flat(&[
        &n.to_array(),
        &l.to_array(),
        &v.to_array(),
        &[shininess(rng)],
    ])
}

fn specular_edges() -> Vec<Vec<f32>> {
    let z = [0.0, 0.0, 1.0];
    let s = 0.6f32;
    let c = 0.8f32;
    vec![
        flat(&[&z, &z, &z, &[32.0]]),
        flat(&[&z, &z, &z, &[0.0]]),
        flat(&[&z, &z, &[0.0, 0.0, -1.0], &[0.0]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, c], &[128.0]]),
        flat(&[&z, &[0.0, 0.0, -1.0], &z, &[32.0]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, -c], &[32.0]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, c], &[1e-4]]),
        flat(&[&z, &[0.0, s, c], &[0.0, -s, c], &[1e4]]),
        flat(&[&z, &[1.0, 0.0, 0.0], &[-1.0, 0.0, 0.0], &[8.0]]),
    ]
}

fn material_at(a: &[f32], at: usize) -> Material {
    Material::new(v3(a, at), v3(a, at + 3), v3(a, at + 6), a[at + 9])
}

fn light_at(a: &[f32], at: usize) -> Light {
    Light::new(v3(a, at), v3(a, at + 3), v3(a, at + 6), v3(a, at + 9))
}

fn shade_args(
    material: &Material,
    light: &Light,
    normal: Vec3,
    frag: Vec3,
    view: Vec3,
) -> Vec<f32> {
    flat(&[
        &material.ambient,
        &material.diffuse,
        &material.specular,
        &[material.shininess],
        &light.position,
        &light.ambient,
        &light.diffuse,
        &light.specular,
        &normal.to_array(),
        &frag.to_array(),
        &view.to_array(),
    ])
}

fn shade_sample(rng: &mut StdRng) -> Vec<f32> {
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
    shade_args(
        &material,
        &light,
        normal,
        point(rng, 10.0),
        point(rng, 10.0),
    )
}

fn shade_edges() -> Vec<Vec<f32>> {
    let coral =
        crate::stages::basic_lighting(crate::stages::CORAL, DVec3::ONE, crate::stages::LIGHT_POS);
    let (m, l) = coral.gpu();
    let z = Vec3::Z;
    let light_pos = Vec3::from(l.position);
    vec![
        // The lit face of the lecture's cube, seen from the front.
        shade_args(
            &m,
            &l,
            z,
            Vec3::new(0.0, 0.0, 0.5),
            Vec3::new(0.0, 0.0, 3.0),
        ),
        // The light exactly at the fragment: no direction, ambient only.
        shade_args(&m, &l, z, light_pos, Vec3::new(0.0, 0.0, 3.0)),
        // The camera exactly at the fragment.
        shade_args(
            &m,
            &l,
            z,
            Vec3::new(0.0, 0.0, 0.5),
            Vec3::new(0.0, 0.0, 0.5),
        ),
        // A zero normal.
        shade_args(
            &m,
            &l,
            Vec3::ZERO,
            Vec3::new(0.0, 0.0, 0.5),
            Vec3::new(0.0, 0.0, 3.0),
        ),
        // The light behind the surface, the viewer behind it too: no highlight.
        shade_args(
            &m,
            &l,
            -z,
            Vec3::new(0.0, 0.0, 0.5),
            Vec3::new(0.0, 0.0, 3.0),
        ),
        // Coordinates of 1e20.
        shade_args(
            &m,
            &l,
            z,
            Vec3::new(1e20, -1e20, 1e20),
            Vec3::new(-1e20, 1e20, 3e20),
        ),
    ]
}

/// A camera at `eye` looking at the origin.
fn camera_at(eye: Vec3) -> crate::layout::Camera {
    let up = if eye.cross(Vec3::Y).length() > 1e-3 * eye.length() {
        Vec3::Y
    } else {
        Vec3::Z
    };
    let view = glam::camera::rh::view::look_at_mat4(eye, Vec3::ZERO, up);
    let projection = glam::camera::rh::proj::directx::perspective(0.8, 1.5, 0.1, 100.0);
    crate::layout::Camera::new(view, projection, eye)
}

fn camera_from(a: &[f32], at: usize) -> crate::layout::Camera {
    let mat = |i: usize| glam::Mat4::from_cols_slice(&a[at + i..at + i + 16]);
    crate::layout::Camera::new(glam::Mat4::IDENTITY, glam::Mat4::IDENTITY, v3(a, at + 32))
        .with_matrices(mat(0), mat(16))
}

/// shade's arguments (material, light, normal, frag, view) rearranged for lit
/// (material, light, camera, world_pos, world_normal).
fn lit_args(shade: &[f32], camera: &crate::layout::Camera) -> Vec<f32> {
    let matrices: Vec<f32> = camera
        .view_proj
        .iter()
        .chain(&camera.view)
        .flatten()
        .copied()
        .collect();
    flat(&[
        &shade[..22],
        &matrices,
        &camera.position,
        &shade[25..28],
        &shade[22..25],
    ])
}

fn ripple_sample(rng: &mut StdRng) -> Vec<f32> {
    let half = if rng.random_bool(0.8) { 5.0 } else { 100.0 };
    let p = Vec2::new(uniform(rng, -half, half), uniform(rng, -half, half));
    let phase = crate::phase(rng.random_range(0.0..1e4));
    vec![p.x, p.y, phase.x, phase.y]
}

fn ripple_edges() -> Vec<Vec<f32>> {
    let phase = crate::phase(0.3);
    let at = |x: f32, y: f32| vec![x, y, phase.x, phase.y];
    vec![
        at(0.0, 0.0),
        at(1e-20, 0.0),
        at(1e-20, -1e-20),
        at(1e-40, 0.0),
        at(0.1, 0.0),
        at(0.099_999_99, 0.0),
        at(5.0, 5.0),
        at(1e20, -1e20),
        at(3e38, 3e38),
    ]
}

// Stress inputs: degenerate, extreme and adversarial, per function (zero and near-zero
// vectors, parallel, antiparallel and grazing pairs, coordinates 1e-20 to 1e20, shininess 0 to
// 1e4, negative light colours, singular, mirrored and anisotropic matrices, uniform scales 1e-19
// to 1e19, the ripple at r = 0 and times to 1e7 s).

fn stress_one_vector() -> Vec<Vec<f32>> {
    stress_vectors()
        .iter()
        .map(|v| v.to_array().to_vec())
        .collect()
}

fn stress_normalize_or() -> Vec<Vec<f32>> {
    stress_vectors()
        .iter()
        .map(|v| flat(&[&v.to_array(), &[0.0, 0.0, 1.0]]))
        .collect()
}

fn stress_two_colors() -> Vec<Vec<f32>> {
    let surfaces = [[1.0, 0.5, 0.31], [0.0; 3], [1.0; 3]];
    let lights = [[-1.0, 0.5, -0.2], [1e20, -1e20, 1e-20], [1e-40, 0.0, 3e38]];
    // Surfaces reflect at most all of the light: the products stay within f32's range.
    lights
        .iter()
        .flat_map(|l| surfaces.iter().map(move |s| flat(&[l, s])))
        .collect()
}

fn stress_ambient() -> Vec<Vec<f32>> {
    // Strengths and colours whose products stay within f32's range (beyond it any product
    // overflows).
    let colors = [[-1.0, 0.5, -0.2], [1.0, 1.0, 1.0], [1e-20, -1e-20, 0.0]];
    STRESS_SCALES
        .iter()
        .flat_map(|&s| {
            colors
                .iter()
                .flat_map(move |c| [flat(&[&[s], c]), flat(&[&[-s], c])])
        })
        .collect()
}

fn stress_lambert() -> Vec<Vec<f32>> {
    let mut out: Vec<Vec<f32>> = stress_pairs()
        .iter()
        .map(|(n, l)| flat(&[&n.to_array(), &l.to_array()]))
        .collect();
    out.push(vec![0.0; 6]);
    out
}

fn stress_specular_power() -> Vec<Vec<f32>> {
    let bases = [
        -1.0f32,
        -1e-7,
        0.0,
        1e-30,
        1e-7,
        0.5,
        1.0 - 1e-7,
        1.0,
        1.000_001,
    ];
    bases
        .iter()
        .flat_map(|&b| STRESS_SHININESS.map(|s| vec![b, s]))
        .collect()
}

fn stress_specular() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for (n, l) in stress_pairs() {
        let n64 = n.as_dvec3();
        let l64 = l.as_dvec3();
        let mirror = (-l64 + 2.0 * n64.dot(l64) * n64).as_vec3();
        // The mirror direction, the normal, the light itself and its opposite (l = -v).
        for v in [mirror, n, l, -l] {
            for s in STRESS_SHININESS {
                out.push(flat(&[&n.to_array(), &l.to_array(), &v.to_array(), &[s]]));
            }
        }
    }
    out
}

fn stress_normal_matrix() -> Vec<Vec<f32>> {
    stress_matrices()
        .iter()
        .map(|m| m.to_cols_array().to_vec())
        .collect()
}

fn stress_transform_normal() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for m in stress_matrices() {
        let n = reference::normal_matrix(m.as_dmat3()).as_mat3();
        for d in stress_directions() {
            out.push(flat(&[&n.to_cols_array(), &d.to_array()]));
        }
    }
    out
}

fn stress_world_normal() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for m in stress_matrices() {
        for d in stress_directions() {
            out.push(flat(&[
                &m.to_cols_array(),
                &Mat3::IDENTITY.to_cols_array(),
                &d.to_array(),
            ]));
        }
    }
    out
}

/// Scenes at every scale from 1e-20 to 1e20: the light and camera in front, the light at the
/// fragment, the camera at the fragment, the light opposite the viewer (l = -v), the light behind;
/// normals of zero, tiny and huge length; every stress shininess; negative light colours.
fn stress_shade() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    let dirs = [Vec3::new(0.0, 0.6, 0.8), Vec3::new(0.0, -0.6, 0.8)];
    for scale in [1e-20f32, 1e-10, 1.0, 1e10, 1e20] {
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
                    let m = Material::new(
                        Vec3::new(1.0, 0.5, 0.31),
                        Vec3::new(1.0, 0.5, 0.31),
                        Vec3::splat(0.5),
                        shine,
                    );
                    let sign = if (i + k) % 2 == 0 { 1.0 } else { -1.0 };
                    let l = Light::new(
                        light_pos,
                        Vec3::splat(0.2 * sign),
                        Vec3::new(0.5, -0.5, 0.5) * sign,
                        Vec3::ONE,
                    );
                    out.push(shade_args(&m, &l, normal, frag, eye));
                }
            }
        }
    }
    out
}

fn stress_lit() -> Vec<Vec<f32>> {
    stress_shade()
        .iter()
        .map(|s| lit_args(s, &camera_at(glam::Vec3::from_slice(&s[28..31]))))
        .collect()
}

fn stress_uber() -> Vec<Vec<f32>> {
    stress_shade()
        .into_iter()
        .enumerate()
        .map(|(i, s)| flat(&[&s, &[f32::from_bits((i % 16) as u32)]]))
        .collect()
}

fn stress_wrap_angle() -> Vec<Vec<f32>> {
    use std::f32::consts::PI;
    let xs = [
        0.0f32,
        1e-30,
        PI,
        2.0 * PI,
        3.0 * PI,
        1e3,
        1e5,
        1e7,
        1e10,
        3e38,
    ];
    xs.iter().flat_map(|&x| [vec![x], vec![-x]]).collect()
}

fn stress_ripple() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for p in stress_ripple_points() {
        for t in STRESS_TIMES {
            let phase = crate::phase(t);
            out.push(vec![p.x, p.y, phase.x, phase.y]);
        }
    }
    out
}

fn stress_slopes() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    for &a in &STRESS_SCALES {
        for &b in &STRESS_SCALES {
            out.push(vec![a, -b]);
        }
    }
    out
}

fn stress_tangents() -> Vec<Vec<f32>> {
    let mut out = Vec::new();
    let vectors = stress_vectors();
    for (i, du) in vectors.iter().enumerate() {
        // Perpendicular, parallel and nearly parallel partners at other scales.
        let other = vectors[(i * 7 + 3) % vectors.len()];
        for dv in [
            du.any_orthonormal_vector() * other.length().max(1e-30),
            *du * 3.0,
            *du + du.any_orthonormal_vector() * du.length() * 1e-6,
            other,
        ] {
            out.push(flat(&[&du.to_array(), &dv.to_array()]));
        }
    }
    out
}
