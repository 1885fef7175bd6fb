// generated from wgsl/point.wgsl by candela::wesl::convert; do not edit (UPDATE_WESL=1 cargo test --test wesl rewrites it)

import package::material::Material;
import package::vector::{MIN_NORMAL, ORDINARY_CLAMP, normalize_or_zero};
// Imported as a module: a struct member named like an imported item would be renamed with it.
import package::attenuation as falloff;
import package::light::shade_from;

// A point light: a position, light in every direction, fading with distance (LearnOpenGL's
// light casters). Both attenuation forms of candela::attenuation in one light:
//   falloff = attenuation((Kc, Kl, Kq), d) * range_window(d, range)
// the lecture family's with range <= 0 (no window), the physically based inverse square with
// (Kc, Kl, Kq) = (0, 0, 1) and a range (glTF's KHR_lights_punctual, three.js).
//   position:    world-space position (light.position)
//   range:       where the light ends; <= 0 for nowhere
//   attenuation: (Kc, Kl, Kq), the constant, linear and quadratic terms
//   ambient, diffuse, specular: its intensities
// Uniform layout: position @0, range @12, attenuation @16, ambient @32, diffuse @48,
// specular @64; 80 bytes.
struct PointLight {
    position: vec3<f32>,
    range: f32,
    attenuation: vec3<f32>,
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// Where a point light arrives from, and how much of it:
//   lightDir  = normalize(light.position - FragPos),   d = |light.position - FragPos|
//   incidence = (lightDir, attenuation(light.attenuation, d) * range_window(d, light.range))
//   frag_pos: the fragment's world-space position (FragPos)
// No sqrt (WGSL's is undefined at 0), and d = 0 where the light is at the fragment:
//   ordinary path: w = light.position - FragPos, q = dot(w, w), s = inverseSqrt(max(q, 2^-126)):
//     lightDir = w s and d = q s, one inverseSqrt for both (as candela::vector::normalize_or_zero
//     computes lightDir). Within its bound on the path's domain; beyond it (a component of w past
//     2^63, where q may overflow and is not read) lightDir = 0 and d = 2^63, past 2^42, where
//     attenuation's clamp settles the falloff as it would for the true distance;
//   CANDELA_FULL_RANGE: the positions are halved before they are subtracted (exact), so no
//     difference overflows, and d = 2 dot(c, normalize(c)) for the half difference clamped to c
//     in [-2^42, 2^42]^3. Where no component of h reaches 2^42, c = h and d = 2 |h|; where one
//     does, |c| >= 2^42 and the true distance is beyond 2^42 too, so both count as 2^42. c is
//     normalized on its own so that d stays right for lights up to the f32 range.
// The light at the fragment: lightDir = (0, 0, 0) (no diffuse or specular light) and the
// falloff at d = 0, 1 / Kc (at most 2^40): the ambient term remains.
fn point_incidence(light: PointLight, frag_pos: vec3<f32>) -> vec4<f32> {
    @if(CANDELA_FULL_RANGE) let half = 0.5 * light.position - 0.5 * frag_pos;
    @if(CANDELA_FULL_RANGE) let light_dir = normalize_or_zero(half);
    @if(CANDELA_FULL_RANGE) let c = clamp(half, vec3<f32>(-falloff::MAX_DISTANCE), vec3<f32>(falloff::MAX_DISTANCE));
    @if(CANDELA_FULL_RANGE) let d = 2.0 * dot(c, normalize_or_zero(c));
    @if(!CANDELA_FULL_RANGE) let w = light.position - frag_pos;
    @if(!CANDELA_FULL_RANGE) let inside = all(abs(w) <= vec3<f32>(ORDINARY_CLAMP));
    @if(!CANDELA_FULL_RANGE) let q = dot(w, w);
    @if(!CANDELA_FULL_RANGE) let s = inverseSqrt(select(q, MIN_NORMAL, MIN_NORMAL > q));
    @if(!CANDELA_FULL_RANGE) let light_dir = select(vec3<f32>(0.0), w * s, inside);
    @if(!CANDELA_FULL_RANGE) let d = select(ORDINARY_CLAMP, q * s, inside);
    let strength = falloff::attenuation(light.attenuation, d) * falloff::range_window(d, light.range);
    return vec4<f32>(light_dir, strength);
}

// A point light's contribution at a fragment, each of its terms faded:
//   result = falloff * shade_from(material, light.ambient, light.diffuse, light.specular, norm, lightDir, viewDir)
//   normal:   unit surface normal (norm), or zero
//   frag_pos: the fragment's world-space position (FragPos)
//   view_dir: unit vector from the fragment towards the viewer (viewDir), or zero
// normal and view_dir come normalized, as candela::lights and candela::light_list pass them.
// Degenerate values as for point_incidence and shade_from.
fn point_light(material: Material, light: PointLight, normal: vec3<f32>, frag_pos: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let incidence = point_incidence(light, frag_pos);
    return incidence.w * shade_from(material, light.ambient, light.diffuse, light.specular, normal, incidence.xyz, view_dir);
}
