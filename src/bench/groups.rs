//! What is benchmarked: groups of variants that compute the same thing, each group with its
//! kernel in `wgsl/bench/`, its inputs, its settings (scenes), and the f64 twin that every
//! variant's results are measured against.

use glam::{DMat3, DVec2, DVec3, Mat3, Mat4, Vec3};
use rand::{Rng, SeedableRng, rngs::StdRng};

use super::kernels::Params;
use super::stats::Unit;
use crate::layout::Model;
use crate::reference;
use crate::variant::{SpecularModel, Variant};
use crate::{Light, defs};

/// `wgsl/bench/shading.wgsl`.
pub const SHADING: &str = include_str!("../../wgsl/bench/shading.wgsl");
/// `wgsl/bench/tutorial.wgsl`.
pub const TUTORIAL: &str = include_str!("../../wgsl/bench/tutorial.wgsl");
/// `wgsl/bench/ripple.wgsl`.
pub const RIPPLE: &str = include_str!("../../wgsl/bench/ripple.wgsl");
/// `wgsl/bench/time.wgsl`.
pub const TIME: &str = include_str!("../../wgsl/bench/time.wgsl");
/// `wgsl/bench/normals.wgsl`.
pub const NORMALS: &str = include_str!("../../wgsl/bench/normals.wgsl");
/// `wgsl/bench/floor.wgsl`.
pub const FLOOR: &str = include_str!("../../wgsl/bench/floor.wgsl");

/// The scene time of the shading and normal groups: 17 minutes into a run.
const SCENE_TIME: f64 = 1000.0;

/// What a variant's role is in its group.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// candela's own choice: the group's baseline for ratios, and it should be on the front.
    Default,
    /// Another way to compute the same thing.
    Alternative,
    /// Moves the same bytes and computes nothing: the memory-bandwidth floor.
    Floor,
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
    /// Nothing: the floor's bytes are not a lighting result.
    None,
}

/// One scene a group runs in: the uniform as the GPU gets it, and its exact values.
pub(crate) struct Setting {
    pub label: String,
    pub params: Params,
    pub material: reference::Material,
    pub light: reference::Light,
    pub view_pos: DVec3,
    /// `(cos 2t, sin 2t)` in f64, not rounded.
    pub phase: DVec2,
    /// The model matrix the GPU gets, in f64.
    pub model: DMat3,
}

/// What a group's elements are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Input {
    /// Surface points (x, y): the vertices of the lecture's grid over [-5, 5]^2
    /// (candela::render::mesh::grid) with an odd side, so the origin is one of them.
    Points,
    /// Unit normals, uniform on the sphere.
    Normals,
}

impl Input {
    pub fn floats(self) -> usize {
        match self {
            Input::Points => 2,
            Input::Normals => 3,
        }
    }

