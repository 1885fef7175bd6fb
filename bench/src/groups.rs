//! What is benchmarked: groups of variants that compute the same thing, each group with its
//! kernel in `bench/wgsl/`, its inputs, its settings (scenes), and the f64 twin that every
//! variant's results are measured against.

use glam::{DMat3, DVec2, DVec3, Mat3, Mat4, Vec3};
use rand::{Rng, SeedableRng, rngs::StdRng};

use super::kernels::Params;
use super::lights::{FalloffForm, LightScene, LightSetup};
use super::stats::Unit;
use candela::defs::PbrTerms;
use candela::layout::Model;
use candela::material_table::TABLE;
use candela::reference;
use candela::variant::{Lobe, Variant};
use candela::{Light, defs};

/// `bench/wgsl/shading.wgsl`.
pub const SHADING: &str = include_str!("../wgsl/shading.wgsl");
/// `bench/wgsl/tutorial.wgsl`.
pub const TUTORIAL: &str = include_str!("../wgsl/tutorial.wgsl");
/// `bench/wgsl/ripple.wgsl`.
pub const RIPPLE: &str = include_str!("../wgsl/ripple.wgsl");
/// `bench/wgsl/time.wgsl`.
pub const TIME: &str = include_str!("../wgsl/time.wgsl");
/// `bench/wgsl/normals.wgsl`.
pub const NORMALS: &str = include_str!("../wgsl/normals.wgsl");
/// `bench/wgsl/floor.wgsl`.
pub const FLOOR: &str = include_str!("../wgsl/floor.wgsl");
/// `bench/wgsl/hand.wgsl`.
pub const HAND: &str = include_str!("../wgsl/hand.wgsl");
/// `bench/wgsl/shade.wgsl`.
pub const SHADE: &str = include_str!("../wgsl/shade.wgsl");
/// `bench/wgsl/vertex.wgsl`.
pub const VERTEX: &str = include_str!("../wgsl/vertex.wgsl");
/// `bench/wgsl/material.wgsl`.
pub const MATERIAL: &str = include_str!("../wgsl/material.wgsl");

/// The scene time of the shading and normal groups: 17 minutes into a run.
pub(crate) const SCENE_TIME: f64 = 1000.0;

/// What a variant's role is in its group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// candela's own choice: the group's baseline for ratios, and it should be on the front.
    Default,
    /// Another way to compute the same thing.
    Alternative,
    /// Moves the same bytes and computes nothing: the memory-bandwidth floor.
    Floor,
    /// The group's result by the lecture's formulas without guards, with the same loads and
    /// stores and one invocation an element: the arithmetic floor. It computes the same thing, so
    /// it has errors and a place on the front.
    ArithmeticFloor,
    /// A part of other variants' work timed alone (the work every lighting variant shares, or a
    /// classification): what no choice among them can save. Not a result; no errors.
    Part,
}

impl Role {
    /// Whether its results are compared with a twin.
    pub fn has_errors(self) -> bool {
        !matches!(self, Role::Floor | Role::Part)
    }
}

/// How a variant's kernels are dispatched.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Program {
    /// One kernel, one dispatch over every element (the bandwidth floor: over every vec4).
    Kernel,
    /// The material pass specialised per material: classify the elements by material, then one
    /// dispatch per material over its list, each with the pipeline composed for its terms.
    Classified,
    /// The classification alone.
    Classify,
    /// Per vertex: the lighting at the vertices (one dispatch a vertex), then every element's
    /// colour interpolated from them (one dispatch an element).
    PerVertex,
}

/// The exact result a variant is measured against.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Truth {
    /// The ripple at the point, shaded by `shade` as this variant composes it.
    Shade(Variant),
    /// The ripple's unit normal.
    RippleNormal,
    /// The ripple's height.
    Height,
    /// `normalize((M^-1)^T n)`.
    WorldNormal,
    /// The vertex stage's position and normal for this variant: the ripple's normal where a term
    /// reads it, (0, 0, 1) where none does.
    Vertex(Variant),
    /// Each element shaded with its own material of the table and that material's terms.
    Materials,
    /// The element lit by a scene's lights: `candela::lights`' twin, or with `true` the light
    /// list's.
    Lights(LightScene, bool),
    /// The per-vertex program's: the twin at the vertices, interpolated.
    Gouraud(LightScene),
    /// A point light's falloff at the element's position, in the setting's light.
    Falloff(FalloffForm),
    /// The height-correlated Smith visibility of the element's (n.v, n.l, alpha).
    Visibility,
    /// GGX of the element's (n, h, alpha).
    Distribution,
    /// The exact dielectric Fresnel reflectance of the element's (cos theta, eta).
    Fresnel,
    /// The element shaded physically (`candela::pbr`) by a scene's lights: `candela::pbr_lights`'
    /// twin, or with `true` the light list's, composed for the terms.
    PbrLights(LightScene, bool, PbrTerms),
    /// Nothing: the floor's bytes are not a lighting result.
    None,
}

