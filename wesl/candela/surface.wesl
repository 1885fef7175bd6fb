// generated from wgsl/surface.wgsl by candela::wesl::convert; do not edit (UPDATE_WESL=1 cargo test --test wesl rewrites it)

import package::vector::{MIN_NORMAL, frexp_scale, normalize_or, normalize_or_zero};
@if(CANDELA_ACCURATE_TRIG) import package::trig::{sine, cosine};

// Defs:
//   CANDELA_ACCURATE_TRIG  the ripple and its normals take sin and cos from candela::trig
//                          (within 2.6e-7 absolute) instead of the built-ins (2^-11 by WGSL)
//   CANDELA_FULL_RANGE     the full-range path of polar and parametric_normal (candela::vector)

// f32 constants of the angle reduction. 2 pi = TWO_PI_HI + TWO_PI_LO, where TWO_PI_HI has 8
// significant bits so that k * TWO_PI_HI is exact for |k| < 2^16 (Cody and Waite).
const INV_TWO_PI: f32 = 0.15915494;
const TWO_PI_HI: f32 = 6.28125;
const TWO_PI_LO: f32 = 0.0019353072;
// The largest f32 below pi: WGSL promises sin and cos only on [-pi, pi].
const PI_BELOW: f32 = 3.1415925;
// Beyond |p| = 2^24 an f32 cannot resolve the ripple's phase at all; taking the radius as 2^40
// past 2^40 (the full-range path clamps the coordinates there) keeps every intermediate finite
// without changing any result below that.
const RADIUS_CLAMP: f32 = 1099511627776.0;
// The ordinary path's clamp of parametric_normal's tangents, 2^62: each product of the cross
// product stays below 2^124, its differences finite.
const TANGENT_CLAMP: f32 = 4.611686e18;

// wrap_angle(x) = x - 2 pi k, k = round(x / (2 pi)), clamped to [-PI_BELOW, PI_BELOW]:
// the same angle, moved into the only range on which WGSL bounds the error of sin and cos
// (2^-11 absolute). Accurate to a few ULP of x; the clamp moves the result by at most 1.1e-7.
fn wrap_angle(x: f32) -> f32 {
    let k = round(x * INV_TWO_PI);
    let y = (x - k * TWO_PI_HI) - k * TWO_PI_LO;
    // clamp(y, -PI_BELOW, PI_BELOW) as comparisons and selects (see candela::vector).
    let above = select(y, -PI_BELOW, -PI_BELOW > y);
    return select(above, PI_BELOW, y > PI_BELOW);
}

// The polar form of the grid point p: its unit direction and its radius,
//   polar(p) = (p / r, r),   r = |p| = sqrt(x^2 + y^2)
// from one inverseSqrt: with d = p.p and s = inverseSqrt(max(d, 2^-126)), p / r = p s and r = d s.
// No sqrt (WGSL's sqrt is 1 / inverseSqrt, undefined at 0): (0, 0, 0) exactly at p = 0. Beyond
// 2^40 in either coordinate, where an f32 has long stopped resolving the ripple's phase (2^24),
// the result is (0, 0, 2^40), chosen by a comparison before d is read, so nothing overflows.
// Where d is not a normal f32 (|p| < 2^-63) r is still within 2^-63 of |p|, and the direction
// is shorter than 1.
// CANDELA_FULL_RANGE: q = clamp(p, -2^40, 2^40), the direction by normalize_or_zero (unit down to
// |q| = 2^-126), r = q.dir.
fn polar(p: vec2<f32>) -> vec3<f32> {
    @if(CANDELA_FULL_RANGE) let q = clamp(p, vec2<f32>(-RADIUS_CLAMP), vec2<f32>(RADIUS_CLAMP));
    @if(CANDELA_FULL_RANGE) let dir = normalize_or_zero(vec3<f32>(q, 0.0)).xy;
    @if(CANDELA_FULL_RANGE) return vec3<f32>(dir, dot(q, dir));
    @if(!CANDELA_FULL_RANGE) let inside = all(abs(p) <= vec2<f32>(RADIUS_CLAMP));
    @if(!CANDELA_FULL_RANGE) let d = dot(p, p);
    @if(!CANDELA_FULL_RANGE) let s = select(0.0, inverseSqrt(select(d, MIN_NORMAL, MIN_NORMAL > d)), inside);
    @if(!CANDELA_FULL_RANGE) return vec3<f32>(p * s, select(RADIUS_CLAMP, d * s, inside));
}

// The lecture's animated wave, a parametric surface over the grid point p = (x, y):
//   f(x, y) = (x, y, cos(2 r + 2 t)),   r = sqrt(x^2 + y^2)
//   p:     the grid point (x, y)
//   phase: the angle 2t reduced to [-pi, pi] on the CPU in f64 (candela::phase): an f32 time
//          inside the shader loses the phase by itself (8e-3 at t = 1e5 s)
// cos(2r + 2t) = cos(wrap_angle(2r + phase)): 2r is exact, the sum rounds once.
fn ripple(p: vec2<f32>, phase: f32) -> vec3<f32> {
    let a = wrap_angle(2.0 * polar(p).z + phase);
    @if(CANDELA_ACCURATE_TRIG) return vec3<f32>(p, cosine(a));
    @if(!CANDELA_ACCURATE_TRIG) return vec3<f32>(p, cos(a));
}

