#define_import_path candela::phong

#import candela::material::{Material, Light}
#import candela::vector::normalize_or_zero
#import candela::diffuse::lambert
#import candela::specular::phong

// The lecture's final Phong lighting model, per fragment, in world space:
//   norm       = normalize(Normal)
//   lightDir   = normalize(light.position - FragPos)
//   viewDir    = normalize(viewPos - FragPos)
//   diff       = max(dot(norm, lightDir), 0)
//   spec       = pow(max(dot(viewDir, reflect(-lightDir, norm)), 0), material.shininess)
//   result     = light.ambient  * material.ambient
//              + light.diffuse  * (diff * material.diffuse)
//              + light.specular * (spec * material.specular)
//   material:  the surface (candela::material::Material)
//   light:     the point light (candela::material::Light)
//   normal:    the interpolated normal (any length; normalized here)
//   frag_pos:  the fragment's world-space position (FragPos)
//   view_pos:  the camera's world-space position (viewPos)
// Differences from the lecture's shader, all at degenerate points:
//   - no specular where diff == 0: a light behind the surface puts no highlight on it;
//   - a zero normal, or the light or camera exactly at the fragment, gives a zero direction,
//     so the terms that need it vanish and the ambient term remains (never NaN);
//   - directions are normalized with candela::vector, exact over the whole f32 range.
fn shade(material: Material, light: Light, normal: vec3<f32>, frag_pos: vec3<f32>, view_pos: vec3<f32>) -> vec3<f32> {
    let norm = normalize_or_zero(normal);
    let light_dir = normalize_or_zero(light.position - frag_pos);
    let view_dir = normalize_or_zero(view_pos - frag_pos);
    let diff = lambert(norm, light_dir);
    let spec = select(0.0, phong(norm, light_dir, view_dir, material.shininess), diff > 0.0);
    return light.ambient * material.ambient
        + light.diffuse * (diff * material.diffuse)
        + light.specular * (spec * material.specular);
}
