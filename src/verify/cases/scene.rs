//! `candela::scene`: lit.

use glam::Vec3;

use super::phong::{Scene, scene_edges, scene_sample, stress_scenes};
use super::{call, flat, packed, three};
use crate::gpu::ArgType;
use crate::layout::Camera;
use crate::verify::Case;
use crate::{accuracy, reference};

pub(super) fn cases() -> Vec<Case> {
    use ArgType::*;
    vec![Case {
        call: call(
            "candela::scene::lit",
            &[
                ArgType::material(),
                ArgType::light(),
                ArgType::camera(),
                Vec3,
                Vec3,
            ],
            Vec3,
        ),
        domain: "as for shade, the camera looking from a random point at the origin",
        rule: "as for shade (without defs lit is shade in world space)",
        sample: |rng, _| lit_args(&scene_sample(rng)),
        edges: || scene_edges().iter().map(lit_args).collect(),
        stress: || stress_scenes().iter().map(lit_args).collect(),
        check: |a, g, range| {
            let (m, l, camera) = (a.material(), a.light(), a.camera());
            let (world_pos, world_normal) = (a.vec3(), a.vec3());
            let twin_camera = reference::Camera {
                view_proj: glam::Mat4::from_cols_array_2d(&camera.view_proj).as_dmat4(),
                view: glam::Mat4::from_cols_array_2d(&camera.view).as_dmat4(),
                position: glam::Vec3::from(camera.position).as_dvec3(),
            };
            three(
                g,
                reference::lit(
                    m.into(),
                    l.into(),
                    twin_camera,
                    world_pos.as_dvec3(),
                    world_normal.as_dvec3(),
                ),
                accuracy::lit(&m, &l, &camera, world_pos, world_normal, range),
            )
        },
    }]
}

/// A camera at `eye` looking at the origin.
fn camera_at(eye: Vec3) -> Camera {
    let up = if eye.cross(Vec3::Y).length() > 1e-3 * eye.length() {
        Vec3::Y
    } else {
        Vec3::Z
    };
    let view = glam::camera::rh::view::look_at_mat4(eye, Vec3::ZERO, up);
    let projection = glam::camera::rh::proj::directx::perspective(0.8, 1.5, 0.1, 100.0);
    Camera::new(view, projection, eye)
}

/// lit's arguments (material, light, camera, world_pos, world_normal) for a shade scene, the
/// camera at its viewer.
fn lit_args(scene: &Scene) -> Vec<f32> {
    flat(&[
        &packed(&ArgType::material(), &scene.material),
        &packed(&ArgType::light(), &scene.light),
        &packed(&ArgType::camera(), &camera_at(scene.view)),
        &scene.frag.to_array(),
        &scene.normal.to_array(),
    ])
}
