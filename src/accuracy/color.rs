use glam::Vec3;

use super::BVec3;

/// `reflected(light, surface)`: one rounded product per channel.
pub fn reflected(light: Vec3, surface: Vec3) -> BVec3 {
    BVec3::input(light).zip(BVec3::input(surface), |a, b| a * b)
}
