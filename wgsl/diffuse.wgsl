#define_import_path candela::diffuse

// Lambert's cosine law: the diffuse impact of a light is the cosine of the angle between the
// surface normal and the direction to the light, never negative:
//   diff = max(dot(norm, lightDir), 0)
//   normal:    unit surface normal (norm)
//   light_dir: unit vector from the fragment towards the light (lightDir)
// In [0, 1] for unit vectors; 0 when the light is behind the surface (angle > 90 degrees).
fn lambert(normal: vec3<f32>, light_dir: vec3<f32>) -> f32 {
    return max(dot(normal, light_dir), 0.0);
}

// 1 / pi, rounded to f32.
const INV_PI: f32 = 0.31830987;

// Burley's diffuse BRDF (Disney 2012; Filament's Fd_Burley), Lambert's 1 / pi with a
// retro-reflection at grazing angles that grows with roughness:
//   f90 = 0.5 + 2 alpha (l.h)^2
//   fd  = (1 + (f90 - 1) (1 - n.l)^5) (1 + (f90 - 1) (1 - n.v)^5) / pi
//   n_dot_v:   cosine between the normal and the view direction, clamped to [0, 1]
//   n_dot_l:   cosine between the normal and the light direction, clamped to [0, 1]
//   l_dot_h:   cosine between the light direction and the half vector, clamped to [0, 1]
//   roughness: the GGX roughness alpha (candela::microfacet::roughness_from_perceptual),
//              clamped to [0, 1]
// A BRDF, so the lit colour is fd * n.l * light; 1 / pi (Lambert) at n.v = n.l = 1. In
// [0.25 / pi, 6.25 / pi] for every input.
// Its clamps are comparisons and selects (see candela::vector).
fn burley(n_dot_v: f32, n_dot_l: f32, l_dot_h: f32, roughness: f32) -> f32 {
    let nv = 1.0 - select(select(n_dot_v, 0.0, 0.0 > n_dot_v), 1.0, n_dot_v > 1.0);
    let nl = 1.0 - select(select(n_dot_l, 0.0, 0.0 > n_dot_l), 1.0, n_dot_l > 1.0);
    let lh = select(select(l_dot_h, 0.0, 0.0 > l_dot_h), 1.0, l_dot_h > 1.0);
    let a = select(select(roughness, 0.0, 0.0 > roughness), 1.0, roughness > 1.0);
    let f90_minus_1 = 2.0 * a * lh * lh - 0.5;
    let nv2 = nv * nv;
    let nl2 = nl * nl;
    let view = 1.0 + f90_minus_1 * (nv2 * nv2 * nv);
    let light = 1.0 + f90_minus_1 * (nl2 * nl2 * nl);
    return light * view * INV_PI;
}
