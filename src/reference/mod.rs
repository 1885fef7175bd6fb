//! The f64 twin of every public WGSL function: same names, same argument order, glam's `DVec2`,
//! `DVec3` and `DMat3` for WGSL's `vec2<f32>`, `vec3<f32>` and `mat3x3<f32>`.
//!
//! This is the truth the GPU is measured against. It is written for clarity and accuracy: the
//! formulas as the lecture states them, in f64, with the degenerate points defined the same way
//! the WGSL documents them (never by copying the WGSL's f32 shortcuts).

mod ambient;
mod attenuation;
mod color;
mod diffuse;
mod directional;
mod light;
mod light_list;
mod lights;
mod material;
mod normal;
mod phong;
mod point;
mod scene;
mod specular;
mod spot;
mod surface;
mod trig;
mod uber;
mod vector;

pub use ambient::ambient;
pub use attenuation::{
    MAX_COEFFICIENT, MAX_DISTANCE, MAX_RANGE, MIN_DENOMINATOR, attenuation, inverse_square,
    range_window,
};
pub use color::reflected;
pub use diffuse::lambert;
pub use directional::{DirectionalLight, directional_incidence, directional_light};
pub use light::shade_from;
pub use light_list::{
    LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT, LightList, PackedLight, packed_incidence,
    packed_light, shade_light_list, shade_light_range, shade_light_range_for,
};
pub use lights::{Lights, shade_lights, shade_lights_for};
pub use material::{Light, Material};
pub use normal::{full_range_scale, normal_matrix, transform_normal, world_normal};
pub use phong::{direct_light, shade, shade_blinn_phong, shade_for};
pub use point::{PointLight, point_incidence, point_light};
pub use scene::{Camera, lit};
pub use specular::{blinn_phong, phong, specular, specular_power};
pub use spot::{SpotLight, spot_cone, spot_incidence, spot_light};
pub use surface::{
    height_field_normal, parametric_normal, polar, ripple, ripple_normal,
    ripple_normal_unnormalized, wrap_angle,
};
pub use trig::{SIN_COEFFICIENTS, cosine, sin_polynomial, sine};
pub use uber::{
    UBER_AMBIENT, UBER_BLINN_PHONG, UBER_DIFFUSE, UBER_SPECULAR, shade_uber, uber_material,
};
pub(crate) use vector::power_of_two_scale;
pub use vector::{MIN_NORMAL, direction_to, frexp_scale, normalize_or, normalize_or_zero};
