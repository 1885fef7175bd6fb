//! Finds candela's WGSL modules in `wgsl/` and writes the lists that would otherwise be kept by
//! hand: the embedded modules in the order their imports give, and the Rust file of each module
//! (`src/functions/<name>.rs`: its twins, bounds and GPU cases) with the twin, bound and case
//! lists gathered from them. A new module is its WGSL file and its Rust file; nothing else names it.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One `wgsl/<name>.wgsl`: its short name and the candela modules it imports.
struct Found {
    name: String,
    imports: BTreeSet<String>,
}

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets it"));
    println!("cargo:rerun-if-changed=wgsl");
    println!("cargo:rerun-if-changed=src/functions");
    match generate(&root) {
        Ok((modules, functions)) => {
            std::fs::write(out.join("modules.rs"), modules).expect("OUT_DIR is writable");
            std::fs::write(out.join("functions.rs"), functions).expect("OUT_DIR is writable");
        }
        Err(message) => {
            // A build script's panic shows its message in cargo's output, file named.
            panic!("candela's module list: {message}");
        }
    }
}

fn generate(root: &Path) -> Result<(String, String), String> {
    let found = scan(&root.join("wgsl"))?;
    let order = import_order(&found)?;
    let functions = root.join("src/functions");
    for name in &order {
        let file = functions.join(format!("{name}.rs"));
        if !file.exists() {
            return Err(format!(
                "wgsl/{name}.wgsl has no Rust file: add src/functions/{name}.rs with its twins, \
                 bounds and cases"
            ));
        }
        println!("cargo:rerun-if-changed={}", file.display());
    }
    for entry in read_dir(&functions)? {
        let stem = entry.file_stem().and_then(|s| s.to_str()).unwrap_or("");
        if entry.extension().is_some_and(|e| e == "rs") && !order.iter().any(|n| n == stem) {
            return Err(format!(
                "src/functions/{stem}.rs has no WGSL module: wgsl/{stem}.wgsl is missing"
            ));
        }
    }

    let path = |p: &Path| p.display().to_string().replace('\\', "/");
    let mut modules = String::new();
    writeln!(
        modules,
        "/// Every module, each after the modules it imports."
    )
    .unwrap();
    writeln!(modules, "pub const MODULES: &[Module] = &[").unwrap();
    for name in &order {
        let source = path(&root.join("wgsl").join(format!("{name}.wgsl")));
        writeln!(
            modules,
            "    Module {{ import_path: \"candela::{name}\", file_name: \"{name}.wgsl\", \
             source: include_str!(\"{source}\") }},"
        )
        .unwrap();
    }
    writeln!(modules, "];").unwrap();

    // The Rust files as modules of `crate::functions`, and for each part a file may have (its
    // twins, its bounds, its cases) a macro that applies another to every module that has it.
    let mut rust = String::new();
    writeln!(
        rust,
        "/// Each WGSL module's Rust file: its twins, bounds and GPU cases."
    )
    .unwrap();
    writeln!(rust, "pub(crate) mod functions {{").unwrap();
    let mut parts: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for name in &order {
        let file = functions.join(format!("{name}.rs"));
        let text =
            std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        for (part, marker) in [
            ("twins", "pub mod twin"),
            ("bounds", "pub mod bound"),
            ("cases", "mod cases"),
        ] {
            if text
                .lines()
                .any(|l| l.trim_start().starts_with(marker) || l.contains(&format!(" {marker} ")))
            {
                parts.entry(part).or_default().push(name);
            }
        }
        writeln!(
            rust,
            "    #[path = \"{}\"]\n    pub(crate) mod {name};",
            path(&file)
        )
        .unwrap();
    }
    writeln!(rust, "}}").unwrap();
    writeln!(
        rust,
        "\n/// Calls a macro with every module's short name, in import order, as one list."
    )
    .unwrap();
    writeln!(rust, "#[allow(unused_macros)]\nmacro_rules! with_module_names {{\n    ($m:ident) => {{\n        $m!({})\n    }};\n}}", order.join(", ")).unwrap();
    // A new module's WESL file does not exist until `candela generate` writes it, and generate
    // is built from this crate: a missing file reads as empty (which `generate --check` and the
    // WESL tests report as stale) instead of failing the build.
    println!("cargo:rerun-if-changed=wesl/candela");
    writeln!(
        rust,
        "\n/// The committed `wesl/candela/<name>.wesl` of a module, empty where generate has not written it yet."
    )
    .unwrap();
    writeln!(rust, "#[allow(unused_macros)]\nmacro_rules! wesl_source {{").unwrap();
    for name in &order {
        let file = root.join("wesl/candela").join(format!("{name}.wesl"));
        if file.exists() {
            writeln!(
                rust,
                "    ({name}) => {{ include_str!(\"{}\") }};",
                path(&file)
            )
            .unwrap();
        } else {
            writeln!(rust, "    ({name}) => {{ \"\" }};").unwrap();
        }
    }
    writeln!(rust, "}}").unwrap();
    for part in ["twins", "bounds", "cases"] {
        writeln!(
            rust,
            "\n/// Applies a macro to each module whose Rust file has its {part}, in import order."
        )
        .unwrap();
        writeln!(
            rust,
            "#[allow(unused_macros)]\nmacro_rules! each_module_with_{part} {{\n    ($m:ident) => {{"
        )
        .unwrap();
        for name in parts.get(part).into_iter().flatten() {
            writeln!(rust, "        $m!({name});").unwrap();
        }
        writeln!(rust, "    }};\n}}").unwrap();
    }
    Ok((modules, rust))
}

