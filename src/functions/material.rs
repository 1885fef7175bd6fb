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

    /// Conversions between the uniform layouts (f32, [`crate::layout`]) and these twins (f64):
    /// exact one way, rounding each member to the nearest f32 the other.
    mod from_layout {
        use crate::layout::*;
        use crate::layout::{to_f32, to_f64};
        use crate::reference;

        impl From<Material> for reference::Material {
            fn from(m: Material) -> Self {
                Self {
                    ambient: to_f64(m.ambient),
                    diffuse: to_f64(m.diffuse),
                    specular: to_f64(m.specular),
                    shininess: f64::from(m.shininess),
                }
            }
        }

        impl From<reference::Material> for Material {
            /// Rounds each member to the nearest f32.
            fn from(m: reference::Material) -> Self {
                Self {
                    ambient: to_f32(m.ambient),
                    diffuse: to_f32(m.diffuse),
                    specular: to_f32(m.specular),
                    shininess: m.shininess as f32,
                    ..Self::default()
                }
            }
        }

        impl From<Light> for reference::Light {
            fn from(l: Light) -> Self {
                Self {
                    position: to_f64(l.position),
                    ambient: to_f64(l.ambient),
                    diffuse: to_f64(l.diffuse),
                    specular: to_f64(l.specular),
                }
            }
        }

        impl From<reference::Light> for Light {
            /// Rounds each member to the nearest f32.
            fn from(l: reference::Light) -> Self {
                Self {
                    position: to_f32(l.position),
                    ambient: to_f32(l.ambient),
                    diffuse: to_f32(l.diffuse),
                    specular: to_f32(l.specular),
                    ..Self::default()
                }
            }
        }
    }
}
