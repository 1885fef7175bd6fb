//! The lecture's scenes, as data a [`super::Renderer`] draws and the tests probe (the scenes lit
//! by light sources are in [`super::light_scenes`]).

use glam::{DVec3, Mat4, Vec3};

use super::camera::OrbitCamera;
use candela::layout::PbrMaterial;
use candela::lights::SceneLights;
use candela::variant::{Lobe, NormalTransform, Pipeline, SceneData, Shading, Variant};
use candela::{Light, Material, material_table, stages};

/// Which mesh an object draws (the renderer keeps one GPU copy of each).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeshKind {
    /// The lecture's 36-vertex cube.
    Cube,
    /// A UV sphere with this many rings and segments.
    Sphere(u32, u32),
    /// The lecture's n x n grid over [-5, 5]^2, for the surface pipeline.
    Grid(u32),
}

impl MeshKind {
    /// The mesh itself.
    pub fn build(self) -> super::mesh::Mesh {
        match self {
            MeshKind::Cube => super::mesh::cube(),
            MeshKind::Sphere(r, s) => super::mesh::sphere(r, s),
            MeshKind::Grid(n) => super::mesh::grid(n),
        }
    }
}

/// What lights an object.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Lighting {
    /// The scene's one light ([`Scene::light`]), by the object's pipeline shader.
    Lecture,
    /// The scene's light sources ([`Scene::sources`]), by the light pipeline
    /// (`wgsl/pipelines/lights.wgsl`) on the object's geometry (a mesh for [`Pipeline::Lit`],
    /// the ripple for [`Pipeline::Surface`]), read as the variant's [`Variant::lights`] says.
    /// A lamp is never lit.
    Sources,
}

/// One drawn object.
#[derive(Clone, Debug, PartialEq)]
pub struct Object {
    /// Its mesh.
    pub mesh: MeshKind,
    /// Its pipeline shader, or with [`Lighting::Sources`] the geometry the light pipeline draws.
    pub pipeline: Pipeline,
    /// What lights it.
    pub lighting: Lighting,
    /// What its shader computes.
    pub variant: Variant,
    /// Its material.
    pub material: Material,
    /// Its model matrix.
    pub model: Mat4,
    /// A label for the viewer's overlay.
    pub label: Option<String>,
    /// Its physically based material, if it is shaded physically: the light pipeline then draws
    /// it under `CANDELA_PBR` and `material` is not read (only [`Lighting::Sources`] shades
    /// physically).
    pub pbr: Option<PbrMaterial>,
}

impl Object {
    /// Whether the light pipeline draws it: lit by the scene's sources, and not a lamp.
    pub fn lit_by_sources(&self) -> bool {
        self.lighting == Lighting::Sources && self.pipeline != Pipeline::Lamp
    }

    /// The variant its shader is composed for: [`Variant::canonical`] for its pipeline, or for
    /// the light pipeline [`Variant::canonical_lights_with`] its geometry.
    pub fn drawn_variant(&self) -> Variant {
        if self.lit_by_sources() {
            Variant {
                pbr: self.pbr.is_some(),
                ..self.variant
            }
            .canonical_lights_with(self.pipeline)
        } else {
            self.variant.canonical(self.pipeline)
        }
    }

    /// The name of the shader variant it is drawn with, such as
    /// `lit.ambient+diffuse+phong.per_fragment.cofactor` or
    /// `lights.1_directional+1_point.ambient+diffuse+phong.rigid`; the light pipeline on the
    /// surface adds `.surface.animated` (or `.surface.static`).
    pub fn shader_name(&self) -> String {
        if !self.lit_by_sources() {
            return self.variant.name(self.pipeline);
        }
        let v = self.drawn_variant();
        match self.pipeline {
            Pipeline::Surface if v.animated => format!("{}.surface.animated", v.light_name()),
            Pipeline::Surface => format!("{}.surface.static", v.light_name()),
            _ => v.light_name(),
        }
    }
}

