//! candela's modules depend on one another in one direction, with no cycle: shader defs, the
//! numeric path and the light counts at the bottom, then the uniform layouts, the twins
//! (`candela::reference`), the bounds (`candela::accuracy`), the light sources, the variants
//! with their twins, and the harness and sweep on top.
//!
//! Read from the source text: every `crate::<module>` path outside comments is an edge, the
//! parts of a `src/functions/<module>.rs` count as the layer they are re-exported from (its
//! `twin` as `reference`, its `bound` as `accuracy`, its `cases` as `verify`), and a name the
//! crate root re-exports counts as the module it comes from.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// An edge `from -> to` and one place that makes it.
type Edges = BTreeMap<String, BTreeMap<String, String>>;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The source without comments (`//` to the end of the line, outside string literals).
fn code(source: &str) -> String {
    let mut out = String::new();
    for line in source.lines() {
        let mut in_string = false;
        let mut prev = ' ';
        let mut kept = String::new();
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            if c == '"' && prev != '\\' {
                in_string = !in_string;
            }
            if !in_string && c == '/' && chars.get(i + 1) == Some(&'/') {
                break;
            }
            kept.push(c);
            prev = c;
            i += 1;
        }
        out.push_str(&kept);
        out.push('\n');
    }
    out
}

/// The crate root's re-exports: `pub use module::{A, b}` makes `crate::A` a path into `module`.
fn root_names(lib: &str) -> BTreeMap<String, String> {
    let mut names = BTreeMap::new();
    let lib = code(lib);
    for statement in lib.split(';') {
        let statement = statement.trim();
        let Some(rest) = statement.strip_prefix("pub use ") else {
            continue;
        };
        let Some((module, items)) = rest.split_once("::") else {
            continue;
        };
        let items = items.trim_matches(|c| c == '{' || c == '}');
        for item in items.split(',') {
            let item = item.trim();
            let name = item.rsplit(" as ").next().unwrap_or(item).trim();
            if !name.is_empty() {
                names.insert(name.to_string(), module.to_string());
            }
        }
    }
    names
}

/// The layer a `crate::functions::<module>::<part>` path belongs to.
fn part_layer(part: &str) -> &'static str {
    match part {
        "twin" => "reference",
        "bound" => "accuracy",
        _ => "verify",
    }
}

/// The top-level module a path after `crate::` names, if it is one of candela's.
fn target(
    path: &str,
    modules: &BTreeSet<String>,
    roots: &BTreeMap<String, String>,
) -> Option<String> {
    let mut segments = path.split("::");
    let first = segments.next()?;
    if first == "functions" {
        let _module = segments.next()?;
        return Some(part_layer(segments.next().unwrap_or("twin")).to_string());
    }
    if modules.contains(first) {
        return Some(first.to_string());
    }
    roots.get(first).cloned()
}

/// Every `crate::...` path in `code`: plain paths, and each top-level name of a
/// `crate::{a, b::c}` group.
fn crate_paths(code: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("crate::") {
        let after = &rest[at + "crate::".len()..];
        if let Some(group) = after.strip_prefix('{') {
            let mut depth = 1;
            let mut item = String::new();
            for c in group.chars() {
                match c {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    _ => {}
                }
                if depth == 0 {
                    break;
                }
                if depth == 1 && c == ',' {
                    out.push(item.trim().to_string());
                    item.clear();
                } else {
                    item.push(c);
                }
            }
            out.push(item.trim().to_string());
        } else {
            let path: String = after
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            out.push(path);
        }
        rest = after;
    }
    out
}

