use glam::{DVec3, DVec4};

use super::light::{Lobe, shade_from_with};
use super::{Material, attenuation, normalize_or_zero, phong, range_window};

/// Twin of the WGSL `candela::point::PointLight`, in f64. See [`crate::layout::PointLight`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointLight {
    /// World-space position.
    pub position: DVec3,
    /// Where the light ends; <= 0 for nowhere.
    pub range: f64,
    /// `(Kc, Kl, Kq)`.
    pub attenuation: DVec3,
    /// Ambient intensity.
    pub ambient: DVec3,
    /// Diffuse intensity.
    pub diffuse: DVec3,
    /// Specular intensity.
    pub specular: DVec3,
}

impl PointLight {
    pub(crate) fn intensities(&self) -> [DVec3; 3] {
        [self.ambient, self.diffuse, self.specular]
    }
}

/// `(normalize_or_zero(p - frag), attenuation(k, d) * range_window(d, range))` with
/// `d = |p - frag|`. Twin of `candela::point::point_incidence`.
pub fn point_incidence(light: PointLight, frag_pos: DVec3) -> DVec4 {
    let to_light = light.position - frag_pos;
    let d = to_light.length();
    let falloff = attenuation(light.attenuation, d) * range_window(d, light.range);
    normalize_or_zero(to_light).extend(falloff)
}

/// The falloff times `shade_from` with the light's intensities. Twin of
/// `candela::point::point_light` without defs.
pub fn point_light(
    material: Material,
    light: PointLight,
    normal: DVec3,
    frag_pos: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    point_light_with(phong, material, light, normal, frag_pos, view_dir)
}

pub(crate) fn point_light_with(
    lobe: Lobe,
    material: Material,
    light: PointLight,
    normal: DVec3,
    frag_pos: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    let incidence = point_incidence(light, frag_pos);
    incidence.w
        * shade_from_with(
            lobe,
            material,
            light.intensities(),
            normal,
            incidence.truncate(),
            view_dir,
        )
}