fn read_dir(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    Ok(entries)
}

/// Every `wgsl/*.wgsl` (not its subfolders): its `#define_import_path candela::<name>`, which
/// must match the file's name, and its `#import candela::<module>` lines.
fn scan(dir: &Path) -> Result<Vec<Found>, String> {
    let mut found = Vec::new();
    for file in read_dir(dir)? {
        if file.extension().is_none_or(|e| e != "wgsl") {
            continue;
        }
        let stem = file
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("")
            .to_string();
        let source =
            std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        let mut path = None;
        let mut imports = BTreeSet::new();
        for (i, line) in source.lines().enumerate() {
            let line = line.trim();
            if let Some(rest) = line.strip_prefix("#define_import_path") {
                path = Some(rest.trim().to_string());
            } else if let Some(rest) = line.strip_prefix("#import") {
                let rest = rest.trim();
                let Some(after) = rest.strip_prefix("candela::") else {
                    return Err(format!(
                        "wgsl/{stem}.wgsl:{}: imports `{rest}`, which is not a candela module",
                        i + 1
                    ));
                };
                let module: String = after
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                imports.insert(module);
            }
        }
        match path.as_deref() {
            Some(p) if p == format!("candela::{stem}") => {}
            Some(p) => {
                return Err(format!(
                    "wgsl/{stem}.wgsl declares `#define_import_path {p}`; its file name says \
                     candela::{stem}"
                ));
            }
            None => {
                return Err(format!(
                    "wgsl/{stem}.wgsl has no `#define_import_path candela::{stem}`"
                ));
            }
        }
        found.push(Found {
            name: stem,
            imports,
        });
    }
    Ok(found)
}

/// The modules with each after every module it imports; among those free to go next, the first
/// by name, so the order is the same on every machine.
fn import_order(found: &[Found]) -> Result<Vec<String>, String> {
    let names: BTreeSet<&str> = found.iter().map(|f| f.name.as_str()).collect();
    let mut waiting: BTreeMap<&str, BTreeSet<&str>> = BTreeMap::new();
    for f in found {
        let mut deps = BTreeSet::new();
        for import in &f.imports {
            if !names.contains(import.as_str()) {
                return Err(format!(
                    "wgsl/{}.wgsl imports candela::{import}, which is not in wgsl/",
                    f.name
                ));
            }
            deps.insert(import.as_str());
        }
        waiting.insert(f.name.as_str(), deps);
    }
    let mut order = Vec::new();
    while !waiting.is_empty() {
        let Some(next) = waiting
            .iter()
            .find(|(_, deps)| deps.iter().all(|d| order.contains(&d.to_string())))
            .map(|(name, _)| *name)
        else {
            let cycle: Vec<&str> = waiting.keys().copied().collect();
            return Err(format!("the imports of {cycle:?} form a cycle"));
        };
        waiting.remove(next);
        order.push(next.to_string());
    }
    Ok(order)
}
