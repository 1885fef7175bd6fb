//! Scenes lit by light sources ([`candela::lights`]) instead of the lecture's one light: the light
//! casters over ten cubes, and many moving coloured lights over the ripple. Their objects are
//! drawn with the light pipeline (`wgsl/pipelines/lights.wgsl`), the variant derived by
//! [`Variant::for_scene`] from the scene's lights, so a kind of light the scene lacks is not in
//! the specialised shader.

use glam::{Mat4, Vec3};

use super::camera::OrbitCamera;
use super::lecture::{self, Lighting, MeshKind, Object, Scene};
use candela::layout::PbrMaterial;
use candela::lights::{Falloff, Intensities, LightCounts, LightSource, SceneLights};
use candela::variant::{LightLayout, ListBuffer, Pipeline, SceneData, Variant};
use candela::{Error, Light, Material};

/// The variant a scene lit by `sources` needs for `materials` and `models`: specialised to the
/// scene's counts, or the dynamic list in a storage buffer.
fn needs(
    dynamic: bool,
    sources: &SceneLights,
    materials: &[Material],
    models: &[Mat4],
    animated: bool,
) -> Variant {
    let lights = if dynamic {
        LightLayout::Dynamic(ListBuffer::Storage)
    } else {
        LightLayout::Specialised(LightCounts::default())
    };
    Variant::for_scene(
        Variant {
            lights,
            ..Variant::COMPLETE
        },
        &SceneData {
            materials,
            models,
            animated,
            scene_lights: Some(sources),
            ..SceneData::default()
        },
    )
}

/// A scene of objects lit by `sources`: the lecture's single light is unused (all zero).
fn scene(sources: SceneLights, objects: Vec<Object>, camera: OrbitCamera) -> Scene {
    Scene {
        camera,
        light: Light::new(Vec3::ZERO, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO),
        sources: Some(sources),
        objects,
        clear: lecture::CLEAR,
        phase: candela::phase(0.0),
    }
}

fn lit(
    mesh: MeshKind,
    pipeline: Pipeline,
    variant: Variant,
    material: Material,
    model: Mat4,
) -> Object {
    Object {
        mesh,
        pipeline,
        lighting: Lighting::Sources,
        variant,
        material,
        model,
        label: None,
        pbr: None,
    }
}

/// A lamp cube of side `size` at `position` (white, unlit).
fn lamp(position: Vec3, size: f32) -> Object {
    Object {
        model: Mat4::from_translation(position) * Mat4::from_scale(Vec3::splat(size)),
        ..lecture::lamp(position)
    }
}

/// The parameters of [`light_casters`]: each light on or off and adjustable, and how the shader
/// reads them. The defaults follow LearnOpenGL (Light Casters, Multiple Lights): a sun along
/// (-0.2, -1, -0.3), a point light to the left of the cubes, and a spotlight aimed so that its
/// cone's edge (9 and 12.5 degrees) crosses the front cube's face; both fade as
/// `1 / (1 + 0.09 d + 0.032 d^2)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightCasters {
    /// Whether the directional light shines.
    pub directional: bool,
    /// The direction it shines in (any length but 0).
    pub direction: Vec3,
    /// Whether the point light shines.
    pub point: bool,
    /// The point light's position.
    pub point_position: Vec3,
    /// How the point light fades.
    pub point_falloff: Falloff,
    /// A factor on the point light's intensities (the inverse square needs more than the
    /// lecture's form at the same distance).
    pub point_power: f32,
    /// Whether the spotlight shines.
    pub spot: bool,
    /// The spotlight's position.
    pub spot_position: Vec3,
    /// The point it is aimed at.
    pub spot_target: Vec3,
    /// The inner cone's half-angle, radians (LearnOpenGL's cutOff).
    pub inner: f32,
    /// The outer cone's half-angle, radians (outerCutOff).
    pub outer: f32,
    /// How the spotlight fades.
    pub spot_falloff: Falloff,
    /// A factor on the spotlight's intensities.
    pub spot_power: f32,
    /// The dynamic light list (`candela::light_list`) instead of the specialised lights.
    pub dynamic: bool,
}

/// LearnOpenGL's attenuation for a distance of about 50.
pub const CASTERS_FALLOFF: Falloff = Falloff {
    constant: 1.0,
    linear: 0.09,
    quadratic: 0.032,
    range: None,
};

