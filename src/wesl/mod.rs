//! candela's modules as a WESL package, for the [`wesl`](https://crates.io/crates/wesl) compiler
//! (feature `wesl`).
//!
//! The naga_oil sources in `wgsl/` stay the only hand-written form: [`convert`] writes each as
//! WESL, and the results are committed in `wesl/candela/` (for WESL tools in any language) and
//! embedded here as [`PACKAGE`]. A test fails when they are stale.
//!
//! Shader defs become WESL features with the same names (`CANDELA_NO_SPECULAR`): a def that is
//! set, whatever its value, is an enabled feature, as naga_oil's `#ifdef` tests only presence,
//! and a def that is not set is a disabled one. A def with a number
//! (`CANDELA_POINT_LIGHTS = 3`) is also a constant of WESL's `constants` package, which the
//! module reads where naga_oil wrote `#{CANDELA_POINT_LIGHTS}`. [`configure`] does both.
//!
//! ```
//! use candela::ShaderDefValue;
//!
//! let mut compiler = wesl::Wesl::new("shaders");
//! compiler.add_package(&candela::wesl::PACKAGE);
//! candela::wesl::configure(&mut compiler, &[
//!     ("CANDELA_BLINN_PHONG".to_string(), ShaderDefValue::Bool(true)),
//!     ("CANDELA_POINT_LIGHTS".to_string(), ShaderDefValue::UInt(3)),
//! ])?;
//! // compiler.compile(&"package::main".parse()?) then compiles shaders/main.wesl, which may
//! // `import candela::phong::shade;`.
//! # Ok::<(), candela::Error>(())
//! ```

mod convert;

use std::borrow::Cow;
use std::collections::BTreeSet;

use ::wesl::syntax::ModulePath;
use ::wesl::{CodegenModule, CodegenPkg, Mangler, ResolveError, Resolver, StandardResolver, Wesl};
use naga_oil::compose::ShaderDefValue;

use crate::{Composed, Error};

pub use convert::convert;

/// Each module's committed `wesl/candela/<name>.wesl`, for every module the build script found.
macro_rules! submodules {
    ($($name:ident),*) => {
        &[$(&CodegenModule {
            name: stringify!($name),
            source: wesl_source!($name),
            submodules: &[],
        }),*]
    };
}

/// The package `candela`: every module of [`crate::MODULES`], in the same order, as
/// `wesl/candela/<name>.wesl` holds it. Register it with `Wesl::add_package`; a shader then
/// imports `candela::phong::shade`, and the modules import one another as `package::...`.
pub static PACKAGE: CodegenPkg = CodegenPkg {
    crate_name: "candela",
    root: &CodegenModule {
        name: "candela",
        source: "",
        submodules: with_module_names!(submodules),
    },
    dependencies: &[],
};

/// The package's folder in the repository, relative to its root: `wesl/candela`.
pub const PACKAGE_DIR: &str = "wesl/candela";

/// Every module of [`crate::MODULES`] converted now: its path in the repository
/// (`wesl/candela/phong.wesl`) and its WESL text, what [`PACKAGE`] should hold.
pub fn generate() -> Result<Vec<(String, String)>, Error> {
    crate::MODULES
        .iter()
        .map(|m| {
            let name = m.file_name.trim_end_matches(".wgsl");
            Ok((
                format!("{PACKAGE_DIR}/{name}.wesl"),
                convert(m.file_name, m.source)?,
            ))
        })
        .collect()
}

/// The features and constants of `defs`, refusing a def that no module tests and `root` (a WESL
/// shader) does not name in an `@if`.
fn settings<'d>(
    defs: &'d [(String, ShaderDefValue)],
    root: &str,
) -> Result<Vec<(&'d str, Option<Constant>)>, Error> {
    let mut known = features_tested(root);
    for module in crate::MODULES {
        crate::modules::collect_defs(module.source, &mut known);
    }
    defs.iter()
        .map(|(name, value)| {
            if !known.contains(name) {
                return Err(Error::UnknownShaderDef {
                    name: name.clone(),
                    known: known.iter().cloned().collect(),
                });
            }
            let constant = match *value {
                ShaderDefValue::Bool(_) => None,
                ShaderDefValue::Int(n) => Some(Constant::I32(n)),
                ShaderDefValue::UInt(n) => Some(Constant::U32(n)),
            };
            Ok((name.as_str(), constant))
        })
        .collect()
}

/// The features named in the `@if`, `@elif` attributes of a WESL source.
fn features_tested(source: &str) -> BTreeSet<String> {
    let mut features = BTreeSet::new();
    for attribute in ["@if(", "@elif("] {
        for (at, _) in source.match_indices(attribute) {
            let rest = &source[at + attribute.len()..];
            let mut depth = 1usize;
            let end = rest
                .char_indices()
                .find(|&(_, c)| {
                    match c {
                        '(' => depth += 1,
                        ')' => depth -= 1,
                        _ => {}
                    }
                    depth == 0
                })
                .map_or(rest.len(), |(i, _)| i);
            let words = rest[..end].split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'));
            features.extend(
                words
                    .filter(|w| !w.is_empty() && *w != "true" && *w != "false")
                    .map(String::from),
            );
        }
    }
    features
}

