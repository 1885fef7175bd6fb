//! The light groups: how a fragment's cost grows with the number of lights (specialised against
//! dynamic, per fragment against per vertex, against the lecture's by hand), and the attenuation
//! forms on the time-error plane. Their scenes, the bytes their kernels read at binding 3, and
//! their f64 twins.

use candela::ShaderDefValue;
use glam::{DVec3, Vec3};
use rand::{Rng, SeedableRng, rngs::StdRng};

use super::groups::{
    GroupSpec, Input, Program, Role, Setting, Truth, VariantSpec, comparison, floor, scene_setting,
    setting, variant,
};
use super::stats::Unit;
use candela::defs::PbrTerms;
use candela::layout::{self, Lights};
use candela::lights::{Falloff, Intensities, LightSource, SceneLights};
use candela::reference;
use candela::variant::{LightLayout, ListBuffer, Variant};
use candela::{Error, defs};

/// `bench/wgsl/lights.wgsl`.
pub const LIGHTS: &str = include_str!("../wgsl/lights.wgsl");
/// `bench/wgsl/attenuation.wgsl`.
pub const ATTENUATION: &str = include_str!("../wgsl/attenuation.wgsl");

/// The light counts of the cost group.
pub const COUNTS: [u32; 9] = [1, 2, 4, 8, 16, 32, 64, 128, 256];
/// The counts the uniform-buffer list is timed at.
pub const UNIFORM_COUNTS: [u32; 3] = [1, 16, 256];
/// The counts the mix of kinds is timed at.
pub const MIX_COUNTS: [u32; 4] = [4, 16, 64, 256];
/// The uniform list's capacity (`CANDELA_LIGHT_LIST_CAPACITY`): the largest count, 24 KiB.
const UNIFORM_CAPACITY: u32 = 256;
/// The cost group's element count is the others' over this (at least [`LEAST_ELEMENTS`]): its
/// largest scene costs 256 lights an element.
const ELEMENT_DIVISOR: usize = 64;
const LEAST_ELEMENTS: usize = 1024;

/// How a variant of the cost group reads its lights.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Form {
    /// `candela::lights`, composed for the counts; the lights a uniform.
    Specialised,
    /// `candela::light_list` from a storage buffer.
    Storage,
    /// `candela::light_list` from a uniform buffer of [`UNIFORM_CAPACITY`] lights.
    Uniform,
    /// The specialised lighting at the vertices, then interpolated.
    PerVertex,
    /// The lecture's point lights by hand.
    Lecture,
    /// `candela::pbr_lights`, composed for the counts.
    Pbr,
    /// `candela::pbr_light_list` from a storage buffer.
    PbrStorage,
    /// `candela::pbr_lights` with the compensated lobe (`CANDELA_MULTISCATTER`).
    PbrMultiscatter,
    /// The same physically based formulas by hand, in one file, point lights only.
    PbrHand,
}

/// A scene of the cost group: `count` lights, point lights only or a mix of kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct LightScene {
    pub count: u32,
    pub mix: bool,
}

/// What a variant of the cost group lights with, and how.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct LightSetup {
    pub scene: LightScene,
    pub form: Form,
}

impl LightSetup {
    /// The defs it is composed with beyond the variant's own.
    pub fn defs(&self) -> Vec<(String, ShaderDefValue)> {
        let counts = self.scene.lights().counts();
        let lights = match self.form {
            Form::Specialised | Form::PerVertex | Form::Pbr | Form::PbrMultiscatter => {
                LightLayout::Specialised(counts)
            }
            Form::Storage | Form::PbrStorage => LightLayout::Dynamic(ListBuffer::Storage),
            Form::Uniform => LightLayout::Dynamic(ListBuffer::Uniform {
                capacity: UNIFORM_CAPACITY,
            }),
            Form::Lecture | Form::PbrHand => {
                return vec![(
                    "BENCH_LIGHT_COUNT".into(),
                    ShaderDefValue::UInt(self.scene.count),
                )];
            }
        };
        let mut out = Variant {
            lights,
            pbr: self.form == Form::PbrMultiscatter,
            multiscatter: self.form == Form::PbrMultiscatter,
            ..Variant::COMPLETE
        }
        .light_defs();
        let (group, binding) = if self.reads_list() {
            (defs::LIGHT_LIST_GROUP, defs::LIGHT_LIST_BINDING)
        } else {
            (defs::LIGHTS_GROUP, defs::LIGHTS_BINDING)
        };
        out.push((group.into(), ShaderDefValue::UInt(0)));
        out.push((binding.into(), ShaderDefValue::UInt(3)));
        out
    }

