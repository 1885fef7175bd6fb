//! The pipeline shaders of `wgsl/pipelines/`, composed per [`Variant`] and cached.

use std::collections::HashMap;
use std::sync::Arc;

use crate::defs::SRGB_TARGET;
use crate::variant::{Pipeline, Variant};
use crate::{Composed, Error, ShaderDefValue, Shaders};

/// `wgsl/pipelines/lit.wgsl`: the lit object, the surface, world or view space.
pub const LIT: &str = include_str!("../wgsl/pipelines/lit.wgsl");
/// `wgsl/pipelines/lamp.wgsl`: the lamp.
pub const LAMP: &str = include_str!("../wgsl/pipelines/lamp.wgsl");
/// `wgsl/pipelines/lights.wgsl`: a mesh lit by a scene's lights of any kinds, specialised or
/// dynamic ([`Variant::lights`]).
pub const LIGHTS: &str = include_str!("../wgsl/pipelines/lights.wgsl");

/// The file name and source of a pipeline's shader.
pub fn source(pipeline: Pipeline) -> (&'static str, &'static str) {
    match pipeline {
        Pipeline::Lamp => ("lamp.wgsl", LAMP),
        _ => ("lit.wgsl", LIT),
    }
}

/// Composed, validated and compacted pipeline shaders, one per distinct (pipeline, variant):
/// each variant is composed once, however often it is asked for.
pub struct PipelineShaders {
    shaders: Shaders,
    cache: HashMap<(Pipeline, Variant), Arc<Composed>>,
    lights: HashMap<(Pipeline, Variant), Arc<Composed>>,
    /// The target's defs: `CANDELA_SRGB_TARGET` for a target that encodes sRGB.
    target: Vec<(String, ShaderDefValue)>,
}

impl PipelineShaders {
    /// An empty cache with candela's modules registered, for a target that stores what it is
    /// given (`...Unorm`): composed without target defs.
    pub fn new() -> Result<Self, Error> {
        Self::for_target(false)
    }

    /// An empty cache for a target that encodes sRGB when written (`srgb`, an `...UnormSrgb`
    /// format: every shader composed with `CANDELA_SRGB_TARGET`) or one that stores what it is
    /// given. Either way the pixel holds the same value ([`crate::defs::SRGB_TARGET`]).
    pub fn for_target(srgb: bool) -> Result<Self, Error> {
        let target = if srgb {
            vec![(SRGB_TARGET.to_string(), ShaderDefValue::Bool(true))]
        } else {
            Vec::new()
        };
        Ok(Self {
            shaders: Shaders::new()?,
            cache: HashMap::new(),
            lights: HashMap::new(),
            target,
        })
    }

    /// `defs` and the target's.
    fn with_target(
        &self,
        mut defs: Vec<(String, ShaderDefValue)>,
    ) -> Vec<(String, ShaderDefValue)> {
        defs.extend(self.target.iter().cloned());
        defs
    }

    /// The shader of `pipeline` for `variant` (taken in its canonical form), composed on first
    /// use. Compaction leaves only what the entry points use.
    pub fn get(&mut self, pipeline: Pipeline, variant: Variant) -> Result<Arc<Composed>, Error> {
        let key = (pipeline, variant.canonical(pipeline));
        if let Some(composed) = self.cache.get(&key) {
            return Ok(composed.clone());
        }
        let (file, source) = source(pipeline);
        let defs = self.with_target(key.1.defs(pipeline));
        let composed = self.shaders.compose(file, source, &defs)?;
        let composed = Arc::new(crate::compact(file, composed)?);
        self.cache.insert(key, composed.clone());
        Ok(composed)
    }

    /// The light pipeline (`wgsl/pipelines/lights.wgsl`) for `variant` (taken in its canonical
    /// form, [`Variant::canonical_lights`]) with [`Variant::light_pipeline_defs`], composed on
    /// first use and compacted.
    pub fn lights(&mut self, variant: Variant) -> Result<Arc<Composed>, Error> {
        self.lights_with(Pipeline::Lit, variant)
    }

    /// The light pipeline drawing `pipeline`'s geometry: a mesh with normals ([`Pipeline::Lit`],
    /// as [`PipelineShaders::lights`]) or the lecture's ripple on a grid ([`Pipeline::Surface`],
    /// with [`Variant::light_pipeline_defs_with`]), `variant` taken in its canonical form
    /// ([`Variant::canonical_lights_with`]). The light pipeline lights in world space and is not
    /// the lamp: other pipelines are an [`Error::Input`].
    pub fn lights_with(
        &mut self,
        pipeline: Pipeline,
        variant: Variant,
    ) -> Result<Arc<Composed>, Error> {
        if !matches!(pipeline, Pipeline::Lit | Pipeline::Surface) {
            return Err(Error::Input(format!(
                "the light pipeline draws meshes (lit) or the surface (surface), not {}",
                pipeline.name()
            )));
        }
        let key = (pipeline, variant.canonical_lights_with(pipeline));
        if let Some(composed) = self.lights.get(&key) {
            return Ok(composed.clone());
        }
        let file = "lights.wgsl";
        let defs = self.with_target(key.1.light_pipeline_defs_with(pipeline));
        let composed = self.shaders.compose(file, LIGHTS, &defs)?;
        let composed = Arc::new(crate::compact(file, composed)?);
        self.lights.insert(key, composed.clone());
        Ok(composed)
    }

    /// How many variants have been composed (light pipelines included).
    pub fn composed(&self) -> usize {
        self.cache.len() + self.lights.len()
    }
}
