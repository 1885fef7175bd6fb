// generated from wgsl/vector.wgsl by candela::wesl::convert; do not edit (UPDATE_WESL=1 cargo test --test wesl rewrites it)

// Vector helpers that stay finite for every finite input, on two numeric paths.
//
// WGSL's `normalize(v)` is `v / length(v)`: it is NaN for v = 0, `dot(v, v)` overflows for
// |v| > ~1.8e19 and underflows (to a subnormal or to zero) for |v| < ~1e-19, and an overflow is
// an indeterminate value in WGSL, not a dependable infinity.
//
// The ordinary path (the default) is for the vectors of every scene anyone draws: components
// up to 2^63 in magnitude and lengths of 2^-50 or more (or exactly 0). There `dot(v, v)` neither
// overflows nor underflows, and a plain `v * inverseSqrt(dot(v, v))` is within its bound. Beyond
// it the result is still finite: the fallback (zero) where a component passes 2^63, whatever
// `dot(v, v)` came to, and shorter than 1 below 2^-63.
// The guards are comparisons and selects, not min, max or clamp: every implementation does a
// comparison and a select in two operations, while min, max and clamp measured several times
// dearer each, per component, where nothing optimises them away (SwiftShader behind Chrome's
// Tint: `candela bench --browser`).
//
// The full-range path (CANDELA_FULL_RANGE) scales by a power of two first, which is exact, so it
// loses nothing over the whole f32 range (1e-38 to 3e38), for a few more operations.

// The smallest normal f32, 2^-126. Full range: vectors whose largest component is below it count
// as zero (GPUs may flush subnormals, so their direction is not reliably available). Ordinary:
// the floor of dot(v, v), so that inverseSqrt never sees 0.
const MIN_NORMAL: f32 = 1.17549435e-38;

// The ordinary path's largest component, 2^63: 3 (2^63)^2 = 1.5 2^127 is below the largest f32.
const ORDINARY_CLAMP: f32 = 9.223372e18;

// frexp_scale(v) = v * 2^k, the power of two k that brings max_i |v_i| into [0.5, 1).
//   k = -exponent(max_i |v_i|), clamped to [-126, 126] so that 2^k is itself a normal f32;
//   for max_i |v_i| >= 2^126 the largest component ends in [0.5, 4) instead.
// Exact: only components below 2^-126 relative to the largest can be lost (flushed).
// Returns v itself (a zero or subnormal vector) where max_i |v_i| < 2^-126. The same on both
// paths.
fn frexp_scale(v: vec3<f32>) -> vec3<f32> {
    let a = abs(v);
    let m_xy = select(a.x, a.y, a.y > a.x);
    let m = select(m_xy, a.z, a.z > m_xy);
    // 2^k from m's biased exponent e (m >= 0: the sign bit is clear, no mask is needed), applied by
    // one multiply: the same exact scaling as ldexp(v, k), one scalar exponent instead of a
    // vector ldexp. Its biased exponent max(253 - e, 1) is clamp(126 - e, -126, 126) + 127 for
    // every e from 0 to 255.
    let scale = bitcast<f32>(u32(max(253 - i32(bitcast<u32>(m) >> 23u), 1)) << 23u);
    return select(v, v * scale, m >= MIN_NORMAL);
}

