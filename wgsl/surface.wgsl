#define_import_path candela::surface

#import candela::vector::{frexp_scale, normalize_or, normalize_or_zero}
#ifdef CANDELA_ACCURATE_TRIG
#import candela::trig::{sine, cosine}
#endif // CANDELA_ACCURATE_TRIG

// Defs:
//   CANDELA_ACCURATE_TRIG  ripple and ripple_normal take sin and cos from candela::trig (within
//                          2.6e-7 absolute) instead of the built-ins (2^-11 by WGSL's rules)

// f32 constants of the angle reduction. 2 pi = TWO_PI_HI + TWO_PI_LO, where TWO_PI_HI has 8
// significant bits so that k * TWO_PI_HI is exact for |k| < 2^16 (Cody and Waite).
const INV_TWO_PI: f32 = 0.15915494;
const TWO_PI_HI: f32 = 6.28125;
const TWO_PI_LO: f32 = 0.0019353072;
// The largest f32 below pi: WGSL promises sin and cos only on [-pi, pi].
const PI_BELOW: f32 = 3.1415925;
// Beyond |p| = 2^24 an f32 cannot resolve the ripple's phase at all; clamping the coordinates used
// for the radius at 2^40 keeps every intermediate finite without changing any result below that.
const RADIUS_CLAMP: f32 = 1099511627776.0;

// wrap_angle(x) = x - 2 pi k, k = round(x / (2 pi)), clamped to [-PI_BELOW, PI_BELOW]:
// the same angle, moved into the only range on which WGSL bounds the error of sin and cos
// (2^-11 absolute). Accurate to a few ULP of x; the clamp moves the result by at most 1.1e-7.
fn wrap_angle(x: f32) -> f32 {
    let k = round(x * INV_TWO_PI);
    let y = (x - k * TWO_PI_HI) - k * TWO_PI_LO;
    return clamp(y, -PI_BELOW, PI_BELOW);
}

// The lecture's animated wave, a parametric surface over the grid point p = (x, y):
//   f(x, y) = (x, y, cos(2 r + 2 t)),   r = sqrt(x^2 + y^2)
//   p:     the grid point (x, y)
//   phase: (cos 2t, sin 2t), computed on the CPU in f64 (candela::phase): an f32 time inside the
//          shader loses the phase by itself (8e-3 at t = 1e5 s)
// With angle addition, cos(2r + 2t) = cos(2r) cos(2t) - sin(2r) sin(2t).
// r = q . (q / |q|): no sqrt (WGSL's sqrt is 1 / inverseSqrt, undefined at 0), exactly 0 at p = 0.
fn ripple(p: vec2<f32>, phase: vec2<f32>) -> vec3<f32> {
    let q = clamp(p, vec2<f32>(-RADIUS_CLAMP), vec2<f32>(RADIUS_CLAMP));
    let r = dot(q, normalize_or_zero(vec3<f32>(q, 0.0)).xy);
    let a = wrap_angle(2.0 * r);
#ifdef CANDELA_ACCURATE_TRIG
    return vec3<f32>(p, cosine(a) * phase.x - sine(a) * phase.y);
#else
    return vec3<f32>(p, cos(a) * phase.x - sin(a) * phase.y);
#endif // CANDELA_ACCURATE_TRIG
}

// The unit normal of ripple(p, phase), oriented +z: normalize(-dz/dx, -dz/dy, 1) of its gradient
//   dz/dx = -2 x sin(2r + 2t) / r,   dz/dy = -2 y sin(2r + 2t) / r
// p / r is the unit direction of p, so the gradient is a slope along it, with no quotient by r:
//   grad z = -2 s dir,   s = sin(2r + 2t) = sin(2r) cos(2t) + cos(2r) sin(2t),   dir = p / |p|
//   n = m / |m|,   m = (2 s dir, 1)
// |s| <= 1 for a unit phase, so 1 <= |m|^2 <= 5 (and a little, for sin's own error): a plain
// inverseSqrt, with neither overflow nor underflow to guard against.
// r = 0 is a cone tip unless sin(2t) = 0: the gradient has no limit there, and the normal at the
// origin (max(|x|, |y|) < 2^-126, where dir = 0) is the symmetric choice (0, 0, 1).
fn ripple_normal(p: vec2<f32>, phase: vec2<f32>) -> vec3<f32> {
    let q = clamp(p, vec2<f32>(-RADIUS_CLAMP), vec2<f32>(RADIUS_CLAMP));
    let dir = normalize_or_zero(vec3<f32>(q, 0.0)).xy;
    let a = wrap_angle(2.0 * dot(q, dir));
#ifdef CANDELA_ACCURATE_TRIG
    let slope = sine(a) * phase.x + cosine(a) * phase.y;
#else
    let slope = sin(a) * phase.x + cos(a) * phase.y;
#endif // CANDELA_ACCURATE_TRIG
    let m = vec3<f32>(2.0 * slope * dir, 1.0);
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
// Each tangent is first scaled by a power of two (exact, same direction) so the cross product
// neither overflows nor underflows. (0, 0, 0) where the tangents are parallel or zero: f is not an
// immersion there and has no normal.
fn parametric_normal(du: vec3<f32>, dv: vec3<f32>) -> vec3<f32> {
    return normalize_or_zero(cross(frexp_scale(du), frexp_scale(dv)));
}
