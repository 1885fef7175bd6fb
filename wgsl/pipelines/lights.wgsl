// A mesh, or under CANDELA_SURFACE the lecture's animated ripple, lit by a scene's lights of any kinds: the specialised list (candela::lights, the count
// of each kind fixed by defs) or, under CANDELA_LIGHT_LIST, the dynamic one (candela::light_list).
//
// Defs (candela::variant::Variant::light_pipeline_defs derives them from the scene):
//   CANDELA_LIGHT_LIST      the dynamic list, in its own bind group (candela::light_list's defs:
//                           CANDELA_LIGHT_LIST_UNIFORM, CANDELA_LIGHT_LIST_CAPACITY, ...)
//   CANDELA_DIRECTIONAL_LIGHTS, CANDELA_POINT_LIGHTS, CANDELA_SPOT_LIGHTS and their
//   CANDELA_NO_*_LIGHTS     the specialised counts (candela::lights)
//   CANDELA_LIGHTS_GROUP, CANDELA_LIGHTS_BINDING
//                           where the specialised lights are bound (0 and 1, below)
//   CANDELA_SURFACE         the vertex stage evaluates the ripple on a grid point, with its
//                           analytic normal, instead of reading a position and a normal (as
//                           wgsl/pipelines/lit.wgsl does)
//   CANDELA_STATIC_SURFACE  the surface at t = 0: no Wave uniform
//   CANDELA_NORMALS_*       how normals reach world space (candela::normal::world_normal)
//   CANDELA_NO_AMBIENT, CANDELA_NO_DIFFUSE, CANDELA_NO_SPECULAR, CANDELA_BLINN_PHONG
//                           the lighting terms (candela::light::shade_from)
//   CANDELA_PBR             physically based shading (candela::pbr_lights, candela::pbr_light_list):
//                           the object's material is a candela::pbr::PbrMaterial
// Lighting is per fragment.
//
//   CANDELA_SRGB_TARGET     the target encodes sRGB itself (`...UnormSrgb`; the renderer sets it)
//
// What the pixel holds: Phong's colour as the lecture's model computes it, clamped to [0, 1], as
// OpenGL's default framebuffer shows it (display-referred: the lecture's look); the physically
// based radiance through Khronos PBR Neutral (candela::transfer), which keeps base colours under
// white light of 1 and compresses brighter light, sRGB-encoded (scene-referred). An sRGB target
// is handed the linear value its encode turns into that; a plain one the value itself.
//
// Bindings: group 0 is the frame (camera, and the specialised lights at binding 1: the defs
// CANDELA_LIGHTS_GROUP = 0 and CANDELA_LIGHTS_BINDING = 1 place candela::lights' uniform there),
// group 1 the object (material, model, and the moving surface's wave at binding 2), group 2 the
// dynamic list (binding 0).
// Vertex input: position @location(0) and normal @location(1) (vec3<f32> each), or for the
// surface the grid point (x, y) @location(0).

#ifdef CANDELA_PBR
#import candela::pbr::PbrMaterial
#import candela::transfer::{tonemap_pbr_neutral, linear_to_srgb}
#else
#import candela::material::Material
#ifdef CANDELA_SRGB_TARGET
#import candela::transfer::srgb_to_linear
#endif // CANDELA_SRGB_TARGET
#endif // CANDELA_PBR
#import candela::scene::{Camera, Model}
#import candela::normal::world_normal
#ifdef CANDELA_SURFACE
#import candela::scene::Wave
#import candela::surface::ripple_surface
#endif // CANDELA_SURFACE
#ifdef CANDELA_PBR
#ifdef CANDELA_LIGHT_LIST
#import candela::pbr_light_list::pbr_shade_light_list
#else
#import candela::pbr_lights::pbr_shade_lights
#endif // CANDELA_LIGHT_LIST
#else
#ifdef CANDELA_LIGHT_LIST
#import candela::light_list::shade_light_list
#else
#import candela::lights::shade_lights
#endif // CANDELA_LIGHT_LIST
#endif // CANDELA_PBR

@group(0) @binding(0) var<uniform> camera: Camera;
#ifdef CANDELA_PBR
@group(1) @binding(0) var<uniform> material: PbrMaterial;
#else
@group(1) @binding(0) var<uniform> material: Material;
#endif // CANDELA_PBR
@group(1) @binding(1) var<uniform> model: Model;
#ifdef CANDELA_SURFACE
#ifndef CANDELA_STATIC_SURFACE
@group(1) @binding(2) var<uniform> wave: Wave;
#endif // CANDELA_STATIC_SURFACE
#endif // CANDELA_SURFACE

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
}

// One vertex stage for both geometries: the surface's entry point evaluates the ripple into the
// position and normal that the mesh's entry point reads, and the rest is the same.
#ifdef CANDELA_SURFACE
@vertex
fn vs_main(@location(0) grid: vec2<f32>) -> VertexOut {
#ifdef CANDELA_STATIC_SURFACE
    let phase: f32 = 0.0;
#else
    let phase = wave.phase;
#endif // CANDELA_STATIC_SURFACE
    let ripple_at = ripple_surface(grid, phase);
    let position = vec3<f32>(grid, ripple_at.w);
    let normal = ripple_at.xyz;
#else
@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOut {
#endif // CANDELA_SURFACE
    let world_pos = (model.model * vec4<f32>(position, 1.0)).xyz;
    let m = mat3x3<f32>(model.model[0].xyz, model.model[1].xyz, model.model[2].xyz);
#ifdef CANDELA_NORMALS_CPU_MATRIX
    let cpu_normal = model.normal_matrix;
#else
    // Not read by world_normal; left out so the uniform's matrix is not even loaded.
    let cpu_normal = mat3x3<f32>();
#endif // CANDELA_NORMALS_CPU_MATRIX
    var out: VertexOut;
    out.clip = camera.view_proj * vec4<f32>(world_pos, 1.0);
    out.world_pos = world_pos;
    out.normal = world_normal(m, cpu_normal, normal);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
#ifdef CANDELA_PBR
#ifdef CANDELA_LIGHT_LIST
    let radiance = pbr_shade_light_list(material, in.normal, in.world_pos, camera.position);
#else
    let radiance = pbr_shade_lights(material, in.normal, in.world_pos, camera.position);
#endif // CANDELA_LIGHT_LIST
    let linear = tonemap_pbr_neutral(radiance);
#ifdef CANDELA_SRGB_TARGET
    return vec4<f32>(linear, 1.0);
#else
    return vec4<f32>(linear_to_srgb(linear), 1.0);
#endif // CANDELA_SRGB_TARGET
#else
#ifdef CANDELA_LIGHT_LIST
    let color = shade_light_list(material, in.normal, in.world_pos, camera.position);
#else
    let color = shade_lights(material, in.normal, in.world_pos, camera.position);
#endif // CANDELA_LIGHT_LIST
#ifdef CANDELA_SRGB_TARGET
    return vec4<f32>(srgb_to_linear(color), 1.0);
#else
    return vec4<f32>(color, 1.0);
#endif // CANDELA_SRGB_TARGET
#endif // CANDELA_PBR
}
