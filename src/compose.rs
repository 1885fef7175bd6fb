//! Turning a user's top-level WGSL, with candela imports and shader defs, into a validated module.

use std::collections::{BTreeSet, HashMap};

use naga_oil::compose::{Composer, NagaModuleDescriptor, ShaderDefValue, ShaderType};

use crate::{Error, modules};

/// A composed and validated shader: naga's IR for `wgpu::ShaderSource::Naga`, its analysis, and
/// the same module as WGSL text for any wgpu version or a browser.
#[derive(Debug)]
pub struct Composed {
    /// The composed module.
    pub module: naga::Module,
    /// naga's validation result for it (needed to write it out in any back end).
    pub info: naga::valid::ModuleInfo,
    /// The module written back out as WGSL.
    pub wgsl: String,
}

/// A naga_oil [`Composer`] with every candela module registered, kept for reuse: building a
/// composer sets up its regexes (milliseconds), so make one and compose many shaders with it.
pub struct Shaders {
    composer: Composer,
    /// Sources of modules added through [`Shaders::add_module`], scanned for the defs they test.
    extra_sources: Vec<String>,
}

impl Shaders {
    /// A composer with candela's modules registered.
    pub fn new() -> Result<Self, Error> {
        let mut composer = Composer::default();
        modules::register(&mut composer)?;
        Ok(Self {
            composer,
            extra_sources: Vec::new(),
        })
    }

    /// The underlying composer, to add modules of your own or compose with naga_oil directly.
    pub fn composer(&mut self) -> &mut Composer {
        &mut self.composer
    }

    /// Adds a composable module of your own (it must start with `#define_import_path`), so that
    /// shaders composed here can import it next to candela's.
    pub fn add_module(&mut self, file_path: &str, source: &str) -> Result<(), Error> {
        let added = self
            .composer
            .add_composable_module(naga_oil::compose::ComposableModuleDescriptor {
                source,
                file_path,
                ..Default::default()
            })
            .map(|_| ());
        added.map_err(|e| Error::Compose {
            message: e.emit_to_string(&self.composer),
        })?;
        self.extra_sources.push(source.to_string());
        Ok(())
    }

    /// Composes `source` (a top-level WGSL shader that may `#import candela::...`) with the given
    /// shader defs, validates it, and writes it back out as WGSL.
    ///
    /// A def that neither the shader nor any module tests for is refused as
    /// [`Error::UnknownShaderDef`]: naga_oil would ignore it silently, hiding a typo. Syntax,
    /// import and type errors come back as [`Error::Compose`] with naga_oil's file-and-line report.
    pub fn compose(
        &mut self,
        file_path: &str,
        source: &str,
        defs: &[(String, ShaderDefValue)],
    ) -> Result<Composed, Error> {
        let known = self.defs_tested(source);
        if let Some((name, _)) = defs.iter().find(|(name, _)| !known.contains(name)) {
            return Err(Error::UnknownShaderDef {
                name: name.clone(),
                known: known.into_iter().collect(),
            });
        }
        let module = self
            .composer
            .make_naga_module(NagaModuleDescriptor {
                source,
                file_path,
                shader_type: ShaderType::Wgsl,
                shader_defs: defs.iter().cloned().collect::<HashMap<_, _>>(),
                additional_imports: &[],
            })
            .map_err(|e| Error::Compose {
                message: e.emit_to_string(&self.composer),
            })?;
        validate(file_path, module)
    }

    /// Every shader def tested by an `#ifdef`, `#ifndef` or `#if` in `source` or a registered module.
    pub fn defs_tested(&self, source: &str) -> BTreeSet<String> {
        let mut defs = BTreeSet::new();
        let sources = modules::MODULES
            .iter()
            .map(|m| m.source)
            .chain(self.extra_sources.iter().map(String::as_str))
            .chain(std::iter::once(source));
        for text in sources {
            collect_defs(text, &mut defs);
        }
        defs
    }
}

/// Validates a composed module and writes it out as WGSL.
pub fn validate(file_path: &str, module: naga::Module) -> Result<Composed, Error> {
    let mut validator = naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    );
    let info = validator.validate(&module).map_err(|e| Error::Validation {
        file: file_path.to_string(),
        message: error_chain(&e),
    })?;
    let wgsl = naga::back::wgsl::write_string(
        &module,
        &info,
        naga::back::wgsl::WriterFlags::EXPLICIT_TYPES,
    )
    .map_err(|e| Error::Validation {
        file: file_path.to_string(),
        message: format!("cannot write WGSL: {e}"),
    })?;
    Ok(Composed { module, info, wgsl })
}

const DECORATION_PRE: &str = "X_naga_oil_mod_X";
const OVERRIDE_PRE: &str = "X_naga_oil_vrt_X";

/// Composed WGSL made readable: naga_oil's decorated names (`shadeX_naga_oil_mod_X...X`) turned
/// back into `candela::phong::shade`. The result is for reading and snapshots, not for compiling
/// (`::` is not valid in a WGSL identifier).
pub fn readable(wgsl: &str) -> String {
    let mut text = wgsl.to_string();
    for marker in [DECORATION_PRE, OVERRIDE_PRE] {
        text = undecorate(&text, marker);
    }
    text
}

