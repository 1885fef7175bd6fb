// generated from wgsl/pbr.wgsl by candela::wesl::convert; do not edit (UPDATE_WESL=1 cargo test --test wesl rewrites it)

import package::vector::normalize_or_zero;
import package::microfacet::{roughness_from_perceptual, distribution_ggx_cross, visibility_smith_ggx, specular_albedo, energy_compensation};
import package::fresnel::fresnel_schlick;
import package::diffuse::burley;
import package::directional::{DirectionalLight, directional_incidence};
import package::point::{PointLight, point_incidence};
import package::spot::{SpotLight, spot_incidence};

// Every clamp and floor here is written as comparisons and selects, not clamp, min or max (see
// candela::vector: where nothing optimises them away, those functions cost several times more).
//
// Physically based shading: Cook-Torrance's specular lobe (candela::microfacet's D and V,
// candela::fresnel's Schlick F) beside Burley's diffuse, for a metallic-roughness material
// (glTF's, Filament's and Bevy's), lit by the same lights as the lecture's Phong model.
//
// A light's colour for these lobes is its `diffuse` member: the radiance that arrives (colour
// times intensity, as LearnOpenGL's PBR lights carry it). Its `ambient` member lights the base
// colour evenly, as the lecture's ambient term does; its `specular` member is not read. A scene
// lit for the lecture keeps its light list; one lit physically sets diffuse to the radiance and
// ambient to 0.
//
// The same term defs as candela::phong: CANDELA_NO_AMBIENT, CANDELA_NO_DIFFUSE and
// CANDELA_NO_SPECULAR drop the ambient term, the diffuse lobe and the specular lobe.
// CANDELA_MULTISCATTER scales the specular lobe by candela::microfacet's energy_compensation, so
// that rough materials keep the energy single scattering loses (up to 69% of it at
// roughness 1).

// A metallic-roughness material (glTF 2.0's core material, Filament's standard model):
//   base_color:           the albedo of a dielectric, the specular colour of a metal (linear)
//   metallic:             0 for a dielectric, 1 for a metal, clamped to [0, 1]
//   emissive:             light the surface gives off itself (linear radiance)
//   perceptual_roughness: 0 smooth to 1 rough, as an artist paints it (squared once, by
//                         candela::microfacet::roughness_from_perceptual, clamped to 0.045)
//   reflectance:          a dielectric's reflectance, clamped to [0, 1]: f0 = 0.16 reflectance^2
//                         (0.5 gives 0.04, the common dielectric)
// Uniform layout: base_color @0, metallic @12, emissive @16, perceptual_roughness @28,
// reflectance @32; 48 bytes.
struct PbrMaterial {
    base_color: vec3<f32>,
    metallic: f32,
    emissive: vec3<f32>,
    perceptual_roughness: f32,
    reflectance: f32,
}

// The reflectance at normal incidence (Filament's f0):
//   f0 = 0.16 reflectance^2 (1 - metallic) + base_color metallic
// 0.04 for a dielectric of reflectance 0.5, the base colour for a metal.
fn pbr_f0(material: PbrMaterial) -> vec3<f32> {
    let metallic = select(select(material.metallic, 0.0, 0.0 > material.metallic), 1.0, material.metallic > 1.0);
    let reflectance = select(select(material.reflectance, 0.0, 0.0 > material.reflectance), 1.0, material.reflectance > 1.0);
    let dielectric = 0.16 * reflectance * reflectance * (1.0 - metallic);
    return vec3<f32>(dielectric) + material.base_color * metallic;
}

// The colour the diffuse lobe reflects: a metal has none.
//   diffuse_color = base_color (1 - metallic)
fn pbr_diffuse_color(material: PbrMaterial) -> vec3<f32> {
    let metallic = material.metallic;
    return material.base_color * (1.0 - select(select(metallic, 0.0, 0.0 > metallic), 1.0, metallic > 1.0));
}

