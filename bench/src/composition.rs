//! How long composing and validating the pipeline variants takes, first and from the cache.

use std::time::Instant;

use crate::stats::Spread;
use candela::Error;
use candela::pipelines::PipelineShaders;
use candela::variant::{Pipeline, Variant};

/// Composition times of every pipeline variant, in seconds.
#[derive(Clone, Debug, PartialEq)]
pub struct ComposeTimes {
    /// Variants composed.
    pub variants: usize,
    /// Creating the composer and registering candela's modules.
    pub setup: f64,
    /// First request of each variant: compose, validate, compact.
    pub first: Spread,
    /// The slowest first request, and its variant's name.
    pub slowest: (f64, String),
    /// Every first request together.
    pub total: f64,
    /// A second request of each variant, served from the cache.
    pub cached: Spread,
}

/// Composes every variant of every pipeline twice and times each request.
pub(crate) fn measure() -> Result<ComposeTimes, Error> {
    let start = Instant::now();
    let mut shaders = PipelineShaders::new()?;
    let setup = start.elapsed().as_secs_f64();
    let variants: Vec<(Pipeline, Variant)> = Pipeline::ALL
        .iter()
        .flat_map(|&p| Variant::all(p).into_iter().map(move |v| (p, v)))
        .collect();
    let mut first = Vec::with_capacity(variants.len());
    let mut slowest = (0.0, String::new());
    for &(p, v) in &variants {
        let start = Instant::now();
        shaders.get(p, v)?;
        let t = start.elapsed().as_secs_f64();
        if t > slowest.0 {
            slowest = (t, v.name(p));
        }
        first.push(t);
    }
    let mut cached = Vec::with_capacity(variants.len());
    for &(p, v) in &variants {
        let start = Instant::now();
        shaders.get(p, v)?;
        cached.push(start.elapsed().as_secs_f64());
    }
    Ok(ComposeTimes {
        variants: shaders.composed(),
        setup,
        first: Spread::of(&first),
        slowest,
        total: first.iter().sum(),
        cached: Spread::of(&cached),
    })
}