impl Default for LightCasters {
    fn default() -> Self {
        Self {
            directional: true,
            direction: Vec3::new(-0.2, -1.0, -0.3),
            point: true,
            point_position: Vec3::new(-2.2, -0.6, 0.3),
            point_falloff: CASTERS_FALLOFF,
            point_power: 1.0,
            spot: true,
            spot_position: Vec3::new(1.2, 1.4, 2.5),
            spot_target: Vec3::new(-0.15, 0.05, 0.5),
            inner: 9f32.to_radians(),
            outer: 12.5f32.to_radians(),
            spot_falloff: CASTERS_FALLOFF,
            spot_power: 1.0,
            dynamic: false,
        }
    }
}

impl LightCasters {
    /// The lights that are on, each checked: an unusable parameter is an
    /// [`Error::InvalidLight`] naming the light and the field.
    pub fn sources(&self) -> Result<SceneLights, Error> {
        let scaled =
            |i: Intensities, k: f32| Intensities::new(i.ambient * k, i.diffuse * k, i.specular * k);
        let mut lights = Vec::new();
        if self.directional {
            let white = Intensities::new(Vec3::splat(0.05), Vec3::splat(0.4), Vec3::splat(0.5));
            lights.push(LightSource::directional(self.direction, white)?);
        }
        if self.point {
            let white = Intensities::new(Vec3::splat(0.05), Vec3::splat(0.8), Vec3::ONE);
            lights.push(LightSource::point(
                self.point_position,
                self.point_falloff,
                scaled(white, self.point_power),
            )?);
        }
        if self.spot {
            let white = Intensities::new(Vec3::ZERO, Vec3::ONE, Vec3::ONE);
            lights.push(LightSource::spot(
                self.spot_position,
                self.spot_target - self.spot_position,
                self.inner,
                self.outer,
                self.spot_falloff,
                scaled(white, self.spot_power),
            )?);
        }
        SceneLights::new(Vec3::ZERO, lights)
    }
}

/// Where LearnOpenGL's ten containers stand; the i-th is turned by 20 i degrees about
/// (1, 0.3, 0.5).
pub const CUBE_POSITIONS: [Vec3; 10] = [
    Vec3::new(0.0, 0.0, 0.0),
    Vec3::new(2.0, 5.0, -15.0),
    Vec3::new(-1.5, -2.2, -2.5),
    Vec3::new(-3.8, -2.0, -12.3),
    Vec3::new(2.4, -0.4, -3.5),
    Vec3::new(-1.7, 3.0, -7.5),
    Vec3::new(1.3, -2.0, -2.5),
    Vec3::new(1.5, 2.0, -2.5),
    Vec3::new(1.5, 0.2, -1.5),
    Vec3::new(-1.3, 1.0, -1.5),
];

/// Light Casters: the ten cubes (coral, as the lecture's) lit by the lights of `p` that are on,
/// with a lamp at the point and the spot light. Switching a light off leaves its kind out of
/// the specialised shader.
pub fn light_casters(p: &LightCasters) -> Result<Scene, Error> {
    let sources = p.sources()?;
    let material = lecture::coral_material();
    let axis = Vec3::new(1.0, 0.3, 0.5).normalize();
    let models: Vec<Mat4> = CUBE_POSITIONS
        .iter()
        .enumerate()
        .map(|(i, &at)| {
            Mat4::from_translation(at) * Mat4::from_axis_angle(axis, (20.0 * i as f32).to_radians())
        })
        .collect();
    let variant = needs(p.dynamic, &sources, &[material], &models, false);
    let mut objects: Vec<Object> = models
        .iter()
        .map(|&model| lit(MeshKind::Cube, Pipeline::Lit, variant, material, model))
        .collect();
    if p.point {
        objects.push(lamp(p.point_position, 0.2));
    }
    if p.spot {
        objects.push(lamp(p.spot_position, 0.2));
    }
    Ok(scene(
        sources,
        objects,
        OrbitCamera::looking_at(Vec3::new(0.0, 0.6, 6.0), Vec3::new(0.0, 0.0, -4.0)),
    ))
}

/// The most lights [`many_lights`] takes: 512 specialised point lights fill 40 KiB of uniform,
/// inside WebGPU's default 64 KiB binding.
pub const MAX_MANY_LIGHTS: u32 = 512;

/// A saturated colour of hue `h` (turns).
fn hue(h: f32) -> Vec3 {
    let channel = |offset: f32| {
        let x = ((h + offset).fract() * 6.0 - 3.0).abs() - 1.0;
        x.clamp(0.0, 1.0)
    };
    Vec3::new(channel(0.0), channel(2.0 / 3.0), channel(1.0 / 3.0))
}