    /// Whether binding 3 is a storage buffer (else a uniform).
    pub fn storage(&self) -> bool {
        matches!(self.form, Form::Storage | Form::PbrStorage)
    }

    /// Whether the kernel reads the dynamic list (else the specialised lights).
    fn reads_list(&self) -> bool {
        matches!(self.form, Form::Storage | Form::Uniform | Form::PbrStorage)
    }

    /// The bytes at binding 3.
    pub fn bytes(&self) -> Result<Vec<u8>, Error> {
        let lights = self.scene.lights();
        Ok(match self.form {
            Form::Specialised
            | Form::PerVertex
            | Form::Lecture
            | Form::Pbr
            | Form::PbrMultiscatter
            | Form::PbrHand => lights.specialised().to_bytes(),
            Form::Storage | Form::PbrStorage => lights.list().storage_bytes(),
            Form::Uniform => lights.list().uniform_bytes(UNIFORM_CAPACITY)?,
        })
    }
}

impl LightScene {
    /// The scene's lights, the same for every run: point lights at random over the surface,
    /// 1 to 3 above it, with the lecture's falloff for a distance of about 50, (1, 0.09, 0.032),
    /// and intensities over the count so that the sum stays near one light's; with `mix`, every
    /// fourth light directional (pointing down and sideways) and every fourth a spotlight
    /// pointing down (cones of 20 and 30 degrees).
    pub fn lights(&self) -> SceneLights {
        let mut rng = StdRng::seed_from_u64(u64::from(self.count) + u64::from(self.mix) * 1000);
        let n = self.count as f32;
        let white = Intensities::new(
            Vec3::splat(0.2 / n),
            Vec3::splat(0.8 / n),
            Vec3::splat(1.0 / n),
        );
        let falloff = Falloff {
            constant: 1.0,
            linear: 0.09,
            quadratic: 0.032,
            range: None,
        };
        let lights = (0..self.count)
            .map(|i| {
                let position = Vec3::new(
                    rng.random_range(-5.0..5.0),
                    rng.random_range(-5.0..5.0),
                    rng.random_range(1.0..3.0),
                );
                match (self.mix, i % 4) {
                    (true, 0) => LightSource::Directional {
                        direction: Vec3::new(position.x, position.y, -5.0),
                        intensities: white,
                    },
                    (true, 2) => LightSource::Spot {
                        position,
                        direction: Vec3::NEG_Z,
                        inner: 20f32.to_radians(),
                        outer: 30f32.to_radians(),
                        falloff,
                        intensities: white,
                    },
                    _ => LightSource::Point {
                        position,
                        falloff,
                        intensities: white,
                    },
                }
            })
            .collect();
        // Every light above is valid by construction; an empty scene is the fallback that
        // keeps this infallible, and the twins would show it.
        SceneLights::new(Vec3::ZERO, lights).unwrap_or_default()
    }
}

/// Elements of the cost group for `elements` elements of the others: a full square grid with
/// an odd side (so the per-vertex program's vertices cover it), about `elements / 64`.
pub(crate) fn grid_elements(elements: usize) -> usize {
    let side = grid_side((elements / ELEMENT_DIVISOR).max(LEAST_ELEMENTS));
    side * side
}

/// The odd side of the smallest square grid with at least `n` points (as [`Input::generate`]
/// lays them out).
pub(crate) fn grid_side(n: usize) -> usize {
    ((n as f64).sqrt().ceil() as usize).max(3) | 1
}

