//! The embedded WGSL modules, found in `wgsl/` by the build script and listed in the order their
//! imports give, and their registration with naga_oil.

use naga_oil::compose::{ComposableModuleDescriptor, Composer, ShaderLanguage};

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
