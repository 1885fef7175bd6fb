use std::fmt;

/// Everything that can go wrong in candela's API. No function of the library panics on bad input:
/// each failure comes back as one of these, with a message that says what and where.
///
/// New kinds of failure may be added in any release: a `match` on it needs a `_` arm.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// naga_oil could not add a module or compose a shader: a WGSL syntax, import or validation
    /// error. `message` is naga_oil's undecorated report, naming the file and line.
    #[error("{message}")]
    Compose {
        /// The file-and-line report, without colour codes.
        message: String,
    },
    /// The composed module did not pass naga's validator.
    #[error("the composed shader `{file}` does not validate:\n{message}")]
    Validation {
        /// The top-level shader's file path, as given to the compose call.
        file: String,
        /// naga's validation error with its chain of causes.
        message: String,
    },
    /// A naga back end could not write the shader in another language (`candela::lang`, feature
    /// `lang`): a feature the language or its chosen version cannot express, a missing or
    /// ambiguous entry point, or an `override` without a value.
    #[error("cannot write `{file}` as {lang}: {message}")]
    Translate {
        /// The shader's file path, as given to the translate call.
        file: String,
        /// The language: `GLSL`, `SPIR-V`, `MSL`, `HLSL` or `WGSL`.
        lang: &'static str,
        /// naga's error with its chain of causes.
        message: String,
    },
    /// A shader def that no candela module and not the shader itself tests for: most likely a typo.
    #[error(
        "unknown shader def `{name}`: no module tests for it (defs in use: {})",
        KnownList(known)
    )]
    UnknownShaderDef {
        /// The def as given.
        name: String,
        /// Every def that the composed sources test for.
        known: Vec<String>,
    },
    /// An `#import` whose path is no registered module, no item of one and no prefix of one.
    /// naga_oil accepts such an import as long as nothing uses it; candela refuses it, since it is
    /// a typo or a module not added yet.
    #[error(
        "{file}:{line}: unknown import `{path}`: no registered module has that path, holds it as \
         an item or starts with it (modules: {})",
        KnownList(known)
    )]
    UnknownImport {
        /// The importing file's path, as given to the compose or add-module call.
        file: String,
        /// The line of the `#import`, from 1.
        line: usize,
        /// The imported path as naga_oil reads it, braces expanded (`candela::phong::shade`).
        path: String,
        /// Every registered module's import path.
        known: Vec<String>,
    },
    /// An `#import` of an item that its module does not have (`candela::phong::nope`), or a use of
    /// one through an imported module (`m::nope` after `#import candela::phong as m`). naga_oil
    /// accepts an unused one; candela refuses it, since it is a typo or an item of another module.
    /// Only lines that the shader defs compose are checked, against the items the module has
    /// under those defs.
    #[error(
        "{file}:{line}: `{module}` has no item `{item}` (its items: {})",
        KnownList(items)
    )]
    UnknownImportItem {
        /// The importing file's path, as given to the compose or add-module call.
        file: String,
        /// The line of the `#import` or of the use, from 1.
        line: usize,
        /// The module's import path (`candela::phong`).
        module: String,
        /// The item as written (`nope`).
        item: String,
        /// Every item the module declares under the shader defs in use, sorted: its functions,
        /// structs, constants, overrides and module-scope variables.
        items: Vec<String>,
    },
    /// A uniform of candela's that the shader defs make larger than WebGPU's default
    /// `maxUniformBufferBindingSize` ([`crate::layout::MAX_UNIFORM_BINDING_SIZE`] bytes): the
    /// specialised lights `candela::lights::lights` composed for too many lights, or the uniform
    /// form of `candela::light_list` for too large a capacity. The shader would compose and
    /// validate, and creating its pipeline would fail on a device with the default limits.
    #[error(
        "{file}: `{uniform}` composed for {counts} takes {size} bytes, more than the {limit} of \
         WebGPU's default maxUniformBufferBindingSize, so no pipeline can bind it on a device \
         with the default limits: {remedy}"
    )]
    UniformTooLarge {
        /// The top-level shader's file path, as given to the compose call.
        file: String,
        /// The uniform's path (`candela::lights::lights`).
        uniform: String,
        /// The counts it was composed for, as the defs that set them
        /// (`CANDELA_POINT_LIGHTS = 1000`).
        counts: String,
        /// Its size in bytes, from naga's layout of the composed struct.
        size: u64,
        /// WebGPU's default `maxUniformBufferBindingSize`.
        limit: u64,
        /// What to do instead.
        remedy: &'static str,
    },
    /// A naga_oil construct that has no WESL form, met by [`crate::wesl::convert`] (feature
    /// `wesl`): which file and line, and what to write instead.
    #[error("{file}:{line}: {message}")]
    WeslConvert {
        /// The file as given to the converter.
        file: String,
        /// The line, from 1.
        line: usize,
        /// What has no WESL form, and what would.
        message: String,
    },
    /// A `NAME[=VALUE]` def string that does not parse.
    #[error(
        "invalid shader def `{0}`: expected NAME, NAME=true, NAME=false, NAME=<i32> or NAME=<u32>u"
    )]
    InvalidShaderDef(String),
    /// A material name that is not in the lecture's table.
    #[error("unknown material `{name}`; the table has: {}", KnownList(known))]
    UnknownMaterial {
        /// The name as given.
        name: String,
        /// Every name in the table.
        known: Vec<String>,
    },
    /// A light whose parameter cannot be used: which light (`spot light`, or `light 3 (spot)` in
    /// a scene's list), which field, and why. Lights are checked where they are made, never
    /// clamped in silence.
    #[error("{light}: `{field}` {problem}")]
    InvalidLight {
        /// The light: its kind, and its place in the scene's list where it has one.
        light: String,
        /// The field, as the Rust type names it (`outer`, `falloff.range`, `direction`).
        field: &'static str,
        /// What is wrong with its value.
        problem: String,
    },
    /// No GPU adapter could be opened (or none matched `WGPU_ADAPTER_NAME`).
    #[error("{0}")]
    NoAdapter(String),
    /// The device reported an error: validation, out of memory, device loss, or a failed readback.
    #[error("GPU error: {0}")]
    Gpu(String),
    /// Arguments that cannot be used, for example an input slice whose length is not a whole number
    /// of elements.
    #[error("invalid input: {0}")]
    Input(String),
    /// The browser sweep could not run: no browser started, its page failed (a WGSL compile
    /// error names the function and Tint's line), or it did not report in time.
    #[error("browser: {0}")]
    Browser(String),
    /// A file could not be read.
    #[error("cannot read `{path}`: {source}")]
    Io {
        /// The path as given.
        path: String,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A file could not be written.
    #[error("cannot write `{path}`: {source}")]
    Write {
        /// The path as given.
        path: String,
        /// The operating system's error.
        source: std::io::Error,
    },
}

struct KnownList<'a>(&'a [String]);

impl fmt::Display for KnownList<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return f.write_str("none");
        }
        f.write_str(&self.0.join(", "))
    }
}
