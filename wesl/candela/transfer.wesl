// generated from wgsl/transfer.wgsl by candela::wesl::convert; do not edit (UPDATE_WESL=1 cargo test --test wesl rewrites it)

// From the linear light a shader computes to what a display shows: tone maps that bring any
// radiance into [0, 1], and the sRGB curve that encodes it.
//
// Which one a pipeline applies depends on its target: an `...UnormSrgb` target encodes sRGB by
// itself when written, so a shader writing to it outputs linear values; a plain `...Unorm`
// target stores what it is given, so the shader encodes with linear_to_srgb. Encoding twice
// washes the image out, not encoding leaves it too dark.

// The linear value where the sRGB curve turns from its linear toe to the power law.
const SRGB_TOE: f32 = 0.0031308;

// The encoded value where the sRGB curve's toe ends: 12.92 SRGB_TOE, rounded as IEC 61966-2-1
// gives it.
const SRGB_KNEE: f32 = 0.04045;

// The brightest light the tone maps take, 2^60: c^2 stays far inside f32's range.
const MAX_RADIANCE: f32 = 1.1529215e18;

// Where Khronos PBR Neutral starts to compress: 0.8 - 0.04, the brightest base colour glTF
// asks for after the offset of a black-level 0.04.
const NEUTRAL_START: f32 = 0.76;

// How much Khronos PBR Neutral desaturates the colours it compresses.
const NEUTRAL_DESATURATION: f32 = 0.15;

// Linear to sRGB, the exact piecewise curve of IEC 61966-2-1 (not a plain power of 1 / 2.2):
//   srgb = 12.92 c                    for c <= 0.0031308
//          1.055 c^(1 / 2.4) - 0.055  above
//   linear: a linear colour, each channel clamped to [0, 1]
// In [0, 1]; 0 at 0 and 1 at 1 (up to the constants' rounding). pow's argument stays at the toe
// or above, where WGSL promises its accuracy, also in the branch that select drops.
fn linear_to_srgb(linear: vec3<f32>) -> vec3<f32> {
    let c = clamp(linear, vec3<f32>(0.0), vec3<f32>(1.0));
    let toe = 12.92 * c;
    let power = 1.055 * pow(max(c, vec3<f32>(SRGB_TOE)), vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(power, toe, c <= vec3<f32>(SRGB_TOE));
}

// sRGB to linear, the exact inverse of linear_to_srgb (IEC 61966-2-1):
//   linear = srgb / 12.92                     for srgb <= 0.04045
//            ((srgb + 0.055) / 1.055)^2.4     above
//   srgb: an sRGB-encoded colour, each channel clamped to [0, 1]
// In [0, 1]; 0 at 0 and 1 at 1 (up to the constants' rounding). What a shader writes to an
// `...UnormSrgb` target so that the stored value is `srgb` itself: the target's encode undoes it.
// pow's argument stays at (0.04045 + 0.055) / 1.055 or above, also in the branch that select
// drops.
fn srgb_to_linear(srgb: vec3<f32>) -> vec3<f32> {
    let c = clamp(srgb, vec3<f32>(0.0), vec3<f32>(1.0));
    let toe = c / 12.92;
    let power = pow((max(c, vec3<f32>(SRGB_KNEE)) + 0.055) / 1.055, vec3<f32>(2.4));
    return select(power, toe, c <= vec3<f32>(SRGB_KNEE));
}

// Reinhard's tone map, per channel:
//   mapped = c / (1 + c)
//   color: a linear colour, each channel clamped to [0, 2^60] (negative light counts as 0)
// In [0, 1]: 0.5 at 1, approaching 1 for bright light without a clip (f32 rounds it to 1 from
// c = 2^24 on).
fn tonemap_reinhard(color: vec3<f32>) -> vec3<f32> {
    let c = clamp(color, vec3<f32>(0.0), vec3<f32>(MAX_RADIANCE));
    return c / (1.0 + c);
}

// Narkowicz's fit of the ACES filmic curve (the "ACES fitted" of many engines), per channel:
//   mapped = saturate(c (2.51 c + 0.03) / (c (2.43 c + 0.59) + 0.14))
//   color: a linear colour, each channel clamped to [0, 2^60]
// In [0, 1]: a toe that darkens the shadows, a shoulder that reaches 1 at c = 7.24.
fn tonemap_aces(color: vec3<f32>) -> vec3<f32> {
    let c = clamp(color, vec3<f32>(0.0), vec3<f32>(MAX_RADIANCE));
    return saturate(c * (2.51 * c + 0.03) / (c * (2.43 * c + 0.59) + 0.14));
}

// Khronos PBR Neutral (the glTF viewers' tone map): base colours up to 0.8 under white light
// of 1 come out as they went in, up to a small offset that keeps the black level; brighter
// light is compressed towards 1 and desaturated towards white:
//   x        = min(r, g, b),   offset = x - 6.25 x^2 for x < 0.08, else 0.04
//   s        = c - offset,      peak = max(s.r, s.g, s.b),   d = 1 - 0.76
//   result   = s                                              where peak < 0.76
//   new_peak = 1 - d^2 / (peak + d - 0.76)
//   g        = 1 - 1 / (0.15 (peak - new_peak) + 1)
//   result   = mix(s new_peak / peak, vec3(new_peak), g)   elsewhere
//   color: a linear colour, each channel clamped to [0, 2^60]
// In [0, 1], continuous with a continuous slope at both seams. Both sides of each select are
// finite: the compressed side takes the peak at 0.76 or above.
fn tonemap_pbr_neutral(color: vec3<f32>) -> vec3<f32> {
    let c = clamp(color, vec3<f32>(0.0), vec3<f32>(MAX_RADIANCE));
    let x = min(c.r, min(c.g, c.b));
    let offset = select(0.04, x - 6.25 * x * x, x < 0.08);
    let s = c - offset;
    let peak = max(s.r, max(s.g, s.b));
    let p = max(peak, NEUTRAL_START);
    let d = 1.0 - NEUTRAL_START;
    let new_peak = 1.0 - d * d / (p + d - NEUTRAL_START);
    let g = 1.0 - 1.0 / (NEUTRAL_DESATURATION * (p - new_peak) + 1.0);
    let compressed = mix(s * (new_peak / p), vec3<f32>(new_peak), g);
    return select(compressed, s, peak < NEUTRAL_START);
}