/// The vertices of the per-vertex program over `elements` elements.
pub(crate) fn vertices(elements: usize) -> usize {
    let per_row = grid_side(elements).div_ceil(2);
    per_row * per_row
}

fn lit(
    key: &'static str,
    name: &'static str,
    scene: LightScene,
    form: Form,
    about: &'static str,
) -> VariantSpec {
    let setup = LightSetup { scene, form };
    let truth = match form {
        Form::Specialised | Form::Lecture => Truth::Lights(scene, false),
        Form::Storage | Form::Uniform => Truth::Lights(scene, true),
        Form::PerVertex => Truth::Gouraud(scene),
        Form::Pbr | Form::PbrHand => Truth::PbrLights(scene, false, PbrTerms::COMPLETE),
        Form::PbrStorage => Truth::PbrLights(scene, true, PbrTerms::COMPLETE),
        Form::PbrMultiscatter => Truth::PbrLights(scene, false, PbrTerms::MULTISCATTER),
    };
    VariantSpec {
        role: match (form, scene.count) {
            (Form::Specialised, 1) if !scene.mix => Role::Default,
            (Form::Lecture, _) => Role::ArithmeticFloor,
            _ => Role::Alternative,
        },
        source: Some(("lights.wgsl", LIGHTS)),
        defs: match form {
            Form::Storage | Form::Uniform => &["BENCH_LIGHT_LIST"],
            Form::Pbr | Form::PbrMultiscatter => &["BENCH_PBR"],
            Form::PbrStorage => &["BENCH_PBR", "BENCH_LIGHT_LIST"],
            Form::PbrHand => &["BENCH_PBR_HAND"],
            _ => &[],
        },
        program: if form == Form::PerVertex {
            Program::PerVertex
        } else {
            Program::Kernel
        },
        lights: Some(setup),
        about,
        ..variant(key, name, truth)
    }
}

