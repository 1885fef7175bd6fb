// generated from wgsl/fresnel.wgsl by candela::wesl::convert; do not edit (UPDATE_WESL=1 cargo test --test wesl rewrites it)

import package::vector::MIN_NORMAL;

// Every clamp and floor here is written as comparisons and selects, not clamp, min or max (see
// candela::vector: where nothing optimises them away, those functions cost several times more).
//
// How much light a surface reflects rather than refracts, by the angle it arrives at: the F of
// the physically based specular lobe (candela::microfacet).

// Schlick's approximation of Fresnel reflectance:
//   F = f0 + (f90 - f0) (1 - v.h)^5
//   f0:      the reflectance at normal incidence (0.04 for most dielectrics, the base colour
//            for metals)
//   f90:     the reflectance at grazing incidence (1 for every real material; less to dim
//            the rim of a material whose f0 is tiny)
//   v_dot_h: cosine between the view direction and the half vector, clamped to [0, 1]
// f0 at v.h = 1, f90 at v.h = 0; each channel between them. (1 - v.h)^5 is two squarings and
// a product, not pow: exact at 0 and 1, and cheaper.
fn fresnel_schlick(f0: vec3<f32>, f90: f32, v_dot_h: f32) -> vec3<f32> {
    let m = 1.0 - select(select(v_dot_h, 0.0, 0.0 > v_dot_h), 1.0, v_dot_h > 1.0);
    let m2 = m * m;
    let m5 = m2 * m2 * m;
    return f0 + (vec3<f32>(f90) - f0) * m5;
}

// The exact Fresnel reflectance of a dielectric for unpolarized light (Walter et al. 2007, the
// average of the s and p reflectances), the reference Schlick's approximation is measured
// against:
//   g = sqrt(eta^2 - 1 + c^2)
//   F = 1/2 ((g - c) / (g + c))^2 (1 + ((c (g + c) - 1) / (c (g - c) + 1))^2)
//   cos_theta: cosine of the angle of incidence, its magnitude clamped to [0, 1]
//   eta:       the relative index of refraction, inside over outside (1.5 for glass in air),
//              clamped to [2^-20, 2^20]
// 1 under total internal reflection (eta^2 - 1 + c^2 <= 0, only where eta < 1); ((eta - 1) /
// (eta + 1))^2 at normal incidence (0.04 for glass), 1 at grazing incidence; 0 at eta = 1.
fn fresnel_dielectric(cos_theta: f32, eta: f32) -> f32 {
    let c_abs = abs(cos_theta);
    let c = select(c_abs, 1.0, c_abs > 1.0);
    let n = select(select(eta, 9.536743e-7, 9.536743e-7 > eta), 1048576.0, eta > 1048576.0);
    let g2 = n * n - 1.0 + c * c;
    let g = sqrt(select(g2, MIN_NORMAL, MIN_NORMAL > g2));
    let a = (g - c) / (g + c);
    let b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return select(0.5 * a * a * (1.0 + b * b), 1.0, g2 <= 0.0);
}