/// One scene a group runs in: the uniform as the GPU gets it, and its exact values.
pub(crate) struct Setting {
    pub label: String,
    pub params: Params,
    pub material: reference::DMaterial,
    pub light: reference::DLight,
    pub view_pos: DVec3,
    /// The angle 2t reduced to [-pi, pi] in f64, not rounded.
    pub phase: f64,
    /// The model matrix the GPU gets, in f64.
    pub model: DMat3,
    /// The point light the attenuation group reads at binding 3.
    pub falloff: Option<candela::layout::PointLight>,
}

/// What a group's elements are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Input {
    /// Surface points (x, y): the vertices of the lecture's grid over [-5, 5]^2
    /// (candela_render::mesh::grid) with an odd side, so the origin is one of them.
    Points,
    /// Unit normals, uniform on the sphere.
    Normals,
    /// What a fragment stage is handed on the waves: the ripple's unit normal and its position
    /// (six floats) at the grid points of [`Input::Points`], at the scene time, from the f64
    /// twin rounded to f32.
    Lit,
    /// Grid points with a material index into [`TABLE`], uniformly random from the seed: the
    /// materials mixed per pixel.
    Materials,
    /// The lobe's cosines and roughness (n.v, n.l, alpha), random from the seed.
    Cosines,
    /// A unit normal, a half vector near it and a roughness (n, h, alpha), random from the seed.
    HalfVectors,
    /// An angle of incidence's cosine and a relative index of refraction (cos theta, eta, 0).
    Incidences,
}

impl Input {
    pub fn floats(self) -> usize {
        match self {
            Input::Points => 2,
            Input::Normals | Input::Materials | Input::Cosines | Input::Incidences => 3,
            Input::Lit => 6,
            Input::HalfVectors => 7,
        }
    }

    /// `n` elements: the first `n` grid points, row by row, on the smallest odd grid with at
    /// least `n` (its centre, the origin, is among them for `n` >= 13); or `n` random normals
    /// from `seed`; or the ripple there; or the grid points with random materials.
    pub fn generate(self, n: usize, seed: u64) -> Vec<f32> {
        let mut out = Vec::with_capacity(n * self.floats());
        let side = ((n as f64).sqrt().ceil() as usize).max(3) | 1;
        let at = |i: usize| (10.0 * (i as f64 / (side - 1) as f64 - 0.5)) as f32;
        match self {
            Input::Points => {
                for k in 0..n {
                    out.push(at(k / side));
                    out.push(at(k % side));
                }
            }
            Input::Lit => {
                let phase = scene_setting()[0].phase;
                for k in 0..n {
                    let p = DVec2::new(at(k / side).into(), at(k % side).into());
                    let normal = reference::ripple_normal(p, phase).as_vec3();
                    let position = reference::ripple(p, phase).as_vec3();
                    out.extend_from_slice(&normal.to_array());
                    out.extend_from_slice(&position.to_array());
                }
            }
            Input::Materials => {
                let mut rng = StdRng::seed_from_u64(seed);
                for k in 0..n {
                    out.push(at(k / side));
                    out.push(at(k % side));
                    out.push(rng.random_range(0..TABLE.len()) as f32);
                }
            }
            Input::Cosines => out = super::microfacet::cosines(n, seed),
            Input::HalfVectors => out = super::microfacet::half_vectors(n, seed),
            Input::Incidences => out = super::microfacet::incidences(n, seed),
            Input::Normals => {
                let mut rng = StdRng::seed_from_u64(seed);
                while out.len() < 3 * n {
                    let v = Vec3::new(
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                        rng.random_range(-1.0..1.0),
                    );
                    if (0.01..=1.0).contains(&v.length_squared()) {
                        out.extend_from_slice(&v.normalize().to_array());
                    }
                }
            }
        }
        out
    }
}

/// One way of computing a group's result.
pub(crate) struct VariantSpec {
    /// A short name for targets and files.
    pub key: &'static str,
    /// The name the table shows.
    pub name: &'static str,
    pub role: Role,
    /// The kernel's file and source, if not the group's.
    pub source: Option<(&'static str, &'static str)>,
    pub defs: &'static [&'static str],
    /// `candela::uber` flags.
    pub flags: u32,
    pub truth: Truth,
    /// Whether the finite-difference step is searched for before timing.
    pub step_search: bool,
    /// Whether the kernel is built from its composed WGSL text rather than the naga module.
    pub as_text: bool,
    pub program: Program,
    /// The lights it is lit by and how it reads them (the light-count group): its key and name
    /// then carry the count.
    pub lights: Option<LightSetup>,
    /// What the table says about it.
    pub about: &'static str,
}

impl VariantSpec {
    /// The row's key: with lights, `specialised-16`.
    pub fn row_key(&self) -> String {
        match self.lights {
            Some(l) => format!("{}-{}", self.key, l.scene.count),
            None => self.key.to_string(),
        }
    }

    /// The row's name: with lights, `specialised, 16 lights`.
    pub fn row_name(&self) -> String {
        match self.lights {
            Some(l) if l.scene.count == 1 => format!("{}, 1 light", self.name),
            Some(l) => format!("{}, {} lights", self.name, l.scene.count),
            None => self.name.to_string(),
        }
    }
}

