//! The white furnace: the directional albedo of the GGX specular lobe with F = 1,
//! `E(v) = ∫ D(h) V(v, l) (n.l) dl` over the hemisphere, with D and V computed on the GPU by
//! `candela::microfacet` and against the same integral of their f64 twins. A lobe that
//! conserves energy keeps E at or below 1; the single-scattering lobe loses what its
//! multiply scattered light would have carried, more the rougher it is.
//!
//! The integral is taken in the coordinates of GGX's own importance sampling (the half vector
//! from `(u1, u2)`), so the lobe's peak is resolved at every roughness:
//! `E = ∫∫ D V (n.l) / pdf(l) du1 du2` with `pdf(l) = D (n.h) / (4 v.h)`, the pdf in f64. The
//! lobe's tail, from n.h = cos(alpha) to the horizon, is squeezed into u2 near 1, so u2 is
//! taken as `1 - (1 - w)^4` and the midpoint rule is applied on a square grid in `(u1, w)`. The
//! GPU's and the twins' sums use the same points and the same f32 inputs.

mod common;

use std::f64::consts::PI;

use candela::{accuracy, reference};
use glam::DVec3;

/// Points per side of the (u1, u2) grid.
const GRID: usize = 256;
/// Perceptual roughnesses of the table (the GGX alpha is their square).
const PERCEPTUAL: [f64; 6] = [0.045, 0.1, 0.25, 0.5, 0.75, 1.0];
/// Cosines between the normal and the view direction.
const N_DOT_V: [f64; 5] = [1.0, 0.75, 0.5, 0.25, 0.1];

/// One quadrature point of one cell: the f32 inputs of D and V and the point's f64 weight
/// `(n.l) / (pdf(l) GRID^2)` (0 for a light below the horizon).
struct Point {
    n_dot_h: f32,
    n_dot_l: f32,
    weight: f64,
    /// `D V (n.l) / pdf(l)` per point in f64 at the exact geometry (D cancels against the pdf:
    /// `V (n.l) 4 (v.h) / (n.h)`), times the rule's weight.
    exact: f64,
}

/// The points of a `grid x grid` rule for GGX roughness `alpha` and view cosine `n_dot_v`
/// (normal +z, view in the xz plane).
fn points(alpha: f64, n_dot_v: f64, grid: usize) -> Vec<Point> {
    let v = DVec3::new((1.0 - n_dot_v * n_dot_v).sqrt(), 0.0, n_dot_v);
    let mut out = Vec::with_capacity(grid * grid);
    for i in 0..grid {
        for j in 0..grid {
            let u1 = (i as f64 + 0.5) / grid as f64;
            let w = (j as f64 + 0.5) / grid as f64;
            // u2 = 1 - (1 - w)^4, du2 = 4 (1 - w)^3 dw.
            let (u2, jacobian) = (1.0 - (1.0 - w).powi(4), 4.0 * (1.0 - w).powi(3));
            // GGX's inverse CDF: cos^2(theta_h) = (1 - u2) / (1 + (alpha^2 - 1) u2).
            let cos2 = (1.0 - u2) / (1.0 + (alpha * alpha - 1.0) * u2);
            let (cos_h, sin_h) = (cos2.sqrt(), (1.0 - cos2).max(0.0).sqrt());
            let phi = 2.0 * PI * u1;
            let h = DVec3::new(sin_h * phi.cos(), sin_h * phi.sin(), cos_h);
            let v_dot_h = v.dot(h);
            let l = 2.0 * v_dot_h * h - v;
            let pdf = reference::distribution_ggx(cos_h, alpha) * cos_h / (4.0 * v_dot_h);
            let lit = l.z > 0.0 && v_dot_h > 0.0;
            let rule = jacobian / (grid * grid) as f64;
            let (weight, exact) = if lit {
                let v = reference::visibility_smith_ggx(n_dot_v, l.z, alpha);
                (rule * l.z / pdf, rule * v * l.z * 4.0 * v_dot_h / cos_h)
            } else {
                (0.0, 0.0)
            };
            out.push(Point {
                n_dot_h: cos_h as f32,
                n_dot_l: l.z as f32,
                weight,
                exact,
            });
        }
    }
    out
}

/// One cell of the table: the lobe's albedo (f64, exact geometry), the twins' at the f32
/// inputs the GPU takes, the GPU's, and the bound on the GPU's difference from the twins' from
/// the functions' bounds.
struct Albedo {
    exact: f64,
    twin: f64,
    gpu: f64,
    bound: f64,
    /// The compensation for f0 = 1 (`energy_compensation(1, specular_albedo(n.v, alpha))`, the
    /// factor `CANDELA_MULTISCATTER` applies): the twins' and the GPU's, and the bound on their
    /// difference.
    compensation: f64,
    gpu_compensation: f64,
    compensation_bound: f64,
}

