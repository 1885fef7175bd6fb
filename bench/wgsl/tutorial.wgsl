// The waves' lighting as a tutorial writes it, by hand in one file with no imports: the lecture's
// ripple with the time as an f32 uniform and its normal by the chain rule, then the lecture's
// Phong (LearnOpenGL's "Materials" fragment shader). No guards: it is the arithmetic floor of the
// benchmarks' lighting groups, the least work that computes their results the lecture's way, with
// the same loads and stores and one invocation an element. The bindings and the uniform are the
// same bytes as bench::layout's.
//
// Defs (bench/src/groups.rs names them):
//   BENCH_SHADE_ALONE  the lighting alone: each element is (normal, frag_pos)
//   BENCH_VERTEX       the surface's vertex stage: the position and the normal cross(t1, t2),
//                      not normalized (the fragment stage normalizes), no lighting
//   BENCH_MATERIALS    each element is (x, y, material index) into the table at binding 3; an
//                      entry whose flags lack the specular bit (4) has no specular term
// Otherwise the ripple at the element (x, y), lit.

struct Material {
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
    shininess: f32,
}

struct Light {
    position: vec3<f32>,
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

struct Params {
    material: Material,
    light: Light,
    view_pos: vec3<f32>,
    time: f32,
    phase: f32,
    step: f32,
    flags: u32,
    count: u32,
    row: u32,
    reads: u32,
    writes: u32,
    model: mat3x3<f32>,
    normal_matrix: mat3x3<f32>,
}

@group(0) @binding(0) var<storage, read> input: array<f32>;
@group(0) @binding(1) var<storage, read_write> output: array<f32>;
@group(0) @binding(2) var<uniform> params: Params;

#ifdef BENCH_MATERIALS
struct Entry {
    material: Material,
    flags: u32,
}

@group(0) @binding(3) var<storage, read> table: array<Entry>;
#endif // BENCH_MATERIALS

// The lecture's animated surface and its normal.
fn surface(x: f32, y: f32, frag_pos: ptr<function, vec3<f32>>, normal: ptr<function, vec3<f32>>) {
    let timer = params.time;
    let z = cos(2.0 * sqrt(x * x + y * y) + 2.0 * timer);
    let derive_x = -2.0 * x / sqrt(x * x + y * y) * sin(2.0 * sqrt(x * x + y * y) + 2.0 * timer);
    let derive_y = -2.0 * y / sqrt(x * x + y * y) * sin(2.0 * sqrt(x * x + y * y) + 2.0 * timer);
    let t1 = vec3<f32>(1.0, 0.0, derive_x);
    let t2 = vec3<f32>(0.0, 1.0, derive_y);
    *frag_pos = vec3<f32>(x, y, z);
    *normal = cross(t1, t2);
}

// The lecture's Phong.
fn phong(material: Material, normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    let ambient = params.light.ambient * material.ambient;
    let norm = normalize(normal);
    let light_dir = normalize(params.light.position - frag_pos);
    let diff = max(dot(norm, light_dir), 0.0);
    let diffuse = params.light.diffuse * (diff * material.diffuse);
    let view_dir = normalize(params.view_pos - frag_pos);
    let reflect_dir = reflect(-light_dir, norm);
    let spec = pow(max(dot(view_dir, reflect_dir), 0.0), material.shininess);
    let specular = params.light.specular * (spec * material.specular);
    return ambient + diffuse + specular;
}

fn write3(i: u32, v: vec3<f32>) {
    output[3u * i] = v.x;
    output[3u * i + 1u] = v.y;
    output[3u * i + 2u] = v.z;
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x + id.y * params.row;
    if i >= params.count {
        return;
    }
#ifdef BENCH_SHADE_ALONE
    let normal = vec3<f32>(input[6u * i], input[6u * i + 1u], input[6u * i + 2u]);
    let frag_pos = vec3<f32>(input[6u * i + 3u], input[6u * i + 4u], input[6u * i + 5u]);
    write3(i, phong(params.material, normal, frag_pos));
#else ifdef BENCH_VERTEX
    var frag_pos: vec3<f32>;
    var normal: vec3<f32>;
    surface(input[2u * i], input[2u * i + 1u], &frag_pos, &normal);
    write3(2u * i, frag_pos);
    write3(2u * i + 1u, normal);
#else ifdef BENCH_MATERIALS
    var frag_pos: vec3<f32>;
    var normal: vec3<f32>;
    surface(input[3u * i], input[3u * i + 1u], &frag_pos, &normal);
    let entry = table[u32(input[3u * i + 2u])];
    var material = entry.material;
    material.specular = select(vec3<f32>(0.0), material.specular, (entry.flags & 4u) != 0u);
    write3(i, phong(material, normal, frag_pos));
#else
    var frag_pos: vec3<f32>;
    var normal: vec3<f32>;
    surface(input[2u * i], input[2u * i + 1u], &frag_pos, &normal);
    write3(i, phong(params.material, normal, frag_pos));
#endif // BENCH_*
}
