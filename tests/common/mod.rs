//! Shared by the test binaries of every crate in the workspace: one device per process, a
//! function's call and kernel, a struct's layout against naga's, the example binaries as cargo
//! built them (next to the test, no older than the sources of the crate that runs it), and
//! whether a window can be opened. The browser tests' browser is in `chromium.rs`.
#![allow(dead_code)]

use candela::gpu::Gpu;
use candela::verify;

/// Random samples per function in the tests that sweep a variant of a case (edge cases come on
/// top).
pub const SAMPLES: usize = 100_000;

/// The process's GPU. Without an adapter the test fails with the message that says how to
/// install a software one: CI installs lavapipe, so a missing adapter is an error, not a skip.
pub fn gpu() -> &'static Gpu {
    match Gpu::shared() {
        Ok(gpu) => gpu,
        Err(e) => panic!("{e}"),
    }
}

/// The call of `function`'s verify case: its path and argument types, as the sweeps run it.
pub fn call(function: &str) -> candela::gpu::Call {
    verify::cases()
        .into_iter()
        .find(|c| c.name() == function)
        .unwrap_or_else(|| panic!("no verify case for {function}"))
        .call
}

/// Runs `function` once per element of `inputs` and returns the packed results.
pub fn run(call: &candela::gpu::Call, inputs: &[f32]) -> Vec<f32> {
    let kernel = gpu().kernel(call).expect("the kernel compiles");
    kernel.run(gpu(), inputs).expect("the kernel runs")
}

/// A member's first 32-bit word, to find where encase placed it.
pub trait FirstWord {
    /// The bits of the member's first scalar.
    fn first_word(&self) -> u32;
}

impl FirstWord for f32 {
    fn first_word(&self) -> u32 {
        self.to_bits()
    }
}
impl FirstWord for u32 {
    fn first_word(&self) -> u32 {
        *self
    }
}
impl FirstWord for glam::Vec3 {
    fn first_word(&self) -> u32 {
        self.x.to_bits()
    }
}
impl FirstWord for glam::Mat3 {
    fn first_word(&self) -> u32 {
        self.x_axis.x.to_bits()
    }
}
impl FirstWord for glam::Mat4 {
    fn first_word(&self) -> u32 {
        self.x_axis.x.to_bits()
    }
}
impl FirstWord for candela::Material {
    fn first_word(&self) -> u32 {
        self.ambient.first_word()
    }
}
impl FirstWord for candela::layout::PbrMaterial {
    fn first_word(&self) -> u32 {
        self.base_color.first_word()
    }
}
impl FirstWord for candela::Light {
    fn first_word(&self) -> u32 {
        self.position.first_word()
    }
}

/// A member's name and how to read its first word.
pub type Member<T> = (&'static str, fn(&T) -> u32);

/// The size of an encase layout and the byte offset of each member as encase places it: the
/// struct read from a buffer whose word `i` holds `i + 1` tells where each member starts.
pub fn encase_offsets<T>(members: &[Member<T>]) -> (usize, Vec<(&'static str, usize)>)
where
    T: encase::ShaderType + encase::ShaderSize + encase::internal::CreateFrom,
{
    let size = T::SHADER_SIZE.get() as usize;
    let counting: Vec<u8> = (1..=size as u32 / 4).flat_map(u32::to_le_bytes).collect();
    let value: T = encase::StorageBuffer::new(counting.as_slice())
        .create()
        .unwrap();
    let offsets = members
        .iter()
        .map(|(name, first_word)| (*name, 4 * (first_word(&value) as usize - 1)))
        .collect();
    (size, offsets)
}

/// `(size, [(member, offset)])` of the encase layout `$ty` for the members listed, in order.
#[macro_export]
macro_rules! encase_layout {
    ($ty:ty: $($field:ident),* $(,)?) => {
        $crate::common::encase_offsets::<$ty>(&[$((stringify!($field), |v: &$ty| {
            $crate::common::FirstWord::first_word(&v.$field)
        })),*])
    };
}

/// The size and member offsets of the struct whose name starts with `name` in the composed
/// `source`, from naga's layouter, equal the Rust ones.
pub fn assert_layout(source: &str, name: &str, (rust_size, rust): (usize, Vec<(&str, usize)>)) {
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
    for (member, (rust_name, rust_offset)) in members.iter().zip(&rust) {
        let member_name = member.name.clone().unwrap_or_default();
        assert_eq!(
            (member_name.as_str(), member.offset as usize),
            (*rust_name, *rust_offset),
            "{name}"
        );
    }
}

/// The example binary `name` that cargo built next to this test, no older than its sources
/// (`cargo test` builds the examples; `cargo test --test NAME` alone does not).
pub fn example(name: &str) -> std::path::PathBuf {
    use std::path::Path;
    let exe = std::env::current_exe().unwrap();
    let dir = exe.parent().unwrap().parent().unwrap().join("examples");
    let path = dir.join(name);
    assert!(
        path.exists(),
        "{} was not built (cargo test builds the examples)",
        path.display()
    );
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let sources = [
        root.join(format!("{name}.rs")),
        root.join("common/mod.rs"),
        root.join("common/window.rs"),
    ];
    for source in sources {
        if let (Some(built), Some(edited)) = (modified(&path), modified(&source)) {
            assert!(
                built >= edited,
                "{} is older than {}: cargo build --examples",
                path.display(),
                source.display()
            );
        }
    }
    path
}

/// Whether the window tests can run: Xvfb is there, or (outside CI) it says why they are skipped.
pub fn have_xvfb() -> bool {
    if std::process::Command::new("xvfb-run")
        .arg("--help")
        .output()
        .is_err()
    {
        // CI installs Xvfb, so there a missing one is a failure, not a skip.
        assert!(
            std::env::var_os("CI").is_none(),
            "xvfb-run is not installed (apt-get install xvfb): the window test cannot run"
        );
        eprintln!(
            "SKIPPED: xvfb-run is not installed (apt-get install xvfb); the windows were not opened"
        );
        return false;
    }
    true
}