/// A ratio between two of a group's variants that the table shows on its own line.
pub(crate) struct ComparisonSpec {
    pub name: &'static str,
    /// The ratio is `a`'s time over `b`'s, round by round.
    pub a: &'static str,
    pub b: &'static str,
    /// A part of `a`'s work that `b` shares (a [`Role::Part`] row): `a`'s time over the part's
    /// is the most that leaving out what `a` does beyond it could gain (Amdahl's law).
    pub part: Option<&'static str>,
}

/// Variants that compute the same thing, measured in one unit.
pub(crate) struct GroupSpec {
    pub key: &'static str,
    pub title: &'static str,
    pub about: &'static str,
    pub file: &'static str,
    pub source: &'static str,
    pub input: Input,
    pub unit: Unit,
    /// Whether the group's variants are compared on one time-error plane (they compute the
    /// same thing); the specialisation group's variants compute different models.
    pub front: bool,
    /// Its elements for the run's count.
    pub elements: fn(usize) -> usize,
    pub settings: Vec<Setting>,
    pub variants: Vec<VariantSpec>,
    pub comparisons: Vec<ComparisonSpec>,
}

pub(crate) fn comparison(
    name: &'static str,
    a: &'static str,
    b: &'static str,
    part: Option<&'static str>,
) -> ComparisonSpec {
    ComparisonSpec { name, a, b, part }
}

pub(crate) fn variant(key: &'static str, name: &'static str, truth: Truth) -> VariantSpec {
    VariantSpec {
        key,
        name,
        role: Role::Alternative,
        source: None,
        defs: &[],
        flags: 0,
        truth,
        step_search: false,
        as_text: false,
        program: Program::Kernel,
        lights: None,
        about: "",
    }
}

/// The tutorial's kernel, the lecture's formulas without guards, under `defs`: the arithmetic
/// floor of a lighting group.
fn tutorial(
    key: &'static str,
    name: &'static str,
    defs: &'static [&'static str],
    truth: Truth,
    about: &'static str,
) -> VariantSpec {
    VariantSpec {
        role: Role::ArithmeticFloor,
        source: Some(("tutorial.wgsl", TUTORIAL)),
        defs,
        about,
        ..variant(key, name, truth)
    }
}

/// A kernel of `bench/wgsl/hand.wgsl`: candela's formulas for one scene, inlined by hand.
fn hand(
    key: &'static str,
    name: &'static str,
    defs: &'static [&'static str],
    truth: Truth,
    about: &'static str,
) -> VariantSpec {
    VariantSpec {
        source: Some(("hand.wgsl", HAND)),
        defs,
        about,
        ..variant(key, name, truth)
    }
}

pub(crate) fn floor() -> VariantSpec {
    VariantSpec {
        role: Role::Floor,
        source: Some(("floor.wgsl", FLOOR)),
        about: "moves the same bytes in 16-byte loads and stores, computes nothing",
        ..variant("floor", "bandwidth floor", Truth::None)
    }
}

/// The waves' material and light (candela_render::lecture::waves), the light above the
/// surface and the viewer in front of it, at time `t`, with model matrix `model`.
pub(crate) fn setting(label: String, t: f64, model: Mat3) -> Setting {
    let material = candela_render::lecture::waves_material();
    let light = Light::new(
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::splat(0.2),
        Vec3::splat(0.8),
        Vec3::ONE,
    );
    let view_pos = Vec3::new(0.0, -6.0, 6.0);
    let gpu_model = Model::new(Mat4::from_mat3(model));
    let params = Params {
        material,
        light,
        view_pos,
        time: t as f32,
        phase: candela::phase(t),
        model,
        normal_matrix: gpu_model.normal_matrix,
        pbr: super::lights::pbr_material(),
        ..Params::default()
    };
    Setting {
        label,
        params,
        material: material.into(),
        light: light.into(),
        view_pos: view_pos.as_dvec3(),
        phase: candela::phase_angle(t),
        model: model.as_dmat3(),
        falloff: None,
    }
}

/// A rotation times the scale (3, 1, 1/4): the non-uniformly scaled model of the lecture's
/// normal-matrix scene, times `scale`.
fn anisotropic(scale: f32) -> Mat3 {
    Mat3::from_axis_angle(Vec3::new(1.0, 2.0, 2.0).normalize(), 0.7)
        * Mat3::from_diagonal(Vec3::new(3.0, 1.0, 0.25) * scale)
}

/// The complete model without its specular term.
const NO_SPECULAR: Variant = Variant {
    specular: None,
    ..Variant::COMPLETE
};

/// The complete model with Blinn-Phong's lobe.
const BLINN_PHONG: Variant = Variant {
    specular: Some(Lobe::BlinnPhong),
    ..Variant::COMPLETE
};

/// The ambient term alone: no term reads the normal.
const AMBIENT_ONLY: Variant = Variant {
    diffuse: false,
    specular: None,
    ..Variant::COMPLETE
};