fn edges() -> Edges {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let lib = std::fs::read_to_string(root.join("lib.rs")).unwrap();
    let roots = root_names(&lib);
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    let modules: BTreeSet<String> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter_map(|p| Some(p.file_stem()?.to_str()?.to_string()))
        .filter(|m| m != "lib" && m != "main")
        .collect();
    let mut edges = Edges::new();
    for file in files {
        let relative = file.strip_prefix(&root).unwrap();
        let top = relative
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_str()
            .unwrap()
            .trim_end_matches(".rs")
            .to_string();
        if top == "lib" || top == "main" {
            continue;
        }
        let source = code(&std::fs::read_to_string(&file).unwrap());
        // A module's file in src/functions: each part in its own layer.
        let parts: Vec<(String, String)> = if top == "functions" {
            split_parts(&source)
        } else {
            vec![(top.clone(), source)]
        };
        for (layer, text) in parts {
            for (line, content) in text.lines().enumerate() {
                for path in crate_paths(content) {
                    let Some(to) = target(&path, &modules, &roots) else {
                        continue;
                    };
                    if to != layer {
                        edges
                            .entry(layer.clone())
                            .or_default()
                            .entry(to)
                            .or_insert_with(|| {
                                format!("{}:{}: crate::{path}", relative.display(), line + 1)
                            });
                    }
                }
            }
        }
    }
    edges
}

/// The `twin`, `bound` and `cases` parts of a `src/functions/<module>.rs`, each as its layer.
fn split_parts(source: &str) -> Vec<(String, String)> {
    let mut parts: Vec<(String, String)> = Vec::new();
    for line in source.lines() {
        let trimmed = line.trim_start();
        let opens = ["twin", "bound", "cases"].into_iter().find(|part| {
            trimmed.starts_with(&format!("pub mod {part} {{"))
                || trimmed.starts_with(&format!("pub(crate) mod {part} {{"))
        });
        if let Some(part) = opens {
            parts.push((part_layer(part).to_string(), String::new()));
        }
        if let Some((_, text)) = parts.last_mut() {
            text.push_str(line);
            text.push('\n');
        }
    }
    parts
}

/// The strongly connected components of more than one module (Tarjan's algorithm).
fn cycles(edges: &Edges) -> Vec<Vec<String>> {
    struct State<'a> {
        edges: &'a Edges,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        found: Vec<Vec<String>>,
    }
    fn visit<'a>(s: &mut State<'a>, v: &'a str) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on_stack.insert(v);
        let targets: Vec<&'a str> = s
            .edges
            .get(v)
            .map(|t| t.keys().map(String::as_str).collect())
            .unwrap_or_default();
        for w in targets {
            if !s.index.contains_key(w) {
                visit(s, w);
                let low = s.low[v].min(s.low[w]);
                s.low.insert(v, low);
            } else if s.on_stack.contains(w) {
                let low = s.low[v].min(s.index[w]);
                s.low.insert(v, low);
            }
        }
        if s.low[v] == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                component.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if component.len() > 1 {
                component.sort();
                s.found.push(component);
            }
        }
    }
    let mut state = State {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        found: Vec::new(),
    };
    for v in edges.keys() {
        if !state.index.contains_key(v.as_str()) {
            visit(&mut state, v);
        }
    }
    state.found
}

#[test]
fn no_module_depends_on_itself_through_others() {
    let edges = edges();
    let found = cycles(&edges);
    let explain = |component: &Vec<String>| {
        let mut lines = Vec::new();
        for from in component {
            for (to, place) in edges.get(from).into_iter().flatten() {
                if component.contains(to) {
                    lines.push(format!("  {from} -> {to} ({place})"));
                }
            }
        }
        format!("{component:?}:\n{}", lines.join("\n"))
    };
    let report: Vec<String> = found.iter().map(explain).collect();
    assert!(found.is_empty(), "module cycles:\n{}", report.join("\n"));
}

#[test]
fn the_reader_sees_a_cycle_when_there_is_one() {
    let mut edges = Edges::new();
    for (from, to) in [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d")] {
        edges
            .entry(from.to_string())
            .or_default()
            .insert(to.to_string(), String::new());
    }
    assert_eq!(cycles(&edges), vec![vec!["a", "b", "c"]]);
    assert_eq!(
        crate_paths("use crate::{Light, layout::{A, B}, lights};"),
        vec!["Light", "layout::{A, B}", "lights"]
    );
    assert_eq!(code("let x = \"a // b\"; // c"), "let x = \"a // b\"; \n");
}
