//! What a scene needs, and the shader defs that leave out the rest.
//!
//! A [`Variant`] describes which parts of the lighting model a scene uses. It maps to shader defs
//! ([`Variant::defs`]) that candela's modules and pipeline shaders test, so a scene's pipeline
//! compiles only what it uses. It can be set by hand or derived from the scene's data
//! ([`Variant::for_scene`]): materials and lights with no specular colour need no specular code,
//! rotations with uniform scale need no normal matrix, a static surface needs no phase uniform.
//! Without defs, every module is the complete model.
//!
//! The same holds for a scene's lights ([`crate::lights::SceneLights`]): [`Variant::lights`]
//! says how they reach the shader, specialised (the counts of each kind fixed at composition,
//! so a kind the scene lacks compiles to nothing) or dynamic (one shader for any list), and
//! [`Variant::light_defs`] gives the defs of `candela::lights` and `candela::light_list`.

use std::fmt;

use glam::{DMat3, DVec3, Mat4, Vec3};
use naga_oil::compose::ShaderDefValue;

use crate::defs::PbrTerms;
pub use crate::defs::{
    Lobe, NormalTransform, NumericRange, ORDINARY_COORDINATE, ORDINARY_SCALES, Shading, Terms,
};
use crate::layout::PbrMaterial;
use crate::lights::{LightCounts, LightKind, LightSource, SceneLights};
use crate::{Light, Material, defs};

/// The pipeline shaders of `wgsl/pipelines/`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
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

/// How a scene's lights reach the shader: what a shader importing `candela::lights` or
/// `candela::light_list` is composed for. The lecture's pipelines (one
/// `candela::material::Light`) do not read it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum LightLayout {
    /// Specialised (`candela::lights`): the count of each kind fixed when the shader is
    /// composed; a kind with none compiles to nothing. Its uniform must fit WebGPU's default
    /// binding ([`crate::layout::MAX_UNIFORM_BINDING_SIZE`]): counts past it are refused when the
    /// shader is composed ([`crate::Error::UniformTooLarge`]), and such a scene takes `Dynamic`.
    Specialised(LightCounts),
    /// Dynamic (`candela::light_list`): one shader for any number of lights of any kinds.
    Dynamic(ListBuffer),
}

/// Where the dynamic light list lives.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum ListBuffer {
    /// A read-only storage buffer of any length (the default).
    Storage,
    /// A uniform buffer of `capacity` lights, for adapters without storage buffers in fragment
    /// shaders (`CANDELA_LIGHT_LIST_UNIFORM`); 96 bytes a light.
    Uniform {
        /// Lights the buffer holds (512 fit WebGPU's default 64 KiB; a capacity past it is
        /// refused when the shader is composed, as for `Specialised`).
        capacity: u32,
    },
}

/// What a scene's pipeline computes. The complete model is [`Variant::COMPLETE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Variant {
    /// The ambient term.
    pub ambient: bool,
    /// The diffuse term.
    pub diffuse: bool,
    /// The specular term and its lobe, or none.
    pub specular: Option<Lobe>,
    /// Per fragment or per vertex.
    pub shading: Shading,
    /// How normals reach world space.
    pub normals: NormalTransform,
    /// Whether the surface moves (a phase uniform); only the surface pipeline reads it.
    pub animated: bool,
    /// The numeric path.
    pub range: NumericRange,
    /// How the scene's lights reach the shader; only shaders lit by `candela::lights` or
    /// `candela::light_list` read it (see [`Variant::light_defs`]).
    pub lights: LightLayout,
    /// Physically based shading (`candela::pbr`: Burley's diffuse and Cook-Torrance's lobe for a
    /// metallic-roughness material) instead of the lecture's Phong model. Only the light
    /// pipeline reads it (`wgsl/pipelines/lights.wgsl` under `CANDELA_PBR`); the lecture's
    /// pipelines are Phong's.
    pub pbr: bool,
    /// With `pbr`, the specular lobe compensated for the energy single scattering loses
    /// (`CANDELA_MULTISCATTER`); not read without `pbr` or without the specular term.
    pub multiscatter: bool,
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
    /// The scene's light sources (directional, point and spot lights), for shaders lit by
    /// `candela::lights` or `candela::light_list`.
    pub scene_lights: Option<&'a SceneLights>,
    /// Every physically based material drawn with the pipeline; read instead of `materials`
    /// when the variant is physically based.
    pub pbr_materials: &'a [PbrMaterial],
}

