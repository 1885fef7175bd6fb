//! The f64 twin of every public WGSL function: same names, same argument order, glam's `DVec2`,
//! `DVec3` and `DMat3` for WGSL's `vec2<f32>`, `vec3<f32>` and `mat3x3<f32>`.
//!
//! This is the truth the GPU is measured against. It is written for clarity and accuracy: the
//! formulas as the lecture states them, in f64, with the degenerate points defined the same way
//! the WGSL documents them (never by copying the WGSL's f32 shortcuts).
//!
//! Each twin is declared beside its bound and its GPU case, in its module's Rust file
//! (`src/functions/<module>.rs`, its `twin` part); this page lists them all.

macro_rules! twins {
    ($m:ident) => {
        pub use crate::functions::$m::twin::*;
    };
}
each_module_with_twins!(twins);
