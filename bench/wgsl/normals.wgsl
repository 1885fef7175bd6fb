// Benchmark kernel: an object-space unit normal taken to world space, as a vertex stage does.
// Input: the normal. Output: the world-space unit normal.
//
// Defs:
//   BENCH_INVERSE_TRANSPOSE  the lecture's transpose(inverse(model)), in the shader
//                            (baselines::naive)
//   BENCH_NORMALS_LECTURE    the lecture's efficient form, unguarded: normalize(N n) with the
//                            normal matrix N computed on the CPU (the arithmetic floor)
//   CANDELA_NORMALS_NONE, CANDELA_NORMALS_RIGID, CANDELA_NORMALS_CPU_MATRIX
//                            candela::normal::world_normal's other transforms
// Otherwise world_normal's default: the cofactor normal matrix, in the shader.

#import bench::layout::{params, element, read3, write3}
#import candela::normal::world_normal
#import candela::vector::normalize_or_zero
#import baselines::naive

fn transformed(n: vec3<f32>) -> vec3<f32> {
#ifdef BENCH_INVERSE_TRANSPOSE
    return normalize_or_zero(naive::inverse_transpose(params.model) * n);
#else ifdef BENCH_NORMALS_LECTURE
    return normalize(params.normal_matrix * n);
#else
    return normalize_or_zero(world_normal(params.model, params.normal_matrix, n));
#endif // BENCH_*
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    write3(i, transformed(read3(i)));
}
