//! The embedded WGSL modules, found in `wgsl/` by the build script and listed in the order their
//! imports give, and their registration with naga_oil.

use naga_oil::compose::{ComposableModuleDescriptor, Composer, ShaderLanguage};

use std::collections::BTreeSet;

use crate::Error;

/// One of candela's WGSL modules, embedded in the crate so that a downstream crate needs no files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Module {
    /// The naga_oil import path, e.g. `candela::phong`.
    pub import_path: &'static str,
    /// The file's name in the crate's `wgsl/` folder, e.g. `phong.wgsl`.
    pub file_name: &'static str,
    /// The WGSL source, starting with `#define_import_path`.
    pub source: &'static str,
}

include!(concat!(env!("OUT_DIR"), "/modules.rs"));

impl Module {
    /// The candela modules this one imports directly (its `#import candela::...` lines).
    pub fn imports(&self) -> Vec<&'static Module> {
        imported_modules(self.source)
    }

    /// Every shader def this module reads, with those of the modules it imports: the names
    /// after `#ifdef`, `#ifndef` and `#if`, sorted, each once.
    ///
    /// ```
    /// let point = candela::find_module("point").unwrap();
    /// assert!(point.defs().iter().any(|d| d == "CANDELA_FULL_RANGE"));
    /// assert!(!point.defs().iter().any(|d| d == "CANDELA_POINT_LIGHTS"));
    /// ```
    pub fn defs(&self) -> Vec<String> {
        let mut defs = BTreeSet::new();
        collect_defs(self.source, &mut defs);
        for module in self.imports() {
            defs.extend(module.defs());
        }
        defs.into_iter().collect()
    }
}

/// The candela modules that a WGSL source imports (`#import candela::x`, with or without items
/// or braces), each once, in the order of their first import.
pub(crate) fn imported_modules(source: &str) -> Vec<&'static Module> {
    let mut modules: Vec<&'static Module> = Vec::new();
    for line in source.lines() {
        let Some(path) = line.trim_start().strip_prefix("#import ") else {
            continue;
        };
        let path = path.trim();
        // The longest registered module path the import starts with: `candela::phong::shade`
        // and `candela::phong::{shade, lit}` import `candela::phong`.
        let found = MODULES
            .iter()
            .filter(|m| {
                path.strip_prefix(m.import_path).is_some_and(|rest| {
                    rest.is_empty() || rest.starts_with("::") || rest.starts_with(' ')
                })
            })
            .max_by_key(|m| m.import_path.len());
        if let Some(module) = found
            && !modules.contains(&module)
        {
            modules.push(module);
        }
    }
    modules
}

/// The module with this import path (`candela::diffuse`) or short name (`diffuse`).
pub fn find(name: &str) -> Option<&'static Module> {
    MODULES
        .iter()
        .find(|m| m.import_path == name || m.import_path.strip_prefix("candela::") == Some(name))
}

/// Adds every candela module to `composer`, in dependency order, so that shaders composed with it
/// can `#import candela::...`. Modules the composer already has are left as they are, so calling
/// this twice is harmless.
///
/// ```
/// let mut composer = naga_oil::compose::Composer::default();
/// candela::register(&mut composer)?;
/// candela::register(&mut composer)?;
/// assert!(composer.contains_module("candela::phong"));
/// # Ok::<(), candela::Error>(())
/// ```
pub fn register(composer: &mut Composer) -> Result<(), Error> {
    for module in MODULES {
        if composer.contains_module(module.import_path) {
            continue;
        }
        let added = composer
            .add_composable_module(ComposableModuleDescriptor {
                source: module.source,
                file_path: module.file_name,
                language: ShaderLanguage::Wgsl,
                ..Default::default()
            })
            .map(|_| ());
        added.map_err(|e| Error::Compose {
            message: e.emit_to_string(composer),
        })?;
    }
    Ok(())
}

/// A public item of a module, as `candela modules` lists it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Item {
    /// `fn` or `struct`.
    pub kind: &'static str,
    /// The item's name.
    pub name: String,
    /// For a function, its signature from `fn` to the return type; for a struct, its members.
    pub signature: String,
}

/// The functions and structs a module declares, in source order.
pub fn items(module: &Module) -> Vec<Item> {
    let mut items = Vec::new();
    let mut lines = module.source.lines();
    while let Some(line) = lines.next() {
        if let Some(rest) = line.strip_prefix("fn ") {
            let name = rest.split('(').next().unwrap_or_default().to_string();
            let signature = line.trim_end_matches('{').trim().to_string();
            items.push(Item {
                kind: "fn",
                name,
                signature,
            });
        } else if let Some(rest) = line.strip_prefix("struct ") {
            let name = rest.trim_end_matches('{').trim().to_string();
            // Members under a shader def are listed as the struct composes without defs: the
            // directives dropped, an `#else` branch left out.
            let mut alternative = false;
            let members: Vec<&str> = lines
                .by_ref()
                .take_while(|l| !l.starts_with('}'))
                .map(|l| l.trim().trim_end_matches(','))
                .filter(|l| {
                    if l.starts_with("#else") {
                        alternative = true;
                    } else if l.starts_with("#endif") {
                        alternative = false;
                    }
                    !l.starts_with('#') && !alternative
                })
                .collect();
            items.push(Item {
                kind: "struct",
                signature: format!("struct {name} {{ {} }}", members.join(", ")),
                name,
            });
        }
    }
    items
}

/// Adds to `defs` every shader def that `source` tests: the names after `#ifdef`, `#ifndef` and
/// `#if` (and their `#else` forms).
pub(crate) fn collect_defs(source: &str, defs: &mut BTreeSet<String>) {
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
