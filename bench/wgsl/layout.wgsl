#define_import_path bench::layout

#import candela::material::{Material, Light}
#import candela::pbr::PbrMaterial

// What every benchmark kernel reads and writes (bench/src/kernels.rs mirrors it): the elements'
// inputs and results, packed f32s, and one uniform with the scene and the dispatch's shape.
struct Params {
    material: Material,
    light: Light,
    // The viewer's position (viewPos).
    view_pos: vec3<f32>,
    // Seconds, as an f32: how the lecture's shaders receive the time (the baselines).
    time: f32,
    // The angle 2t reduced to [-pi, pi], computed in f64 on the CPU: how candela receives it.
    phase: f32,
    // The finite-difference step of baselines::surface.
    step: f32,
    // candela::uber's term flags.
    flags: u32,
    // Elements in the dispatch.
    count: u32,
    // Invocations per row of the (2-D) dispatch.
    row: u32,
    // vec4s the floor kernel reads and writes (floor.wgsl).
    reads: u32,
    writes: u32,
    // The model matrix's upper 3x3 and its normal matrix computed in f64 on the CPU.
    model: mat3x3<f32>,
    normal_matrix: mat3x3<f32>,
    // The physically based material of the light groups' PBR rows.
    pbr: PbrMaterial,
}

@group(0) @binding(0) var<storage, read> input: array<f32>;
@group(0) @binding(1) var<storage, read_write> output: array<f32>;
@group(0) @binding(2) var<uniform> params: Params;

// The element this invocation computes; params.count or more past the end.
fn element(id: vec3<u32>) -> u32 {
    return id.x + id.y * params.row;
}

fn read2(i: u32) -> vec2<f32> {
    return vec2<f32>(input[2u * i], input[2u * i + 1u]);
}

fn read3(i: u32) -> vec3<f32> {
    return vec3<f32>(input[3u * i], input[3u * i + 1u], input[3u * i + 2u]);
}

fn write3(i: u32, v: vec3<f32>) {
    output[3u * i] = v.x;
    output[3u * i + 1u] = v.y;
    output[3u * i + 2u] = v.z;
}