/// A frame's worth of scene: camera, lights, objects, background, and the wave's phase.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    /// The camera.
    pub camera: OrbitCamera,
    /// The one light of the lecture's pipelines ([`Lighting::Lecture`]).
    pub light: Light,
    /// The light sources of objects lit by [`Lighting::Sources`], if the scene has any.
    pub sources: Option<SceneLights>,
    /// What is drawn.
    pub objects: Vec<Object>,
    /// The clear colour, linear RGBA.
    pub clear: [f64; 4],
    /// The surface's phase, the angle 2t reduced to [-pi, pi] ([`candela::phase`]).
    pub phase: f32,
}

/// The lecture's background, `glClearColor(0.1, 0.1, 0.1, 1.0)`.
pub const CLEAR: [f64; 4] = [0.1, 0.1, 0.1, 1.0];

pub(super) fn lamp(position: Vec3) -> Object {
    Object {
        mesh: MeshKind::Cube,
        pipeline: Pipeline::Lamp,
        lighting: Lighting::Lecture,
        variant: Variant::COMPLETE,
        material: Material::default(),
        model: Mat4::from_translation(position) * Mat4::from_scale(Vec3::splat(0.2)),
        label: Some("lamp".into()),
        pbr: None,
    }
}

fn lit(mesh: MeshKind, variant: Variant, material: Material, model: Mat4, label: &str) -> Object {
    Object {
        mesh,
        pipeline: Pipeline::Lit,
        lighting: Lighting::Lecture,
        variant,
        material,
        model,
        label: Some(label.into()),
        pbr: None,
    }
}

/// The variant each lit object needs, derived from its data (`base` supplies the shading rate
/// and the lobe).
fn needs(base: Variant, material: &Material, light: &Light, model: &Mat4) -> Variant {
    Variant::for_scene(
        base,
        &SceneData {
            materials: std::slice::from_ref(material),
            lights: std::slice::from_ref(light),
            models: std::slice::from_ref(model),
            animated: false,
            ..SceneData::default()
        },
    )
}

fn default_camera() -> OrbitCamera {
    OrbitCamera::looking_at(Vec3::new(-1.6, 1.8, 4.6), Vec3::new(0.5, 0.45, 0.8))
}

/// The lecture's set: the lit cube at the origin and the lamp at the light, from the default camera.
fn cube_and_lamp(variant: Variant, material: Material, light: Light) -> Scene {
    scene(
        light,
        vec![
            lit(MeshKind::Cube, variant, material, Mat4::IDENTITY, "coral"),
            lamp(light.position),
        ],
        default_camera(),
    )
}

fn scene(light: Light, objects: Vec<Object>, camera: OrbitCamera) -> Scene {
    Scene {
        camera,
        light,
        sources: None,
        objects,
        clear: CLEAR,
        phase: candela::phase(0.0),
    }
}

/// A Lighting Scene: the coral cube in white light (`lightColor * objectColor`) and the lamp at
/// (1.2, 1, 2), scaled 0.2, drawn with its own white shader from the same vertex buffer.
pub fn colors() -> Scene {
    let stage = stages::colors(stages::CORAL, DVec3::ONE);
    let (material, light) = stage.gpu();
    let model = Mat4::IDENTITY;
    let variant = needs(Variant::COMPLETE, &material, &light, &model);
    cube_and_lamp(variant, material, light)
}

/// The parameters of [`basic_lighting`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BasicLighting {
    /// The ambient term.
    pub ambient: bool,
    /// The diffuse term.
    pub diffuse: bool,
    /// The specular term.
    pub specular: bool,
    /// The exponent (the lecture shows 2, 4, 16, 32, 64, 128).
    pub shininess: f64,
    /// `ambientStrength`, 0.1 in the lecture.
    pub ambient_strength: f64,
    /// `specularStrength`, 0.5 in the lecture.
    pub specular_strength: f64,
}

impl Default for BasicLighting {
    fn default() -> Self {
        Self {
            ambient: true,
            diffuse: true,
            specular: true,
            shininess: stages::BASIC_SHININESS,
            ambient_strength: stages::AMBIENT_STRENGTH,
            specular_strength: stages::SPECULAR_STRENGTH,
        }
    }
}

