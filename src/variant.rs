//! What a scene needs, and the shader defs that leave out the rest.
//!
//! A [`Variant`] describes which parts of the lighting model a scene uses. It maps to shader defs
//! ([`Variant::defs`]) that candela's modules and pipeline shaders test, so a scene's pipeline
//! compiles only what it uses. It can be set by hand or derived from the scene's data
//! ([`Variant::for_scene`]): materials and lights with no specular colour need no specular code,
//! rotations with uniform scale need no normal matrix, a static surface needs no phase uniform.
//! Without defs, every module is the complete model.

use std::fmt;

use glam::{DMat3, DVec3, Mat4, Vec3};
use naga_oil::compose::ShaderDefValue;

use crate::{Light, Material, defs};

/// The pipeline shaders of `wgsl/pipelines/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Pipeline {
    /// The lit object (`lit.wgsl`), lit in world space.
    Lit,
    /// The lit object lit in view space (`lit.wgsl` with `CANDELA_VIEW_SPACE`): the same colours.
    LitViewSpace,
    /// The animated parametric surface (`lit.wgsl` with `CANDELA_SURFACE`).
    Surface,
    /// The lamp (`lamp.wgsl`): a constant colour, no lighting.
    Lamp,
}

impl Pipeline {
    /// Every pipeline.
    pub const ALL: [Pipeline; 4] = [
        Pipeline::Lit,
        Pipeline::LitViewSpace,
        Pipeline::Surface,
        Pipeline::Lamp,
    ];

    /// The pipeline's short name, as in variant names.
    pub fn name(self) -> &'static str {
        match self {
            Pipeline::Lit => "lit",
            Pipeline::LitViewSpace => "lit_view",
            Pipeline::Surface => "surface",
            Pipeline::Lamp => "lamp",
        }
    }

    /// Whether the pipeline lights anything (the lamp does not).
    pub fn is_lit(self) -> bool {
        self != Pipeline::Lamp
    }
}

/// The specular lobe.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum SpecularModel {
    /// Phong's, `pow(max(dot(v, reflect(-l, n)), 0), s)`: the lecture's.
    Phong,
    /// Blinn-Phong's, `pow(max(dot(n, normalize(l + v)), 0), s)`.
    BlinnPhong,
}

/// Where the lighting is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shading {
    /// Per fragment: Phong shading.
    PerFragment,
    /// Per vertex, the colour interpolated: Gouraud shading.
    PerVertex,
}

/// How normals reach world space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NormalTransform {
    /// Not at all: the model matrix is a translation (or the identity).
    None,
    /// `M n`: the model matrix is a rotation times a uniform scale.
    Rigid,
    /// `N n` with N computed on the CPU in f64 and sent as a uniform (the lecture's advice).
    CpuMatrix,
    /// `normal_matrix(M) n` in the shader: the cofactor, for any M, nothing from the CPU.
    Cofactor,
}

/// The numeric path: the range of magnitudes over which the guards keep every result within its
/// bound. Both paths are finite for every finite input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum NumericRange {
    /// The default: vectors with components below 2^63 and lengths of 2^-50 or more (or 0),
    /// model scales from 2^-20 to 2^20; `v * inverseSqrt(max(dot(v, v), 2^-126))` after a clamp.
    /// Every scene anyone draws: coordinates below 2^60 ([`ORDINARY_COORDINATE`]), distinct
    /// points more than 2^-49 apart.
    Ordinary,
    /// `CANDELA_FULL_RANGE`: a power-of-two scaling before each normalize and in the normal
    /// matrix, exact from 2^-126 to the largest f32.
    Full,
}

impl NumericRange {
    /// Both paths, the default first.
    pub const ALL: [NumericRange; 2] = [NumericRange::Ordinary, NumericRange::Full];

    /// The path's shader defs: none for the ordinary path, `CANDELA_FULL_RANGE` for the full one.
    pub fn defs(self) -> Vec<(String, ShaderDefValue)> {
        match self {
            NumericRange::Ordinary => Vec::new(),
            NumericRange::Full => vec![(defs::FULL_RANGE.to_string(), ShaderDefValue::Bool(true))],
        }
    }

    /// `ordinary` or `full range`.
    pub fn label(self) -> &'static str {
        match self {
            NumericRange::Ordinary => "ordinary",
            NumericRange::Full => "full range",
        }
    }
}

/// The largest coordinate magnitude of the ordinary numeric path, 2^60: positions, lights and
/// the camera below it keep every difference that gets normalized inside that path's domain.
pub const ORDINARY_COORDINATE: f32 = 1.152_921_5e18;
/// The ordinary path's range of model scales (the nonzero singular values of the model matrix's
/// upper 3 x 3): 2^-20 to 2^20.
pub const ORDINARY_SCALES: (f64, f64) = (1.0 / 1_048_576.0, 1_048_576.0);