impl Variant {
    /// Everything: ambient, diffuse and Phong specular, per fragment, normals by the in-shader
    /// cofactor, animated, on the ordinary numeric path, one light of each kind (specialised).
    /// The same as composing without defs.
    pub const COMPLETE: Variant = Variant {
        ambient: true,
        diffuse: true,
        specular: Some(Lobe::Phong),
        shading: Shading::PerFragment,
        normals: NormalTransform::Cofactor,
        animated: true,
        range: NumericRange::Ordinary,
        lights: LightLayout::Specialised(LightCounts::ONE_EACH),
        pbr: false,
        multiscatter: false,
    };

    /// Whether any term needs the light's direction (diffuse or specular).
    pub fn has_direct_light(&self) -> bool {
        self.diffuse || self.specular.is_some()
    }

    /// The same variant with the choices that cannot matter to `pipeline` made the cheapest way,
    /// so that equal pipelines have equal descriptions: without direct light, normals and shading
    /// rate do not matter; only the surface moves; the lamp computes nothing; the lecture's
    /// pipelines light with one `candela::material::Light`, whatever [`Variant::lights`] says.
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
                lights: Variant::COMPLETE.lights,
                pbr: false,
                multiscatter: false,
            };
        }
        self.lights = Variant::COMPLETE.lights;
        self.pbr = false;
        self.multiscatter = false;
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

    /// The same variant with what cannot matter to the light pipeline
    /// (`wgsl/pipelines/lights.wgsl`) made the cheapest way: it shades per fragment and nothing
    /// moves; without direct light the normals do not matter; a physically based variant has
    /// no lobe to choose (its specular term is written `Some(Lobe::Phong)`), and compensates
    /// only a specular term; a Phong variant does not compensate.
    pub fn canonical_lights(mut self) -> Variant {
        self.shading = Shading::PerFragment;
        self.animated = false;
        if self.pbr {
            self.specular = self.specular.map(|_| Lobe::Phong);
        }
        self.multiscatter = self.pbr && self.multiscatter && self.specular.is_some();
        if !self.has_direct_light() {
            self.normals = NormalTransform::None;
            self.range = NumericRange::Ordinary;
        }
        self
    }

    /// [`Variant::canonical_lights`] for the light pipeline drawing `pipeline`'s geometry: the
    /// surface ([`Pipeline::Surface`]) keeps whether it moves.
    pub fn canonical_lights_with(self, pipeline: Pipeline) -> Variant {
        let mut v = self.canonical_lights();
        if pipeline == Pipeline::Surface {
            v.animated = self.animated;
        }
        v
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
                Some(lobe) => names.extend(lobe.def()),
            }
            if v.shading == Shading::PerVertex {
                names.push(defs::PER_VERTEX);
            }
            names.extend(v.normals_def());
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
        let speculars = [None, Some(Lobe::Phong), Some(Lobe::BlinnPhong)];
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
                                        lights: Variant::COMPLETE.lights,
                                        pbr: false,
                                        multiscatter: false,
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
    /// material and light pair is dropped (the lights being the single lights, the scene's light
    /// sources and, for the ambient term, the scene's ambient light); normals need no transform
    /// under translations, `M n`
    /// under rotations with uniform scale, and otherwise the CPU-computed normal matrix: the
    /// scene's models are on the CPU, and there it is as accurate as the in-shader cofactor at
    /// less than half its time (the normal-transform group of `docs/bench/`, decided on
    /// lavapipe). A shader composed without defs keeps the cofactor, which needs nothing from the
    /// CPU; ask for it with `Variant { normals: NormalTransform::Cofactor, ..derived }`. The
    /// surface moves only if
    /// the scene says so. The numeric path is the ordinary one unless `base` asks for the full
    /// range or the scene leaves the ordinary domain: a light (or light source), camera or the drawn extent at
    /// [`ORDINARY_COORDINATE`] or beyond, or a model whose scales leave [`ORDINARY_SCALES`].
    /// Shading rate and specular lobe come from `base`, and so does every term the data keeps.
    /// With light sources, a specialised `base` takes the scene's count of each kind (two point
    /// lights and no spotlight: no spot code at all); a dynamic one stays dynamic.
    ///
    /// A physically based `base` ([`Variant::pbr`]) reads [`SceneData::pbr_materials`] and the
    /// light sources instead: the ambient term where a base colour meets an ambient intensity,
    /// Burley's lobe where a diffuse colour `base_color (1 - metallic)` meets a radiance, the
    /// specular lobe wherever a radiance is not zero, and the multiple-scattering compensation
    /// (where `base` asks for it) only where [`compensation_matters`] for some material: a
    /// scene of smooth or dielectric materials does not pay for it.
    pub fn for_scene(base: Variant, data: &SceneData<'_>) -> Variant {
        let sources = data.scene_lights.map_or(&[][..], SceneLights::lights);
        let used = |pick: fn(&Material, [f32; 3], [f32; 3], [f32; 3]) -> bool| {
            data.materials.iter().any(|m| {
                data.lights
                    .iter()
                    .any(|l| pick(m, l.ambient.into(), l.diffuse.into(), l.specular.into()))
                    || sources.iter().any(|s| {
                        let i = s.intensities();
                        pick(m, i.ambient.into(), i.diffuse.into(), i.specular.into())
                    })
            })
        };
        let scene_ambient = data.scene_lights.map_or([0.0; 3], |s| s.ambient().into());
        let ambient = base.ambient
            && (used(|m, a, _, _| nonzero(m.ambient.into(), a))
                || data
                    .materials
                    .iter()
                    .any(|m| nonzero(m.ambient.into(), scene_ambient)));
        let diffuse = base.diffuse && used(|m, _, d, _| nonzero(m.diffuse.into(), d));
        let specular = base
            .specular
            .filter(|_| used(|m, _, _, s| nonzero(m.specular.into(), s)));
        let normals = if data.models.iter().all(is_translation) {
            NormalTransform::None
        } else if data.models.iter().all(is_rigid) {
            NormalTransform::Rigid
        } else {
            NormalTransform::CpuMatrix
        };
        let ordinary = is_ordinary(data);
        let lights = match (base.lights, data.scene_lights) {
            (LightLayout::Specialised(_), Some(scene)) => LightLayout::Specialised(scene.counts()),
            (layout, _) => layout,
        };
        let (ambient, diffuse, specular, multiscatter) = if base.pbr {
            let terms = pbr_needs(base, data.pbr_materials, sources, scene_ambient);
            let lobe = base.specular.filter(|_| terms.specular);
            (terms.ambient, terms.diffuse, lobe, terms.multiscatter)
        } else {
            (ambient, diffuse, specular, false)
        };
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
            lights,
            pbr: base.pbr,
            multiscatter,
        }
    }

    /// The shader defs of `candela::lights` and `candela::light_list` for this variant, for a
    /// shader of your own lit by them: the terms (`CANDELA_NO_AMBIENT`, `CANDELA_NO_DIFFUSE`,
    /// `CANDELA_NO_SPECULAR`, `CANDELA_BLINN_PHONG`), then for a specialised layout each kind's
    /// count (`CANDELA_POINT_LIGHTS = 2`, or `CANDELA_NO_SPOT_LIGHTS` for none), for a dynamic
    /// one the buffer (`CANDELA_LIGHT_LIST_UNIFORM` and its capacity where it is not 512); on the
    /// full-range path, `CANDELA_FULL_RANGE`.
    ///
    /// ```
    /// use candela::lights::LightCounts;
    /// use candela::variant::{LightLayout, Variant};
    /// let two_points = Variant {
    ///     lights: LightLayout::Specialised(LightCounts { directional: 0, point: 2, spot: 0 }),
    ///     ..Variant::COMPLETE
    /// };
    /// let defs: Vec<String> = two_points.light_defs().into_iter().map(|(name, _)| name).collect();
    /// assert_eq!(defs, ["CANDELA_NO_DIRECTIONAL_LIGHTS", "CANDELA_POINT_LIGHTS", "CANDELA_NO_SPOT_LIGHTS"]);
    /// ```
    pub fn light_defs(&self) -> Vec<(String, ShaderDefValue)> {
        let flag = |name: &str| (name.to_string(), ShaderDefValue::Bool(true));
        let value = |name: &str, n: u32| (name.to_string(), ShaderDefValue::UInt(n));
        let mut out: Vec<(String, ShaderDefValue)> =
            self.term_defs().into_iter().map(flag).collect();
        if self.pbr_terms().multiscatter {
            out.push(flag(defs::MULTISCATTER));
        }
        match self.lights {
            LightLayout::Specialised(counts) => {
                let kinds = [
                    (
                        LightKind::Directional,
                        defs::DIRECTIONAL_LIGHTS,
                        defs::NO_DIRECTIONAL_LIGHTS,
                    ),
                    (LightKind::Point, defs::POINT_LIGHTS, defs::NO_POINT_LIGHTS),
                    (LightKind::Spot, defs::SPOT_LIGHTS, defs::NO_SPOT_LIGHTS),
                ];
                for (kind, count, none) in kinds {
                    match counts.of(kind) {
                        0 => out.push(flag(none)),
                        n => out.push(value(count, n)),
                    }
                }
            }
            LightLayout::Dynamic(ListBuffer::Storage) => {}
            LightLayout::Dynamic(ListBuffer::Uniform { capacity }) => {
                out.push(flag(defs::LIGHT_LIST_UNIFORM));
                if capacity != crate::layout::DEFAULT_LIGHT_LIST_CAPACITY {
                    out.push(value(defs::LIGHT_LIST_CAPACITY, capacity));
                }
            }
        }
        out
    }

    /// Every def of this variant that candela's modules read, for any shader that imports them:
    /// the terms and the lobe, the numeric path, the lights ([`Variant::light_defs`]) and the
    /// normal transform. Nothing of candela's own pipelines (their space, the surface, the
    /// shading rate): a shader of one's own decides those.
    pub fn module_defs(&self) -> Vec<(String, ShaderDefValue)> {
        let mut out = self.light_defs();
        out.extend(
            self.normals_def()
                .map(|d| (d.to_string(), ShaderDefValue::Bool(true))),
        );
        out
    }

    /// [`Variant::module_defs`] that a shader of one's own reads: those of the candela modules
    /// its `source` imports (and theirs), and those its own `#ifdef`s name. Pass them to
    /// [`crate::Shaders::compose`] with the same source.
    ///
    /// ```
    /// use candela::variant::Variant;
    /// use candela::defs::Lobe;
    ///
    /// let source = "#import candela::phong::shade\n\
    ///               @fragment fn fs() -> @location(0) vec4<f32> { return vec4<f32>(1.0); }";
    /// let blinn = Variant { specular: Some(Lobe::BlinnPhong), ..Variant::COMPLETE };
    /// let defs = blinn.defs_for_source(source);
    /// let names: Vec<&str> = defs.iter().map(|(name, _)| name.as_str()).collect();
    /// // candela::phong reads the lobe, not the light counts of candela::lights.
    /// assert_eq!(names, ["CANDELA_BLINN_PHONG"]);
    /// let shader = candela::Shaders::new()?.compose("mine.wgsl", source, &defs)?;
    /// # Ok::<(), candela::Error>(())
    /// ```
    pub fn defs_for_source(&self, source: &str) -> Vec<(String, ShaderDefValue)> {
        let mut read = std::collections::BTreeSet::new();
        crate::modules::collect_defs(source, &mut read);
        for module in crate::modules::imported_modules(source) {
            read.extend(module.defs());
        }
        self.module_defs()
            .into_iter()
            .filter(|(name, _)| read.contains(name))
            .collect()
    }

    /// The normal transform's def; none for the in-shader cofactor.
    fn normals_def(&self) -> Option<&'static str> {
        match self.normals {
            NormalTransform::None => Some(defs::NORMALS_NONE),
            NormalTransform::Rigid => Some(defs::NORMALS_RIGID),
            NormalTransform::CpuMatrix => Some(defs::NORMALS_CPU_MATRIX),
            NormalTransform::Cofactor => None,
        }
    }

    /// The defs of the light pipeline (`wgsl/pipelines/lights.wgsl`): [`Variant::light_defs`],
    /// `CANDELA_LIGHT_LIST` for a dynamic layout or the specialised lights' place in the frame's
    /// group (group 0, binding 1), and the normal transform's def.
    pub fn light_pipeline_defs(&self) -> Vec<(String, ShaderDefValue)> {
        let mut out = self.light_defs();
        match self.lights {
            LightLayout::Dynamic(_) => {
                out.push((defs::LIGHT_LIST.to_string(), ShaderDefValue::Bool(true)));
            }
            LightLayout::Specialised(_) => {
                out.push((defs::LIGHTS_GROUP.to_string(), ShaderDefValue::UInt(0)));
                out.push((defs::LIGHTS_BINDING.to_string(), ShaderDefValue::UInt(1)));
            }
        }
        out.extend(
            self.normals_def()
                .map(|d| (d.to_string(), ShaderDefValue::Bool(true))),
        );
        if self.pbr {
            out.push((defs::PBR.to_string(), ShaderDefValue::Bool(true)));
        }
        out
    }

    /// The defs of the light pipeline drawing `pipeline`'s geometry: [`Variant::light_pipeline_defs`],
    /// and for the surface `CANDELA_SURFACE` (with `CANDELA_STATIC_SURFACE` where it does not
    /// move). Take the variant in its canonical form ([`Variant::canonical_lights_with`]).
    pub fn light_pipeline_defs_with(&self, pipeline: Pipeline) -> Vec<(String, ShaderDefValue)> {
        let mut out = self.light_pipeline_defs();
        if pipeline == Pipeline::Surface {
            out.push((defs::SURFACE.to_string(), ShaderDefValue::Bool(true)));
            if !self.animated {
                out.push((defs::STATIC_SURFACE.to_string(), ShaderDefValue::Bool(true)));
            }
        }
        out
    }

    /// The defs that leave out a term or pick the lobe.
    fn term_defs(&self) -> Vec<&'static str> {
        let mut names = Vec::new();
        if !self.ambient {
            names.push(defs::NO_AMBIENT);
        }
        if !self.diffuse {
            names.push(defs::NO_DIFFUSE);
        }
        match self.specular {
            None => names.push(defs::NO_SPECULAR),
            Some(lobe) => names.extend(lobe.def()),
        }
        if self.range == NumericRange::Full {
            names.push(defs::FULL_RANGE);
        }
        names
    }

    /// A name for a lit-by-lights variant, such as
    /// `lights.2_point.ambient+diffuse+phong.cofactor` or
    /// `light_list.storage.ambient+diffuse+phong.cofactor`.
    pub fn light_name(&self) -> String {
        let layout = match self.lights {
            LightLayout::Specialised(c) => {
                let kinds: Vec<String> = [
                    (c.directional, "directional"),
                    (c.point, "point"),
                    (c.spot, "spot"),
                ]
                .iter()
                .filter(|(n, _)| *n > 0)
                .map(|(n, kind)| format!("{n}_{kind}"))
                .collect();
                let kinds = if kinds.is_empty() {
                    "none".to_string()
                } else {
                    kinds.join("+")
                };
                format!("lights.{kinds}")
            }
            LightLayout::Dynamic(ListBuffer::Storage) => "light_list.storage".to_string(),
            LightLayout::Dynamic(ListBuffer::Uniform { capacity }) => {
                format!("light_list.uniform_{capacity}")
            }
        };
        let mut terms = Vec::new();
        if self.ambient {
            terms.push("ambient");
        }
        if self.pbr {
            let pbr = self.pbr_terms();
            let lobes = [
                (pbr.diffuse, "burley"),
                (pbr.specular, "cook_torrance"),
                (pbr.multiscatter, "multiscatter"),
            ];
            terms.extend(lobes.iter().filter(|(on, _)| *on).map(|(_, name)| *name));
        } else {
            if self.diffuse {
                terms.push("diffuse");
            }
            if let Some(lobe) = self.specular {
                terms.push(lobe.name());
            }
        }
        if terms.is_empty() {
            terms.push("unlit");
        }
        let normals = match self.normals {
            NormalTransform::None => "no_normal_transform",
            NormalTransform::Rigid => "rigid",
            NormalTransform::CpuMatrix => "cpu_matrix",
            NormalTransform::Cofactor => "cofactor",
        };
        let range = match self.range {
            NumericRange::Ordinary => "",
            NumericRange::Full => ".full_range",
        };
        format!("{layout}.{}.{normals}{range}", terms.join("+"))
    }

    /// The light variants `candela variants` lists (every term with Phong's lobe, normals by
    /// the cofactor): the specialised layout with no lights, one directional light, two point
    /// lights (and no specular, as a matte scene derives), one spotlight, one of each, four point
    /// lights and two spotlights; the dynamic list in a storage buffer and in a uniform buffer;
    /// one of each and the storage list again on the full-range path; four point lights and the
    /// storage list shaded physically, and four point lights with the compensated lobe.
    pub fn light_variants() -> Vec<Variant> {
        let counts = |directional, point, spot| {
            LightLayout::Specialised(LightCounts {
                directional,
                point,
                spot,
            })
        };
        let layouts = [
            counts(0, 0, 0),
            counts(1, 0, 0),
            counts(0, 2, 0),
            counts(0, 0, 1),
            counts(1, 1, 1),
            counts(0, 4, 2),
            LightLayout::Dynamic(ListBuffer::Storage),
            LightLayout::Dynamic(ListBuffer::Uniform {
                capacity: crate::layout::DEFAULT_LIGHT_LIST_CAPACITY,
            }),
        ];
        let mut out: Vec<Variant> = layouts
            .into_iter()
            .map(|lights| Variant {
                lights,
                ..Variant::COMPLETE
            })
            .collect();
        out.insert(
            3,
            Variant {
                specular: None,
                lights: counts(0, 2, 0),
                ..Variant::COMPLETE
            },
        );
        for lights in [counts(1, 1, 1), LightLayout::Dynamic(ListBuffer::Storage)] {
            out.push(Variant {
                lights,
                range: NumericRange::Full,
                ..Variant::COMPLETE
            });
        }
        for lights in [counts(0, 4, 0), LightLayout::Dynamic(ListBuffer::Storage)] {
            out.push(Variant {
                lights,
                pbr: true,
                ..Variant::COMPLETE
            });
        }
        out.push(Variant {
            lights: counts(0, 4, 0),
            pbr: true,
            multiscatter: true,
            ..Variant::COMPLETE
        });
        out
    }

    /// The flags of `candela::uber::shade_uber` that switch on this variant's terms.
    pub fn uber_flags(&self) -> u32 {
        self.terms().uber_flags()
    }

    /// The terms the variant computes: what its shaders' term and lobe defs leave in, and what
    /// the twins of its shaders take (`reference::shade_with(variant.terms(), ...)`).
    pub fn terms(&self) -> Terms {
        Terms {
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular,
        }
    }

    /// The physically based terms the variant computes (with [`Variant::pbr`]): what its term
    /// defs and `CANDELA_MULTISCATTER` leave in, and what the twins of the physically based
    /// shaders take (`reference::pbr_shade_lights_with(variant.pbr_terms(), ...)`). The
    /// compensation only with the specular term.
    pub fn pbr_terms(&self) -> PbrTerms {
        PbrTerms {
            ambient: self.ambient,
            diffuse: self.diffuse,
            specular: self.specular.is_some(),
            multiscatter: self.pbr && self.multiscatter && self.specular.is_some(),
        }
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
        if let Some(lobe) = v.specular {
            terms.push(lobe.name());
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
        .map(|l| l.position)
        .chain(
            data.scene_lights
                .iter()
                .flat_map(|s| s.lights().iter().filter_map(LightSource::position)),
        )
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

/// The physically based terms a scene's materials and light sources need, each only where
/// `base` has it: ambient where a base colour meets an ambient intensity (a source's or the
/// scene's), Burley's lobe where a diffuse colour (`base_color (1 - metallic)`) meets a
/// radiance, the specular lobe wherever a radiance is not zero (Schlick's f90 is 1: every
/// material reflects at grazing angles), and its compensation where
/// [`compensation_matters`] for some material.
fn pbr_needs(
    base: Variant,
    materials: &[PbrMaterial],
    sources: &[LightSource],
    scene_ambient: [f32; 3],
) -> PbrTerms {
    let intensities = || sources.iter().map(LightSource::intensities);
    let lit = |colour: [f32; 3], pick: fn(crate::lights::Intensities) -> Vec3| {
        intensities().any(|i| nonzero(colour, pick(i).into()))
    };
    let radiance = intensities().any(|i| i.diffuse != Vec3::ZERO);
    let ambient = materials.iter().any(|m| {
        let base_color = m.base_color.into();
        nonzero(base_color, scene_ambient) || lit(base_color, |i| i.ambient)
    });
    let diffuse = materials.iter().any(|m| {
        let colour = crate::reference::pbr_diffuse_color((*m).into()).as_vec3();
        lit(colour.into(), |i| i.diffuse)
    });
    let specular = base.specular.is_some() && radiance;
    PbrTerms {
        ambient: base.ambient && ambient,
        diffuse: base.diffuse && diffuse,
        specular,
        multiscatter: base.multiscatter && specular && materials.iter().any(compensation_matters),
    }
}

/// The multiple-scattering compensation changes no material's lobe by this much or more,
/// relatively, where [`Variant::for_scene`] leaves it out: half a step of an 8-bit target.
pub const MULTISCATTER_NEGLIGIBLE: f64 = 1.0 / 512.0;

/// Whether the compensation of `material`'s lobe, `1 + f0 (1 / E(n.v, alpha) - 1)` with E the
/// shader's fit (`specular_albedo`), departs from 1 by [`MULTISCATTER_NEGLIGIBLE`] or more at
/// some view angle: its largest f0 channel, n.v from 1/64 to 1 in steps of 1/64 (the fit is
/// smooth in n.v). A dielectric's f0 of 0.04 scales the loss down: smooth dielectrics (perceptual
/// roughness below about 0.1) need no compensation. Metals need it at every roughness, for the
/// grazing angles.
pub fn compensation_matters(material: &PbrMaterial) -> bool {
    use crate::reference::{pbr_f0, roughness_from_perceptual, specular_albedo};
    let twin = (*material).into();
    let f0 = pbr_f0(twin).max_element().max(0.0);
    let alpha = roughness_from_perceptual(twin.perceptual_roughness);
    (1..=64).any(|k| {
        let e = specular_albedo(f64::from(k) / 64.0, alpha).clamp(0.25, 1.0);
        f0 * (1.0 / e - 1.0) >= MULTISCATTER_NEGLIGIBLE
    })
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
