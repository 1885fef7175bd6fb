#define_import_path candela::microfacet

#import candela::vector::MIN_NORMAL

// Every clamp and floor here is written as comparisons and selects, not clamp, min or max (see
// candela::vector: where nothing optimises them away, those functions cost several times more).
//
// The microfacet terms of the physically based specular lobe (Cook-Torrance, as Filament, Bevy
// and three.js write it):
//   f_spec(v, l) = D(h) V(v, l) F(v, h)
//   D: how many microfacets face the half vector h = normalize(v + l) (GGX, Trowbridge-Reitz)
//   V: the share of them neither shadowed nor masked, with Cook-Torrance's 1 / (4 n.v n.l)
//      folded in (height-correlated Smith-GGX)
//   F: how much each reflects (candela::fresnel)
// Both terms take the GGX roughness alpha, the square of the perceptual roughness an artist
// paints; roughness_from_perceptual is the one place it is squared.

// The smallest perceptual roughness a material takes (Filament's MIN_PERCEPTUAL_ROUGHNESS):
// alpha >= 0.045^2 = 0.002025, so D stays below 1 / (pi alpha^2) = 7.8e4, within a half float.
const MIN_PERCEPTUAL_ROUGHNESS: f32 = 0.045;

// Every denominator of this module is at least 2^-40, so no term exceeds 2^40 times its
// numerator, even where the geometry degenerates (v and l both in the tangent plane).
const MIN_DENOMINATOR: f32 = 9.094947e-13;

// 1 / pi, rounded to f32.
const INV_PI: f32 = 0.31830987;

// The GGX roughness from the perceptual one:
//   alpha = clamp(perceptual, MIN_PERCEPTUAL_ROUGHNESS, 1)^2
//   perceptual: the material's roughness, 0 (a mirror) to 1 (fully rough)
// In [0.002025, 1]: a perfect mirror would make D a delta, which no sampled light can hit.
fn roughness_from_perceptual(perceptual: f32) -> f32 {
    let p = select(select(perceptual, MIN_PERCEPTUAL_ROUGHNESS, MIN_PERCEPTUAL_ROUGHNESS > perceptual), 1.0, perceptual > 1.0);
    return p * p;
}

// The GGX (Trowbridge-Reitz) normal distribution:
//   D(h) = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2)
// written as Filament does, with k = alpha / ((1 - (n.h)^2) + (n.h alpha)^2) and D = k^2 / pi:
// the same quotient, without the product alpha^2 - 1 that loses alpha^2 for small alpha.
//   n_dot_h:   cosine between the normal and the half vector, clamped to [0, 1]
//   roughness: alpha, clamped to [0, 1]
// The peak, at n.h = 1, is 1 / (pi alpha^2). Defined everywhere: the denominator is at least
// 2^-40, so alpha = 0 gives 0 (a mirror's delta is nowhere finite) and D <= 2^80 / pi never
// overflows. Near n.h = 1 the difference 1 - (n.h)^2 cancels: its error, u relative to 1, is
// large against alpha^2 when alpha is small (the bound says how large).
fn distribution_ggx(n_dot_h: f32, roughness: f32) -> f32 {
    let c = select(select(n_dot_h, 0.0, 0.0 > n_dot_h), 1.0, n_dot_h > 1.0);
    let a = select(select(roughness, 0.0, 0.0 > roughness), 1.0, roughness > 1.0);
    let ca = c * a;
    let denominator = (1.0 - c * c) + ca * ca;
    let k = a / select(denominator, MIN_DENOMINATOR, MIN_DENOMINATOR > denominator);
    return k * k * INV_PI;
}

// GGX from the normal and the half vector, with 1 - (n.h)^2 taken as |n x h|^2 (Filament's
// D_GGX for half floats): the same D as distribution_ggx for unit vectors, without the
// cancellation near the peak, where 1 - (n.h)^2 loses everything below n.h's rounding (u) and
// the lobe of a smooth material (alpha^2 = 4e-6) moves by a few percent for one ulp of n.h.
//   D(h) = alpha^2 / (pi (|n x h|^2 + (n.h alpha)^2)^2),  n.h clamped to [0, 1]
//   normal:    unit surface normal, or zero
//   h:         unit half vector normalize(l + v), or zero
//   roughness: alpha, clamped to [0, 1]
// Where n.h <= 0 (h below the surface, or a zero vector) |n x h|^2 counts as 1, as
// distribution_ggx has it at n.h = 0: alpha^2 / pi. The denominator is at least 2^-40.
fn distribution_ggx_cross(normal: vec3<f32>, h: vec3<f32>, roughness: f32) -> f32 {
    let n_dot_h = dot(normal, h);
    let c = select(select(n_dot_h, 0.0, 0.0 > n_dot_h), 1.0, n_dot_h > 1.0);
    let n_cross_h = cross(normal, h);
    let sin2 = select(1.0, dot(n_cross_h, n_cross_h), n_dot_h > 0.0);
    let a = select(select(roughness, 0.0, 0.0 > roughness), 1.0, roughness > 1.0);
    let ca = c * a;
    let denominator = sin2 + ca * ca;
    let k = a / select(denominator, MIN_DENOMINATOR, MIN_DENOMINATOR > denominator);
    return k * k * INV_PI;
}

