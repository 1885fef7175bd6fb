// candela's own formulas and guards for one scene's terms only, inlined by hand in one file with
// no imports: what candela's composed, specialised kernel would be if a person wrote it for that
// scene. The benchmarks time each specialised variant against the kernel here for its scene, so
// the difference is what composition and specialisation cost, not what the formulas cost.
// The bindings and the uniform are the same bytes as bench::layout's.
//
// Defs (bench/src/groups.rs names them):
//   BENCH_NO_SPECULAR    ambient + diffuse (CANDELA_NO_SPECULAR)
//   BENCH_BLINN_PHONG    Blinn-Phong's lobe instead of Phong's (CANDELA_BLINN_PHONG)
//   BENCH_SHADE_ALONE    the lighting alone: each element is (normal, frag_pos), no ripple
// Otherwise every term (candela::phong::shade without defs) on the ripple at the element.
//
// The lighting is candela's ordinary-range path: v * inverseSqrt(max(dot(v, v), 2^-126)) of the
// plain differences of positions, zero where a component passes 2^63, by comparisons and selects; pow
// guarded as candela::specular::specular_power; no specular where diff == 0.
// The ripple and its normal are candela::surface's on the ordinary path: radius and direction
// from one inverseSqrt, the phase as one angle, the normal left for shade to normalize. Every
// clamp is a comparison and a select, as candela's are.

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

// 2^-126, the smallest normal f32.
const MIN_NORMAL: f32 = 1.17549435e-38;
// 2^63: three squares of it still sum below the largest f32.
const COMPONENT_LIMIT: f32 = 9.223372e18;
const INV_TWO_PI: f32 = 0.15915494;
const TWO_PI_HI: f32 = 6.28125;
const TWO_PI_LO: f32 = 0.0019353072;
const PI_BELOW: f32 = 3.1415925;
const RADIUS_CLAMP: f32 = 1099511627776.0;

// v / |v| over the ordinary range, 0 for v = 0.
fn unit(v: vec3<f32>) -> vec3<f32> {
    let d = dot(v, v);
    let unit = v * inverseSqrt(select(d, MIN_NORMAL, MIN_NORMAL > d));
    return select(vec3<f32>(0.0), unit, all(abs(v) <= vec3<f32>(COMPONENT_LIMIT)));
}

// The angle moved into [-pi, pi], where WGSL bounds sin and cos.
fn wrapped(x: f32) -> f32 {
    let k = round(x * INV_TWO_PI);
    let y = (x - k * TWO_PI_HI) - k * TWO_PI_LO;
    return select(select(y, -PI_BELOW, -PI_BELOW > y), PI_BELOW, y > PI_BELOW);
}

// The ripple (x, y, cos(2r + 2t)) and its normal before normalization (shade normalizes it),
// from the phase angle 2t: radius and direction from one inverseSqrt.
fn surface(p: vec2<f32>, position: ptr<function, vec3<f32>>, normal: ptr<function, vec3<f32>>) {
    let inside = all(abs(p) <= vec2<f32>(RADIUS_CLAMP));
    let d = dot(p, p);
    let s = select(0.0, inverseSqrt(select(d, MIN_NORMAL, MIN_NORMAL > d)), inside);
    let a = wrapped(2.0 * select(RADIUS_CLAMP, d * s, inside) + params.phase);
    *position = vec3<f32>(p, cos(a));
    *normal = vec3<f32>(2.0 * sin(a) * p * s, 1.0);
}

// pow(saturate(x), s) with pow's guards.
fn power(cos_angle: f32, shininess: f32) -> f32 {
    let x = select(cos_angle, 1.0, cos_angle > 1.0);
    let p = pow(x, select(shininess, 0.0, 0.0 > shininess));
    return select(0.0, select(p, 1.0, p > 1.0), cos_angle > 0.0);
}

fn lit(normal: vec3<f32>, frag_pos: vec3<f32>) -> vec3<f32> {
    let material = params.material;
    let light = params.light;
    let norm = unit(normal);
    let light_dir = unit(light.position - frag_pos);
    let diff = max(dot(norm, light_dir), 0.0);
    var direct = light.diffuse * (diff * material.diffuse);
#ifndef BENCH_NO_SPECULAR
    let view_dir = unit(params.view_pos - frag_pos);
#ifdef BENCH_BLINN_PHONG
    let cos_angle = dot(norm, unit(light_dir + view_dir));
#else
    let cos_angle = dot(view_dir, reflect(-light_dir, norm));
#endif // BENCH_BLINN_PHONG
    let spec = select(0.0, power(cos_angle, material.shininess), diff > 0.0);
    direct += light.specular * (spec * material.specular);
#endif // BENCH_NO_SPECULAR
    return light.ambient * material.ambient + direct;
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
#else
    var frag_pos: vec3<f32>;
    var normal: vec3<f32>;
    surface(vec2<f32>(input[2u * i], input[2u * i + 1u]), &frag_pos, &normal);
#endif // BENCH_SHADE_ALONE
    let color = lit(normal, frag_pos);
    output[3u * i] = color.x;
    output[3u * i + 1u] = color.y;
    output[3u * i + 2u] = color.z;
}
