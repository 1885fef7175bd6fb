// Benchmark kernel: the microfacet terms of the physically based lobe alone, one evaluation an
// element, on the time-error plane against their f64 twins at the exact formulas.
//
// The visibility group's elements are (n.v, n.l, alpha), three floats; output V, one float:
//   (none)                candela::microfacet::visibility_smith_ggx, height-correlated
//   BENCH_SEPARABLE       visibility_smith_ggx_separable
//   BENCH_HAMMON          visibility_hammon (Filament's fast form)
//   BENCH_VISIBILITY_HAND the height-correlated form by hand, no clamps, no floors: the
//                         arithmetic floor
// The distribution group's elements are (n, h, alpha), seven floats; output D, one float:
//   BENCH_GGX             candela::microfacet::distribution_ggx_cross (what candela::pbr uses)
//   BENCH_GGX_COSINE      distribution_ggx of dot(n, h): 1 - (n.h)^2 cancels near the peak
//   BENCH_GGX_HAND        the textbook alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2), no guards:
//                         the arithmetic floor
// The Fresnel group's elements are (cos theta, eta, 0), three floats; output F, one float:
//   BENCH_FRESNEL         candela::fresnel::fresnel_dielectric, the exact unpolarized Fresnel
//   BENCH_SCHLICK         candela::fresnel::fresnel_schlick with f0 = ((eta - 1) / (eta + 1))^2
//                         and f90 = 1 (f0 from the uniform-free element, as a material gives it)
//   BENCH_SCHLICK_HAND    Schlick by hand with pow(1 - c, 5): the arithmetic floor

#import bench::layout::{params, element, read3, input, output}
#import candela::microfacet::{distribution_ggx, distribution_ggx_cross, visibility_smith_ggx, visibility_smith_ggx_separable, visibility_hammon}
#import candela::fresnel::{fresnel_dielectric, fresnel_schlick}

fn visibility(x: vec3<f32>) -> f32 {
#ifdef BENCH_SEPARABLE
    return visibility_smith_ggx_separable(x.x, x.y, x.z);
#else ifdef BENCH_HAMMON
    return visibility_hammon(x.x, x.y, x.z);
#else ifdef BENCH_VISIBILITY_HAND
    let a2 = x.z * x.z;
    let view = x.y * sqrt(x.x * x.x * (1.0 - a2) + a2);
    let light = x.x * sqrt(x.y * x.y * (1.0 - a2) + a2);
    return 0.5 / (view + light);
#else
    return visibility_smith_ggx(x.x, x.y, x.z);
#endif // BENCH_SEPARABLE, BENCH_HAMMON, BENCH_VISIBILITY_HAND
}

fn distribution(i: u32) -> f32 {
    let n = vec3<f32>(input[7u * i], input[7u * i + 1u], input[7u * i + 2u]);
    let h = vec3<f32>(input[7u * i + 3u], input[7u * i + 4u], input[7u * i + 5u]);
    let a = input[7u * i + 6u];
#ifdef BENCH_GGX_COSINE
    return distribution_ggx(dot(n, h), a);
#else ifdef BENCH_GGX_HAND
    let c = dot(n, h);
    let a2 = a * a;
    let d = c * c * (a2 - 1.0) + 1.0;
    return a2 / (3.14159265 * d * d);
#else
    return distribution_ggx_cross(n, h, a);
#endif // BENCH_GGX_COSINE, BENCH_GGX_HAND
}

fn fresnel(x: vec3<f32>) -> f32 {
#ifdef BENCH_SCHLICK
    let r = (x.y - 1.0) / (x.y + 1.0);
    return fresnel_schlick(vec3<f32>(r * r), 1.0, x.x).x;
#else ifdef BENCH_SCHLICK_HAND
    let r = (x.y - 1.0) / (x.y + 1.0);
    let f0 = r * r;
    return f0 + (1.0 - f0) * pow(1.0 - x.x, 5.0);
#else
    return fresnel_dielectric(x.x, x.y);
#endif // BENCH_SCHLICK, BENCH_SCHLICK_HAND
}

@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = element(id);
    if i >= params.count {
        return;
    }
#ifdef BENCH_DISTRIBUTION
    output[i] = distribution(i);
#else ifdef BENCH_FRESNEL
    output[i] = fresnel(read3(i));
#else
    output[i] = visibility(read3(i));
#endif // BENCH_DISTRIBUTION
}