/// What a scene's pipeline computes. The complete model is [`Variant::COMPLETE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Variant {
    /// The ambient term.
    pub ambient: bool,
    /// The diffuse term.
    pub diffuse: bool,
    /// The specular term and its lobe, or none.
    pub specular: Option<SpecularModel>,
    /// Per fragment or per vertex.
    pub shading: Shading,
    /// How normals reach world space.
    pub normals: NormalTransform,
    /// Whether the surface moves (a phase uniform); only the surface pipeline reads it.
    pub animated: bool,
    /// The numeric path.
    pub range: NumericRange,
}

/// The scene data a variant can be derived from.
#[derive(Clone, Copy, Debug, Default)]
pub struct SceneData<'a> {
    /// Every material drawn with the pipeline.
    pub materials: &'a [Material],
    /// Every light.
    pub lights: &'a [Light],
    /// Every model matrix drawn with the pipeline.
    pub models: &'a [Mat4],
    /// Whether the surface moves.
    pub animated: bool,
    /// The viewers' world-space positions (cameras).
    pub cameras: &'a [Vec3],
    /// The largest magnitude of any world-space coordinate the pipeline draws (vertices after
    /// the model matrix); 0 where not known.
    pub extent: f32,
}

impl Variant {
    /// Everything: ambient, diffuse and Phong specular, per fragment, normals by the in-shader
    /// cofactor, animated, on the ordinary numeric path. The same as composing without defs.
    pub const COMPLETE: Variant = Variant {
        ambient: true,
        diffuse: true,
        specular: Some(SpecularModel::Phong),
        shading: Shading::PerFragment,
        normals: NormalTransform::Cofactor,
        animated: true,
        range: NumericRange::Ordinary,
    };

    /// Whether any term needs the light's direction (diffuse or specular).
    pub fn has_direct_light(&self) -> bool {
        self.diffuse || self.specular.is_some()
    }

    /// The same variant with the choices that cannot matter to `pipeline` made the cheapest way,
    /// so that equal pipelines have equal descriptions: without direct light, normals and shading
    /// rate do not matter; only the surface moves; the lamp computes nothing.
    pub fn canonical(mut self, pipeline: Pipeline) -> Variant {
        if pipeline == Pipeline::Lamp {
            return Variant {
                ambient: false,
                diffuse: false,
                specular: None,
                shading: Shading::PerVertex,
                normals: NormalTransform::None,
                animated: false,
                range: NumericRange::Ordinary,
            };
        }
        if !self.has_direct_light() {
            self.shading = Shading::PerVertex;
            self.normals = NormalTransform::None;
            // Nothing is normalized, and the surface's height is the same on both paths.
            self.range = NumericRange::Ordinary;
        }
        if pipeline != Pipeline::Surface {
            self.animated = false;
        }
        self
    }

    /// The shader defs of this variant for `pipeline`.
    pub fn defs(&self, pipeline: Pipeline) -> Vec<(String, ShaderDefValue)> {
        let v = self.canonical(pipeline);
        let mut names: Vec<&str> = Vec::new();
        match pipeline {
            Pipeline::Lamp => {}
            Pipeline::Lit => {}
            // Without direct light no position or normal enters: both spaces are the same.
            Pipeline::LitViewSpace if v.has_direct_light() => names.push(defs::VIEW_SPACE),
            Pipeline::LitViewSpace => {}
            Pipeline::Surface => {
                names.push(defs::SURFACE);
                if !v.animated {
                    names.push(defs::STATIC_SURFACE);
                }
            }
        }
        if pipeline.is_lit() {
            if !v.ambient {
                names.push(defs::NO_AMBIENT);
            }
            if !v.diffuse {
                names.push(defs::NO_DIFFUSE);
            }
            match v.specular {
                None => names.push(defs::NO_SPECULAR),
                Some(SpecularModel::BlinnPhong) => names.push(defs::BLINN_PHONG),
                Some(SpecularModel::Phong) => {}
            }
            if v.shading == Shading::PerVertex {
                names.push(defs::PER_VERTEX);
            }
            match v.normals {
                NormalTransform::None => names.push(defs::NORMALS_NONE),
                NormalTransform::Rigid => names.push(defs::NORMALS_RIGID),
                NormalTransform::CpuMatrix => names.push(defs::NORMALS_CPU_MATRIX),
                NormalTransform::Cofactor => {}
            }
            if v.range == NumericRange::Full {
                names.push(defs::FULL_RANGE);
            }
        }
        names
            .into_iter()
            .map(|d| (d.to_string(), ShaderDefValue::Bool(true)))
            .collect()
    }