// bench/wgsl/material.wgsl counts each workgroup's materials in workgroup memory, one slot an
// invocation.
const _: () = assert!(TABLE.len() <= candela::gpu::WORKGROUP as usize);

/// The table's materials that the material pass shades without a specular term: the rubbers,
/// whose highlight is the dullest and widest of the table (shininess 10).
pub(crate) fn matte(index: usize) -> bool {
    TABLE[index].name.ends_with("rubber")
}

/// The terms material `index` of the table is shaded with in the material pass.
pub(crate) fn material_variant(index: usize) -> Variant {
    if matte(index) {
        NO_SPECULAR
    } else {
        Variant::COMPLETE
    }
}

/// The material pass's table as the GPU reads it (`Entry` of `bench/wgsl/material.wgsl`): each
/// material's 48 bytes, its candela::uber flags, padding to 64 bytes.
pub(crate) fn material_table() -> Vec<u8> {
    let mut bytes = Vec::with_capacity(64 * TABLE.len());
    for (i, m) in TABLE.iter().enumerate() {
        bytes.extend(m.gpu().to_bytes());
        bytes.extend_from_slice(&material_variant(i).uber_flags().to_le_bytes());
        bytes.extend_from_slice(&[0; 12]);
    }
    bytes
}

/// The defs of the specialised pipeline for `variant`'s terms.
pub(crate) fn term_defs(variant: Variant) -> Vec<&'static str> {
    let mut out = Vec::new();
    if !variant.ambient {
        out.push(defs::NO_AMBIENT);
    }
    if !variant.diffuse {
        out.push(defs::NO_DIFFUSE);
    }
    match variant.specular {
        None => out.push(defs::NO_SPECULAR),
        Some(lobe) => out.extend(lobe.def()),
    }
    out
}

pub(crate) fn scene_setting() -> Vec<Setting> {
    vec![setting(
        format!("t = {SCENE_TIME} s"),
        SCENE_TIME,
        Mat3::IDENTITY,
    )]
}

/// The defs of the full-range path and what the table says about them.
fn full_range() -> (&'static [&'static str], &'static str) {
    (
        &[defs::FULL_RANGE],
        "CANDELA_FULL_RANGE: exact power-of-two scaling before each normalize",
    )
}

/// Every element of the run: the count of most groups.
pub(crate) fn all_elements(elements: usize) -> usize {
    elements
}

/// The phase of the scene time, as [`scene_setting`] has it.
pub(crate) fn scene_phase() -> f64 {
    candela::phase_angle(SCENE_TIME)
}

