use glam::{Mat4, Vec3, Vec4};

use super::phong::{Geometry, shade_with, terms_bounded};
use super::{BVec3, Bounded, sum};
use crate::layout::Camera;
use crate::variant::NumericRange;
use crate::{Light, Material};

/// `lit(...)` without defs: [`super::shade`] with the camera's position.
pub fn lit(
    material: &Material,
    light: &Light,
    camera: &Camera,
    world_pos: Vec3,
    world_normal: Vec3,
    range: NumericRange,
) -> BVec3 {
    shade_with(
        false,
        material,
        light,
        world_normal,
        world_pos,
        Vec3::from(camera.position),
        range,
    )
}

/// `lit(...)` under `CANDELA_VIEW_SPACE`: the light and the point through the view matrix and the
/// normal through its rotation (four- and three-term dot products), then `shade` with the viewer
/// at the origin. The value is the world-space colour: a rigid view leaves it unchanged.
pub fn lit_view_space(
    material: &Material,
    light: &Light,
    camera: &Camera,
    world_pos: Vec3,
    world_normal: Vec3,
    range: NumericRange,
) -> BVec3 {
    let view = Mat4::from_cols_array_2d(&camera.view);
    let columns = [view.x_axis, view.y_axis, view.z_axis, view.w_axis]
        .map(|c: Vec4| [c.x, c.y, c.z].map(Bounded::input));
    let transform = |v: Vec3, w: f32| {
        let v = [v.x, v.y, v.z, w].map(Bounded::input);
        BVec3(std::array::from_fn(|row| {
            let terms: [Bounded; 4] = std::array::from_fn(|j| columns[j][row] * v[j]);
            sum(&terms)
        }))
    };
    let geometry = Geometry {
        light_pos: transform(Vec3::from(light.position), 1.0),
        normal: transform(world_normal, 0.0),
        frag_pos: transform(world_pos, 1.0),
        view_pos: BVec3::exact(glam::DVec3::ZERO),
    };
    let [a, d, s] = terms_bounded(false, material, light, &geometry, range);
    let world = lit(material, light, camera, world_pos, world_normal, range);
    BVec3(std::array::from_fn(|i| {
        let bound = sum(&[a.0[i], d.0[i], s.0[i]]);
        // The view-space computation's bound, around the exact world-space colour (a rigid view
        // with f32 entries is rigid to about u; the difference is part of the bound's slack).
        Bounded::exact(world.0[i].value)
            .with_error(bound.error + (bound.value - world.0[i].value).abs())
    }))
}
