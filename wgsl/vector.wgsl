#define_import_path candela::vector

// Vector helpers that stay finite for every finite input.
//
// WGSL's `normalize(v)` is `v / length(v)`: it is NaN for v = 0, and `dot(v, v)` overflows for
// |v| > ~1.8e19 and underflows (to a subnormal or to zero) for |v| < ~1e-19. Scaling by a power of
// two first is exact, so the helpers below lose nothing to it and work over the whole f32 range.

// The smallest normal f32, 2^-126. Vectors whose largest component is below it count as zero:
// GPUs may flush subnormals, so their direction is not reliably available.
const MIN_NORMAL: f32 = 1.17549435e-38;

// frexp_scale(v) = v * 2^k, the power of two k that brings max_i |v_i| into [0.5, 1).
//   k = -exponent(max_i |v_i|), clamped to [-126, 126] so that 2^k is itself a normal f32;
//   for max_i |v_i| >= 2^126 the largest component ends in [0.5, 4) instead.
// Exact: only components below 2^-126 relative to the largest can be lost (flushed).
// Returns v itself (a zero or subnormal vector) where max_i |v_i| < 2^-126.
fn frexp_scale(v: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    // 2^k from m's biased exponent e (m >= 0: the sign bit is clear, no mask is needed), applied by
    // one multiply: the same exact scaling as ldexp(v, k), one scalar exponent instead of a
    // vector ldexp. Its biased exponent max(253 - e, 1) is clamp(126 - e, -126, 126) + 127 for
    // every e from 0 to 255.
    let scale = bitcast<f32>(u32(max(253 - i32(bitcast<u32>(m) >> 23u), 1)) << 23u);
    return select(v, v * scale, m >= MIN_NORMAL);
}

// normalize_or(v, fallback) = v / |v|, or `fallback` where max_i |v_i| < 2^-126 (v counts as zero).
//   t = frexp_scale(v) (exact), so 0.25 <= t.t < 48 and neither overflows nor underflows;
//   v / |v| = t * inverseSqrt(t.t).
// t is frexp_scale's product without its select, which the one below makes dead: for v below
// 2^-126 it is v * 2^126 and unused. The max(., 0.25) keeps inverseSqrt away from 0 there.
fn normalize_or(v: vec3<f32>, fallback: vec3<f32>) -> vec3<f32> {
    let m = max(max(abs(v.x), abs(v.y)), abs(v.z));
    let t = v * bitcast<f32>(u32(max(253 - i32(bitcast<u32>(m) >> 23u), 1)) << 23u);
    let unit = t * inverseSqrt(max(dot(t, t), 0.25));
    return select(fallback, unit, m >= MIN_NORMAL);
}

// normalize_or_zero(v) = v / |v|, or (0, 0, 0) where v counts as zero (see normalize_or).
fn normalize_or_zero(v: vec3<f32>) -> vec3<f32> {
    return normalize_or(v, vec3<f32>(0.0));
}