/// The cost group.
pub(crate) fn cost_group() -> GroupSpec {
    let point = |count| LightScene { count, mix: false };
    let mix = |count| LightScene { count, mix: true };
    let mut variants = Vec::new();
    for &n in &COUNTS {
        variants.push(lit(
            "specialised",
            "specialised",
            point(n),
            Form::Specialised,
            "candela::lights::shade_lights, CANDELA_POINT_LIGHTS = n",
        ));
        variants.push(lit(
            "dynamic",
            "dynamic (storage)",
            point(n),
            Form::Storage,
            "candela::light_list::shade_light_list, a storage buffer of n lights",
        ));
        if UNIFORM_COUNTS.contains(&n) {
            variants.push(lit(
                "uniform",
                "dynamic (uniform)",
                point(n),
                Form::Uniform,
                "candela::light_list, CANDELA_LIGHT_LIST_UNIFORM, capacity 256",
            ));
            variants.push(lit(
                "pbr",
                "PBR, specialised",
                point(n),
                Form::Pbr,
                "candela::pbr_lights::pbr_shade_lights (Burley, GGX from n x h, \
                 height-correlated Smith, Schlick), CANDELA_POINT_LIGHTS = n",
            ));
            variants.push(lit(
                "pbr-multiscatter",
                "PBR compensated, specialised",
                point(n),
                Form::PbrMultiscatter,
                "candela::pbr_lights with CANDELA_MULTISCATTER: the lobe times \
                 energy_compensation(f0, specular_albedo(n.v, alpha))",
            ));
            variants.push(lit(
                "pbr-dynamic",
                "PBR, dynamic (storage)",
                point(n),
                Form::PbrStorage,
                "candela::pbr_light_list::pbr_shade_light_list, a storage buffer of n lights",
            ));
            variants.push(lit(
                "pbr-hand",
                "PBR by hand",
                point(n),
                Form::PbrHand,
                "the same formulas by hand in one file, n point lights: no clamps or floors, \
                 GGX from n.h",
            ));
        }
        variants.push(lit(
            "per-vertex",
            "per vertex (specialised)",
            point(n),
            Form::PerVertex,
            "the specialised lighting at one fragment in four, then interpolated; against the \
             twin of that interpolation",
        ));
        variants.push(lit(
            "lecture",
            "lecture by hand",
            point(n),
            Form::Lecture,
            "LearnOpenGL's point lights, NR_POINT_LIGHTS = n: no guards",
        ));
    }
    for &n in &MIX_COUNTS {
        variants.push(lit(
            "mix-specialised",
            "specialised, mixed kinds",
            mix(n),
            Form::Specialised,
            "candela::lights for n / 4 directional, n / 2 point, n / 4 spot",
        ));
        variants.push(lit(
            "mix-dynamic",
            "dynamic (storage), mixed kinds",
            mix(n),
            Form::Storage,
            "candela::light_list, the kind per light",
        ));
    }
    variants.push(floor());
    GroupSpec {
        key: "lights",
        title: "Cost against the number of lights",
        about: "The waves' fragments (the ripple's unit normal and position at each point of a \
                square grid, a 64th of the other groups' elements so that 256 lights stay \
                quick) lit by 1 to 256 point lights at random 1 to 3 above the surface \
                (falloff (1, 0.09, 0.032), intensities over the count), and by a mix of kinds \
                (a quarter directional, half point, a quarter spot). Specialised: \
                candela::lights composed for the count (loops of constant length, the lights a \
                uniform). Dynamic: candela::light_list from a storage buffer, and at 1, 16 and \
                256 lights its uniform form. Per vertex: the specialised lighting at every other \
                fragment of every other row (a vertex: one lighting in four), then each \
                fragment's colour interpolated from its triangle's vertex colours as Gouraud \
                shading does (each quad split along a diagonal), both dispatches timed; its \
                error is against the f64 twin of that interpolation, not of per-fragment \
                lighting. Lecture: LearnOpenGL's point lights by hand, no guards: the arithmetic \
                floor at each count, which the x arithmetic floor column of each point-light row \
                is taken against. ns/light is ns/element over the count.",
        file: "lights.wgsl",
        source: LIGHTS,
        input: Input::Lit,
        unit: Unit::Color,
        front: false,
        elements: grid_elements,
        settings: scene_setting(),
        variants,
        comparisons: vec![
            comparison(
                "PBR against PBR by hand, 1 light",
                "pbr-1",
                "pbr-hand-1",
                None,
            ),
            comparison(
                "PBR against PBR by hand, 16 lights",
                "pbr-16",
                "pbr-hand-16",
                None,
            ),
            comparison(
                "PBR against PBR by hand, 256 lights",
                "pbr-256",
                "pbr-hand-256",
                None,
            ),
            comparison(
                "PBR compensated against PBR, 16 lights",
                "pbr-multiscatter-16",
                "pbr-16",
                None,
            ),
            comparison("PBR against Phong, 1 light", "pbr-1", "specialised-1", None),
            comparison(
                "PBR against Phong, 16 lights",
                "pbr-16",
                "specialised-16",
                None,
            ),
            comparison(
                "PBR against Phong, 256 lights",
                "pbr-256",
                "specialised-256",
                None,
            ),
        ],
    }
}

/// The physically based material of the PBR rows: a half-metallic copper of perceptual
/// roughness 0.5.
pub(crate) fn pbr_material() -> layout::PbrMaterial {
    layout::PbrMaterial::new(Vec3::new(0.95, 0.64, 0.54), 0.5, 0.5)
}

/// Which falloff a variant of the attenuation group computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum FalloffForm {
    /// `1 / (Kc + Kl d + Kq d^2)`, no range.
    Lecture,
    /// `range_window(d, range) / d^2`.
    InverseSquare,
}

/// The point light of an attenuation setting: at `position`, with the lecture form's
/// coefficients and the inverse square's range.
fn falloff_light(position: Vec3, attenuation: [f32; 3], range: f32) -> layout::PointLight {
    layout::PointLight {
        position,
        range,
        attenuation: attenuation.into(),
        ..layout::PointLight::default()
    }
}