// The ripple's normal before normalization, oriented +z: (-dz/dx, -dz/dy, 1) of its gradient
//   dz/dx = -2 x sin(2r + 2t) / r,   dz/dy = -2 y sin(2r + 2t) / r
// p / r is the unit direction of p, so the gradient is a slope along it, with no quotient by r:
//   grad z = -2 s dir,   s = sin(2r + 2t),   dir = p / |p|
//   m = (2 s dir, 1)
// |s| <= 1, so 1 <= |m|^2 <= 5 (and a little, for sin's own error). For callers that normalize
// anyway (candela::phong::shade does): passing m saves a normalize.
// r = 0 is a cone tip unless sin(2t) = 0: the gradient has no limit there, and at the origin
// (dir = 0) m is the symmetric choice (0, 0, 1).
fn ripple_normal_unnormalized(p: vec2<f32>, phase: f32) -> vec3<f32> {
    // Not named `polar`: a local that shadows the function it calls trips some WGSL linkers
    // (wesl-js 0.7 drops the function).
    let form = polar(p);
    let a = wrap_angle(2.0 * form.z + phase);
    @if(CANDELA_ACCURATE_TRIG) let slope = sine(a);
    @if(!CANDELA_ACCURATE_TRIG) let slope = sin(a);
    return vec3<f32>(2.0 * slope * form.xy, 1.0);
}

// The ripple's point and normal together, from one polar form and one reduced angle:
//   ripple_surface(p, phase) = (m, z),   m = (2 sin(a) dir, 1),   z = cos(a),
//   a = wrap_angle(2r + phase),   (dir, r) = polar(p)
// w.xyz is ripple_normal_unnormalized(p, phase) and vec3(p, w.w) is ripple(p, phase), by the
// same expressions: a vertex or fragment stage that needs both calls this once, and pays for
// one radius, one reduction and one sine-cosine pair instead of two of each, whether or not
// its compiler would have merged the two calls.
fn ripple_surface(p: vec2<f32>, phase: f32) -> vec4<f32> {
    let form = polar(p);
    let a = wrap_angle(2.0 * form.z + phase);
    @if(CANDELA_ACCURATE_TRIG) return vec4<f32>(2.0 * sine(a) * form.xy, 1.0, cosine(a));
    @if(!CANDELA_ACCURATE_TRIG) return vec4<f32>(2.0 * sin(a) * form.xy, 1.0, cos(a));
}

// The unit normal of ripple(p, phase), oriented +z:
//   n = m / |m|,   m = ripple_normal_unnormalized(p, phase)
// 1 <= |m|^2 <= 5: a plain inverseSqrt, with neither overflow nor underflow to guard against.
fn ripple_normal(p: vec2<f32>, phase: f32) -> vec3<f32> {
    let m = ripple_normal_unnormalized(p, phase);
    return m * inverseSqrt(dot(m, m));
}

// The unit normal of a height field z = h(x, y) from its partial derivatives:
//   t1 = (1, 0, dz/dx), t2 = (0, 1, dz/dy),   n = normalize(t1 x t2) = normalize(-dz/dx, -dz/dy, 1)
// Oriented +z; finite for every finite slope (also beyond 1e19, where dot() would overflow).
fn height_field_normal(dz_dx: f32, dz_dy: f32) -> vec3<f32> {
    return normalize_or(vec3<f32>(-dz_dx, -dz_dy, 1.0), vec3<f32>(0.0, 0.0, 1.0));
}

// The unit normal of a parametric surface f(u, v) from its two tangents:
//   n(u) = (df/du x df/dv) / |df/du x df/dv|
//   du: df/du,  dv: df/dv (any lengths; the orientation follows their order)
// (0, 0, 0) where the tangents are parallel or zero: f is not an immersion there and has no
// normal.
// Ordinary path: the cross product as it is, within its bound where |du x dv| is in
// normalize_or_zero's domain (tangents from about 2^-25 to 2^30 long). CANDELA_FULL_RANGE: each
// tangent is first scaled by a power of two (exact, same direction), so the cross product neither
// overflows nor underflows for any tangents.
fn parametric_normal(du: vec3<f32>, dv: vec3<f32>) -> vec3<f32> {
    @if(CANDELA_FULL_RANGE) return normalize_or_zero(cross(frexp_scale(du), frexp_scale(dv)));
    @if(!CANDELA_FULL_RANGE) let a = clamp(du, vec3<f32>(-TANGENT_CLAMP), vec3<f32>(TANGENT_CLAMP));
    @if(!CANDELA_FULL_RANGE) let b = clamp(dv, vec3<f32>(-TANGENT_CLAMP), vec3<f32>(TANGENT_CLAMP));
    @if(!CANDELA_FULL_RANGE) return normalize_or_zero(cross(a, b));
}
