use glam::DVec3;

/// `ambientStrength * lightColor`. Twin of `candela::ambient::ambient`.
pub fn ambient(strength: f64, light_color: DVec3) -> DVec3 {
    strength * light_color
}