/// Basic Lighting: the coral cube with ambient, diffuse and specular switched on and off and the
/// shininess and strengths adjustable.
pub fn basic_lighting(p: &BasicLighting) -> Scene {
    let mut stage = stages::basic_lighting(stages::CORAL, DVec3::ONE, stages::LIGHT_POS);
    stage.material.shininess = p.shininess;
    stage.light.ambient = DVec3::splat(p.ambient_strength);
    stage.light.specular = DVec3::splat(p.specular_strength);
    let (material, light) = stage.gpu();
    let base = Variant {
        ambient: p.ambient,
        diffuse: p.diffuse,
        specular: p.specular.then_some(Lobe::Phong),
        ..Variant::COMPLETE
    };
    let model = Mat4::IDENTITY;
    let variant = needs(base, &material, &light, &model);
    cube_and_lamp(variant, material, light)
}

/// The lecture's Light Properties light at the lamp's position.
fn white_light() -> Light {
    stages::light_properties(material_table::GOLD.material, stages::LIGHT_POS)
        .gpu()
        .1
}

/// The normal matrix: the same non-uniformly scaled sphere lit without the normal matrix (left:
/// `M n`, which tilts the normals) and with it (right: `(M^-1)^T n`).
pub fn normal_matrix() -> Scene {
    let material = Material::from(
        stages::materials_full_intensity(material_table::WHITE_PLASTIC.material, stages::LIGHT_POS)
            .material,
    );
    let light = white_light();
    let stretch = Mat4::from_scale(Vec3::new(1.6, 0.5, 1.0));
    let left = Mat4::from_translation(Vec3::new(-0.9, 0.0, 0.0)) * stretch;
    let right = Mat4::from_translation(Vec3::new(0.9, 0.0, 0.0)) * stretch;
    let without = Variant {
        normals: NormalTransform::Rigid,
        ..Variant::COMPLETE
    };
    let with = Variant {
        normals: NormalTransform::CpuMatrix,
        ..Variant::COMPLETE
    };
    scene(
        light,
        vec![
            lit(
                MeshKind::Sphere(32, 64),
                without,
                material,
                left,
                "without the normal matrix",
            ),
            lit(
                MeshKind::Sphere(32, 64),
                with,
                material,
                right,
                "with the normal matrix",
            ),
            lamp(light.position),
        ],
        OrbitCamera::looking_at(Vec3::new(0.0, 0.6, 3.6), Vec3::ZERO),
    )
}

/// Gouraud against Phong shading: a coarse and a fine sphere (rows), each lit per vertex (left)
/// and per fragment (right). The coarse mesh's highlight falls between its vertices, where
/// Gouraud shading cannot show it.
pub fn gouraud_vs_phong() -> Scene {
    let material = coral_material();
    let light = Light::new(
        Vec3::new(0.6, 1.5, 3.0),
        Vec3::splat(0.1),
        Vec3::splat(0.8),
        Vec3::ONE,
    );
    let mut objects = Vec::new();
    for (row, (mesh, name)) in [
        (MeshKind::Sphere(6, 8), "coarse"),
        (MeshKind::Sphere(48, 96), "fine"),
    ]
    .into_iter()
    .enumerate()
    {
        for (col, shading) in [Shading::PerVertex, Shading::PerFragment]
            .into_iter()
            .enumerate()
        {
            let model = Mat4::from_translation(Vec3::new(
                -0.6 + 1.2 * col as f32,
                0.6 - 1.2 * row as f32,
                0.0,
            ));
            let base = Variant {
                shading,
                ..Variant::COMPLETE
            };
            let variant = needs(base, &material, &light, &model);
            let label = format!(
                "{name}, {}",
                if shading == Shading::PerVertex {
                    "Gouraud"
                } else {
                    "Phong"
                }
            );
            objects.push(lit(mesh, variant, material, model, &label));
        }
    }
    scene(
        light,
        objects,
        OrbitCamera::looking_at(Vec3::new(0.0, 0.0, 3.4), Vec3::ZERO),
    )
}

