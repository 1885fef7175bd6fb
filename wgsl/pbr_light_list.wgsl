#define_import_path candela::pbr_light_list

#import candela::vector::{direction_to, normalize_or_zero}
#import candela::light_list::{light_list, LIGHT_LIST_CAPACITY, PackedLight, packed_incidence}
#import candela::pbr::{PbrMaterial, pbr_shade_from}

// A scene's lights, dynamic, shaded physically: candela::light_list's buffer and defs (where it
// is bound, storage or uniform), with candela::pbr's lobes in place of Phong's.

// A light of any kind's contribution at a fragment, the same as its kind's candela::pbr
// function gives:
//   result = incidence.w * pbr_shade_from(material, light.ambient, light.diffuse, norm, lightDir, viewDir)
//   normal, view_dir: unit vectors, or zero;  frag_pos: the fragment's world-space position
// An unknown kind gives nothing. pbr_shade_from runs once whatever the kind.
fn pbr_packed_light(material: PbrMaterial, light: PackedLight, normal: vec3<f32>, frag_pos: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let incidence = packed_incidence(light, frag_pos);
    return incidence.w * pbr_shade_from(material, light.ambient, light.diffuse, normal, incidence.xyz, view_dir);
}

// A fragment lit by the list's ambient light and a run of its lights:
//   result = material.emissive + light_list.ambient * material.base_color
//          + sum of pbr_packed_light(material, light_list.lights[i], norm, FragPos, viewDir)
//            for first <= i < first + count
// The run is cut to the lights in use, as candela::light_list::shade_light_range cuts it.
// Arguments and degenerate values as for that function.
fn pbr_shade_light_range(material: PbrMaterial, normal: vec3<f32>, frag_pos: vec3<f32>, view_pos: vec3<f32>, first: u32, count: u32) -> vec3<f32> {
    let norm = normalize_or_zero(normal);
    let view_dir = direction_to(view_pos, frag_pos);
#ifdef CANDELA_LIGHT_LIST_UNIFORM
    let len = min(light_list.count, LIGHT_LIST_CAPACITY);
#else
    let len = min(light_list.count, arrayLength(&light_list.lights));
#endif // CANDELA_LIGHT_LIST_UNIFORM
    let begin = min(first, len);
    let end = begin + min(count, len - begin);
    var color = material.emissive;
#ifndef CANDELA_NO_AMBIENT
    color += light_list.ambient * material.base_color;
#endif // CANDELA_NO_AMBIENT
    for (var i = begin; i < end; i++) {
        color += pbr_packed_light(material, light_list.lights[i], norm, frag_pos, view_dir);
    }
    return color;
}

// A fragment lit by the whole list: pbr_shade_light_range over every light in use.
fn pbr_shade_light_list(material: PbrMaterial, normal: vec3<f32>, frag_pos: vec3<f32>, view_pos: vec3<f32>) -> vec3<f32> {
    return pbr_shade_light_range(material, normal, frag_pos, view_pos, 0u, 0xffffffffu);
}