// normalize_or(v, fallback) = v / |v|, or `fallback` where v counts as zero.
// Ordinary path:
//   d = v.v,   v / |v| = v * inverseSqrt(max(d, 2^-126)),
//   fallback where d < 2^-126 or some |v_i| > 2^63 (where d may have overflowed: the select
//   never reads it there).
//   Within its bound for components up to 2^63 and |v| >= 2^-50, and for v = 0 (fallback).
// Full range (CANDELA_FULL_RANGE):
//   t = frexp_scale(v) (exact), so 0.25 <= t.t < 48 and neither overflows nor underflows;
//   v / |v| = t * inverseSqrt(t.t),   fallback where max_i |v_i| < 2^-126.
//   t is frexp_scale's product without its select, which the one below makes dead: for v below
//   2^-126 it is v * 2^126 and unused. The max(., 0.25) keeps inverseSqrt away from 0 there.
//   The largest component and the floor are comparisons and selects; the exponent's max is an
//   integer one, which carries no NaN rule.
fn normalize_or(v: vec3<f32>, fallback: vec3<f32>) -> vec3<f32> {
    @if(CANDELA_FULL_RANGE) let a = abs(v);
    @if(CANDELA_FULL_RANGE) let m_xy = select(a.x, a.y, a.y > a.x);
    @if(CANDELA_FULL_RANGE) let m = select(m_xy, a.z, a.z > m_xy);
    @if(CANDELA_FULL_RANGE) let t = v * bitcast<f32>(u32(max(253 - i32(bitcast<u32>(m) >> 23u), 1)) << 23u);
    @if(CANDELA_FULL_RANGE) let d = dot(t, t);
    @if(CANDELA_FULL_RANGE) let unit = t * inverseSqrt(select(d, 0.25, 0.25 > d));
    @if(CANDELA_FULL_RANGE) return select(fallback, unit, m >= MIN_NORMAL);
    @if(!CANDELA_FULL_RANGE) let inside = all(abs(v) <= vec3<f32>(ORDINARY_CLAMP));
    @if(!CANDELA_FULL_RANGE) let d = dot(v, v);
    @if(!CANDELA_FULL_RANGE) let unit = v * inverseSqrt(select(d, MIN_NORMAL, MIN_NORMAL > d));
    @if(!CANDELA_FULL_RANGE) return select(fallback, unit, inside && d >= MIN_NORMAL);
}

// normalize_or_zero(v) = v / |v|, or (0, 0, 0) where v counts as zero (see normalize_or).
// Ordinary path: v * inverseSqrt(max(v.v, 2^-126)), exactly 0 for v = 0; for 0 < |v| < 2^-63
// (off the domain) a vector shorter than 1 in v's direction; zero where some |v_i| > 2^63 (the
// product is not read there, so neither an overflowed v.v nor an infinite v reaches the result).
fn normalize_or_zero(v: vec3<f32>) -> vec3<f32> {
    @if(CANDELA_FULL_RANGE) return normalize_or(v, vec3<f32>(0.0));
    @if(!CANDELA_FULL_RANGE) let d = dot(v, v);
    @if(!CANDELA_FULL_RANGE) let unit = v * inverseSqrt(select(d, MIN_NORMAL, MIN_NORMAL > d));
    @if(!CANDELA_FULL_RANGE) return select(vec3<f32>(0.0), unit, all(abs(v) <= vec3<f32>(ORDINARY_CLAMP)));
}

// direction_to(to_pos, from_pos) = normalize_or_zero(s (to_pos - from_pos)): the unit vector from
// from_pos towards to_pos (the lecture's normalize(lightPos - FragPos)), (0, 0, 0) where the
// points coincide:
//   ordinary path: s = 1, the difference itself (one rounding); it overflows only for
//     coordinates past 2^127, to an infinity on every implementation measured, which
//     normalize_or_zero's comparison sends to zero (WGSL itself leaves an overflow
//     indeterminate: only the full-range path is finite there by WGSL's rules alone);
//   CANDELA_FULL_RANGE: s = 1/2, (to_pos / 2) - (from_pos / 2): the halving is exact (but below
//     2^-125, where it may be flushed) and the difference never overflows.
fn direction_to(to_pos: vec3<f32>, from_pos: vec3<f32>) -> vec3<f32> {
    @if(CANDELA_FULL_RANGE) return normalize_or_zero(0.5 * to_pos - 0.5 * from_pos);
    @if(!CANDELA_FULL_RANGE) return normalize_or_zero(to_pos - from_pos);
}
