// Benchmark kernel: a fragment lit by a scene's lights, on what a fragment stage of the waves is
// handed (the ripple's unit normal and position, six floats). Output: its colour.
//
// Bindings beyond bench::layout's: 3 the lights, 4 the per-vertex program's vertex colours.
// Defs (bench/src/lights.rs names them):
//   (none)                candela::lights::shade_lights, its uniform at binding 3
//                         (CANDELA_LIGHTS_GROUP = 0, CANDELA_LIGHTS_BINDING = 3), composed for
//                         the scene's counts (CANDELA_*_LIGHTS, Variant::light_defs)
//   BENCH_LIGHT_LIST      candela::light_list::shade_light_list, the list at binding 3
//                         (CANDELA_LIGHT_LIST_GROUP = 0, CANDELA_LIGHT_LIST_BINDING = 3), a storage
//                         buffer or with CANDELA_LIGHT_LIST_UNIFORM a uniform one
//   BENCH_VERTICES        the per-vertex program's first pass: the elements are a grid of
//                         params.flags x params.flags fragments, row by row, and every other
//                         fragment of every other row is a vertex; one invocation a vertex lights
//                         it and writes its colour to binding 4
//   BENCH_INTERPOLATE     its second pass: each fragment's colour interpolated from the vertex
//                         colours as a rasterizer interpolates a triangle's (each quad of vertices
//                         split along its diagonal from (i, j) to (i + 1, j + 1)); no lighting
//   BENCH_LIGHT_COUNT = n the lecture's point lights by hand (LearnOpenGL's multiple lights, n of
//                         them: NR_POINT_LIGHTS): WGSL normalize, length and pow, no guards; the
//                         arithmetic floor
//   BENCH_PBR             the physically based sums of params.pbr: candela::pbr_lights, or with
//                         BENCH_LIGHT_LIST candela::pbr_light_list
//   BENCH_PBR_HAND        (with BENCH_LIGHT_COUNT = n) the same physically based formulas by hand
//                         for n point lights: Burley, GGX from n.h, the height-correlated Smith
//                         visibility, Schlick, the lecture's falloff; no clamps or floors

#import bench::layout::{params, element, read3, write3}
#ifdef BENCH_LIGHT_COUNT
#import candela::material::Material
#import candela::pbr::PbrMaterial
#else ifdef BENCH_PBR
#ifdef BENCH_LIGHT_LIST
#import candela::pbr_light_list::pbr_shade_light_list
#else
#import candela::pbr_lights::pbr_shade_lights
#endif // BENCH_LIGHT_LIST
#else ifdef BENCH_LIGHT_LIST
#import candela::light_list::shade_light_list
#else
#import candela::lights::shade_lights
#endif // BENCH_LIGHT_COUNT, BENCH_PBR, BENCH_LIGHT_LIST

@group(0) @binding(4) var<storage, read_write> vertex_colors: array<f32>;

#ifdef BENCH_LIGHT_COUNT
// The same bytes as candela::lights::Lights with point lights only: the lecture's struct, with
// candela's range (unused) where the lecture has none.
struct LecturePointLight {
    position: vec3<f32>,
    range: f32,
    constant: f32,
    linear: f32,
    quadratic: f32,
    ambient: vec3<f32>,
    diffuse: vec3<f32>,
    specular: vec3<f32>,
}

struct LectureLights {
    ambient: vec3<f32>,
    point: array<LecturePointLight, #{BENCH_LIGHT_COUNT}>,
}

@group(0) @binding(3) var<uniform> lights: LectureLights;

fn point_light(material: Material, light: LecturePointLight, normal: vec3<f32>, frag_pos: vec3<f32>, view_dir: vec3<f32>) -> vec3<f32> {
    let light_dir = normalize(light.position - frag_pos);
    let diff = max(dot(normal, light_dir), 0.0);
    let reflect_dir = reflect(-light_dir, normal);
    let spec = pow(max(dot(view_dir, reflect_dir), 0.0), material.shininess);
    let distance = length(light.position - frag_pos);
    let attenuation = 1.0 / (light.constant + light.linear * distance + light.quadratic * (distance * distance));
    let ambient = light.ambient * material.ambient;
    let diffuse = light.diffuse * diff * material.diffuse;
    let specular = light.specular * spec * material.specular;
    return attenuation * (ambient + diffuse + specular);
}

