// Benchmark kernel: the surface pipeline's vertex stage (wgsl/pipelines/lit.wgsl under
// CANDELA_SURFACE, per-fragment shading) without its model and view-projection transforms, which
// every variant shares: the ripple's position and the normal the fragment stage is handed.
// Input: the grid point (x, y). Output: the position, then the normal (six floats).
//
// Defs: CANDELA_NO_DIFFUSE with CANDELA_NO_SPECULAR: no term reads the normal, so the stage hands
// on (0, 0, 1) and takes candela::surface::ripple alone, as lit.wgsl does; otherwise both from
// candela::surface::ripple_surface. An uber-shader cannot:
// its terms are chosen at run time, so its vertex stage is this kernel without defs, whatever the
// flags.

#import bench::layout::{params, element, read2, write3}
#import candela::surface::{ripple, ripple_surface}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    let p = read2(i);
#ifdef CANDELA_NO_DIFFUSE
#ifdef CANDELA_NO_SPECULAR
    write3(2u * i, ripple(p, params.phase));
    write3(2u * i + 1u, vec3<f32>(0.0, 0.0, 1.0));
#else
    write_both(i, p);
#endif // CANDELA_NO_SPECULAR
#else
    write_both(i, p);
#endif // CANDELA_NO_DIFFUSE
}

// The position and the unnormalized normal, from one polar form and one reduced angle.
fn write_both(i: u32, p: vec2<f32>) {
    let ripple_at = ripple_surface(p, params.phase);
    write3(2u * i, vec3<f32>(p, ripple_at.w));
    write3(2u * i + 1u, ripple_at.xyz);
}