fn albedo(alpha: f64, n_dot_v: f64) -> Albedo {
    let points = points(alpha, n_dot_v, GRID);
    let (a, nv) = (alpha as f32, n_dot_v as f32);
    let d_inputs: Vec<f32> = points.iter().flat_map(|p| [p.n_dot_h, a]).collect();
    let v_inputs: Vec<f32> = points.iter().flat_map(|p| [nv, p.n_dot_l, a]).collect();
    let d_gpu = common::run(
        &common::call("candela::microfacet::distribution_ggx"),
        &d_inputs,
    );
    let v_gpu = common::run(
        &common::call("candela::microfacet::visibility_smith_ggx"),
        &v_inputs,
    );
    let e = common::run(
        &common::call("candela::microfacet::specular_albedo"),
        &[nv, a],
    )[0];
    let gpu_compensation = common::run(
        &common::call("candela::microfacet::energy_compensation"),
        &[1.0, 1.0, 1.0, e],
    )[0];
    let e_twin = reference::specular_albedo(f64::from(nv), f64::from(a));
    let e_bound = accuracy::specular_albedo(nv, a).error;
    // 1 / E moves by at most e_bound / (E - e_bound)^2 over E's bound, then its own rounding.
    let compensation_bound = e_bound / (e_twin - e_bound).powi(2)
        + accuracy::energy_compensation(glam::Vec3::ONE, e).0[0].error;
    let mut cell = Albedo {
        exact: points.iter().map(|p| p.exact).sum(),
        twin: 0.0,
        gpu: 0.0,
        bound: 0.0,
        compensation: reference::energy_compensation(DVec3::ONE, e_twin).x,
        gpu_compensation: f64::from(gpu_compensation),
        compensation_bound,
    };
    for (i, p) in points.iter().enumerate() {
        if p.weight == 0.0 {
            continue;
        }
        let (c, l) = (f64::from(p.n_dot_h), f64::from(p.n_dot_l));
        let (a, nv64) = (f64::from(a), f64::from(nv));
        let d = reference::distribution_ggx(c, a);
        let v = reference::visibility_smith_ggx(nv64, l, a);
        let d_bound = accuracy::distribution_ggx(p.n_dot_h, a as f32).error;
        let v_bound = accuracy::visibility_smith_ggx(nv, p.n_dot_l, a as f32).error;
        cell.twin += p.weight * d * v;
        cell.gpu += p.weight * f64::from(d_gpu[i]) * f64::from(v_gpu[i]);
        cell.bound += p.weight * (d.abs() * v_bound + v.abs() * d_bound + d_bound * v_bound);
    }
    cell
}

/// No cell gains energy: the lobe's albedo is at most 1 (up to the rule's error, checked
/// below). Every cell's GPU albedo is the twins' at the same f32 inputs within the bound the
/// functions' bounds give. With the multiple-scattering compensation (`CANDELA_MULTISCATTER`,
/// for f0 = 1, where the lobe loses the most) the albedo is within [`COMPENSATED`] of 1, on the
/// GPU as in f64. The table is printed: near n.h = 1 the f32 inputs themselves move D by a few
/// percent at the smallest roughness, which the twins at those inputs share.
#[test]
fn the_ggx_lobe_never_gains_energy_and_compensation_gives_back_what_it_loses() {
    println!(
        "| perceptual roughness | n.v | albedo (f64) | twins at f32 inputs | GPU | bound on GPU - twins | energy lost | compensated (f64) | compensated (GPU) |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for p in PERCEPTUAL {
        let alpha = f64::from(reference::roughness_from_perceptual(p) as f32);
        for nv in N_DOT_V {
            let cell = albedo(alpha, nv);
            let compensated = cell.exact * cell.compensation;
            let gpu_compensated = cell.gpu * cell.gpu_compensation;
            println!(
                "| {p} | {nv} | {:.5} | {:.5} | {:.5} | {:.1e} | {:.1}% | {compensated:.5} | {gpu_compensated:.5} |",
                cell.exact,
                cell.twin,
                cell.gpu,
                cell.bound,
                100.0 * (1.0 - cell.exact)
            );
            assert!(cell.exact.is_finite() && cell.twin.is_finite() && cell.gpu.is_finite());
            assert!(
                cell.exact <= 1.0 + QUADRATURE,
                "alpha {alpha}, n.v {nv}: the lobe reflects {} of the light",
                cell.exact
            );
            assert!(
                (cell.gpu - cell.twin).abs() <= cell.bound,
                "alpha {alpha}, n.v {nv}: GPU {} against the twins' {} (bound {})",
                cell.gpu,
                cell.twin,
                cell.bound
            );
            assert!(
                (cell.gpu_compensation - cell.compensation).abs() <= cell.compensation_bound,
                "alpha {alpha}, n.v {nv}: the GPU's compensation {} against the twin's {} (bound {})",
                cell.gpu_compensation,
                cell.compensation,
                cell.compensation_bound
            );
            assert!(
                (compensated - 1.0).abs() <= COMPENSATED,
                "alpha {alpha}, n.v {nv}: compensated, the lobe reflects {compensated}"
            );
            // The GPU's: its albedo's and its compensation's differences from the twins' on top.
            let slack = cell.bound * cell.gpu_compensation
                + (cell.twin - cell.exact).abs() * cell.gpu_compensation
                + cell.exact * cell.compensation_bound;
            assert!(
                (gpu_compensated - 1.0).abs() <= COMPENSATED + slack,
                "alpha {alpha}, n.v {nv}: compensated on the GPU, the lobe reflects {gpu_compensated}"
            );
        }
    }
}

