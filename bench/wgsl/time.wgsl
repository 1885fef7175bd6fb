// Benchmark kernel: the animated ripple's height at a surface point and time.
// Input: the point (x, y). Output: the height z.
//
// Defs:
//   BENCH_TIME_F32   the lecture's cos(2 r + 2 t), t an f32 uniform (baselines::naive)
// Otherwise candela::surface::ripple with the phase angle 2t computed in f64 on the CPU
// (with candela's own CANDELA_ACCURATE_TRIG, its sine and cosine from candela::trig).

#import bench::layout::{params, output, element, read2}
#import candela::surface::ripple
#import baselines::naive

fn height(p: vec2<f32>) -> f32 {
#ifdef BENCH_TIME_F32
    return naive::ripple_height(p, params.time);
#else
    return ripple(p, params.phase).z;
#endif // BENCH_*
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    output[i] = height(read2(i));
}
