//! Shared by the test binaries: one device per process, and a WGSL struct's layout against its
//! Rust mirror.
// Each test binary compiles this module and uses part of it.
#![allow(dead_code)]

use candela::gpu::Gpu;

/// The process's GPU. Without an adapter the test fails with the message that says how to
/// install a software one: CI installs lavapipe, so a missing adapter is an error, not a skip.
pub fn gpu() -> &'static Gpu {
    match Gpu::shared() {
        Ok(gpu) => gpu,
        Err(e) => panic!("{e}"),
    }
}

/// The size and member offsets of the struct whose name starts with `name` in the composed
/// `source`, from naga's layouter, equal the Rust ones.
pub fn assert_layout(source: &str, name: &str, rust_size: usize, rust: &[(&str, usize)]) {
    let composed = candela::Shaders::new()
        .unwrap()
        .compose("layout.wgsl", source, &[])
        .unwrap();
    let module = composed.module;
    let mut layouter = naga::proc::Layouter::default();
    layouter.update(module.to_ctx()).unwrap();
    let (handle, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref().is_some_and(|n| n.starts_with(name)))
        .unwrap_or_else(|| panic!("no struct {name}"));
    let naga::TypeInner::Struct { members, .. } = &ty.inner else {
        panic!("{name} is not a struct")
    };
    assert_eq!(layouter[handle].size as usize, rust_size, "size of {name}");
    assert_eq!(members.len(), rust.len(), "members of {name}");
    for (member, (rust_name, rust_offset)) in members.iter().zip(rust) {
        let member_name = member.name.clone().unwrap_or_default();
        assert_eq!(
            (member_name.as_str(), member.offset as usize),
            (*rust_name, *rust_offset),
            "{name}"
        );
    }
}
