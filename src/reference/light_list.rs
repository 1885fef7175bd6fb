use glam::{DVec3, DVec4};

use super::light::{Lobe, shade_from_with};
use super::lights::for_variant;
use super::{
    DirectionalLight, Material, PointLight, SpotLight, directional_incidence, normalize_or_zero,
    point_incidence, spot_incidence,
};
use crate::variant::Variant;

/// `PackedLight.kind` of a directional light (`LIGHT_DIRECTIONAL` in `candela::light_list`).
pub const LIGHT_DIRECTIONAL: u32 = 0;
/// `PackedLight.kind` of a point light.
pub const LIGHT_POINT: u32 = 1;
/// `PackedLight.kind` of a spotlight.
pub const LIGHT_SPOT: u32 = 2;

/// Twin of the WGSL `candela::light_list::PackedLight`, in f64. See
/// [`crate::layout::PackedLight`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PackedLight {
    /// World-space position.
    pub position: DVec3,
    /// Where the light ends; <= 0 for nowhere.
    pub range: f64,
    /// The direction the light shines in.
    pub direction: DVec3,
    /// Cosine of the inner cone's half-angle.
    pub cos_inner: f64,
    /// `(Kc, Kl, Kq)`.
    pub attenuation: DVec3,
    /// Cosine of the outer cone's half-angle.
    pub cos_outer: f64,
    /// Ambient intensity.
    pub ambient: DVec3,
    /// [`LIGHT_DIRECTIONAL`], [`LIGHT_POINT`], [`LIGHT_SPOT`], or another value for no light.
    pub kind: u32,
    /// Diffuse intensity.
    pub diffuse: DVec3,
    /// Specular intensity.
    pub specular: DVec3,
}

impl PackedLight {
    /// The light as a spotlight (all of its members).
    pub fn spot(&self) -> SpotLight {
        SpotLight {
            position: self.position,
            range: self.range,
            direction: self.direction,
            cos_inner: self.cos_inner,
            attenuation: self.attenuation,
            cos_outer: self.cos_outer,
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
        }
    }

    /// The light as a point light.
    pub fn point(&self) -> PointLight {
        self.spot().point()
    }

    /// The light as a directional light.
    pub fn directional(&self) -> DirectionalLight {
        DirectionalLight {
            direction: self.direction,
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
        }
    }
}

/// The kind's incidence, (0, 0, 0, 0) for an unknown kind. Twin of
/// `candela::light_list::packed_incidence`.
pub fn packed_incidence(light: PackedLight, frag_pos: DVec3) -> DVec4 {
    match light.kind {
        LIGHT_DIRECTIONAL => directional_incidence(light.directional()),
        LIGHT_POINT => point_incidence(light.point(), frag_pos),
        LIGHT_SPOT => spot_incidence(light.spot(), frag_pos),
        _ => DVec4::ZERO,
    }
}

/// The incidence's strength times `shade_from` with the light's intensities. Twin of
/// `candela::light_list::packed_light` without defs.
pub fn packed_light(
    material: Material,
    light: PackedLight,
    normal: DVec3,
    frag_pos: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    packed_light_with(super::phong, material, light, normal, frag_pos, view_dir)
}

fn packed_light_with(
    lobe: Lobe,
    material: Material,
    light: PackedLight,
    normal: DVec3,
    frag_pos: DVec3,
    view_dir: DVec3,
) -> DVec3 {
    let incidence = packed_incidence(light, frag_pos);
    let intensities = [light.ambient, light.diffuse, light.specular];
    incidence.w
        * shade_from_with(
            lobe,
            material,
            intensities,
            normal,
            incidence.truncate(),
            view_dir,
        )
}

/// Twin of the buffer `candela::light_list::light_list`: its ambient light and the lights in
/// use (`min(count, lights the buffer holds)` of them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LightList {
    /// The scene's ambient light.
    pub ambient: DVec3,
    /// The lights in use.
    pub lights: Vec<PackedLight>,
}

/// `list.ambient * m.ambient` plus the contributions of lights `first..first + count`, cut to
/// the list. Twin of `candela::light_list::shade_light_range` without defs, the module's buffer
/// passed as `list`.
pub fn shade_light_range(
    material: Material,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
    first: u32,
    count: u32,
    list: &LightList,
) -> DVec3 {
    shade_light_range_for(
        &Variant::COMPLETE,
        material,
        normal,
        frag_pos,
        view_pos,
        first,
        count,
        list,
    )
}

/// `candela::light_list::shade_light_range` as composed with `variant`'s term defs.
#[allow(clippy::too_many_arguments)]
pub fn shade_light_range_for(
    variant: &Variant,
    material: Material,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
    first: u32,
    count: u32,
    list: &LightList,
) -> DVec3 {
    let (lobe, material) = for_variant(variant, material);
    let norm = normalize_or_zero(normal);
    let view_dir = normalize_or_zero(view_pos - frag_pos);
    let begin = (first as usize).min(list.lights.len());
    let end = begin + (count as usize).min(list.lights.len() - begin);
    let mut color = list.ambient * material.ambient;
    for light in &list.lights[begin..end] {
        color += packed_light_with(lobe, material, *light, norm, frag_pos, view_dir);
    }
    color
}

/// [`shade_light_range`] over the whole list. Twin of `candela::light_list::shade_light_list`
/// without defs.
pub fn shade_light_list(
    material: Material,
    normal: DVec3,
    frag_pos: DVec3,
    view_pos: DVec3,
    list: &LightList,
) -> DVec3 {
    shade_light_range(material, normal, frag_pos, view_pos, 0, u32::MAX, list)
}
