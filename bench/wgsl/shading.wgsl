// Benchmark kernel: the waves' lighting, one surface point an element, as the surface pipeline's
// fragment stage computes it: the ripple's position and analytic normal, then Phong shading.
// Input: the point (x, y). Output: its colour.
//
// Defs (bench/src/groups.rs names them):
//   BENCH_UBER            candela::uber::shade_uber, the terms chosen by params.flags at run time
//   BENCH_POWER           baselines::specular::shade, with the specular power that
//                         BENCH_POWER_EXP2, BENCH_POWER_SQUARING or BENCH_POWER_SCHLICK picks
//   BENCH_SHARED          no lighting: the ripple's position plus its normal, the work every
//                         lighting variant of the kernel shares (the Amdahl ceilings' part)
//   CANDELA_NO_SPECULAR, CANDELA_BLINN_PHONG, CANDELA_FULL_RANGE
//                         candela::phong::shade's own specialisations

#import bench::layout::{params, element, read2, write3}
#import candela::surface::ripple_surface
#import candela::phong::shade
#import candela::uber::shade_uber
#import baselines::specular as alternative

fn color(p: vec2<f32>) -> vec3<f32> {
    let ripple_at = ripple_surface(p, params.phase);
    let position = vec3<f32>(p, ripple_at.w);
    // shade normalizes: the unnormalized normal saves one normalize.
    let normal = ripple_at.xyz;
#ifdef BENCH_SHARED
    return position + normal;
#else ifdef BENCH_UBER
    return shade_uber(params.material, params.light, normal, position, params.view_pos, params.flags);
#else ifdef BENCH_POWER
    return alternative::shade(params.material, params.light, normal, position, params.view_pos);
#else
    return shade(params.material, params.light, normal, position, params.view_pos);
#endif // BENCH_SHARED, BENCH_UBER, BENCH_POWER
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    write3(i, color(read2(i)));
}