fn falloff_setting(label: &str, light: layout::PointLight) -> Setting {
    Setting {
        falloff: Some(light),
        ..setting(
            label.into(),
            super::groups::SCENE_TIME,
            glam::Mat3::IDENTITY,
        )
    }
}

/// The attenuation group.
pub(crate) fn attenuation_group() -> GroupSpec {
    let waves_light = Vec3::new(1.0, 2.0, 3.0);
    // The fragment at the grid's centre, where Input::Lit puts the origin's ripple point.
    let phase = super::groups::scene_phase();
    let at_fragment = reference::ripple(glam::DVec2::ZERO, phase).as_vec3();
    let lecture = [1.0, 0.09, 0.032];
    let settings = vec![
        falloff_setting(
            "(1, 0.09, 0.032), range 20",
            falloff_light(waves_light, lecture, 20.0),
        ),
        falloff_setting(
            "at a fragment, (0, 0.09, 0.032)",
            falloff_light(at_fragment, [0.0, 0.09, 0.032], 20.0),
        ),
        falloff_setting("no range (0)", falloff_light(waves_light, lecture, 0.0)),
    ];
    let form = |key, name, defs, role, truth, about| VariantSpec {
        role,
        defs,
        about,
        ..variant(key, name, truth)
    };
    let lecture = Truth::Falloff(FalloffForm::Lecture);
    let inverse = Truth::Falloff(FalloffForm::InverseSquare);
    GroupSpec {
        key: "attenuation",
        title: "Attenuation",
        about: "A point light's falloff at each of the waves' fragments: the lecture family's \
                1 / (Kc + Kl d + Kq d^2) and the physically based inverse square with a smooth \
                range window, each as candela computes it (candela::point::point_incidence: the \
                guarded distance, then candela::attenuation), candela's formula on the \
                unguarded distance length(light - frag), and by hand without guards. The two \
                forms are different falloffs: each variant is measured against its own form's \
                f64 twin, and the front is over both, as the choice of a light's falloff. Time \
                and error are each variant's worst over the waves' light (1, 2, 3), a light \
                at a fragment with Kc = 0 (d = 0), and a light without a range (range 0, \
                as candela stores none).",
        file: "attenuation.wgsl",
        source: ATTENUATION,
        input: Input::Lit,
        unit: Unit::Relative,
        front: true,
        elements: super::groups::all_elements,
        settings,
        variants: vec![
            form(
                "lecture",
                "lecture form (candela)",
                &[],
                Role::Default,
                lecture,
                "point_incidence, (Kc, Kl, Kq), no range",
            ),
            form(
                "inverse-square",
                "inverse square, range window (candela)",
                &["BENCH_INVERSE_SQUARE"],
                Role::Alternative,
                inverse,
                "point_incidence, (0, 0, 1) and the range",
            ),
            form(
                "lecture-length",
                "lecture form, candela's formula on length()",
                &["BENCH_FALLOFF_LENGTH"],
                Role::Alternative,
                lecture,
                "attenuation(k, length(light - frag))",
            ),
            form(
                "inverse-square-length",
                "inverse square, candela's formula on length()",
                &["BENCH_FALLOFF_LENGTH", "BENCH_INVERSE_SQUARE"],
                Role::Alternative,
                inverse,
                "inverse_square(length(light - frag), range)",
            ),
            form(
                "lecture-hand",
                "lecture form by hand",
                &["BENCH_FALLOFF_HAND"],
                Role::ArithmeticFloor,
                lecture,
                "1 / (Kc + Kl d + Kq d^2), d = length(light - frag): no guards",
            ),
            form(
                "inverse-square-hand",
                "inverse square by hand",
                &["BENCH_FALLOFF_HAND", "BENCH_INVERSE_SQUARE"],
                Role::Alternative,
                inverse,
                "saturate(1 - (d / range)^4)^2 / d^2: no guards",
            ),
            floor(),
        ],
        comparisons: vec![
            super::groups::comparison(
                "lecture form: candela over by hand, what the guards cost",
                "lecture",
                "lecture-hand",
                None,
            ),
            super::groups::comparison(
                "inverse square: candela over by hand, what the guards cost",
                "inverse-square",
                "inverse-square-hand",
                None,
            ),
            super::groups::comparison(
                "lecture form: the guarded distance's share (candela over its formula on length())",
                "lecture",
                "lecture-length",
                None,
            ),
            super::groups::comparison(
                "inverse square over the lecture form (both candela)",
                "inverse-square",
                "lecture",
                None,
            ),
        ],
    }
}