/// The `count` lights of [`many_lights`] at time `t`: point lights of every hue, each on its
/// own circle over the surface at its own speed, and bobbing. Spread so that the lit area stays
/// about the same whatever the count, each fades within a range that shrinks as they crowd.
pub fn many_light_sources(t: f64, count: u32) -> Result<SceneLights, Error> {
    if count > MAX_MANY_LIGHTS {
        return Err(Error::Input(format!(
            "many_lights: {count} lights, at most {MAX_MANY_LIGHTS}"
        )));
    }
    let n = count.max(1) as f32;
    let crowd = (32.0 / n).sqrt().min(2.0);
    let falloff = Falloff::lecture(1.0, 0.0, 12.0 / crowd.powi(2))?.with_range(1.1 * crowd)?;
    // The golden angle spreads the circles' starts and hues evenly at any count.
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    let lights = (0..count)
        .map(|i| {
            let f = f64::from(i);
            let radius = 1.4 * ((f + 0.5) / f64::from(n)).sqrt();
            let speed =
                (0.25 + 0.35 * ((f * 0.618_034).fract())) * if i % 2 == 0 { 1.0 } else { -1.0 };
            let angle = (f * golden + speed * t).rem_euclid(std::f64::consts::TAU);
            let height = 0.5 + 0.08 * (1.3 * t + f).rem_euclid(std::f64::consts::TAU).sin();
            let position = Vec3::new(
                (radius * angle.cos()) as f32,
                height as f32,
                (radius * angle.sin()) as f32,
            );
            let colour = hue((f * 0.618_034).fract() as f32) * 1.2 * crowd;
            LightSource::point(
                position,
                falloff,
                Intensities::new(Vec3::ZERO, colour, colour),
            )
        })
        .collect::<Result<Vec<_>, Error>>()?;
    SceneLights::new(Vec3::splat(0.08), lights)
}

/// Many Lights at time `t`: `count` coloured point lights ([`many_light_sources`]) moving over
/// the lecture's ripple (100 x 100), each marked by a small lamp, through the dynamic light
/// list or specialised to the count.
pub fn many_lights(t: f64, count: u32, dynamic: bool) -> Result<Scene, Error> {
    let sources = many_light_sources(t, count)?;
    let material = Material::new(
        Vec3::splat(0.6),
        Vec3::new(0.7, 0.75, 0.8),
        Vec3::splat(0.5),
        32.0,
    );
    let model = lecture::waves_model();
    let variant = needs(dynamic, &sources, &[material], &[model], true);
    let mut objects = vec![lit(
        MeshKind::Grid(100),
        Pipeline::Surface,
        variant,
        material,
        model,
    )];
    objects.extend(
        sources
            .lights()
            .iter()
            .filter_map(LightSource::position)
            .map(|at| lamp(at, 0.04)),
    );
    let mut s = scene(
        sources,
        objects,
        OrbitCamera::looking_at(Vec3::new(0.0, 2.6, 4.4), Vec3::new(0.0, -0.2, 0.0)),
    );
    s.phase = candela::phase(t);
    Ok(s)
}

/// The parameters of [`pbr_spheres`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PbrSpheres {
    /// The same sphere under Phong (left) and physically based shading (right), instead of the
    /// grid.
    pub compare: bool,
    /// Whether the shader reads the dynamic light list instead of the specialised lights.
    pub dynamic: bool,
    /// The four lights' radiance at 1 unit (they fall off with the inverse square).
    pub power: f32,
    /// Whether the specular lobe is compensated for multiple scattering where the materials
    /// need it ([`Variant::for_scene`] decides; `CANDELA_MULTISCATTER`).
    pub multiscatter: bool,
}

impl Default for PbrSpheres {
    /// LearnOpenGL's PBR lighting: four white lights of 300, the grid, the compensated lobe
    /// (as Filament and Bevy shade).
    fn default() -> Self {
        Self {
            compare: false,
            dynamic: false,
            power: 300.0,
            multiscatter: true,
        }
    }
}

/// Spheres per side of [`pbr_spheres`]' grid.
pub const PBR_GRID: usize = 5;