// One light's contribution, for a light that arrives from a known direction (the physically
// based shade_from of candela::light):
//   alpha  = roughness_from_perceptual(material.perceptual_roughness)
//   h      = normalize(l + v),  n.l, n.v, l.h each clamped to [0, 1]
//   f_d    = diffuse_color burley(n.v, n.l, l.h, alpha)
//   f_r    = D(n, h, alpha) V(n.v, n.l, alpha) F(f0, 1, l.h)
//            [* energy_compensation(f0, specular_albedo(n.v, alpha)) under CANDELA_MULTISCATTER]
// D is candela::microfacet's distribution_ggx_cross, whose 1 - (n.h)^2 does not cancel near
// the peak of a smooth material's lobe.
//   result = light_ambient base_color + light_radiance (f_d + f_r) n.l
//   material:       the surface
//   light_ambient:  the light's ambient intensity (light.ambient)
//   light_radiance: the radiance the light brings (light.diffuse)
//   normal:         unit surface normal, or zero
//   light_dir:      unit vector from the fragment towards the light, or zero
//   view_dir:       unit vector from the fragment towards the viewer, or zero
// Defined everywhere: a light behind the surface (n.l <= 0) or a zero vector leaves the
// ambient term; a view behind it (n.v <= 0, a back face or a silhouette of an interpolated
// normal) is taken at n.v = 0, where every term stays finite; v = -l gives h = 0.
fn pbr_shade_from(material: PbrMaterial, light_ambient: vec3<f32>, light_radiance: vec3<f32>, normal: vec3<f32>, light_dir: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let n_dot_l_unclamped = dot(normal, light_dir);
    let n_dot_l = select(select(n_dot_l_unclamped, 0.0, 0.0 > n_dot_l_unclamped), 1.0, n_dot_l_unclamped > 1.0);
    let n_dot_v_unclamped = dot(normal, view_dir);
    let n_dot_v = select(select(n_dot_v_unclamped, 0.0, 0.0 > n_dot_v_unclamped), 1.0, n_dot_v_unclamped > 1.0);
    let h = normalize_or_zero(light_dir + view_dir);
    let l_dot_h_unclamped = dot(light_dir, h);
    let l_dot_h = select(select(l_dot_h_unclamped, 0.0, 0.0 > l_dot_h_unclamped), 1.0, l_dot_h_unclamped > 1.0);
    let alpha = roughness_from_perceptual(material.perceptual_roughness);
    var lobes = vec3<f32>(0.0);
    @if(!CANDELA_NO_DIFFUSE) lobes += pbr_diffuse_color(material) * burley(n_dot_v, n_dot_l, l_dot_h, alpha);
    @if(!CANDELA_NO_SPECULAR) let f0 = pbr_f0(material);
    @if(!CANDELA_NO_SPECULAR) let dv = distribution_ggx_cross(normal, h, alpha) * visibility_smith_ggx(n_dot_v, n_dot_l, alpha);
    @if(!CANDELA_NO_SPECULAR && CANDELA_MULTISCATTER) lobes += dv * fresnel_schlick(f0, 1.0, l_dot_h) * energy_compensation(f0, specular_albedo(n_dot_v, alpha));
    @if(!CANDELA_NO_SPECULAR && !CANDELA_MULTISCATTER) lobes += dv * fresnel_schlick(f0, 1.0, l_dot_h);
    var color = light_radiance * (lobes * n_dot_l);
    @if(!CANDELA_NO_AMBIENT) color += light_ambient * material.base_color;
    return color;
}

// A directional light's contribution (candela::directional's incidence):
//   result = pbr_shade_from(material, light.ambient, light.diffuse, norm, lightDir, viewDir)
//   normal, view_dir: unit vectors, or zero, as candela::pbr_lights passes them
fn pbr_directional_light(material: PbrMaterial, light: DirectionalLight, normal: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let incidence = directional_incidence(light);
    return incidence.w * pbr_shade_from(material, light.ambient, light.diffuse, normal, incidence.xyz, view_dir);
}

// A point light's contribution, faded with distance (candela::point's incidence; the inverse
// square law is attenuation (0, 0, 1), as glTF's punctual lights fall off):
//   result = falloff * pbr_shade_from(material, light.ambient, light.diffuse, norm, lightDir, viewDir)
//   frag_pos: the fragment's world-space position
// The light at the fragment leaves the faded ambient term.
fn pbr_point_light(material: PbrMaterial, light: PointLight, normal: vec3<f32>, frag_pos: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let incidence = point_incidence(light, frag_pos);
    return incidence.w * pbr_shade_from(material, light.ambient, light.diffuse, normal, incidence.xyz, view_dir);
}

// A spotlight's contribution, faded and cut by its cone (candela::spot's incidence):
//   result = incidence.w * pbr_shade_from(material, light.ambient, light.diffuse, norm, lightDir, viewDir)
fn pbr_spot_light(material: PbrMaterial, light: SpotLight, normal: vec3<f32>, frag_pos: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let incidence = spot_incidence(light, frag_pos);
    return incidence.w * pbr_shade_from(material, light.ambient, light.diffuse, normal, incidence.xyz, view_dir);
}
