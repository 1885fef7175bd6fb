use glam::DVec3;

use super::normalize_or_zero;

/// `pow(saturate(cos_angle), max(shininess, 0))`, and 0 where `cos_angle <= 0`.
/// Twin of `candela::specular::specular_power`.
pub fn specular_power(cos_angle: f64, shininess: f64) -> f64 {
    let x = cos_angle.clamp(0.0, 1.0);
    if x > 0.0 {
        x.powf(shininess.max(0.0))
    } else {
        0.0
    }
}

/// Phong's term, `pow(max(dot(v, reflect(-l, n)), 0), shininess)`, with
/// `reflect(i, n) = i - 2 dot(n, i) n`. Twin of `candela::specular::phong`.
pub fn phong(normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
    let incident = -light_dir;
    let reflect_dir = incident - 2.0 * normal.dot(incident) * normal;
    specular_power(view_dir.dot(reflect_dir), shininess)
}

/// Blinn-Phong's term, `pow(max(dot(n, normalize(l + v)), 0), shininess)`; 0 where `l + v = 0`.
/// Twin of `candela::specular::blinn_phong`.
pub fn blinn_phong(normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
    let halfway = normalize_or_zero(light_dir + view_dir);
    specular_power(normal.dot(halfway), shininess)
}

/// The specular term without defs: [`phong`]. Twin of `candela::specular::specular` (which is
/// [`blinn_phong`] under `CANDELA_BLINN_PHONG`).
pub fn specular(normal: DVec3, light_dir: DVec3, view_dir: DVec3, shininess: f64) -> f64 {
    phong(normal, light_dir, view_dir, shininess)
}
