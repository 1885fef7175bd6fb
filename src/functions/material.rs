//! `candela::material` (`wgsl/material.wgsl`) on the Rust side. The module declares structs and
//! no functions: their twins, `DMaterial` and `DLight`, are declared with their layouts in
//! [`crate::layout`].

pub mod twin {
    pub use crate::layout::{DLight, DMaterial};
}
