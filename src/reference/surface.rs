use std::f64::consts::{PI, TAU};

use glam::{DVec2, DVec3};

use super::{MIN_NORMAL, frexp_scale, normalize_or, normalize_or_zero};

/// `x - 2 pi k`, `k = round(x / 2 pi)`: the same angle in [-pi, pi].
/// Twin of `candela::surface::wrap_angle` (which also clamps to the f32 just below pi).
pub fn wrap_angle(x: f64) -> f64 {
    (x - TAU * (x / TAU).round()).clamp(-PI, PI)
}

/// `(x, y, cos(2r) cos(2t) - sin(2r) sin(2t))` with `r = |p|` and `phase = (cos 2t, sin 2t)`:
/// the lecture's `(x, y, cos(2r + 2t))`. Twin of `candela::surface::ripple`.
pub fn ripple(p: DVec2, phase: DVec2) -> DVec3 {
    let r = p.length();
    let z = (2.0 * r).cos() * phase.x - (2.0 * r).sin() * phase.y;
    p.extend(z)
}

/// The unit normal of [`ripple`], `normalize(-dz/dx, -dz/dy, 1)` with
/// `grad z = -2 sin(2r + 2t) p / r`, `sin(2r + 2t) = sin(2r) cos(2t) + cos(2r) sin(2t)`;
/// (0, 0, 1) at the origin (`max(|x|, |y|) < 2^-126`), where the gradient has no limit.
/// Twin of `candela::surface::ripple_normal`.
pub fn ripple_normal(p: DVec2, phase: DVec2) -> DVec3 {
    if p.abs().max_element() < MIN_NORMAL {
        return DVec3::Z;
    }
    let r = p.length();
    let sin_sum = (2.0 * r).sin() * phase.x + (2.0 * r).cos() * phase.y;
    let grad = -2.0 * sin_sum * (p / r);
    height_field_normal(grad.x, grad.y)
}

/// `normalize(-dz_dx, -dz_dy, 1)`. Twin of `candela::surface::height_field_normal`.
pub fn height_field_normal(dz_dx: f64, dz_dy: f64) -> DVec3 {
    normalize_or(DVec3::new(-dz_dx, -dz_dy, 1.0), DVec3::Z)
}

/// `normalize(du x dv)`, or zero where the tangents are parallel or zero.
/// Twin of `candela::surface::parametric_normal`.
pub fn parametric_normal(du: DVec3, dv: DVec3) -> DVec3 {
    normalize_or_zero(frexp_scale(du).cross(frexp_scale(dv)))
}
