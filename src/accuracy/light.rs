use glam::Vec3;

use super::diffuse::lambert_bounded;
use super::specular::{blinn_phong_bounded, phong_bounded};
use super::{BVec3, Bounded, sum};
use crate::Material;
use crate::variant::NumericRange;

/// `shade_from(material, a, d, s, n, l, v)`: Lambert, the lobe (dropped where `diff == 0`, which
/// may go either way where the cosine is within its error of 0, unless n or l is exactly 0), the intensity products, and
/// per channel a three-term sum in any order (γ(2)). The directions are taken as given.
// The WGSL function's arguments in its order, then the numeric path.
#[allow(clippy::too_many_arguments)]
pub fn shade_from(
    material: &Material,
    light_ambient: Vec3,
    light_diffuse: Vec3,
    light_specular: Vec3,
    normal: Vec3,
    light_dir: Vec3,
    view_dir: Vec3,
    range: NumericRange,
) -> BVec3 {
    let intensities = [light_ambient, light_diffuse, light_specular].map(BVec3::input);
    shade_from_bounded(
        false,
        material,
        intensities,
        BVec3::input(normal),
        BVec3::input(light_dir),
        BVec3::input(view_dir),
        range,
    )
}

/// [`shade_from`] for computed directions and intensities given as (ambient, diffuse,
/// specular); `blinn` picks Blinn-Phong's lobe (`CANDELA_BLINN_PHONG`). Terms a variant leaves
/// out are passed as a material with that colour zero.
pub(crate) fn shade_from_bounded(
    blinn: bool,
    material: &Material,
    [ambient, diffuse, specular]: [BVec3; 3],
    normal: BVec3,
    light_dir: BVec3,
    view_dir: BVec3,
    range: NumericRange,
) -> BVec3 {
    let colour = |v: [f32; 3]| BVec3::input(Vec3::from(v));
    let cosine = normal.dot(light_dir);
    let diff = lambert_bounded(normal, light_dir);
    let lobe = || {
        if blinn {
            blinn_phong_bounded(normal, light_dir, view_dir, material.shininess, range)
        } else {
            phong_bounded(normal, light_dir, view_dir, material.shininess)
        }
    };
    let spec = if cosine.value > 0.0 {
        lobe()
    } else {
        Bounded::exact(0.0)
    };
    // A dot product with an exactly zero vector (a normalize's fallback) is exactly 0: then
    // diff > 0 is certainly false, whatever the flush allowance of the cosine's bound says.
    let zero = |v: &BVec3| v.0.iter().all(|c| c.value == 0.0 && c.error == 0.0);
    let certain = zero(&normal) || zero(&light_dir);
    let spec = if cosine.sign_uncertain() && !certain {
        spec.with_error(lobe().hi().abs())
    } else {
        spec
    };
    let a = ambient.zip(colour(material.ambient), |x, y| x * y);
    let d = diffuse.zip(colour(material.diffuse).scale(diff), |x, y| x * y);
    let s = specular.zip(colour(material.specular).scale(spec), |x, y| x * y);
    BVec3(std::array::from_fn(|i| sum(&[a.0[i], d.0[i], s.0[i]])))
}
