//! `candela::scene` (`wgsl/scene.wgsl`) on the Rust side: the f64 twin of each of its functions
//! ([`twin`]), the error bound WGSL's rules give it ([`bound`]) and its GPU cases.

pub mod twin {
    pub use crate::layout::DCamera;
    use glam::DVec3;

    use crate::reference::{DLight, DMaterial, shade};

    /// `shade(material, light, world_normal, world_pos, camera.position)`: the lit colour in world
    /// space. Twin of `candela::scene::lit` (which under `CANDELA_VIEW_SPACE` computes the same colour
    /// in view space).
    pub fn lit(
        material: DMaterial,
        light: DLight,
        camera: DCamera,
        world_pos: DVec3,
        world_normal: DVec3,
    ) -> DVec3 {
        shade(material, light, world_normal, world_pos, camera.position)
    }
}

pub mod bound {
    use glam::{Vec3, Vec4};

    use crate::accuracy::{BVec3, Bounded, sum};
    use crate::defs::NumericRange;
    use crate::functions::phong::bound::{Geometry, shade_lobe, terms_bounded};
    use crate::layout::Camera;
    use crate::{Light, Material};

    /// `lit(...)` without defs: [`crate::accuracy::shade`] with the camera's position.
    pub fn lit(
        material: &Material,
        light: &Light,
        camera: &Camera,
        world_pos: Vec3,
        world_normal: Vec3,
        range: NumericRange,
    ) -> BVec3 {
        shade_lobe(
            crate::defs::Lobe::Phong,
            material,
            light,
            world_normal,
            world_pos,
            camera.position,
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
        let view = camera.view;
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
            light_pos: transform(light.position, 1.0),
            normal: transform(world_normal, 0.0),
            frag_pos: transform(world_pos, 1.0),
            view_pos: BVec3::exact(glam::DVec3::ZERO),
        };
        let [a, d, s] = terms_bounded(crate::defs::Lobe::Phong, material, light, &geometry, range);
        let world = lit(material, light, camera, world_pos, world_normal, range);
        BVec3(std::array::from_fn(|i| {
            let bound = sum(&[a.0[i], d.0[i], s.0[i]]);
            // The view-space computation's bound, around the exact world-space colour (a rigid view
            // with f32 entries is rigid to about u; the difference is part of the bound's slack).
            Bounded::exact(world.0[i].value)
                .with_error(bound.error + (bound.value - world.0[i].value).abs())
        }))
    }
}

#[cfg(feature = "gpu")]
pub(crate) mod cases {
    //! `candela::scene`: lit.

    use glam::Vec3;

    use crate::functions::phong::cases::{Scene, scene_edges, scene_sample, stress_scenes};
    use crate::layout::Camera;
    use crate::verify::cases::three;
    use crate::verify::{Case, Declaration};
    use crate::{Light, Material};
    use crate::{accuracy, reference};

    pub(crate) fn cases() -> Vec<Case> {
        vec![
            Declaration {
                function: "candela::scene::lit",
                domain: "as for shade, the camera looking from a random point at the origin",
                rule: "as for shade (without defs lit is shade in world space)",
                sample: |rng, _| lit_args(&scene_sample(rng)),
                edges: || scene_edges().iter().map(lit_args).collect(),
                stress: || stress_scenes().iter().map(lit_args).collect(),
                check: |(m, l, camera, world_pos, world_normal), g, range| {
                    let twin_camera = reference::DCamera::from(camera);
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
            }
            .case(),
        ]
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
    fn lit_args(scene: &Scene) -> (Material, Light, Camera, Vec3, Vec3) {
        (
            scene.material,
            scene.light,
            camera_at(scene.view),
            scene.frag,
            scene.normal,
        )
    }
}
