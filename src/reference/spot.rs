use glam::{DVec3, DVec4};

use super::light::{Lobe, shade_from_with};
use super::{MIN_NORMAL, Material, PointLight, normalize_or_zero, phong, point_incidence};

/// Twin of the WGSL `candela::spot::SpotLight`, in f64. See [`crate::layout::SpotLight`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpotLight {
    /// World-space position.
    pub position: DVec3,
    /// Where the light ends; <= 0 for nowhere.
    pub range: f64,
    /// The cone's axis (any length).
    pub direction: DVec3,
    /// Cosine of the inner cone's half-angle.
    pub cos_inner: f64,
    /// `(Kc, Kl, Kq)`.
    pub attenuation: DVec3,
    /// Cosine of the outer cone's half-angle.
    pub cos_outer: f64,
    /// Ambient intensity.
    pub ambient: DVec3,
    /// Diffuse intensity.
    pub diffuse: DVec3,
    /// Specular intensity.
    pub specular: DVec3,
}

impl SpotLight {
    pub(crate) fn intensities(&self) -> [DVec3; 3] {
        [self.ambient, self.diffuse, self.specular]
    }

    /// The point light with the same position, range, attenuation and intensities.
    pub fn point(&self) -> PointLight {
        PointLight {
            position: self.position,
            range: self.range,
            attenuation: self.attenuation,
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
        }
    }
}

/// `smoothstep(cos_outer, cos_inner, cos_theta)` where `cos_inner - cos_outer >= 2^-126`, else
/// the hard edge: 1 where `cos_theta >= cos_outer`, 0 elsewhere. Twin of
/// `candela::spot::spot_cone`.
pub fn spot_cone(cos_theta: f64, cos_inner: f64, cos_outer: f64) -> f64 {
    let epsilon = cos_inner - cos_outer;
    if epsilon >= MIN_NORMAL {
        let t = (cos_theta - cos_outer).clamp(0.0, epsilon) / epsilon;
        t * t * (3.0 - 2.0 * t)
    } else if cos_theta >= cos_outer {
        1.0
    } else {
        0.0
    }
}

/// The point light's incidence with its falloff times
/// `spot_cone(dot(l, normalize_or_zero(-direction)), cos_inner, cos_outer)`. Twin of
/// `candela::spot::spot_incidence`.
pub fn spot_incidence(light: SpotLight, frag_pos: DVec3) -> DVec4 {
    let incidence = point_incidence(light.point(), frag_pos);
    let light_dir = incidence.truncate();
    let cos_theta = light_dir.dot(normalize_or_zero(-light.direction));
    light_dir.extend(incidence.w * spot_cone(cos_theta, light.cos_inner, light.cos_outer))
}

/// The incidence's strength times `shade_from` with the light's intensities. Twin of
/// `candela::spot::spot_light` without defs.
pub fn spot_light(
    material: Material,
    light: SpotLight,
    normal: DVec3,
    frag_pos: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    spot_light_with(phong, material, light, normal, frag_pos, view_dir)
}

pub(crate) fn spot_light_with(
    lobe: Lobe,
    material: Material,
    light: SpotLight,
    normal: DVec3,
    frag_pos: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    let incidence = spot_incidence(light, frag_pos);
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
