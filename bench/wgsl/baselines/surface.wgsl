#define_import_path baselines::surface

#import candela::surface::{ripple, height_field_normal}

// The ripple's normal from finite differences of its height, the way a shader gets it without
// the analytic derivative; timed and measured against candela::surface::ripple_normal by the
// benchmarks, which pick each one's best step on the adapter they run on.

// Forward differences:
//   dz/dx ~ (z(x + h, y) - z(x, y)) / h, and the same in y
//   error ~ h |z''| / 2 + 2 e / h, e the error of one height (f32 rounding of the angle, and
//   the sin/cos error)
// p: the surface point; phase: the angle 2t reduced to [-pi, pi]; h: the step, in the surface's units.
fn ripple_normal_forward(p: vec2<f32>, phase: f32, h: f32) -> vec3<f32> {
    let z = ripple(p, phase).z;
    let dx = (ripple(p + vec2<f32>(h, 0.0), phase).z - z) / h;
    let dy = (ripple(p + vec2<f32>(0.0, h), phase).z - z) / h;
    return height_field_normal(dx, dy);
}

// Central differences:
//   dz/dx ~ (z(x + h, y) - z(x - h, y)) / 2h, and the same in y
//   error ~ h^2 |z'''| / 6 + e / h
// Arguments as for ripple_normal_forward. Four heights instead of three.
fn ripple_normal_central(p: vec2<f32>, phase: f32, h: f32) -> vec3<f32> {
    let dx = ripple(p + vec2<f32>(h, 0.0), phase).z - ripple(p - vec2<f32>(h, 0.0), phase).z;
    let dy = ripple(p + vec2<f32>(0.0, h), phase).z - ripple(p - vec2<f32>(0.0, h), phase).z;
    return height_field_normal(dx / (2.0 * h), dy / (2.0 * h));
}