    /// Every distinct variant of `pipeline`, canonical, in a stable order.
    pub fn all(pipeline: Pipeline) -> Vec<Variant> {
        let speculars = [
            None,
            Some(SpecularModel::Phong),
            Some(SpecularModel::BlinnPhong),
        ];
        let shadings = [Shading::PerFragment, Shading::PerVertex];
        let normals = [
            NormalTransform::None,
            NormalTransform::Rigid,
            NormalTransform::CpuMatrix,
            NormalTransform::Cofactor,
        ];
        let mut all = Vec::new();
        for ambient in [true, false] {
            for diffuse in [true, false] {
                for specular in speculars {
                    for shading in shadings {
                        for normals in normals {
                            for animated in [true, false] {
                                for range in NumericRange::ALL {
                                    let v = Variant {
                                        ambient,
                                        diffuse,
                                        specular,
                                        shading,
                                        normals,
                                        animated,
                                        range,
                                    }
                                    .canonical(pipeline);
                                    if !all.contains(&v) {
                                        all.push(v);
                                    }
                                }
                            }
                        }
                    }
                }
            }
        }
        all
    }

    /// The variant a scene needs, from its data: a term whose colour is zero for every
    /// material and light pair is dropped; normals need no transform under translations, `M n`
    /// under rotations with uniform scale, and otherwise the in-shader cofactor where `base` asks
    /// for it (as [`Variant::COMPLETE`] does) or the CPU-computed matrix (any other `base`). The
    /// CPU matrix is as accurate and cheaper per vertex (`docs/bench/`) where the CPU has each
    /// object's model matrix; the cofactor needs nothing from the CPU. The surface moves only if
    /// the scene says so. The numeric path is the ordinary one unless `base` asks for the full
    /// range or the scene leaves the ordinary domain: a light, camera or the drawn extent at
    /// [`ORDINARY_COORDINATE`] or beyond, or a model whose scales leave [`ORDINARY_SCALES`].
    /// Shading rate and specular lobe come from `base`, and so does every term the data keeps.
    pub fn for_scene(base: Variant, data: &SceneData<'_>) -> Variant {
        let used = |pick: fn(&Material, &Light) -> bool| {
            data.materials
                .iter()
                .any(|m| data.lights.iter().any(|l| pick(m, l)))
        };
        let ambient = base.ambient && used(|m, l| nonzero(m.ambient, l.ambient));
        let diffuse = base.diffuse && used(|m, l| nonzero(m.diffuse, l.diffuse));
        let specular = base
            .specular
            .filter(|_| used(|m, l| nonzero(m.specular, l.specular)));
        let normals = if data.models.iter().all(is_translation) {
            NormalTransform::None
        } else if data.models.iter().all(is_rigid) {
            NormalTransform::Rigid
        } else if base.normals == NormalTransform::Cofactor {
            NormalTransform::Cofactor
        } else {
            NormalTransform::CpuMatrix
        };
        let ordinary = is_ordinary(data);
        Variant {
            ambient,
            diffuse,
            specular,
            shading: base.shading,
            normals,
            animated: data.animated,
            range: if base.range == NumericRange::Full || !ordinary {
                NumericRange::Full
            } else {
                NumericRange::Ordinary
            },
        }
    }

    /// The flags of `candela::uber::shade_uber` that switch on this variant's terms.
    pub fn uber_flags(&self) -> u32 {
        use crate::reference::{UBER_AMBIENT, UBER_BLINN_PHONG, UBER_DIFFUSE, UBER_SPECULAR};
        let mut flags = 0;
        if self.ambient {
            flags |= UBER_AMBIENT;
        }
        if self.diffuse {
            flags |= UBER_DIFFUSE;
        }
        match self.specular {
            Some(SpecularModel::Phong) => flags |= UBER_SPECULAR,
            Some(SpecularModel::BlinnPhong) => flags |= UBER_SPECULAR | UBER_BLINN_PHONG,
            None => {}
        }
        flags
    }

