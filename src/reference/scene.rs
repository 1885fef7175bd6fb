use glam::{DMat4, DVec3};

use super::{Light, Material, shade};

/// Twin of the WGSL `candela::scene::Camera`, in f64.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// `projection * view`.
    pub view_proj: DMat4,
    /// The view matrix.
    pub view: DMat4,
    /// The camera's world-space position.
    pub position: DVec3,
}

/// `shade(material, light, world_normal, world_pos, camera.position)`: the lit colour in world
/// space. Twin of `candela::scene::lit` (which under `CANDELA_VIEW_SPACE` computes the same colour
/// in view space).
pub fn lit(
    material: Material,
    light: Light,
    camera: Camera,
    world_pos: DVec3,
    world_normal: DVec3,
) -> DVec3 {
    shade(material, light, world_normal, world_pos, camera.position)
}