/// Every group, in the order the report shows them.
pub(crate) fn groups() -> Vec<GroupSpec> {
    let (full_range, full_range_about) = full_range();
    vec![
        GroupSpec {
            key: "specular",
            title: "Specular power",
            about: "The waves' lighting, one surface point an element: the ripple's position and \
                    analytic normal, then ambient + Lambert diffuse + Phong specular (shininess 64). \
                    Only the way the lobe's cosine is raised to the shininess differs; beside \
                    them, the full-range path, candela's composed text compiled as one file, and \
                    the tutorial's shader written by hand in one file (the arithmetic floor).",
            file: "shading.wgsl",
            source: SHADING,
            input: Input::Points,
            unit: Unit::Color,
            front: true,
            elements: all_elements,
            settings: scene_setting(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "candela::phong::shade: pow, guarded",
                    ..variant(
                        "pow",
                        "pow(x, s) (candela)",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                VariantSpec {
                    defs: &["BENCH_POWER", "BENCH_POWER_EXP2"],
                    about: "pow written out",
                    ..variant("exp2", "exp2(s log2 x)", Truth::Shade(Variant::COMPLETE))
                },
                VariantSpec {
                    defs: &["BENCH_POWER", "BENCH_POWER_SQUARING"],
                    about: "whole exponents only; a loop over the exponent's bits",
                    ..variant(
                        "squaring",
                        "repeated squaring",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                VariantSpec {
                    defs: &["BENCH_POWER", "BENCH_POWER_SCHLICK"],
                    about: "x / (s - s x + x): a wider lobe, not pow",
                    ..variant("schlick", "Schlick", Truth::Shade(Variant::COMPLETE))
                },
                VariantSpec {
                    defs: full_range,
                    about: full_range_about,
                    ..variant(
                        "full-range",
                        "pow(x, s) (candela), full range",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                VariantSpec {
                    as_text: true,
                    about: "the default's composed WGSL text, compiled as one file",
                    ..variant(
                        "one-file",
                        "pow(x, s) (candela) as one WGSL file",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                tutorial(
                    "tutorial",
                    "hand-written tutorial",
                    &[],
                    Truth::Shade(Variant::COMPLETE),
                    "the lecture's shader by hand in one file: f32 time, the chain-rule normal, \
                     no guards",
                ),
                floor(),
            ],
            comparisons: vec![],
        },
        GroupSpec {
            key: "specialisation",
            title: "Specialised pipelines against the uber-shader",
            about: "The same lighting kernel composed for what a scene uses (shader defs), as one \
                    uber-shader that picks its terms from a uniform at run time (candela::uber), \
                    and written by hand for exactly that scene with candela's formulas \
                    (bench/wgsl/hand.wgsl, no imports). Each is measured against its own model's \
                    twin. The ripple and its normal, which every variant computes, are timed \
                    alone: leaving terms out can save no more than the rest (the ceilings).",
            file: "shading.wgsl",
            source: SHADING,
            input: Input::Points,
            unit: Unit::Color,
            front: false,
            elements: all_elements,
            settings: scene_setting(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "no defs: the complete model",
                    ..variant(
                        "full",
                        "specialised: every term",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                VariantSpec {
                    defs: &["BENCH_UBER"],
                    flags: Variant::COMPLETE.uber_flags(),
                    about: "flags = ambient | diffuse | specular",
                    ..variant(
                        "uber-full",
                        "uber: every term",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                hand(
                    "hand-full",
                    "hand-written: every term",
                    &[],
                    Truth::Shade(Variant::COMPLETE),
                    "candela's formulas for this scene, inlined by hand",
                ),
                VariantSpec {
                    defs: &[defs::NO_SPECULAR],
                    about: "CANDELA_NO_SPECULAR",
                    ..variant(
                        "no-specular",
                        "specialised: no specular",
                        Truth::Shade(NO_SPECULAR),
                    )
                },
                VariantSpec {
                    defs: &["BENCH_UBER"],
                    flags: NO_SPECULAR.uber_flags(),
                    about: "flags = ambient | diffuse",
                    ..variant(
                        "uber-no-specular",
                        "uber: no specular",
                        Truth::Shade(NO_SPECULAR),
                    )
                },
                hand(
                    "hand-no-specular",
                    "hand-written: no specular",
                    &["BENCH_NO_SPECULAR"],
                    Truth::Shade(NO_SPECULAR),
                    "candela's formulas for this scene, inlined by hand",
                ),
                VariantSpec {
                    defs: &[defs::BLINN_PHONG],
                    about: "CANDELA_BLINN_PHONG",
                    ..variant(
                        "blinn",
                        "specialised: Blinn-Phong",
                        Truth::Shade(BLINN_PHONG),
                    )
                },
                VariantSpec {
                    defs: &["BENCH_UBER"],
                    flags: BLINN_PHONG.uber_flags(),
                    about: "flags = every term | Blinn-Phong",
                    ..variant("uber-blinn", "uber: Blinn-Phong", Truth::Shade(BLINN_PHONG))
                },
                hand(
                    "hand-blinn",
                    "hand-written: Blinn-Phong",
                    &["BENCH_BLINN_PHONG"],
                    Truth::Shade(BLINN_PHONG),
                    "candela's formulas for this scene, inlined by hand",
                ),
                VariantSpec {
                    role: Role::Part,
                    defs: &["BENCH_SHARED"],
                    about: "the ripple's position plus its normal, no lighting: what every \
                            variant shares",
                    ..variant("shared", "shared: ripple and normal", Truth::None)
                },
                tutorial(
                    "tutorial",
                    "hand-written tutorial",
                    &[],
                    Truth::Shade(Variant::COMPLETE),
                    "the lecture's shader by hand (every term), no guards",
                ),
                floor(),
            ],
            comparisons: vec![
                comparison(
                    "every term: uber-shader over specialised",
                    "uber-full",
                    "full",
                    Some("shared"),
                ),
                comparison(
                    "no specular: uber-shader over specialised",
                    "uber-no-specular",
                    "no-specular",
                    Some("shared"),
                ),
                comparison(
                    "Blinn-Phong: uber-shader over specialised",
                    "uber-blinn",
                    "blinn",
                    Some("shared"),
                ),
                comparison(
                    "specialised, every term over no specular: what leaving the term out saves",
                    "full",
                    "no-specular",
                    Some("shared"),
                ),
                comparison(
                    "uber-shader, specular on over off: what switching it off saves",
                    "uber-full",
                    "uber-no-specular",
                    Some("shared"),
                ),
                comparison(
                    "every term: specialised over hand-written",
                    "full",
                    "hand-full",
                    None,
                ),
                comparison(
                    "no specular: specialised over hand-written",
                    "no-specular",
                    "hand-no-specular",
                    None,
                ),
                comparison(
                    "Blinn-Phong: specialised over hand-written",
                    "blinn",
                    "hand-blinn",
                    None,
                ),
            ],
        },
        GroupSpec {
            key: "shade",
            title: "Shade alone",
            about: "candela::phong::shade and nothing else, on what a fragment stage of the waves \
                    is handed (the ripple's unit normal and position, shininess 64): against \
                    candela's formulas inlined by hand, the full-range path, and the lecture's \
                    Phong by hand (WGSL normalize and pow, no guards: the arithmetic floor). These \
                    inputs need no guard, so no front: the guards' worth is over the whole f32 \
                    range (docs/accuracy.md).",
            file: "shade.wgsl",
            source: SHADE,
            input: Input::Lit,
            unit: Unit::Color,
            front: false,
            elements: all_elements,
            settings: scene_setting(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "candela::phong::shade",
                    ..variant("shade", "shade (candela)", Truth::Shade(Variant::COMPLETE))
                },
                VariantSpec {
                    defs: full_range,
                    about: full_range_about,
                    ..variant(
                        "full-range",
                        "shade (candela), full range",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                hand(
                    "hand",
                    "candela's formulas by hand",
                    &["BENCH_SHADE_ALONE"],
                    Truth::Shade(Variant::COMPLETE),
                    "the ordinary-range path inlined by hand",
                ),
                tutorial(
                    "lecture",
                    "lecture's Phong by hand",
                    &["BENCH_SHADE_ALONE"],
                    Truth::Shade(Variant::COMPLETE),
                    "normalize, pow(max(dot(v, r), 0), s), no guards",
                ),
                floor(),
            ],
            comparisons: vec![
                comparison(
                    "shade over candela's formulas by hand: what composition costs",
                    "shade",
                    "hand",
                    None,
                ),
                comparison(
                    "candela's formulas by hand over the lecture's: what the guards cost",
                    "hand",
                    "lecture",
                    None,
                ),
                comparison("full range over the default", "full-range", "shade", None),
            ],
        },
        GroupSpec {
            key: "vertex",
            title: "Vertex stage",
            about: "The surface pipeline's vertex stage for per-fragment shading: the ripple's \
                    position and the normal handed to the fragment stage. A variant whose terms \
                    read no normal (ambient only) hands on (0, 0, 1) and skips ripple_normal; \
                    the uber-shader chooses its terms at run time, so its vertex stage always \
                    computes the normal.",
            file: "vertex.wgsl",
            source: VERTEX,
            input: Input::Points,
            unit: Unit::Varyings,
            front: false,
            elements: all_elements,
            settings: scene_setting(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "every variant with diffuse or specular, and the uber-shader whatever \
                            its flags",
                    ..variant(
                        "normal",
                        "with the normal (uber-shader)",
                        Truth::Vertex(Variant::COMPLETE),
                    )
                },
                VariantSpec {
                    defs: &[defs::NO_DIFFUSE, defs::NO_SPECULAR],
                    about: "CANDELA_NO_DIFFUSE + CANDELA_NO_SPECULAR",
                    ..variant(
                        "no-normal",
                        "specialised: ambient only, no normal",
                        Truth::Vertex(AMBIENT_ONLY),
                    )
                },
                tutorial(
                    "lecture",
                    "lecture's vertex stage by hand",
                    &["BENCH_VERTEX"],
                    Truth::Vertex(Variant::COMPLETE),
                    "f32 time, the chain-rule normal, normalize",
                ),
                floor(),
            ],
            comparisons: vec![comparison(
                "the uber-shader's vertex stage over the specialised one without a normal",
                "normal",
                "no-normal",
                None,
            )],
        },
        GroupSpec {
            key: "materials",
            title: "Material pass",
            about: "The lecture's 24 materials mixed per pixel (each element's material drawn at \
                    random; the six rubbers without a specular term): the uber-shader, its \
                    flags per element from the table, against classification (count, offsets, \
                    scatter) and then one specialised pipeline per material over its list \
                    (indirect dispatches, the material a uniform), the classification included.",
            file: "material.wgsl",
            source: MATERIAL,
            input: Input::Materials,
            unit: Unit::Color,
            front: false,
            elements: all_elements,
            settings: scene_setting(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "candela::uber::shade_uber with each element's flags",
                    ..variant("uber", "uber-shader, flags per element", Truth::Materials)
                },
                VariantSpec {
                    program: Program::Classified,
                    about: "classification + one dispatch per material",
                    ..variant(
                        "specialised",
                        "specialised per material, classification included",
                        Truth::Materials,
                    )
                },
                VariantSpec {
                    role: Role::Part,
                    program: Program::Classify,
                    about: "count, offsets, scatter: no shading",
                    ..variant("classify", "classification alone", Truth::None)
                },
                tutorial(
                    "lecture",
                    "lecture's Phong by hand, material per element",
                    &["BENCH_MATERIALS"],
                    Truth::Materials,
                    "the tutorial with the element's material; its specular colour zeroed where \
                     the flags have no specular",
                ),
                floor(),
            ],
            comparisons: vec![
                comparison(
                    "specialised per material (classification included) over the uber-shader",
                    "specialised",
                    "uber",
                    None,
                ),
                comparison(
                    "classification's share of the specialised pass",
                    "classify",
                    "specialised",
                    None,
                ),
            ],
        },
        GroupSpec {
            key: "ripple",
            title: "Ripple normals",
            about: "The animated ripple's unit normal at a surface point: analytic against \
                    finite differences of the height at the step that is best on this adapter \
                    (the smallest max error away from the origin), and the lecture's own \
                    formula (the arithmetic floor); and the analytic normal with candela::trig's \
                    sine and cosine, for drivers that use all of the 2^-11 WGSL allows its own. \
                    At the origin the moving ripple has a cone tip that no difference quotient \
                    resolves, whatever its step: their max errors come from there. Time and \
                    error are each variant's worst over t = 1 and 1e5 s.",
            file: "ripple.wgsl",
            source: RIPPLE,
            input: Input::Points,
            unit: Unit::Angle,
            front: true,
            elements: all_elements,
            settings: [1.0, 1e5]
                .iter()
                .map(|&t| setting(format!("t = {t:e} s"), t, Mat3::IDENTITY))
                .collect(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "candela::surface::ripple_normal: the slope along the unit direction of p",
                    ..variant("analytic", "analytic (candela)", Truth::RippleNormal)
                },
                VariantSpec {
                    defs: &[defs::ACCURATE_TRIG],
                    about: "the same with candela::trig's sine and cosine (CANDELA_ACCURATE_TRIG): \
                            within 2.6e-7 where WGSL allows sin and cos 2^-11",
                    ..variant(
                        "accurate-trig",
                        "analytic, accurate sin/cos",
                        Truth::RippleNormal,
                    )
                },
                VariantSpec {
                    defs: &["BENCH_NORMAL_FORWARD"],
                    step_search: true,
                    ..variant("forward", "forward differences", Truth::RippleNormal)
                },
                VariantSpec {
                    defs: &["BENCH_NORMAL_CENTRAL"],
                    step_search: true,
                    ..variant("central", "central differences", Truth::RippleNormal)
                },
                VariantSpec {
                    role: Role::ArithmeticFloor,
                    defs: &["BENCH_NORMAL_LECTURE"],
                    about: "-2 x / r sin(2r + 2t), f32 t; NaN at r = 0",
                    ..variant("lecture", "lecture's formula", Truth::RippleNormal)
                },
                floor(),
            ],
            comparisons: vec![],
        },
        GroupSpec {
            key: "time",
            title: "How time enters",
            about: "The ripple's height at a surface point as the run goes on: candela's phase \
                    angle 2t reduced in f64 on the CPU, against the lecture's \
                    cos(2r + 2t) with t an f32 uniform (the arithmetic floor). Time and error \
                    are each variant's worst over t = 1, 1e3 and 1e5 s.",
            file: "time.wgsl",
            source: TIME,
            input: Input::Points,
            unit: Unit::Height,
            front: true,
            elements: all_elements,
            settings: [1.0, 1e3, 1e5]
                .iter()
                .map(|&t| setting(format!("t = {t:e} s"), t, Mat3::IDENTITY))
                .collect(),
            variants: vec![
                VariantSpec {
                    role: Role::Default,
                    about: "candela::surface::ripple with the phase uniform",
                    ..variant("phase", "phase from the CPU (candela)", Truth::Height)
                },
                VariantSpec {
                    defs: &[defs::ACCURATE_TRIG],
                    about: "the same with candela::trig's sine and cosine (CANDELA_ACCURATE_TRIG)",
                    ..variant(
                        "phase-accurate-trig",
                        "phase from the CPU, accurate sin/cos",
                        Truth::Height,
                    )
                },
                VariantSpec {
                    role: Role::ArithmeticFloor,
                    defs: &["BENCH_TIME_F32"],
                    about: "baselines::naive::ripple_height",
                    ..variant("f32-time", "f32 t in the shader", Truth::Height)
                },
                floor(),
            ],
            comparisons: vec![],
        },
        GroupSpec {
            key: "normals",
            title: "Normal transforms",
            about: "An object-space unit normal taken to world space under a rotation times the \
                    scale (3, 1, 1/4), and the same model times 1e-15. Time and error are each \
                    variant's worst over both. The arithmetic floor is the lecture's efficient \
                    form: the normal matrix from the CPU, then WGSL's normalize.",
            file: "normals.wgsl",
            source: NORMALS,
            input: Input::Normals,
            unit: Unit::Angle,
            front: true,
            elements: all_elements,
            settings: vec![
                setting("M = R diag(3, 1, 1/4)".into(), SCENE_TIME, anisotropic(1.0)),
                setting(
                    "M = 1e-15 R diag(3, 1, 1/4)".into(),
                    SCENE_TIME,
                    anisotropic(1e-15),
                ),
            ],
            variants: vec![
                VariantSpec {
                    defs: &[defs::NORMALS_NONE],
                    about: "n as it is: right only for translations",
                    ..variant("none", "none", Truth::WorldNormal)
                },
                VariantSpec {
                    defs: &[defs::NORMALS_RIGID],
                    about: "right only for rotations and uniform scales",
                    ..variant("rigid", "model matrix (M n)", Truth::WorldNormal)
                },
                VariantSpec {
                    role: Role::Default,
                    defs: &[defs::NORMALS_CPU_MATRIX],
                    about: "N from the CPU in f64, as a uniform (CANDELA_NORMALS_CPU_MATRIX): \
                            what Variant::for_scene picks for a general model",
                    ..variant(
                        "cpu_matrix",
                        "CPU normal matrix (candela)",
                        Truth::WorldNormal,
                    )
                },
                VariantSpec {
                    about: "candela::normal::normal_matrix, signed cofactor: composed without \
                            defs, for shaders that have no matrix from the CPU",
                    ..variant("cofactor", "cofactor in the shader", Truth::WorldNormal)
                },
                VariantSpec {
                    defs: &["BENCH_INVERSE_TRANSPOSE"],
                    about: "cofactor / determinant: det = s^3 underflows",
                    ..variant(
                        "inverse-transpose",
                        "inverse-transpose in the shader",
                        Truth::WorldNormal,
                    )
                },
                VariantSpec {
                    role: Role::ArithmeticFloor,
                    defs: &["BENCH_NORMALS_LECTURE"],
                    about: "normalize(N n), N from the CPU: no guard",
                    ..variant("lecture", "lecture's CPU normal matrix", Truth::WorldNormal)
                },
                floor(),
            ],
            comparisons: vec![],
        },
        super::lights::cost_group(),
        super::lights::attenuation_group(),
        super::microfacet::visibility_group(),
        super::microfacet::distribution_group(),
        super::microfacet::fresnel_group(),
    ]
}

/// The exact results of `truth` for every element of `inputs` in `setting`, packed as the
/// kernels pack theirs (empty for [`Truth::None`]).
pub(crate) fn exact(truth: Truth, setting: &Setting, input: Input, inputs: &[f32]) -> Vec<f64> {
    let point = |c: &[f32]| DVec2::new(c[0].into(), c[1].into());
    let vec3 = |c: &[f32]| DVec3::new(c[0].into(), c[1].into(), c[2].into());
    let phase = setting.phase;
    // The normal and the position a lighting kernel shades at this element.
    let surface = |c: &[f32]| match input {
        Input::Lit => (vec3(&c[..3]), vec3(&c[3..])),
        _ => {
            let p = point(c);
            (
                reference::ripple_normal(p, phase),
                reference::ripple(p, phase),
            )
        }
    };
    let shade = |c: &[f32], variant: &Variant, material: reference::DMaterial| {
        let (normal, position) = surface(c);
        reference::shade_with(
            variant.terms(),
            material,
            setting.light,
            normal,
            position,
            setting.view_pos,
        )
    };
    let normal_matrix = setting.model.inverse().transpose();
    if let Truth::Gouraud(scene) = truth {
        return super::lights::exact_gouraud(scene, setting, inputs);
    }
    let twin = match truth {
        Truth::Lights(scene, list) | Truth::PbrLights(scene, list, _) => {
            Some(super::lights::SceneTwin::new(scene, list))
        }
        _ => None,
    };
    let one = |c: &[f32]| -> Vec<f64> {
        match truth {
            Truth::Shade(variant) => shade(c, &variant, setting.material).to_array().to_vec(),
            Truth::Materials => {
                let index = (c[2] as usize).min(TABLE.len() - 1);
                let material = TABLE[index].gpu().into();
                shade(c, &material_variant(index), material)
                    .to_array()
                    .to_vec()
            }
            Truth::Vertex(variant) => {
                let (_, position) = surface(c);
                // The stage hands on the normal before normalization, as lit.wgsl does.
                let normal = if variant.has_direct_light() {
                    reference::ripple_normal_unnormalized(point(c), phase)
                } else {
                    DVec3::Z
                };
                [position.to_array(), normal.to_array()].concat()
            }
            Truth::RippleNormal => reference::ripple_normal(point(c), phase)
                .to_array()
                .to_vec(),
            Truth::Height => vec![reference::ripple(point(c), phase).z],
            Truth::WorldNormal => (normal_matrix * vec3(c)).normalize().to_array().to_vec(),
            Truth::Lights(..) => {
                let (normal, position) = surface(c);
                twin.as_ref()
                    .map(|t| t.shade(setting.material, normal, position, setting.view_pos))
                    .unwrap_or_default()
                    .to_array()
                    .to_vec()
            }
            Truth::Falloff(form) => {
                let (_, position) = surface(c);
                let light = setting.falloff.unwrap_or_default();
                vec![super::lights::exact_falloff(form, &light, position)]
            }
            Truth::PbrLights(_, _, terms) => {
                let (normal, position) = surface(c);
                let pbr = super::lights::pbr_material().into();
                twin.as_ref()
                    .map(|t| t.shade_pbr(terms, pbr, normal, position, setting.view_pos))
                    .unwrap_or_default()
                    .to_array()
                    .to_vec()
            }
            Truth::Visibility | Truth::Distribution | Truth::Fresnel => {
                super::microfacet::exact(truth, c)
            }
            Truth::None | Truth::Gouraud(_) => Vec::new(),
        }
    };
    par_flat_map(inputs, input.floats(), one)
}

/// `f` of every `width`-float element of `inputs`, concatenated, on every core.
fn par_flat_map(inputs: &[f32], width: usize, f: impl Fn(&[f32]) -> Vec<f64> + Sync) -> Vec<f64> {
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let elements = inputs.len() / width;
    let per = elements.div_ceil(threads).max(1) * width;
    std::thread::scope(|s| {
        let parts: Vec<_> = inputs
            .chunks(per)
            .map(|part| s.spawn(|| part.chunks_exact(width).flat_map(&f).collect::<Vec<f64>>()))
            .collect();
        parts
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_default())
            .collect()
    })
}
