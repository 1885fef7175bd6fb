use glam::Vec3;

use super::{BVec3, Bounded};

/// `lambert(normal, light_dir) = max(dot(n, l), 0)`: the dot product's `γ(3) Σ|n_i l_i|`; the
/// max is exact and cannot increase the error.
pub fn lambert(normal: Vec3, light_dir: Vec3) -> Bounded {
    lambert_bounded(BVec3::input(normal), BVec3::input(light_dir))
}

pub(crate) fn lambert_bounded(normal: BVec3, light_dir: BVec3) -> Bounded {
    normal.dot(light_dir).max_const(0.0)
}