#[derive(Clone, Copy)]
enum Constant {
    I32(i32),
    U32(u32),
}

impl Constant {
    /// The value as wesl's literal type (which its `add_constant` takes, from a crate candela
    /// does not name).
    fn literal<T: From<i32> + From<u32>>(self) -> T {
        match self {
            Constant::I32(n) => n.into(),
            Constant::U32(n) => n.into(),
        }
    }
}

/// Sets candela's shader defs (as [`crate::variant::Variant::light_defs`] and the rest give
/// them) on a wesl compiler: each def an enabled feature of the same name, whatever its value
/// (naga_oil's `#ifdef` tests only that it is set), and each number also a constant of the
/// `constants` package, which the modules read where naga_oil substitutes `#{NAME}`. Features
/// not set stay disabled, as a def not given.
///
/// Prefer this to setting them by hand: a count given as a feature without its constant fails
/// to compile, and a constant without its feature is ignored in favour of the default count.
/// A def that no module tests is refused as [`Error::UnknownShaderDef`], as
/// [`crate::Shaders::compose`] refuses it.
pub fn configure(
    compiler: &mut Wesl<StandardResolver>,
    defs: &[(String, ShaderDefValue)],
) -> Result<(), Error> {
    for (name, constant) in settings(defs, "")? {
        compiler.set_feature(name, true);
        if let Some(constant) = constant {
            compiler.add_constant(name, constant.literal());
        }
    }
    Ok(())
}

/// A root module given as text, with candela's package and the `constants` package behind it.
/// Nothing is read from files: a root that imports `package::...` gets an error naming it.
struct Root<'a> {
    path: ModulePath,
    file: &'a str,
    source: &'a str,
    packages: StandardResolver,
}

impl Resolver for Root<'_> {
    fn resolve_source<'a>(&'a self, path: &ModulePath) -> Result<Cow<'a, str>, ResolveError> {
        if *path == self.path {
            Ok(Cow::Borrowed(self.source))
        } else if path.origin.is_package() {
            self.packages.resolve_source(path)
        } else {
            Err(ResolveError::ModuleNotFound(
                path.clone(),
                format!(
                    "{} is composed from text: it can import the candela package, not files",
                    self.file
                ),
            ))
        }
    }

    fn display_name(&self, path: &ModulePath) -> Option<String> {
        if *path == self.path {
            Some(self.file.to_string())
        } else {
            self.packages.display_name(path)
        }
    }
}

/// Compiles `source`, a WESL shader that may `import candela::...`, with [`PACKAGE`] and the
/// shader defs `defs` (as [`configure`] sets them, and the features that `source` tests itself),
/// validates the WGSL that wesl writes with
/// naga, and gives it in the same form as [`crate::Shaders::compose`]: the twin of that call for
/// WESL. `file_path` names the shader in errors. wesl's own errors come back as
/// [`Error::Compose`], naga's as [`Error::Validation`], and one of candela's uniforms made too
/// large by the defs as [`Error::UniformTooLarge`], as there.
///
/// The names in the output are wesl's: a package's items mangled with their module path
/// (`candela_phong_shade`), the shader's own as written; `wgsl` and `wgsl_decorated` are the
/// same text.
///
/// ```
/// let composed = candela::wesl::compose("lambert.wesl", "import candela::diffuse::lambert;\n\
///     @fragment fn fs(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {\n\
///         return vec4<f32>(lambert(n, vec3<f32>(0.0, 0.0, 1.0)));\n}\n", &[])?;
/// assert!(composed.wgsl.contains("fn fs("));
/// # Ok::<(), candela::Error>(())
/// ```
pub fn compose(
    file_path: &str,
    source: &str,
    defs: &[(String, ShaderDefValue)],
) -> Result<Composed, Error> {
    let settings = settings(defs, source)?;
    let mut packages = StandardResolver::new("");
    packages.add_package(&PACKAGE);
    for (name, constant) in &settings {
        if let Some(constant) = constant {
            packages.add_constant(name, constant.literal());
        }
    }
    let path: ModulePath = "package::main".parse().map_err(|e| Error::Compose {
        message: format!("{file_path}: {e}"),
    })?;
    let root = Root {
        path: path.clone(),
        file: file_path,
        source,
        packages,
    };
    let mut compiler = Wesl::new("").set_custom_resolver(root);
    for (name, _) in &settings {
        compiler.set_feature(name, true);
    }
    let wgsl = compiler
        .compile(&path)
        .map_err(|e| Error::Compose {
            message: e.to_string(),
        })?
        .to_string();
    let module = naga::front::wgsl::parse_str(&wgsl).map_err(|e| Error::Validation {
        file: file_path.to_string(),
        message: e.emit_to_string(&wgsl),
    })?;
    let composed = crate::validate(file_path, module)?;
    // wesl names a package's items with its default mangler, which can be read back.
    crate::compose::check_uniform_sizes(file_path, &composed.module, &|name| {
        ::wesl::EscapeMangler
            .unmangle(name)
            .map(|(path, item)| (path.to_string(), item))
    })?;
    Ok(composed)
}
