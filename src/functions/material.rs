//! `candela::material` (`wgsl/material.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
use glam::DVec3;

/// Twin of the WGSL `candela::material::Material`, in f64. See [`crate::Material`] for the
/// uniform-buffer form and the meaning of each member.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Colour reflected under ambient light.
    pub ambient: DVec3,
    /// Colour reflected under diffuse light.
    pub diffuse: DVec3,
    /// Colour of the specular highlight.
    pub specular: DVec3,
    /// The specular exponent itself.
    pub shininess: f64,
}

/// Twin of the WGSL `candela::material::Light`, in f64. See [`crate::Light`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    /// World-space position.
    pub position: DVec3,
    /// Ambient intensity.
    pub ambient: DVec3,
    /// Diffuse intensity.
    pub diffuse: DVec3,
    /// Specular intensity.
    pub specular: DVec3,
}

}
