// The lecture's lit object, and under CANDELA_SURFACE its animated parametric surface: one
// vertex + fragment shader for both, so the surface is lit by the same fragment path.
//
// Defs (candela::variant derives them from the scene):
//   CANDELA_SURFACE         the vertex stage evaluates the ripple on a grid point, with its
//                           analytic normal, instead of reading a position and a normal
//   CANDELA_STATIC_SURFACE  the surface at t = 0: no Wave uniform
//   CANDELA_PER_VERTEX      lighting per vertex, the colour interpolated (Gouraud shading);
//                           otherwise per fragment (Phong shading)
//   CANDELA_VIEW_SPACE      lighting in view space (same colours)
//   CANDELA_NORMALS_*       how normals reach world space (candela::normal::world_normal)
//   CANDELA_NO_AMBIENT, CANDELA_NO_DIFFUSE, CANDELA_NO_SPECULAR, CANDELA_BLINN_PHONG
//                           the lighting terms (candela::phong::shade)
//   CANDELA_SRGB_TARGET     the target encodes sRGB itself: the colour is handed to it
//                           through candela::transfer::srgb_to_linear (the renderer sets it)
//
// Bindings: group 0 is the frame (camera, light), group 1 the object (material, model, wave).
// Vertex input: position @location(0) and normal @location(1) (vec3<f32> each), or for the
// surface the grid point (x, y) @location(0).

#import candela::material::{Material, Light}
#ifdef CANDELA_SRGB_TARGET
#import candela::transfer::srgb_to_linear
#endif // CANDELA_SRGB_TARGET
#import candela::scene::{Camera, Model, Wave, lit}
#import candela::normal::world_normal
#import candela::surface::{ripple, ripple_surface}

@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> light: Light;
@group(1) @binding(0) var<uniform> material: Material;
@group(1) @binding(1) var<uniform> model: Model;
#ifdef CANDELA_SURFACE
#ifndef CANDELA_STATIC_SURFACE
@group(1) @binding(2) var<uniform> wave: Wave;
#endif // CANDELA_STATIC_SURFACE
#endif // CANDELA_SURFACE

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
#ifdef CANDELA_PER_VERTEX
    @location(0) color: vec3<f32>,
#else
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
#endif // CANDELA_PER_VERTEX
}

fn vertex_out(object_pos: vec3<f32>, object_normal: vec3<f32>) -> VertexOut {
    let world_pos = (model.model * vec4<f32>(object_pos, 1.0)).xyz;
    let m = mat3x3<f32>(model.model[0].xyz, model.model[1].xyz, model.model[2].xyz);
#ifdef CANDELA_NORMALS_CPU_MATRIX
    let cpu_normal = model.normal_matrix;
#else
    // Not read by world_normal; left out so the uniform's matrix is not even loaded.
    let cpu_normal = mat3x3<f32>();
#endif // CANDELA_NORMALS_CPU_MATRIX
    let normal = world_normal(m, cpu_normal, object_normal);
    var out: VertexOut;
    out.clip = camera.view_proj * vec4<f32>(world_pos, 1.0);
#ifdef CANDELA_PER_VERTEX
    out.color = lit(material, light, camera, world_pos, normal);
#else
    out.world_pos = world_pos;
    out.normal = normal;
#endif // CANDELA_PER_VERTEX
    return out;
}

#ifdef CANDELA_SURFACE
fn phase() -> f32 {
#ifdef CANDELA_STATIC_SURFACE
    return 0.0;
#else
    return wave.phase;
#endif // CANDELA_STATIC_SURFACE
}

// The ripple's point, and its normal where a term reads it, not normalized: world_normal and
// shade do not need a unit normal, and shade normalizes after interpolation anyway. Both come
// from one polar form and one reduced angle (ripple_surface).
@vertex
fn vs_main(@location(0) grid: vec2<f32>) -> VertexOut {
    let angle = phase();
#ifdef CANDELA_NO_DIFFUSE
#ifdef CANDELA_NO_SPECULAR
    return vertex_out(ripple(grid, angle), vec3<f32>(0.0, 0.0, 1.0));
#else
    let ripple_at = ripple_surface(grid, angle);
    return vertex_out(vec3<f32>(grid, ripple_at.w), ripple_at.xyz);
#endif // CANDELA_NO_SPECULAR
#else
    let ripple_at = ripple_surface(grid, angle);
    return vertex_out(vec3<f32>(grid, ripple_at.w), ripple_at.xyz);
#endif // CANDELA_NO_DIFFUSE
}
#else
@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOut {
    return vertex_out(position, normal);
}
#endif // CANDELA_SURFACE

// The lecture's colour as the pixel's value, as OpenGL's default framebuffer shows it: an sRGB
// target (CANDELA_SRGB_TARGET) is handed the linear value its encode turns back into it.
fn display(color: vec3<f32>) -> vec4<f32> {
#ifdef CANDELA_SRGB_TARGET
    return vec4<f32>(srgb_to_linear(color), 1.0);
#else
    return vec4<f32>(color, 1.0);
#endif // CANDELA_SRGB_TARGET
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
#ifdef CANDELA_PER_VERTEX
    return display(in.color);
#else
    return display(lit(material, light, camera, in.world_pos, in.normal));
#endif // CANDELA_PER_VERTEX
}