/// How far from 1 the compensated lobe's albedo may be: the albedo fit's largest relative error
/// against the integral (1%, [`the_albedo_fit_is_within_one_percent_of_the_integral`]) and the
/// rule's.
const COMPENSATED: f64 = FIT + QUADRATURE;

/// The albedo fit's largest relative error, `|E / fit - 1|`, that its comment states.
const FIT: f64 = 0.01;

/// `candela::microfacet::specular_albedo`'s fit against the integral it fits, at the table's
/// roughnesses and at view cosines from grazing (where smooth materials' albedo dips, near
/// n.v = alpha) to head-on: within [`FIT`], relative.
#[test]
fn the_albedo_fit_is_within_one_percent_of_the_integral() {
    let cosines = [
        1e-3, 0.003, 0.01, 0.03, 0.06, 0.1, 0.2, 0.35, 0.5, 0.7, 0.85, 1.0,
    ];
    let mut worst = 0.0f64;
    for p in [0.045, 0.07, 0.1, 0.18, 0.25, 0.4, 0.5, 0.65, 0.75, 0.9, 1.0] {
        let alpha = reference::roughness_from_perceptual(p);
        for nv in cosines {
            let exact = exact_albedo(alpha, nv, GRID);
            let fit = reference::specular_albedo(nv, alpha);
            let error = (exact / fit - 1.0).abs();
            worst = worst.max(error);
            assert!(
                error <= FIT,
                "perceptual roughness {p}, n.v {nv}: the integral is {exact}, the fit {fit}"
            );
        }
    }
    println!("the albedo fit's worst relative error: {worst:.2e}");
}

/// What the rule may be off by, at most, in any cell: checked against the same integral with
/// half the points a side (a rule that converges differs from the finer grid by more than the
/// finer grid's own error).
const QUADRATURE: f64 = 2e-4;

/// The lobe's albedo (f64, exact geometry) on the points of a `grid x grid` rule.
fn exact_albedo(alpha: f64, n_dot_v: f64, grid: usize) -> f64 {
    points(alpha, n_dot_v, grid).iter().map(|q| q.exact).sum()
}

#[test]
fn the_quadrature_is_converged_to_within_its_stated_error() {
    for p in PERCEPTUAL {
        let alpha = f64::from(reference::roughness_from_perceptual(p) as f32);
        for nv in N_DOT_V {
            let (fine, coarse) = (
                exact_albedo(alpha, nv, GRID),
                exact_albedo(alpha, nv, GRID / 2),
            );
            assert!(
                (fine - coarse).abs() <= QUADRATURE,
                "alpha {alpha}, n.v {nv}: {fine} on {GRID}^2 points, {coarse} on half as many a side"
            );
        }
    }
}
/// Smith's visibility is symmetric in v and l: on the GPU, swapping them changes the result by
/// no more than the two bounds together.
#[test]
fn the_visibility_is_reciprocal_on_the_gpu() {
    let call = common::call("candela::microfacet::visibility_smith_ggx");
    let cosines = [0.0f32, 1e-3, 0.1, 0.25, 0.5, 0.75, 0.999, 1.0];
    let alphas = [0.002025f32, 0.01, 0.25, 1.0];
    let mut cells = Vec::new();
    for &v in &cosines {
        for &l in &cosines {
            for &a in &alphas {
                cells.push((v, l, a));
            }
        }
    }
    let forward: Vec<f32> = cells.iter().flat_map(|&(v, l, a)| [v, l, a]).collect();
    let swapped: Vec<f32> = cells.iter().flat_map(|&(v, l, a)| [l, v, a]).collect();
    let (f, s) = (common::run(&call, &forward), common::run(&call, &swapped));
    for (i, &(v, l, a)) in cells.iter().enumerate() {
        let bound = accuracy::visibility_smith_ggx(v, l, a).error
            + accuracy::visibility_smith_ggx(l, v, a).error;
        assert!(
            (f64::from(f[i]) - f64::from(s[i])).abs() <= bound,
            "V({v}, {l}, {a}) = {} but V({l}, {v}, {a}) = {} (bound {bound})",
            f[i],
            s[i]
        );
    }
}