#ifdef BENCH_PBR_HAND
fn pbr_point_light(m: PbrMaterial, light: LecturePointLight, n: vec3<f32>, frag_pos: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let to_light = light.position - frag_pos;
    let distance = length(to_light);
    let l = to_light / distance;
    let h = normalize(l + v);
    let nl = max(dot(n, l), 0.0);
    let nv = max(dot(n, v), 0.0);
    let nh = max(dot(n, h), 0.0);
    let lh = max(dot(l, h), 0.0);
    let p = max(m.perceptual_roughness, 0.045);
    let a = p * p;
    let a2 = a * a;
    let nha = nh * a;
    let k = a / ((1.0 - nh * nh) + nha * nha);
    let d = k * k * 0.31830987;
    let vis = 0.5 / (nl * sqrt(nv * nv * (1.0 - a2) + a2) + nv * sqrt(nl * nl * (1.0 - a2) + a2));
    let f0 = vec3<f32>(0.16 * m.reflectance * m.reflectance * (1.0 - m.metallic)) + m.base_color * m.metallic;
    let w = 1.0 - lh;
    let w2 = w * w;
    let f = f0 + (vec3<f32>(1.0) - f0) * (w2 * w2 * w);
    let f90 = 0.5 + 2.0 * a * lh * lh;
    let sl = 1.0 - nl;
    let sv = 1.0 - nv;
    let fd = (1.0 + (f90 - 1.0) * (sl * sl * sl * sl * sl)) * (1.0 + (f90 - 1.0) * (sv * sv * sv * sv * sv)) * 0.31830987;
    let diffuse = m.base_color * (1.0 - m.metallic) * fd;
    let attenuation = 1.0 / (light.constant + light.linear * distance + light.quadratic * (distance * distance));
    return attenuation * (light.ambient * m.base_color + light.diffuse * ((diffuse + d * vis * f) * nl));
}

fn color(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    let norm = normalize(normal);
    let view_dir = normalize(params.view_pos - frag_pos);
    var result = params.pbr.emissive + lights.ambient * params.pbr.base_color;
    for (var i = 0u; i < #{BENCH_LIGHT_COUNT}u; i++) {
        result += pbr_point_light(params.pbr, lights.point[i], norm, frag_pos, view_dir);
    }
    return result;
}
#else
fn color(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    let norm = normalize(normal);
    let view_dir = normalize(params.view_pos - frag_pos);
    var result = lights.ambient * params.material.ambient;
    for (var i = 0u; i < #{BENCH_LIGHT_COUNT}u; i++) {
        result += point_light(params.material, lights.point[i], norm, frag_pos, view_dir);
    }
    return result;
}
#endif // BENCH_PBR_HAND
#else ifdef BENCH_PBR
#ifdef BENCH_LIGHT_LIST
fn color(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    return pbr_shade_light_list(params.pbr, normal, frag_pos, params.view_pos);
}
#else
fn color(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    return pbr_shade_lights(params.pbr, normal, frag_pos, params.view_pos);
}
#endif // BENCH_LIGHT_LIST
#else ifdef BENCH_LIGHT_LIST
fn color(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    return shade_light_list(params.material, normal, frag_pos, params.view_pos);
}
#else
fn color(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    return shade_lights(params.material, normal, frag_pos, params.view_pos);
}
#endif // BENCH_LIGHT_COUNT, BENCH_PBR, BENCH_LIGHT_LIST

fn vertex_color(i: u32, j: u32) -> vec3<f32> {
    let v = i * ((params.flags + 1u) / 2u) + j;
    return vec3<f32>(vertex_colors[3u * v], vertex_colors[3u * v + 1u], vertex_colors[3u * v + 2u]);
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
#ifdef BENCH_VERTICES
    let side = params.flags;
    let per_row = (side + 1u) / 2u;
    let k = 2u * (i / per_row) * side + 2u * (i % per_row);
    let c = color(read3(2u * k), read3(2u * k + 1u));
    vertex_colors[3u * i] = c.x;
    vertex_colors[3u * i + 1u] = c.y;
    vertex_colors[3u * i + 2u] = c.z;
#else ifdef BENCH_INTERPOLATE
    let side = params.flags;
    let r = i / side;
    let c = i % side;
    let a = r & 1u;
    let b = c & 1u;
    let v00 = vertex_color(r / 2u, c / 2u);
    let v01 = vertex_color(r / 2u, c / 2u + b);
    let v10 = vertex_color(r / 2u + a, c / 2u);
    let v11 = vertex_color(r / 2u + a, c / 2u + b);
    // On a vertex, an edge or the diagonal: the vertex, or the mean of the two at its ends.
    let on_diagonal = (a & b) == 1u;
    write3(i, select(0.25 * (v00 + v01 + v10 + v11), 0.5 * (v00 + v11), on_diagonal));
#else
    write3(i, color(read3(2u * i), read3(2u * i + 1u)));
#endif // BENCH_VERTICES, BENCH_INTERPOLATE
}