fn undecorate(text: &str, marker: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(marker) {
        let (before, after) = rest.split_at(at);
        // The base32 run includes the closing `X` (itself a base32 letter).
        let run: String = after[marker.len()..]
            .chars()
            .take_while(|c| c.is_ascii_uppercase() || ('2'..='7').contains(c))
            .collect();
        let tail = &after[marker.len() + run.len()..];
        match run.strip_suffix('X').and_then(base32_decode) {
            Some(module) => {
                let name_start = before
                    .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                    .map_or(0, |i| i + 1);
                out.push_str(&before[..name_start]);
                out.push_str(&module);
                out.push_str("::");
                out.push_str(&before[name_start..]);
                rest = tail;
            }
            _ => {
                out.push_str(before);
                out.push_str(marker);
                rest = &after[marker.len()..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// RFC 4648 base32 without padding, as naga_oil encodes module paths.
fn base32_decode(text: &str) -> Option<String> {
    let mut bits = 0u32;
    let mut count = 0;
    let mut bytes = Vec::new();
    for c in text.bytes() {
        let value = match c {
            b'A'..=b'Z' => c - b'A',
            b'2'..=b'7' => c - b'2' + 26,
            _ => return None,
        };
        bits = (bits << 5) | u32::from(value);
        count += 5;
        if count >= 8 {
            count -= 8;
            bytes.push((bits >> count) as u8);
            bits &= (1 << count) - 1;
        }
    }
    String::from_utf8(bytes).ok().filter(|s| !s.is_empty())
}

/// Removes what no entry point uses (functions, globals, types, constants that are not named),
/// then validates again: a pipeline's WGSL then shows exactly what it runs.
pub fn compact(file_path: &str, composed: Composed) -> Result<Composed, Error> {
    let mut module = composed.module;
    naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
    validate(file_path, module)
}

fn error_chain(e: &dyn std::error::Error) -> String {
    let mut message = e.to_string();
    let mut source = e.source();
    while let Some(cause) = source {
        message.push_str(": ");
        message.push_str(&cause.to_string());
        source = cause.source();
    }
    message
}

fn collect_defs(source: &str, defs: &mut BTreeSet<String>) {
    for line in source.lines() {
        let line = line.trim_start();
        let Some(directive) = line.strip_prefix('#') else {
            continue;
        };
        let directive = directive.trim_start_matches("else").trim_start();
        let rest = ["ifdef", "ifndef", "if"]
            .iter()
            .find_map(|d| directive.strip_prefix(d).filter(|r| r.starts_with(' ')));
        if let Some(rest) = rest {
            let name: String = rest
                .trim_start()
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            if !name.is_empty() {
                defs.insert(name);
            }
        }
    }
}

/// Parses a def given as `NAME`, `NAME=true|false`, `NAME=<i32>` or `NAME=<u32>u`
/// (`NAME` alone means `NAME=true`).
///
/// ```
/// use naga_oil::compose::ShaderDefValue;
/// assert_eq!(candela::parse_def("LIGHTS=4")?, ("LIGHTS".to_string(), ShaderDefValue::Int(4)));
/// assert_eq!(candela::parse_def("GOURAUD")?, ("GOURAUD".to_string(), ShaderDefValue::Bool(true)));
/// assert!(candela::parse_def("=3").is_err());
/// # Ok::<(), candela::Error>(())
/// ```
pub fn parse_def(text: &str) -> Result<(String, ShaderDefValue), Error> {
    let invalid = || Error::InvalidShaderDef(text.to_string());
    let (name, value) = match text.split_once('=') {
        Some((name, value)) => (name.trim(), Some(value.trim())),
        None => (text.trim(), None),
    };
    let valid_name = name
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid_name {
        return Err(invalid());
    }
    let value = match value {
        None | Some("true") => ShaderDefValue::Bool(true),
        Some("false") => ShaderDefValue::Bool(false),
        Some(v) => match v.strip_suffix('u') {
            Some(u) => ShaderDefValue::UInt(u.parse().map_err(|_| invalid())?),
            None => ShaderDefValue::Int(v.parse().map_err(|_| invalid())?),
        },
    };
    Ok((name.to_string(), value))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decorated_names_read_as_module_paths() {
        let decorated =
            naga_oil::compose::Composer::decorated_name(Some("candela::phong"), "shade");
        let text = format!("let c = {decorated}(m, l);");
        assert_eq!(readable(&text), "let c = candela::phong::shade(m, l);");
        assert_eq!(readable("no decorations"), "no decorations");
    }

    #[test]
    fn defs_are_collected_from_conditionals_only() {
        let mut defs = BTreeSet::new();
        collect_defs(
            "#ifdef A_1\n  #ifndef B\n#if C == 3\n#else ifdef D\n#define_import_path x::y\n#import q\n",
            &mut defs,
        );
        let found: Vec<_> = defs.into_iter().collect();
        assert_eq!(found, ["A_1", "B", "C", "D"]);
    }
}