    /// A name such as `lit.ambient+diffuse+phong.per_fragment.cofactor`, unique per pipeline.
    pub fn name(&self, pipeline: Pipeline) -> String {
        let v = self.canonical(pipeline);
        if pipeline == Pipeline::Lamp {
            return "lamp".to_string();
        }
        let mut terms = Vec::new();
        if v.ambient {
            terms.push("ambient");
        }
        if v.diffuse {
            terms.push("diffuse");
        }
        match v.specular {
            Some(SpecularModel::Phong) => terms.push("phong"),
            Some(SpecularModel::BlinnPhong) => terms.push("blinn"),
            None => {}
        }
        if terms.is_empty() {
            terms.push("unlit");
        }
        let mut name = format!("{}.{}", pipeline.name(), terms.join("+"));
        if v.has_direct_light() {
            let shading = match v.shading {
                Shading::PerFragment => "per_fragment",
                Shading::PerVertex => "per_vertex",
            };
            let normals = match v.normals {
                NormalTransform::None => "no_normal_transform",
                NormalTransform::Rigid => "rigid",
                NormalTransform::CpuMatrix => "cpu_matrix",
                NormalTransform::Cofactor => "cofactor",
            };
            name = format!("{name}.{shading}.{normals}");
        }
        if pipeline == Pipeline::Surface {
            name.push_str(if v.animated { ".animated" } else { ".static" });
        }
        if v.range == NumericRange::Full {
            name.push_str(".full_range");
        }
        name
    }
}

impl fmt::Display for Variant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name(Pipeline::Lit))
    }
}

/// Whether every light, camera, the drawn extent and every model's scales are inside the
/// ordinary numeric path's domain.
fn is_ordinary(data: &SceneData<'_>) -> bool {
    let inside = |v: Vec3| v.abs().max_element() < ORDINARY_COORDINATE;
    let positions = data
        .lights
        .iter()
        .map(|l| Vec3::from(l.position))
        .chain(data.cameras.iter().copied())
        .all(inside);
    let extent = data.extent.abs() < ORDINARY_COORDINATE;
    let scales = data.models.iter().all(|m| {
        let (lo, hi) = singular_value_range(&upper3(m));
        // A zero scale flattens exactly (the cofactor handles it); a tiny one may underflow.
        (lo == 0.0 || lo >= ORDINARY_SCALES.0) && hi <= ORDINARY_SCALES.1
    });
    positions && extent && scales
}

/// The smallest and largest singular values of `m`. The largest is the square root of the
/// largest eigenvalue of `M^T M`, from its characteristic polynomial (accurate to f64 rounding
/// relative to itself); the smallest is `1 / sigma_max(M^-1)`, so that it too is accurate
/// relative to itself (the polynomial's smallest root would cancel), and 0 for a singular M.
fn singular_value_range(m: &DMat3) -> (f64, f64) {
    let largest = largest_singular_value(m);
    let smallest = if m.determinant() == 0.0 {
        0.0
    } else {
        1.0 / largest_singular_value(&m.inverse())
    };
    (smallest, largest)
}

fn largest_singular_value(m: &DMat3) -> f64 {
    let g = m.transpose() * *m;
    let [a, b, c] = [g.x_axis, g.y_axis, g.z_axis];
    let q = (a.x + b.y + c.z) / 3.0;
    let p1 = a.y * a.y + a.z * a.z + b.z * b.z;
    let p2 = (a.x - q).powi(2) + (b.y - q).powi(2) + (c.z - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    if !(p > 0.0 && p.is_finite()) {
        return q.max(0.0).sqrt();
    }
    let shifted = (g - DMat3::from_diagonal(DVec3::splat(q))) * (1.0 / p);
    let r = (shifted.determinant() / 2.0).clamp(-1.0, 1.0);
    (q + 2.0 * p * (r.acos() / 3.0).cos()).max(0.0).sqrt()
}

fn nonzero(a: [f32; 3], b: [f32; 3]) -> bool {
    (0..3).any(|i| a[i] * b[i] != 0.0)
}

/// Relative tolerance for recognising translations and rotations with uniform scale: the
/// rounding of an f32 matrix built from f64 trigonometry, with room to spare. A matrix this close
/// to rigid gives normals within about this angle of the true ones when taken as rigid.
const RIGID_TOLERANCE: f64 = 1e-5;

fn upper3(m: &Mat4) -> DMat3 {
    DMat3::from_mat4(m.as_dmat4())
}

fn is_translation(m: &Mat4) -> bool {
    let a = upper3(m);
    (a - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .all(|x| x.abs() <= RIGID_TOLERANCE)
}

/// `M^T M = s^2 I` with s > 0 (a rotation, possibly mirrored, times a uniform scale).
fn is_rigid(m: &Mat4) -> bool {
    let a = upper3(m);
    let gram = a.transpose() * a;
    let s2 = (gram.x_axis.x + gram.y_axis.y + gram.z_axis.z) / 3.0;
    if !(s2 > 0.0 && s2.is_finite()) {
        return false;
    }
    let residual = (gram - DMat3::from_diagonal(DVec3::splat(s2))).to_cols_array();
    residual.iter().all(|x| x.abs() <= RIGID_TOLERANCE * s2)
}
