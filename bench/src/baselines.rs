//! The formulas candela is measured against, in `bench/wgsl/baselines/`: the textbook ones it
//! replaces (`baselines::naive`) and other ways to compute the same terms (`baselines::specular`,
//! `baselines::surface`). They are not part of the lighting API: `bench/tests/baselines.rs` shows
//! the naive ones failing where candela's do not, and the benchmarks time all of them.

use candela::{Error, Shaders};

/// `bench/wgsl/baselines/naive.wgsl` (`baselines::naive`): the lecture's inverse-transpose, ripple
/// normal and f32-time height, the unguarded Phong term, WGSL's own `normalize`.
pub const NAIVE: &str = include_str!("../wgsl/baselines/naive.wgsl");
/// `bench/wgsl/baselines/specular.wgsl` (`baselines::specular`): the specular power as `exp2(s log2 x)`,
/// by repeated squaring, and by Schlick's rational stand-in, and `shade` with the one chosen.
pub const SPECULAR: &str = include_str!("../wgsl/baselines/specular.wgsl");
/// `bench/wgsl/baselines/surface.wgsl` (`baselines::surface`): the ripple's normal by forward and by
/// central finite differences.
pub const SURFACE: &str = include_str!("../wgsl/baselines/surface.wgsl");

/// Every baseline module as `(file name, source)`, each after the modules it imports.
pub const BASELINES: [(&str, &str); 3] = [
    ("naive.wgsl", NAIVE),
    ("specular.wgsl", SPECULAR),
    ("surface.wgsl", SURFACE),
];

/// Adds every baseline module to `shaders`, so its shaders can `#import baselines::...`.
pub fn register(shaders: &mut Shaders) -> Result<(), Error> {
    for (file, source) in BASELINES {
        shaders.add_module(file, source)?;
    }
    Ok(())
}