    /// `n` elements: the first `n` grid points, row by row, on the smallest odd grid with at
    /// least `n` (its centre, the origin, is among them for `n` >= 13); or `n` random normals
    /// from `seed`.
    pub fn generate(self, n: usize, seed: u64) -> Vec<f32> {
        let mut out = Vec::with_capacity(n * self.floats());
        match self {
            Input::Points => {
                let side = ((n as f64).sqrt().ceil() as usize).max(3) | 1;
                let at = |i: usize| (10.0 * (i as f64 / (side - 1) as f64 - 0.5)) as f32;
                for k in 0..n {
                    out.push(at(k / side));
                    out.push(at(k % side));
                }
            }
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
    /// What the table says about it.
    pub about: &'static str,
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
    pub settings: Vec<Setting>,
    pub variants: Vec<VariantSpec>,
}

fn variant(key: &'static str, name: &'static str, truth: Truth) -> VariantSpec {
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
        about: "",
    }
}

fn floor() -> VariantSpec {
    VariantSpec {
        role: Role::Floor,
        source: Some(("floor.wgsl", FLOOR)),
        about: "moves the same bytes in 16-byte loads and stores, computes nothing",
        ..variant("floor", "bandwidth floor", Truth::None)
    }
}

/// The waves' material and light (candela::render::lecture::waves), the light above the
/// surface and the viewer in front of it, at time `t`, with model matrix `model`.
fn setting(label: String, t: f64, model: Mat3) -> Setting {
    let material = crate::render::lecture::waves_material();
    let light = Light::new(
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::splat(0.2),
        Vec3::splat(0.8),
        Vec3::ONE,
    );
    let view_pos = Vec3::new(0.0, -6.0, 6.0);
    let gpu_model = Model::new(Mat4::from_mat3(model));
    let pad = |c: Vec3| [c.x, c.y, c.z, 0.0];
    let params = Params {
        material,
        light,
        view_pos: view_pos.into(),
        time: t as f32,
        phase: crate::phase(t).into(),
        model: [pad(model.x_axis), pad(model.y_axis), pad(model.z_axis)],
        normal_matrix: gpu_model.normal_matrix,
        ..Params::default()
    };
    let (s, c) = (2.0 * t).sin_cos();
    Setting {
        label,
        params,
        material: material.into(),
        light: light.into(),
        view_pos: view_pos.as_dvec3(),
        phase: DVec2::new(c, s),
        model: model.as_dmat3(),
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
    specular: Some(SpecularModel::BlinnPhong),
    ..Variant::COMPLETE
};

fn scene_setting() -> Vec<Setting> {
    vec![setting(
        format!("t = {SCENE_TIME} s"),
        SCENE_TIME,
        Mat3::IDENTITY,
    )]
}

/// Every group, in the order the report shows them.
pub(crate) fn groups() -> Vec<GroupSpec> {
    vec![
        GroupSpec {
            key: "specular",
            title: "Specular power",
            about: "The waves' lighting, one surface point an element: the ripple's position and \
                    analytic normal, then ambient + Lambert diffuse + Phong specular (shininess 64). \
                    Only the way the lobe's cosine is raised to the shininess differs; beside \
                    them, candela's composed text compiled as one file, and the tutorial's \
                    shader written by hand in one file.",
            file: "shading.wgsl",
            source: SHADING,
            input: Input::Points,
            unit: Unit::Color,
            front: true,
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
                    as_text: true,
                    about: "the default's composed WGSL text, compiled as one file",
                    ..variant(
                        "one-file",
                        "pow(x, s) (candela) as one WGSL file",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                VariantSpec {
                    source: Some(("tutorial.wgsl", TUTORIAL)),
                    about: "the lecture's shader by hand in one file: f32 time, the chain-rule \
                            normal, no guards",
                    ..variant(
                        "tutorial",
                        "hand-written tutorial",
                        Truth::Shade(Variant::COMPLETE),
                    )
                },
                floor(),
            ],
        },
        GroupSpec {
            key: "specialisation",
            title: "Specialised pipelines against the uber-shader",
            about: "The same lighting kernel composed for what a scene uses (shader defs) and as \
                    one uber-shader that picks its terms from a uniform at run time \
                    (candela::uber). Each is measured against its own model's twin.",
            file: "shading.wgsl",
            source: SHADING,
            input: Input::Points,
            unit: Unit::Color,
            front: false,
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
                floor(),
            ],
        },
        GroupSpec {
            key: "ripple",
            title: "Ripple normals",
            about: "The animated ripple's unit normal at a surface point: analytic against \
                    finite differences of the height at the step that is best on this adapter \
                    (the smallest max error away from the origin), and the lecture's own \
                    formula; and the analytic normal with candela::trig's sine and cosine, for \
                    drivers that use all of the 2^-11 WGSL allows its own. At the origin the \
                    moving ripple has a cone tip that no difference \
                    quotient resolves, whatever its step: their max errors come from there. \
                    Time and error are each variant's worst over t = 1 and 1e5 s.",
            file: "ripple.wgsl",
            source: RIPPLE,
            input: Input::Points,
            unit: Unit::Angle,
            front: true,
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
                    defs: &["BENCH_NORMAL_LECTURE"],
                    about: "-2 x / r sin(2r + 2t), f32 t; NaN at r = 0",
                    ..variant("lecture", "lecture's formula", Truth::RippleNormal)
                },
                floor(),
            ],
        },
        GroupSpec {
            key: "time",
            title: "How time enters",
            about: "The ripple's height at a surface point as the run goes on: candela's phase \
                    (cos 2t, sin 2t) computed in f64 on the CPU, against the lecture's \
                    cos(2r + 2t) with t an f32 uniform. Time and error are each variant's worst \
                    over t = 1, 1e3 and 1e5 s.",
            file: "time.wgsl",
            source: TIME,
            input: Input::Points,
            unit: Unit::Height,
            front: true,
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
                    defs: &["BENCH_TIME_F32"],
                    about: "baselines::naive::ripple_height",
                    ..variant("f32-time", "f32 t in the shader", Truth::Height)
                },
                floor(),
            ],
        },
        GroupSpec {
            key: "normals",
            title: "Normal transforms",
            about: "An object-space unit normal taken to world space under a rotation times the \
                    scale (3, 1, 1/4), and the same model times 1e-15. Time and error are each \
                    variant's worst over both.",
            file: "normals.wgsl",
            source: NORMALS,
            input: Input::Normals,
            unit: Unit::Angle,
            front: true,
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
                    defs: &[defs::NORMALS_CPU_MATRIX],
                    about: "N from the CPU in f64, as a uniform (CANDELA_NORMALS_CPU_MATRIX)",
                    ..variant("cpu_matrix", "CPU normal matrix", Truth::WorldNormal)
                },
                VariantSpec {
                    role: Role::Default,
                    about: "candela::normal::normal_matrix: scaled, signed cofactor",
                    ..variant(
                        "cofactor",
                        "cofactor in the shader (candela)",
                        Truth::WorldNormal,
                    )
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
                floor(),
            ],
        },
    ]
}

/// The exact results of `truth` for every element of `inputs` in `setting`, packed as the
/// kernels pack theirs (empty for [`Truth::None`]).
pub(crate) fn exact(truth: Truth, setting: &Setting, input: Input, inputs: &[f32]) -> Vec<f64> {
    let point = |c: &[f32]| DVec2::new(c[0].into(), c[1].into());
    let phase = setting.phase;
    let shade = |c: &[f32], variant: &Variant| {
        let p = point(c);
        let position = reference::ripple(p, phase);
        let normal = reference::ripple_normal(p, phase);
        reference::shade_for(
            variant,
            setting.material,
            setting.light,
            normal,
            position,
            setting.view_pos,
        )
    };
    let normal_matrix = setting.model.inverse().transpose();
    let one = |c: &[f32]| -> Vec<f64> {
        match truth {
            Truth::Shade(variant) => shade(c, &variant).to_array().to_vec(),
            Truth::RippleNormal => reference::ripple_normal(point(c), phase)
                .to_array()
                .to_vec(),
            Truth::Height => vec![reference::ripple(point(c), phase).z],
            Truth::WorldNormal => {
                let n = DVec3::new(c[0].into(), c[1].into(), c[2].into());
                (normal_matrix * n).normalize().to_array().to_vec()
            }
            Truth::None => Vec::new(),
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
