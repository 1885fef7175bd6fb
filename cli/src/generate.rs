//! `candela generate`: every file made from the code, written again (or, with `--check`, compared
//! with what is committed): the WESL package, `docs/variants.md`, the contract table of
//! `docs/accuracy.md`, the README's module table, the web page's scenes (`web/scenes.js`), and
//! the composed-kernel snapshots.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use candela::Error;
use candela::variant::{Pipeline, Variant};

/// The repository's root: the CLI crate's parent folder.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_default()
}

/// The README's generated module table sits between these lines.
const MODULES_BEGIN: &str = "<!-- candela generate: modules -->";
const MODULES_END: &str = "<!-- end candela generate: modules -->";

/// `docs/variants.md`: every pipeline variant with its cost in naga IR.
pub fn variants_document() -> Result<String, Error> {
    let mut doc = String::from(
        "# Pipeline variants and their cost in naga IR\n\n\
Made by `cargo run -- generate` (the table alone: `cargo run -- variants`). Expressions and \
statements count each call as if inlined; math built-ins are counted over both stages.\n\n",
    );
    for line in variants_table(None)? {
        doc.push_str(&line);
        doc.push('\n');
    }
    Ok(doc)
}

/// The lines of the variants table: the header, then a row per variant of `pipelines` (every
/// pipeline where `None`) and, with every pipeline or `lights`, the light pipeline's layouts.
pub fn variants_table(only: Option<&str>) -> Result<Vec<String>, Error> {
    const LIGHTS: &str = "lights";
    let pipelines: Vec<Pipeline> = match only {
        None => Pipeline::ALL.to_vec(),
        Some(LIGHTS) => Vec::new(),
        Some(name) => match Pipeline::ALL.iter().find(|p| p.name() == name) {
            Some(p) => vec![*p],
            None => {
                let mut known: Vec<&str> = Pipeline::ALL.iter().map(|p| p.name()).collect();
                known.push(LIGHTS);
                return Err(Error::Input(format!(
                    "unknown pipeline `{name}`; the pipelines are {}",
                    known.join(", ")
                )));
            }
        },
    };
    let mut shaders = candela::pipelines::PipelineShaders::new()?;
    let mut lines = vec![candela::cost::TABLE_HEADER.to_string()];
    for pipeline in pipelines {
        for variant in Variant::all(pipeline) {
            let composed = shaders.get(pipeline, variant)?;
            lines.push(candela::cost::table_row(&variant.name(pipeline), &composed));
        }
    }
    if only.is_none() || only == Some(LIGHTS) {
        for variant in Variant::light_variants() {
            let composed = shaders.lights(variant)?;
            lines.push(candela::cost::table_row(
                &variant.canonical_lights().light_name(),
                &composed,
            ));
        }
    }
    Ok(lines)
}

/// The README's module table: each module (in the order their imports give) with its functions
/// and structs, as `candela modules` lists them.
pub fn module_table() -> String {
    let mut table = format!(
        "{MODULES_BEGIN}\n| module | items (twins, bounds and cases in `src/functions/<module>.rs`) |\n|---|---|\n"
    );
    for module in candela::MODULES {
        let items: Vec<String> = candela::items(module)
            .iter()
            .map(|i| format!("`{}`", i.signature.replace('|', "\\|")))
            .collect();
        let _ = writeln!(
            table,
            "| `{}` | {} |",
            module.import_path,
            items.join("<br>")
        );
    }
    table.push_str(MODULES_END);
    table
}

/// `readme` with its module table replaced by [`module_table`]; an error if it has none.
pub fn readme_with_modules(readme: &str) -> Result<String, Error> {
    let (Some(begin), Some(end)) = (readme.find(MODULES_BEGIN), readme.find(MODULES_END)) else {
        return Err(Error::Input(format!(
            "README.md has no `{MODULES_BEGIN}` ... `{MODULES_END}` block"
        )));
    };
    Ok(format!(
        "{}{}{}",
        &readme[..begin],
        module_table(),
        &readme[end + MODULES_END.len()..]
    ))
}

/// Every generated file with what it should hold now, as (path from the root, text).
pub fn files() -> Result<Vec<(String, String)>, Error> {
    let root = root();
    let read = |path: &str| {
        std::fs::read_to_string(root.join(path)).map_err(|source| Error::Io {
            path: path.to_string(),
            source,
        })
    };
    let mut files = candela::wesl::generate()?;
    files.push(("docs/variants.md".into(), variants_document()?));
    let accuracy = read("docs/accuracy.md")?;
    files.push((
        "docs/accuracy.md".into(),
        candela::verify::contract::refresh(&candela::verify::cases(), &accuracy),
    ));
    files.push((
        "README.md".into(),
        readme_with_modules(&read("README.md")?)?,
    ));
    files.push(("web/scenes.js".into(), candela_render::web::scenes_js()?));
    Ok(files)
}

/// Writes every generated file (with `check`, compares instead and writes nothing), then the
/// snapshots through their tests with insta's `INSTA_UPDATE=always` (with `check` they are left
/// to their own tests, which fail on any change). Returns whether the run succeeded: with
/// `check`, whether everything was current.
pub fn run(check: bool) -> Result<bool, Error> {
    let root = root();
    let mut current = true;
    for (path, text) in files()? {
        let on_disk = std::fs::read_to_string(root.join(&path)).unwrap_or_default();
        if on_disk == text {
            continue;
        }
        current = false;
        if check {
            println!("stale: {path}");
        } else {
            std::fs::write(root.join(&path), text).map_err(|source| Error::Write {
                path: path.clone(),
                source,
            })?;
            println!("wrote {path}");
        }
    }
    if check {
        return Ok(current);
    }
    // The composed-kernel snapshots are insta's files: their tests write them.
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = std::process::Command::new(cargo)
        .current_dir(&root)
        .args(["test", "-q", "-p", "candela", "--test", "snapshots"])
        .args(["--test", "variant_snapshots", "--test", "light_snapshots"])
        .env("INSTA_UPDATE", "always")
        .status()
        .map_err(|e| Error::Input(format!("cannot run cargo for the snapshots: {e}")))?;
    if !status.success() {
        println!("the snapshot tests failed: cargo test --test snapshots shows why");
        return Ok(false);
    }
    Ok(true)
}
