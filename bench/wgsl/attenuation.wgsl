// Benchmark kernel: how much of a point light reaches a fragment, its falloff with distance,
// on what a fragment stage of the waves is handed (the ripple's unit normal and position, six
// floats; only the position is read). Output: the falloff, one float.
//
// Binding beyond bench::layout's: 3 the point light (candela::point::PointLight), which carries
// both forms' parameters: the lecture form's (Kc, Kl, Kq) in `attenuation`, the inverse square's
// range in `range`.
// Defs (bench/src/lights.rs names them):
//   (none)                     candela::point::point_incidence with the lecture form: the light's
//                              (Kc, Kl, Kq), no range
//   BENCH_INVERSE_SQUARE       the same with the inverse square and the light's range:
//                              (Kc, Kl, Kq) = (0, 0, 1)
//   BENCH_FALLOFF_LENGTH       candela::attenuation's formula on d = length(light - frag), the
//                              distance unguarded: what the guarded distance costs
//   BENCH_FALLOFF_HAND         the form by hand, no guards: 1 / (Kc + Kl d + Kq d^2), or
//                              saturate(1 - (d / range)^4)^2 / d^2, with d = length(light - frag)

#import bench::layout::{params, element, read3, output}
#import candela::point::{PointLight, point_incidence}
#import candela::attenuation::{attenuation, inverse_square}

@group(0) @binding(3) var<uniform> light: PointLight;

fn falloff(frag_pos: vec3<f32>) -> f32 {
#ifdef BENCH_FALLOFF_HAND
    let d = length(light.position - frag_pos);
#ifdef BENCH_INVERSE_SQUARE
    let x = d / light.range;
    let x2 = x * x;
    let w = saturate(1.0 - x2 * x2);
    return w * w / (d * d);
#else
    let k = light.attenuation;
    return 1.0 / (k.x + k.y * d + k.z * (d * d));
#endif // BENCH_INVERSE_SQUARE
#else ifdef BENCH_FALLOFF_LENGTH
    let d = length(light.position - frag_pos);
#ifdef BENCH_INVERSE_SQUARE
    return inverse_square(d, light.range);
#else
    return attenuation(light.attenuation, d);
#endif // BENCH_INVERSE_SQUARE
#else
    var form = light;
#ifdef BENCH_INVERSE_SQUARE
    form.attenuation = vec3<f32>(0.0, 0.0, 1.0);
#else
    form.range = 0.0;
#endif // BENCH_INVERSE_SQUARE
    return point_incidence(form, frag_pos).w;
#endif // BENCH_FALLOFF_HAND, BENCH_FALLOFF_LENGTH
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
    output[i] = falloff(read3(2u * i + 1u));
}
