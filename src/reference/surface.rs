use std::f64::consts::{PI, TAU};

use glam::{DVec2, DVec3};

use super::{MIN_NORMAL, frexp_scale, normalize_or, normalize_or_zero};

/// `x - 2 pi k`, `k = round(x / 2 pi)`: the same angle in [-pi, pi].
/// Twin of `candela::surface::wrap_angle` (which also clamps to the f32 just below pi).
pub fn wrap_angle(x: f64) -> f64 {
    (x - TAU * (x / TAU).round()).clamp(-PI, PI)
}

/// `(p / |p|, |p|)`, the unit direction and the radius of the grid point; the direction is 0 at
/// the origin (`max(|x|, |y|) < 2^-126`, where it is not reliably available in f32).
/// Twin of `candela::surface::polar`.
pub fn polar(p: DVec2) -> DVec3 {
    let r = p.length();
    if p.abs().max_element() < MIN_NORMAL {
        return DVec3::new(0.0, 0.0, r);
    }
    (p / r).extend(r)
}

/// `(x, y, cos(2r + phase))` with `r = |p|` and `phase` the angle 2t: the lecture's
/// `(x, y, cos(2r + 2t))`. Twin of `candela::surface::ripple`.
pub fn ripple(p: DVec2, phase: f64) -> DVec3 {
    p.extend((2.0 * p.length() + phase).cos())
}

/// `(-dz/dx, -dz/dy, 1) = (2 sin(2r + 2t) p / r, 1)`, the normal of [`ripple`] before
/// normalization; (0, 0, 1) at the origin (`max(|x|, |y|) < 2^-126`), where the gradient has no
/// limit. Twin of `candela::surface::ripple_normal_unnormalized`.
pub fn ripple_normal_unnormalized(p: DVec2, phase: f64) -> DVec3 {
    if p.abs().max_element() < MIN_NORMAL {
        return DVec3::Z;
    }
    let r = p.length();
    (2.0 * (2.0 * r + phase).sin() * (p / r)).extend(1.0)
}

/// The unit normal of [`ripple`], `normalize(-dz/dx, -dz/dy, 1)`; (0, 0, 1) at the origin.
/// Twin of `candela::surface::ripple_normal`.
pub fn ripple_normal(p: DVec2, phase: f64) -> DVec3 {
    ripple_normal_unnormalized(p, phase).normalize()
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
