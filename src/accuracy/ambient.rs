use glam::Vec3;

use super::{BVec3, Bounded};

/// `ambient(strength, light_color)`: one rounded product per channel.
pub fn ambient(strength: f32, light_color: Vec3) -> BVec3 {
    BVec3::input(light_color).scale(Bounded::input(strength))
}
