#define_import_path candela::surface

#import candela::vector::{frexp_scale, normalize_or, normalize_or_zero}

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
// Below this radius sin(2r)/r comes from its Taylor series.
const SERIES_RADIUS: f32 = 0.1;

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
    return vec3<f32>(p, cos(a) * phase.x - sin(a) * phase.y);
}

// The unit normal of ripple(p, phase), oriented +z: height_field_normal of its gradient
//   dz/dx = -2 x sin(2r + 2t) / r,   dz/dy = -2 y sin(2r + 2t) / r
// The lecture's quotient is 0/0 at r = 0, so the gradient is split with angle addition:
//   grad z = -2 [cos(2t) sinc2(r) p + sin(2t) cos(2r) p / r],   sinc2(r) = sin(2r) / r
// with sinc2 from its series 2 - 4r^2/3 + 4r^4/15 - 8r^6/315 below r = 0.1 (truncation < 2e-11)
// and p / r from candela::vector (exact, 0 at p = 0).
// r = 0 is a cone tip unless sin(2t) = 0: the gradient has no limit there, and the normal at the
// origin (max(|x|, |y|) < 2^-126) is the symmetric choice (0, 0, 1).
fn ripple_normal(p: vec2<f32>, phase: vec2<f32>) -> vec3<f32> {
    let q = clamp(p, vec2<f32>(-RADIUS_CLAMP), vec2<f32>(RADIUS_CLAMP));
    let dir = normalize_or_zero(vec3<f32>(q, 0.0)).xy;
    let r = dot(q, dir);
    let a = wrap_angle(2.0 * r);
    let r2 = r * r;
    let series = 2.0 + r2 * (-4.0 / 3.0 + r2 * (4.0 / 15.0 + r2 * (-8.0 / 315.0)));
    let sinc2 = select(sin(a) / max(r, SERIES_RADIUS), series, r < SERIES_RADIUS);
    let grad = -2.0 * (phase.x * sinc2 * q + phase.y * cos(a) * dir);
    return height_field_normal(grad.x, grad.y);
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
