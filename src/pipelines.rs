//! The pipeline shaders of `wgsl/pipelines/`, composed per [`Variant`] and cached.

use std::collections::HashMap;
use std::sync::Arc;

use crate::variant::{Pipeline, Variant};
use crate::{Composed, Error, Shaders};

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
}

impl PipelineShaders {
    /// An empty cache with candela's modules registered.
    pub fn new() -> Result<Self, Error> {
        Ok(Self {
            shaders: Shaders::new()?,
            cache: HashMap::new(),
            lights: HashMap::new(),
        })
    }

    /// The shader of `pipeline` for `variant` (taken in its canonical form), composed on first
    /// use. Compaction leaves only what the entry points use.
    pub fn get(&mut self, pipeline: Pipeline, variant: Variant) -> Result<Arc<Composed>, Error> {
        let key = (pipeline, variant.canonical(pipeline));
        if let Some(composed) = self.cache.get(&key) {
            return Ok(composed.clone());
        }
        let (file, source) = source(pipeline);
        let composed = self.shaders.compose(file, source, &key.1.defs(pipeline))?;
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
        let composed =
            self.shaders
                .compose(file, LIGHTS, &key.1.light_pipeline_defs_with(pipeline))?;
        let composed = Arc::new(crate::compact(file, composed)?);
        self.lights.insert(key, composed.clone());
        Ok(composed)
    }

    /// How many variants have been composed (light pipelines included).
    pub fn composed(&self) -> usize {
        self.cache.len() + self.lights.len()
    }
}
