// Benchmark kernel: the memory-bandwidth floor. It moves a group's bytes (every input read once,
// every result written once) and computes nothing, in 16-byte loads and stores one after
// another, the widest and best-coalesced access a kernel can make: no lighting kernel over the
// same bytes can be faster on the same adapter, other than by caching.

#import bench::layout::Params

@group(0) @binding(0) var<storage, read> input: array<vec4<f32>>;
@group(0) @binding(1) var<storage, read_write> output: array<vec4<f32>>;
@group(0) @binding(2) var<uniform> params: Params;

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let j = id.x + id.y * params.row;
    if j >= params.count {
        return;
    }
    var v = vec4<f32>(f32(j));
    if j < params.reads {
        v = input[j];
    }
    if j < params.writes {
        output[j] = v;
    }
}