/// The perceptual roughness and the metallic of the sphere in column `column` and row `row`
/// of [`pbr_spheres`]' grid: roughness from 0.05 (left) to 1 (right), metallic from 0 (bottom)
/// to 1 (top), as LearnOpenGL lays them out.
pub fn pbr_grid_material(column: usize, row: usize) -> PbrMaterial {
    let step = |i: usize| i as f32 / (PBR_GRID - 1) as f32;
    PbrMaterial::new(
        Vec3::new(0.5, 0.0, 0.0),
        step(row),
        step(column).clamp(0.05, 1.0),
    )
}

/// The four point lights of [`pbr_spheres`]: white, at (+-10, +-10, 10), the inverse square,
/// their radiance in `diffuse` (and `specular`, for the Phong sphere), and the scene's ambient
/// light 0.03 (LearnOpenGL's `vec3(0.03) * albedo`).
pub fn pbr_lights(power: f32) -> Result<SceneLights, Error> {
    let white = Vec3::splat(power);
    let lights = [(-10.0, 10.0), (10.0, 10.0), (-10.0, -10.0), (10.0, -10.0)]
        .map(|(x, y)| {
            LightSource::point(
                Vec3::new(x, y, 10.0),
                Falloff::inverse_square(None)?,
                Intensities::new(Vec3::ZERO, white, white),
            )
        })
        .into_iter()
        .collect::<Result<Vec<_>, Error>>()?;
    SceneLights::new(Vec3::splat(0.03), lights)
}

/// LearnOpenGL's PBR lighting scene: a grid of red spheres, metallic along one axis and
/// roughness along the other ([`pbr_grid_material`]), under four point lights
/// ([`pbr_lights`]), shaded physically by the light pipeline (`CANDELA_PBR`) and written
/// through Khronos PBR Neutral. With `compare`, one sphere under the lecture's Phong model
/// beside the same sphere shaded physically.
pub fn pbr_spheres(p: &PbrSpheres) -> Result<Scene, Error> {
    let sources = pbr_lights(p.power)?;
    // Coarse enough that most pixels lie inside one triangle, where a probe of the twin is safe;
    // the interpolated normals keep the shading smooth.
    let sphere = MeshKind::Sphere(16, 24);
    let spacing = 2.5;
    let phong = Material::new(
        Vec3::new(0.5, 0.0, 0.0),
        Vec3::new(0.5, 0.0, 0.0),
        Vec3::splat(0.5),
        32.0,
    );
    let placed = |at: Vec3, pbr: Option<PbrMaterial>, variant: Variant| Object {
        pbr,
        ..lit(
            sphere,
            Pipeline::Lit,
            variant,
            phong,
            Mat4::from_translation(at),
        )
    };
    // The physically based variant the materials need: its terms and whether to compensate.
    let pbr_variant = |materials: &[PbrMaterial]| {
        let base = needs(p.dynamic, &sources, &[phong], &[Mat4::IDENTITY], false);
        Variant::for_scene(
            Variant {
                pbr: true,
                multiscatter: p.multiscatter,
                ..base
            },
            &SceneData {
                pbr_materials: materials,
                models: &[Mat4::IDENTITY],
                scene_lights: Some(&sources),
                ..SceneData::default()
            },
        )
    };
    let mut objects = Vec::new();
    if p.compare {
        let variant = needs(p.dynamic, &sources, &[phong], &[Mat4::IDENTITY], false);
        let material = PbrMaterial::new(Vec3::new(0.5, 0.0, 0.0), 0.0, 0.4);
        objects.push(Object {
            label: Some("Phong".into()),
            ..placed(Vec3::new(-1.25, 0.0, 0.0), None, variant)
        });
        objects.push(Object {
            label: Some("PBR".into()),
            ..placed(
                Vec3::new(1.25, 0.0, 0.0),
                Some(material),
                pbr_variant(&[material]),
            )
        });
    } else {
        let offset = (PBR_GRID - 1) as f32 / 2.0;
        let materials: Vec<PbrMaterial> = (0..PBR_GRID * PBR_GRID)
            .map(|i| pbr_grid_material(i % PBR_GRID, i / PBR_GRID))
            .collect();
        let variant = pbr_variant(&materials);
        for (i, material) in materials.into_iter().enumerate() {
            let (column, row) = (i % PBR_GRID, i / PBR_GRID);
            let at = Vec3::new(column as f32 - offset, row as f32 - offset, 0.0) * spacing;
            objects.push(placed(at, Some(material), variant));
        }
    }
    let distance = if p.compare { 5.0 } else { 15.0 };
    Ok(scene(
        sources,
        objects,
        OrbitCamera::looking_at(Vec3::new(0.0, 0.0, distance), Vec3::ZERO),
    ))
}