/// The f64 falloff of `form` for `light` at `frag_pos`.
pub(crate) fn exact_falloff(form: FalloffForm, light: &layout::PointLight, frag_pos: DVec3) -> f64 {
    let mut light: reference::DPointLight = (*light).into();
    match form {
        FalloffForm::Lecture => light.range = 0.0,
        FalloffForm::InverseSquare => light.attenuation = DVec3::Z,
    }
    reference::point_incidence(light, frag_pos).w
}

/// The twins of the cost group's scene: the specialised one (`candela::lights`) or the list's.
pub(crate) enum SceneTwin {
    Specialised(reference::DLights),
    List(reference::DLightList),
}

impl SceneTwin {
    pub fn new(scene: LightScene, list: bool) -> Self {
        let lights = scene.lights();
        if list {
            SceneTwin::List(reference::DLightList::from(&lights.list()))
        } else {
            let specialised: Lights = lights.specialised();
            SceneTwin::Specialised(reference::DLights::from(&specialised))
        }
    }

    /// The colour at a fragment.
    pub fn shade(
        &self,
        material: reference::DMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        match self {
            SceneTwin::Specialised(l) => {
                reference::shade_lights(material, normal, frag_pos, view_pos, l)
            }
            SceneTwin::List(l) => {
                reference::shade_light_list(material, normal, frag_pos, view_pos, l)
            }
        }
    }

    /// The physically based colour at a fragment, of the shader composed for `terms`.
    pub fn shade_pbr(
        &self,
        terms: PbrTerms,
        material: reference::DPbrMaterial,
        normal: DVec3,
        frag_pos: DVec3,
        view_pos: DVec3,
    ) -> DVec3 {
        match self {
            SceneTwin::Specialised(l) => {
                reference::pbr_shade_lights_with(terms, material, normal, frag_pos, view_pos, l)
            }
            SceneTwin::List(l) => reference::pbr_shade_light_range_with(
                terms,
                material,
                normal,
                frag_pos,
                view_pos,
                0,
                u32::MAX,
                l,
            ),
        }
    }
}

/// The per-vertex program's exact result over `inputs` (Input::Lit on a full square grid):
/// the twin's colour at each vertex, interpolated in f64 as the kernel interpolates.
pub(crate) fn exact_gouraud(scene: LightScene, setting: &Setting, inputs: &[f32]) -> Vec<f64> {
    let twin = SceneTwin::new(scene, false);
    let elements = inputs.len() / 6;
    let side = grid_side(elements);
    let per_row = side.div_ceil(2);
    let vec3 = |c: &[f32]| DVec3::new(c[0].into(), c[1].into(), c[2].into());
    let colors: Vec<DVec3> = (0..per_row * per_row)
        .map(|v| {
            let k = 2 * (v / per_row) * side + 2 * (v % per_row);
            let c = &inputs[6 * k..6 * k + 6];
            twin.shade(
                setting.material,
                vec3(&c[..3]),
                vec3(&c[3..]),
                setting.view_pos,
            )
        })
        .collect();
    let at = |i: usize, j: usize| colors[i * per_row + j];
    (0..elements)
        .flat_map(|k| {
            let (r, c) = (k / side, k % side);
            let (a, b) = (r & 1, c & 1);
            let (i, j) = (r / 2, c / 2);
            let (v00, v01, v10, v11) = (at(i, j), at(i, j + b), at(i + a, j), at(i + a, j + b));
            let color = if a & b == 1 {
                0.5 * (v00 + v11)
            } else {
                0.25 * (v00 + v01 + v10 + v11)
            };
            color.to_array()
        })
        .collect()
}