// The height-correlated Smith-GGX visibility, with Cook-Torrance's 1 / (4 n.v n.l) folded in
// (Heitz 2014; Filament's V_SmithGGXCorrelated):
//   V = 0.5 / (n.l sqrt((n.v)^2 (1 - alpha^2) + alpha^2) + n.v sqrt((n.l)^2 (1 - alpha^2) + alpha^2))
//   n_dot_v:   cosine between the normal and the view direction, clamped to [0, 1]
//   n_dot_l:   cosine between the normal and the light direction, clamped to [0, 1]
//   roughness: alpha, clamped to [0, 1]
// 0.25 at n.v = n.l = 1 for any alpha. Defined everywhere: the denominator is at least 2^-40, so
// V <= 2^39, also for v and l in the tangent plane (where the lit colour, times n.l, is 0).
fn visibility_smith_ggx(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> f32 {
    let nv = select(select(n_dot_v, 0.0, 0.0 > n_dot_v), 1.0, n_dot_v > 1.0);
    let nl = select(select(n_dot_l, 0.0, 0.0 > n_dot_l), 1.0, n_dot_l > 1.0);
    let a = select(select(roughness, 0.0, 0.0 > roughness), 1.0, roughness > 1.0);
    let a2 = a * a;
    let one_minus_a2 = 1.0 - a2;
    // sqrt's argument is kept normal: WGSL promises nothing of sqrt (1 / inverseSqrt) at 0.
    let view_square = nv * nv * one_minus_a2 + a2;
    let light_square = nl * nl * one_minus_a2 + a2;
    let view = nl * sqrt(select(view_square, MIN_NORMAL, MIN_NORMAL > view_square));
    let light = nv * sqrt(select(light_square, MIN_NORMAL, MIN_NORMAL > light_square));
    let sum = view + light;
    return 0.5 / select(sum, MIN_DENOMINATOR, MIN_DENOMINATOR > sum);
}

// The separable Smith-GGX visibility, with 1 / (4 n.v n.l) folded in: the masking and the
// shadowing taken as independent (Walter et al. 2007), what LearnOpenGL's and many engines'
// GeometrySmith computes with GGX's own G1 (not the Schlick fit):
//   V = 1 / ((n.v + sqrt(alpha^2 + (1 - alpha^2) (n.v)^2)) (n.l + sqrt(alpha^2 + (1 - alpha^2) (n.l)^2)))
//   n_dot_v, n_dot_l: cosines with the normal, clamped to [0, 1];  roughness: alpha, clamped to [0, 1]
// At or below the height-correlated form (it counts the shadowing of masked microfacets twice),
// equal to it where n.v = 1 or n.l = 1 (0.25 at both). The denominator is at least 2^-40.
fn visibility_smith_ggx_separable(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> f32 {
    let nv = select(select(n_dot_v, 0.0, 0.0 > n_dot_v), 1.0, n_dot_v > 1.0);
    let nl = select(select(n_dot_l, 0.0, 0.0 > n_dot_l), 1.0, n_dot_l > 1.0);
    let a = select(select(roughness, 0.0, 0.0 > roughness), 1.0, roughness > 1.0);
    let a2 = a * a;
    let one_minus_a2 = 1.0 - a2;
    let view_square = nv * nv * one_minus_a2 + a2;
    let light_square = nl * nl * one_minus_a2 + a2;
    let view = nv + sqrt(select(view_square, MIN_NORMAL, MIN_NORMAL > view_square));
    let light = nl + sqrt(select(light_square, MIN_NORMAL, MIN_NORMAL > light_square));
    let product = view * light;
    return 1.0 / select(product, MIN_DENOMINATOR, MIN_DENOMINATOR > product);
}

// Hammon's approximation of the height-correlated visibility (GDC 2017), each square root
// sqrt((n.v)^2 (1 - alpha^2) + alpha^2) replaced by the straight line n.v (1 - alpha) + alpha
// through its ends:
//   V = 0.5 / mix(2 n.l n.v, n.l + n.v, alpha)
//   arguments as for visibility_smith_ggx
// Filament's V_SmithGGXCorrelated_Fast, n.l (n.v (1 - alpha) + alpha) + n.v (n.l (1 - alpha) +
// alpha), is the same polynomial in more operations. Equal to the height-correlated form at
// alpha = 0 and alpha = 1, and at n.v = n.l = 1 (0.25); up to 28% from it between; no square
// root. The denominator is at least 2^-40.
fn visibility_hammon(n_dot_v: f32, n_dot_l: f32, roughness: f32) -> f32 {
    let nv = select(select(n_dot_v, 0.0, 0.0 > n_dot_v), 1.0, n_dot_v > 1.0);
    let nl = select(select(n_dot_l, 0.0, 0.0 > n_dot_l), 1.0, n_dot_l > 1.0);
    let a = select(select(roughness, 0.0, 0.0 > roughness), 1.0, roughness > 1.0);
    let denominator = mix(2.0 * nl * nv, nl + nv, a);
    return 0.5 / select(denominator, MIN_DENOMINATOR, MIN_DENOMINATOR > denominator);
}

// The directional albedo of the single-scattering lobe, E(v) = integral of D V (n.l) over the
// hemisphere with F = 1: the share of light GGX with the height-correlated Smith visibility
// reflects from a view angle, the rest being what multiple scattering would have carried
// (Kulla and Conty 2017). A fit, in t = mu / (mu + alpha / 2) (which turns the grazing dip of
// smooth materials, at mu near alpha, into one shape for every small alpha):
//   E = 1 - t (1 - t) (b0 + b1 t + b2 t^2 + b3 t^3) - t sum_i alpha^i (ci0 + ci1 mu + ci2 mu^2 + ci3 mu^3)
//   n_dot_v:   mu, cosine between the normal and the view direction, clamped to [0, 1]
//   roughness: alpha, clamped to [0.045^2, 1]
// The coefficients were fitted (least squares reweighted to the largest relative error) to the
// f64 integral on a 40 x 42 grid of perceptual roughness in [0.045, 1] and mu in [1e-4, 1]:
// within 1% of the integral there and on an offset grid between its points (tests/furnace.rs
// checks it). 1 at mu = 0; the result is clamped to [0.25, 1] (the integral's least is 0.307,
// at alpha = mu = 1).
fn specular_albedo(n_dot_v: f32, roughness: f32) -> f32 {
    let mu = select(select(n_dot_v, 0.0, 0.0 > n_dot_v), 1.0, n_dot_v > 1.0);
    let a = select(select(roughness, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS, MIN_PERCEPTUAL_ROUGHNESS * MIN_PERCEPTUAL_ROUGHNESS > roughness), 1.0, roughness > 1.0);
    let t = mu / (mu + 0.5 * a);
    let bump = t * (1.0 - t) * (0.42692035 + t * (-2.8914986 + t * (8.296237 + t * -5.7123394)));
    let c1 = 0.055695597 + mu * (-0.78943914 + mu * (1.665737 + mu * -1.2120972));
    let c2 = 1.5322028 + mu * (0.33562884 + mu * (-1.41198 + mu * 1.8028617));
    let c3 = -0.035833497 + mu * (-1.9917462 + mu * (2.7194524 + mu * -1.799832));
    let rough = t * a * (c1 + a * (c2 + a * c3));
    let albedo = 1.0 - bump - rough;
    return select(select(albedo, 0.25, 0.25 > albedo), 1.0, albedo > 1.0);
}

// Multiple-scattering energy compensation (Filament's energyCompensation, as Bevy applies it):
// the single-scattering lobe scaled so that a white furnace (F = 1) reflects all its light:
//   compensation = 1 + f0 (1 / E - 1) = mix(1, 1 / E, f0)
//   f0:     the reflectance at normal incidence (candela::pbr::pbr_f0)
//   albedo: E, the lobe's directional albedo (specular_albedo), clamped to [0.25, 1]
// 1 for f0 = 0; 1 / E for f0 = 1, at most 4. Written as the mix, (1 - f0) + f0 / E: WGSL lets a
// compiler reassociate, and lavapipe turns the first arrangement into this one, whose rounding
// of 1 - f0 the first one's bound does not cover.
fn energy_compensation(f0: vec3<f32>, albedo: f32) -> vec3<f32> {
    let e = select(select(albedo, 0.25, 0.25 > albedo), 1.0, albedo > 1.0);
    return mix(vec3<f32>(1.0), vec3<f32>(1.0 / e), f0);
}
