#define_import_path candela::directional

#import candela::material::Material
#import candela::vector::normalize_or_zero
#import candela::light::shade_from

// A directional light: a source so far away that its rays are parallel (the sun), given by a
// direction alone, with no position and no fade (LearnOpenGL's light casters).
//   direction: the direction the light shines in, from the light into the scene
//              (light.direction, e.g. (-0.2, -1.0, -0.3)); any length with components
//              up to 2^63 on the ordinary path (past it the direction counts as zero), any
//              length under CANDELA_FULL_RANGE
//   ambient, diffuse, specular: its intensities
// Uniform layout: direction @0, ambient @16, diffuse @32, specular @48; 64 bytes.
struct DirectionalLight {
    direction: vec3<f32>,
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

// Where a directional light arrives from, and how much of it:
//   lightDir  = normalize(-light.direction)
//   incidence = (lightDir, 1): the same direction at every fragment, nothing lost on the way
// A zero direction gives (0, 0, 0, 1): no diffuse or specular light, the ambient term remains.
fn directional_incidence(light: DirectionalLight) -> vec4<f32> {
    return vec4<f32>(normalize_or_zero(-light.direction), 1.0);
}

// A directional light's contribution at a fragment:
//   result = shade_from(material, light.ambient, light.diffuse, light.specular, norm, lightDir, viewDir)
//   normal:   unit surface normal (norm), or zero
//   view_dir: unit vector from the fragment towards the viewer (viewDir), or zero
// normal and view_dir come normalized, as candela::lights and candela::light_list pass them
// (once per fragment, not once per light). Degenerate values as for shade_from.
fn directional_light(material: Material, light: DirectionalLight, normal: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let incidence = directional_incidence(light);
    return incidence.w * shade_from(material, light.ambient, light.diffuse, light.specular, normal, incidence.xyz, view_dir);
}
