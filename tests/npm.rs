//! The WESL package as JavaScript users take it: `wesl/candela/` installed from the repository's
//! path next to the `wesl` npm package, a shader that imports `candela::phong::shade` and
//! `candela::surface::ripple_normal` linked by wesl-js in Node, the linked WGSL validated by
//! naga and compiled by Tint in headless Chromium.
//!
//! It needs `node`, `npm` and the npm registry (for `wesl`); where one is missing it prints
//! SKIPPED, and so without a browser outside CI.

#[path = "common/chromium.rs"]
mod chromium;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// The `wesl` release the test links with.
const WESL: &str = "0.7.31";

/// The three lines a JavaScript user writes (and the shader), as the README shows them.
const LINK: &str = r#"import { link } from "wesl";
import { weslBundle as candela } from "candela";
const shader = `
import candela::phong::shade;
import candela::material::{Material, Light};
import candela::surface::ripple_normal;
@group(0) @binding(0) var<uniform> material: Material;
@group(0) @binding(1) var<uniform> light: Light;
@fragment fn fs_main(@location(0) p: vec2f) -> @location(0) vec4f {
  let n = ripple_normal(p, 0.5);
  return vec4f(shade(material, light, n, vec3f(p, 0.0), vec3f(0.0, 0.0, 3.0)), 1.0);
}`;
const linked = await link({ weslSrc: { "main.wesl": shader }, rootModuleName: "main", libs: [candela] });
process.stdout.write(linked.dest);
"#;

/// The page that compiles `linked.wgsl` in the browser and posts Tint's messages.
const PAGE: &str = r#"<!doctype html><script type="module">
const post = (path, body) => fetch(path, { method: "POST", body });
try {
  const adapter = await navigator.gpu.requestAdapter();
  const device = await adapter.requestDevice();
  const code = await (await fetch("linked.wgsl")).text();
  const module = device.createShaderModule({ code });
  const info = await module.getCompilationInfo();
  const lines = info.messages.map((m) => `${m.type} ${m.lineNum}:${m.linePos}: ${m.message}`);
  await post("/capture", lines.join("\n"));
} catch (e) {
  await post("/capture-failed", String(e.message ?? e));
}
</script>"#;

fn run(dir: &Path, program: &str, args: &[&str]) -> Result<String, String> {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .map_err(|e| format!("{program}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{program} {}: {}{}",
            args.join(" "),
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// A fresh folder, removed when dropped.
struct Scratch(PathBuf);

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn the_npm_package_links_with_wesl_js_and_compiles_in_the_browser() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let package = root.join(candela::wesl::PACKAGE_DIR);
    let scratch = Scratch(std::env::temp_dir().join(format!("candela-npm-{}", std::process::id())));
    std::fs::create_dir_all(&scratch.0).unwrap();
    let dir = &scratch.0;
    if run(dir, "node", &["--version"]).is_err() || run(dir, "npm", &["--version"]).is_err() {
        eprintln!("SKIPPED: node or npm is not installed");
        return;
    }
    let manifest = format!(
        r#"{{ "name": "candela-npm-test", "private": true, "type": "module",
  "dependencies": {{ "wesl": "{WESL}", "candela": "file:{}" }} }}"#,
        package.display()
    );
    std::fs::write(dir.join("package.json"), manifest).unwrap();
    std::fs::write(dir.join("link.mjs"), LINK).unwrap();
    let install = run(
        dir,
        "npm",
        &["install", "--no-audit", "--no-fund", "--loglevel=error"],
    );
    if let Err(e) = install {
        // The registry is the one thing here that a machine may not reach.
        eprintln!("SKIPPED: npm install (wesl {WESL} from the registry) failed: {e}");
        return;
    }
    let wgsl = run(dir, "node", &["link.mjs"]).unwrap_or_else(|e| panic!("linking: {e}"));
    assert!(
        wgsl.contains("fn shade(") && wgsl.contains("fn ripple_normal("),
        "{wgsl}"
    );
    assert!(!wgsl.contains("import "), "{wgsl}");
    // naga reads and validates what wesl-js linked.
    let module = naga::front::wgsl::parse_str(&wgsl).unwrap_or_else(|e| {
        panic!(
            "naga cannot read the linked WGSL: {}",
            e.emit_to_string(&wgsl)
        )
    });
    naga::valid::Validator::new(
        naga::valid::ValidationFlags::all(),
        naga::valid::Capabilities::default(),
    )
    .validate(&module)
    .unwrap_or_else(|e| panic!("the linked WGSL does not validate: {e:?}"));
    eprintln!("wesl {WESL} linked {} characters", wgsl.len());
    let Some(browser) = chromium::browser() else {
        return;
    };
    std::fs::write(dir.join("index.html"), PAGE).unwrap();
    std::fs::write(dir.join("linked.wgsl"), &wgsl).unwrap();
    let capture = browser
        .with_timeout(Duration::from_secs(120))
        .capture(dir, "/index.html")
        .unwrap_or_else(|e| panic!("{e}"));
    let messages = String::from_utf8_lossy(&capture.body).into_owned();
    assert!(
        !messages.lines().any(|l| l.starts_with("error")),
        "Tint's messages on the linked WGSL:\n{messages}"
    );
    eprintln!("Tint compiled it: {} messages", messages.lines().count());
}
