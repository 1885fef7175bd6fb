// Benchmark kernel: the lighting alone, candela::phong::shade and nothing else.
// Input: the normal and the fragment's position (six floats), as a fragment stage receives them.
// Output: the colour.
//
// Defs: CANDELA_FULL_RANGE (and any of candela::phong::shade's own).

#import bench::layout::{params, element, read3, write3}
#import candela::phong::shade

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    write3(i, shade(params.material, params.light, read3(2u * i), read3(2u * i + 1u), params.view_pos));
}
