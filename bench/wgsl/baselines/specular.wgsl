#define_import_path baselines::specular

#import candela::material::{Material, Light}
#import candela::vector::normalize_or_zero
#import candela::diffuse::lambert

// Other ways to raise the specular lobe's cosine to the shininess, timed and measured against
// candela::specular::specular_power (pow) by the benchmarks (bench/src). Each keeps pow's guards
// (a cosine <= 0 gives 0, the result is at most 1, a shininess <= 0 counts as 0), so only the
// power itself differs. BENCH_POWER_EXP2, BENCH_POWER_SQUARING or BENCH_POWER_SCHLICK picks one.

// x^n by repeated squaring for a whole exponent n: one squaring per bit of n after the first,
// one more multiply per set bit (x^64 is six squarings and one multiply). Good to a few ulps;
// only for whole exponents.
fn power_squaring(x: f32, n: u32) -> f32 {
    var result = 1.0;
    var base = x;
    var bits = n;
    loop {
        if (bits & 1u) != 0u {
            result *= base;
        }
        bits = bits >> 1u;
        if bits == 0u {
            break;
        }
        base *= base;
    }
    return result;
}

// Schlick's rational stand-in for x^s:
//   x / (s - s x + x)
// It equals x^s at x = 0 and x = 1 only: a different, wider lobe (off by up to about 0.2).
fn power_schlick(x: f32, s: f32) -> f32 {
    return x / (s - s * x + x);
}

// spec = power(saturate(cos_angle), shininess) with the chosen power, guarded as
// candela::specular::specular_power is.
fn specular_power(cos_angle: f32, shininess: f32) -> f32 {
    let x = saturate(cos_angle);
    let s = max(shininess, 0.0);
#ifdef BENCH_POWER_EXP2
    let p = exp2(s * log2(x));
#else ifdef BENCH_POWER_SQUARING
    let p = power_squaring(x, u32(s));
#else ifdef BENCH_POWER_SCHLICK
    let p = power_schlick(x, s);
#else
    let p = pow(x, s);
#endif // BENCH_POWER_*
    return select(0.0, min(p, 1.0), x > 0.0);
}

// candela::phong::shade (Phong's lobe, every term) with the specular power above.
fn shade(material: Material, light: Light, normal: vec3<f32>, frag_pos: vec3<f32>, view_pos: vec3<f32>) -> vec3<f32> {
    let norm = normalize_or_zero(normal);
    let light_dir = normalize_or_zero(0.5 * light.position - 0.5 * frag_pos);
    let view_dir = normalize_or_zero(0.5 * view_pos - 0.5 * frag_pos);
    let diff = lambert(norm, light_dir);
    let cos_angle = dot(view_dir, reflect(-light_dir, norm));
    let spec = select(0.0, specular_power(cos_angle, material.shininess), diff > 0.0);
    let direct = light.diffuse * (diff * material.diffuse) + light.specular * (spec * material.specular);
    return light.ambient * material.ambient + direct;
}
