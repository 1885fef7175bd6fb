// Benchmark kernels: a material pass where the material, and with it the terms, change from one
// element (pixel) to the next, as in a deferred renderer's lighting pass over the lecture's 24
// materials. Input: (x, y, material index) per element. Output: its colour.
//
// The table (binding 3) holds each material with its candela::uber flags. Two ways to shade:
//   - the uber-shader (no defs): one dispatch; each element loads its entry and shades with
//     candela::uber::shade_uber under the entry's flags, which differ between neighbours;
//   - classification, then one specialised pipeline per material: BENCH_CLASSIFY_COUNT counts
//     the elements of each material, BENCH_CLASSIFY_OFFSETS turns the counts into list offsets
//     and indirect dispatch sizes, BENCH_CLASSIFY_SCATTER writes each element's index into its
//     material's list, and BENCH_CLASSIFIED (with the material's own defs) shades one material's
//     list, its material a uniform (params.material) and its class index in params.flags.
//     Counting and scattering go through workgroup memory first, so each workgroup makes one
//     global atomic per material instead of one per element (at most WORKGROUP materials).
//
// classes (binding 4), n = the table's length: counts [0, n), cursors [n, 2n), list offsets
// [2n, 3n), list sizes [3n, 4n), invocations per row of each list's dispatch [4n, 5n).
// args (binding 5): the indirect dispatch sizes (x, y, 1) of each list.
// lists (binding 6): element indices, one list per material, one after another.

#import bench::layout::{params, input, element, write3}
#import candela::material::Material
#import candela::surface::ripple_surface
#import candela::phong::shade
#import candela::uber::shade_uber

struct Entry {
    material: Material,
    flags: u32,
}

@group(0) @binding(3) var<storage, read> table: array<Entry>;
#ifdef BENCH_CLASSIFY_COUNT
@group(0) @binding(4) var<storage, read_write> classes: array<atomic<u32>>;
#else ifdef BENCH_CLASSIFY_SCATTER
@group(0) @binding(4) var<storage, read_write> classes: array<atomic<u32>>;
@group(0) @binding(6) var<storage, read_write> lists: array<u32>;
#else ifdef BENCH_CLASSIFY_OFFSETS
@group(0) @binding(4) var<storage, read_write> classes: array<u32>;
@group(0) @binding(5) var<storage, read_write> args: array<u32>;
#else ifdef BENCH_CLASSIFIED
@group(0) @binding(4) var<storage, read_write> classes: array<u32>;
@group(0) @binding(6) var<storage, read_write> lists: array<u32>;
#endif // BENCH_CLASSIFY_*

const WORKGROUP: u32 = 64u;

#ifdef BENCH_CLASSIFY_COUNT
var<workgroup> local_counts: array<atomic<u32>, WORKGROUP>;
#else ifdef BENCH_CLASSIFY_SCATTER
var<workgroup> local_counts: array<atomic<u32>, WORKGROUP>;
var<workgroup> local_base: array<u32, WORKGROUP>;
#endif // BENCH_CLASSIFY_*

fn point(i: u32) -> vec2<f32> {
    return vec2<f32>(input[3u * i], input[3u * i + 1u]);
}

// The element's material index, kept inside the table.
fn class_of(i: u32) -> u32 {
    return min(u32(input[3u * i + 2u]), arrayLength(&table) - 1u);
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>, @builtin(local_invocation_index) lane: u32) {
#ifdef BENCH_CLASSIFY_OFFSETS
    if id.x != 0u || id.y != 0u {
        return;
    }
    let n = arrayLength(&table);
    var start = 0u;
    for (var c = 0u; c < n; c++) {
        let size = classes[c];
        // Counts and cursors back to zero, ready for the next classification.
        classes[c] = 0u;
        classes[n + c] = 0u;
        classes[2u * n + c] = start;
        classes[3u * n + c] = size;
        let groups = (size + WORKGROUP - 1u) / WORKGROUP;
        let x = min(groups, 65535u);
        args[3u * c] = x;
        args[3u * c + 1u] = select(1u, (groups + x - 1u) / max(x, 1u), x > 0u);
        args[3u * c + 2u] = 1u;
        classes[4u * n + c] = WORKGROUP * x;
        start += size;
    }
#else ifdef BENCH_CLASSIFIED
    let n = arrayLength(&table);
    let c = params.flags;
    let j = id.x + id.y * classes[4u * n + c];
    if j >= classes[3u * n + c] {
        return;
    }
    let i = lists[classes[2u * n + c] + j];
    let p = point(i);
    let ripple_at = ripple_surface(p, params.phase);
    let position = vec3<f32>(p, ripple_at.w);
    let normal = ripple_at.xyz;
    write3(i, shade(params.material, params.light, normal, position, params.view_pos));
#else ifdef BENCH_CLASSIFY_COUNT
    // No early return: every invocation reaches the barriers.
    let n = arrayLength(&table);
    let i = element(id);
    atomicStore(&local_counts[lane], 0u);
    workgroupBarrier();
    if i < params.count {
        atomicAdd(&local_counts[class_of(i)], 1u);
    }
    workgroupBarrier();
    let k = atomicLoad(&local_counts[lane]);
    if lane < n && k > 0u {
        atomicAdd(&classes[lane], k);
    }
#else ifdef BENCH_CLASSIFY_SCATTER
    let n = arrayLength(&table);
    let i = element(id);
    let valid = i < params.count;
    atomicStore(&local_counts[lane], 0u);
    workgroupBarrier();
    var c = 0u;
    var slot = 0u;
    if valid {
        c = class_of(i);
        slot = atomicAdd(&local_counts[c], 1u);
    }
    workgroupBarrier();
    let k = atomicLoad(&local_counts[lane]);
    if lane < n && k > 0u {
        local_base[lane] = atomicLoad(&classes[2u * n + lane]) + atomicAdd(&classes[n + lane], k);
    }
    workgroupBarrier();
    if valid {
        lists[local_base[c] + slot] = i;
    }
#else
    let i = element(id);
    if i >= params.count {
        return;
    }
    let entry = table[class_of(i)];
    let p = point(i);
    let ripple_at = ripple_surface(p, params.phase);
    let position = vec3<f32>(p, ripple_at.w);
    let normal = ripple_at.xyz;
    write3(i, shade_uber(entry.material, params.light, normal, position, params.view_pos, entry.flags));
#endif // BENCH_*
}
