use glam::DVec3;

/// Lambert's cosine law, `max(dot(n, l), 0)`. Twin of `candela::diffuse::lambert`.
pub fn lambert(normal: DVec3, light_dir: DVec3) -> f64 {
    normal.dot(light_dir).max(0.0)
}
