// The waves' lighting as a tutorial writes it, by hand in one file with no imports: the lecture's
// ripple with the time as an f32 uniform and its normal by the chain rule, then the lecture's
// Phong (LearnOpenGL's "Materials" fragment shader). The benchmarks time candela's composed
// kernel (shading.wgsl) against it; the bindings and the uniform are the same bytes as
// bench::layout's.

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

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x + id.y * params.row;
    if i >= params.count {
        return;
    }
    let x = input[2u * i];
    let y = input[2u * i + 1u];
    let timer = params.time;

    // The lecture's animated surface and its normal.
    let z = cos(2.0 * sqrt(x * x + y * y) + 2.0 * timer);
    let derive_x = -2.0 * x / sqrt(x * x + y * y) * sin(2.0 * sqrt(x * x + y * y) + 2.0 * timer);
    let derive_y = -2.0 * y / sqrt(x * x + y * y) * sin(2.0 * sqrt(x * x + y * y) + 2.0 * timer);
    let t1 = vec3<f32>(1.0, 0.0, derive_x);
    let t2 = vec3<f32>(0.0, 1.0, derive_y);
    let frag_pos = vec3<f32>(x, y, z);
    let normal = cross(t1, t2);

    // The lecture's Phong.
    let ambient = params.light.ambient * params.material.ambient;
    let norm = normalize(normal);
    let light_dir = normalize(params.light.position - frag_pos);
    let diff = max(dot(norm, light_dir), 0.0);
    let diffuse = params.light.diffuse * (diff * params.material.diffuse);
    let view_dir = normalize(params.view_pos - frag_pos);
    let reflect_dir = reflect(-light_dir, norm);
    let spec = pow(max(dot(view_dir, reflect_dir), 0.0), params.material.shininess);
    let specular = params.light.specular * (spec * params.material.specular);
    let result = ambient + diffuse + specular;

    output[3u * i] = result.x;
    output[3u * i + 1u] = result.y;
    output[3u * i + 2u] = result.z;
}