/// The 24 materials of the table as spheres, six by four, under a white light (teapots.c's look:
/// ambient 0.2, diffuse 1, specular 1), with Blinn-Phong (the table's exponents are GL's) or
/// Phong.
pub fn materials(blinn: bool) -> Scene {
    let light = Light::new(
        Vec3::new(2.0, 3.0, 6.0),
        Vec3::splat(0.2),
        Vec3::ONE,
        Vec3::ONE,
    );
    let lobe = if blinn { Lobe::BlinnPhong } else { Lobe::Phong };
    let objects = material_table::TABLE
        .iter()
        .enumerate()
        .map(|(i, entry)| {
            let (col, row) = ((i % 6) as f32, (i / 6) as f32);
            let model = Mat4::from_translation(Vec3::new(-2.75 + 1.1 * col, 2.0 - 1.35 * row, 0.0));
            let material = entry.gpu();
            let base = Variant {
                specular: Some(lobe),
                ..Variant::COMPLETE
            };
            let variant = needs(base, &material, &light, &model);
            lit(
                MeshKind::Sphere(24, 48),
                variant,
                material,
                model,
                entry.name,
            )
        })
        .collect();
    scene(
        light,
        objects,
        OrbitCamera::looking_at(Vec3::new(0.0, -0.1, 7.2), Vec3::new(0.0, -0.1, 0.0)),
    )
}

/// The lecture's material of Setting Materials: coral, a grey highlight, shininess 32.
pub(super) fn coral_material() -> Material {
    Material::new(
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::splat(0.5),
        32.0,
    )
}

/// Different Light Colors at time `t`: `lightColor = (sin 2t, sin 0.7t, sin 1.3t)`, diffuse 0.5
/// of it, ambient 0.2 of that; the lamp stays white.
pub fn light_colors(t: f64) -> Scene {
    let stage = stages::light_colors(coral_material().into(), stages::LIGHT_POS, t);
    let (material, light) = stage.gpu();
    let model = Mat4::IDENTITY;
    let variant = needs(Variant::COMPLETE, &material, &light, &model);
    cube_and_lamp(variant, material, light)
}

/// The model matrix of the waves: the surface's z axis turned up and the whole made smaller, as
/// the lecture "rotated the surface".
pub fn waves_model() -> Mat4 {
    Mat4::from_rotation_x(-std::f32::consts::FRAC_PI_2) * Mat4::from_scale(Vec3::new(0.3, 0.3, 0.3))
}

/// The waves' water: dark blue ambient, blue diffuse, a grey highlight of shininess 64.
pub fn waves_material() -> Material {
    Material::new(
        Vec3::new(0.1, 0.3, 0.6),
        Vec3::new(0.2, 0.5, 0.9),
        Vec3::splat(0.6),
        64.0,
    )
}

/// Animated Waves at time `t`: the ripple on an `n x n` grid, normals analytic, lit per fragment.
pub fn waves(t: f64, n: u32, shading: Shading) -> Scene {
    let material = waves_material();
    // Low enough that the lamp stays in view of the camera below.
    let light = Light::new(
        Vec3::new(1.0, 1.8, 2.0),
        Vec3::splat(0.2),
        Vec3::splat(0.8),
        Vec3::ONE,
    );
    let model = waves_model();
    let base = Variant {
        shading,
        ..Variant::COMPLETE
    };
    let mut variant = needs(base, &material, &light, &model);
    variant.animated = true;
    let surface = Object {
        mesh: MeshKind::Grid(n),
        pipeline: Pipeline::Surface,
        lighting: Lighting::Lecture,
        variant,
        material,
        model,
        label: Some("ripple".into()),
        pbr: None,
    };
    let mut s = scene(
        light,
        vec![surface, lamp(light.position)],
        OrbitCamera::looking_at(Vec3::new(0.0, 2.6, 4.4), Vec3::new(0.0, -0.2, 0.0)),
    );
    s.phase = candela::phase(t);
    s
}
