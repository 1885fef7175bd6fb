#define_import_path candela::pbr_lights

#import candela::vector::{direction_to, normalize_or_zero}
#import candela::lights::{lights, DIRECTIONAL_LIGHTS, POINT_LIGHTS, SPOT_LIGHTS}
#import candela::pbr::{PbrMaterial, pbr_directional_light, pbr_point_light, pbr_spot_light}

// A scene's lights, specialised, shaded physically: candela::lights' uniform and defs (the
// counts of each kind, where it is bound), with candela::pbr's lobes in place of Phong's.

// The sum over the scene's lights, in world space:
//   norm   = normalize(Normal),   viewDir = normalize(viewPos - FragPos)
//   result = material.emissive + lights.ambient * material.base_color
//          + sum of pbr_directional_light(material, light, norm, viewDir) over lights.directional
//          + sum of pbr_point_light(material, light, norm, FragPos, viewDir) over lights.point
//          + sum of pbr_spot_light(material, light, norm, FragPos, viewDir) over lights.spot
//   material: the surface;  lights: the scene's lights (candela::lights' uniform)
//   normal:   the interpolated normal (any length; normalized here, once for every light)
//   frag_pos: the fragment's world-space position (FragPos)
//   view_pos: the camera's world-space position (viewPos)
// Degenerate values as for candela::lights::shade_lights; the emissive term is always there.
fn pbr_shade_lights(material: PbrMaterial, normal: vec3<f32>, frag_pos: vec3<f32>, view_pos: vec3<f32>) -> vec3<f32> {
    let norm = normalize_or_zero(normal);
    let view_dir = direction_to(view_pos, frag_pos);
    var color = material.emissive;
#ifndef CANDELA_NO_AMBIENT
    color += lights.ambient * material.base_color;
#endif // CANDELA_NO_AMBIENT
#ifndef CANDELA_NO_DIRECTIONAL_LIGHTS
    for (var i = 0u; i < DIRECTIONAL_LIGHTS; i++) {
        color += pbr_directional_light(material, lights.directional[i], norm, view_dir);
    }
#endif // CANDELA_NO_DIRECTIONAL_LIGHTS
#ifndef CANDELA_NO_POINT_LIGHTS
    for (var i = 0u; i < POINT_LIGHTS; i++) {
        color += pbr_point_light(material, lights.point[i], norm, frag_pos, view_dir);
    }
#endif // CANDELA_NO_POINT_LIGHTS
#ifndef CANDELA_NO_SPOT_LIGHTS
    for (var i = 0u; i < SPOT_LIGHTS; i++) {
        color += pbr_spot_light(material, lights.spot[i], norm, frag_pos, view_dir);
    }
#endif // CANDELA_NO_SPOT_LIGHTS
    return color;
}
