use glam::Vec3;

use super::light::shade_from_bounded;
use super::vector::normalize_zero_bounded;
use super::{BVec3, Bounded};
use crate::Material;
use crate::layout::DirectionalLight;
use crate::variant::NumericRange;

/// `directional_incidence(light)`: normalize's rule for `-direction`; the strength 1 is exact.
/// As `[x, y, z, w]`.
pub fn directional_incidence(light: &DirectionalLight, range: NumericRange) -> [Bounded; 4] {
    let (dir, w) = directional_incidence_bounded(light, range);
    [dir.0[0], dir.0[1], dir.0[2], w]
}

pub(crate) fn directional_incidence_bounded(
    light: &DirectionalLight,
    range: NumericRange,
) -> (BVec3, Bounded) {
    let direction = -BVec3::input(Vec3::from(light.direction));
    (
        normalize_zero_bounded(direction, range),
        Bounded::exact(1.0),
    )
}

/// `directional_light(material, light, n, v)`: the incidence, [`super::shade_from`] and its
/// product with the strength.
pub fn directional_light(
    material: &Material,
    light: &DirectionalLight,
    normal: Vec3,
    view_dir: Vec3,
    range: NumericRange,
) -> BVec3 {
    directional_light_bounded(
        false,
        material,
        light,
        BVec3::input(normal),
        BVec3::input(view_dir),
        range,
    )
}

pub(crate) fn directional_light_bounded(
    blinn: bool,
    material: &Material,
    light: &DirectionalLight,
    normal: BVec3,
    view_dir: BVec3,
    range: NumericRange,
) -> BVec3 {
    let (dir, w) = directional_incidence_bounded(light, range);
    let intensities =
        [light.ambient, light.diffuse, light.specular].map(|v| BVec3::input(v.into()));
    shade_from_bounded(blinn, material, intensities, normal, dir, view_dir, range).scale(w)
}
