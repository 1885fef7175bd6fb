// Benchmark kernel: the ripple's unit normal at a surface point.
// Input: the point (x, y). Output: the normal.
//
// Defs:
//   BENCH_NORMAL_FORWARD   forward differences of the height, step params.step
//   BENCH_NORMAL_CENTRAL   central differences of the height, step params.step
//   BENCH_NORMAL_LECTURE   the lecture's formula with the time as an f32 (baselines::naive)
// Otherwise candela::surface::ripple_normal, analytic and stable (with candela's own
// CANDELA_ACCURATE_TRIG, its sine and cosine from candela::trig).

#import bench::layout::{params, element, read2, write3}
#import candela::surface::ripple_normal
#import baselines::surface::{ripple_normal_forward, ripple_normal_central}
#import baselines::naive

fn normal(p: vec2<f32>) -> vec3<f32> {
#ifdef BENCH_NORMAL_FORWARD
    return ripple_normal_forward(p, params.phase, params.step);
#else ifdef BENCH_NORMAL_CENTRAL
    return ripple_normal_central(p, params.phase, params.step);
#else ifdef BENCH_NORMAL_LECTURE
    return naive::ripple_normal(p, params.time);
#else
    return ripple_normal(p, params.phase);
#endif // BENCH_*
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    write3(i, normal(read2(i)));
}
