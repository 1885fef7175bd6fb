//! `candela`: list the modules, compose a shader, or verify the WGSL against the f64 twin on the
//! current adapter.

use std::fmt::Display;
use std::io::Write;
use std::process::ExitCode;
use std::time::Instant;

use clap::{Parser, Subcommand};

mod generate;

#[derive(Parser)]
#[command(
    name = "candela",
    version,
    about = "Composable WGSL lighting modules for wgpu"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the WGSL modules, their import paths and their items.
    Modules,
    /// Compose a shader that imports candela's modules and print (or with --out write) the
    /// validated WGSL, with readable names (`shade`, `candela_phong_shade` where names clash):
    /// valid on its own; or the same shader in GLSL, SPIR-V, MSL or HLSL.
    Compose {
        /// The top-level WGSL file.
        file: std::path::PathBuf,
        /// A shader def, NAME or NAME=VALUE (true, false, an i32, or a u32 with a `u` suffix).
        #[arg(long = "def", value_name = "NAME[=VALUE]")]
        defs: Vec<String>,
        /// Print naga_oil's decorated names (`shadeX_naga_oil_mod_X...X`) instead, as in the
        /// composed naga module.
        #[arg(long)]
        decorated: bool,
        /// The language to write: wgsl, glsl (one entry point), spirv (binary, to --out or a
        /// pipe), msl or hlsl.
        #[arg(long, value_name = "LANG", default_value = "wgsl", value_parser = parse_lang)]
        lang: candela::lang::Lang,
        /// The entry point to write (GLSL needs one where the shader has several; SPIR-V, MSL
        /// and HLSL keep every entry point without it).
        #[arg(long, value_name = "NAME")]
        entry: Option<String>,
        /// The GLSL version: 450 (core, also Vulkan GLSL), 330 (OpenGL 3.3), 300es, 310es, ...
        /// [default: 450]
        #[arg(long, value_name = "VERSION")]
        glsl_version: Option<String>,
        /// Write to this file instead of stdout.
        #[arg(long, value_name = "FILE")]
        out: Option<std::path::PathBuf>,
    },
    /// Write again every file made from the code: the WESL package (wesl/candela/),
    /// docs/variants.md, the contract table of docs/accuracy.md, the README's module table and
    /// the composed-kernel snapshots. Measured figures come from `verify --write` and `bench`.
    Generate {
        /// Write nothing; list the stale files and fail if there are any.
        #[arg(long)]
        check: bool,
    },
    /// List every pipeline variant with its cost in naga IR, as a markdown table, and then the
    /// light pipeline's representative light layouts.
    Variants {
        /// Only this pipeline: lit, lit_view, surface, lamp or lights.
        #[arg(long)]
        pipeline: Option<String>,
    },
    /// Run every public WGSL function on the GPU against its f64 twin and print one row each.
    Verify {
        /// Random samples per function (edge cases come on top).
        #[arg(long, default_value_t = 1_000_000)]
        samples: usize,
        /// Seed of the random inputs.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Also write the accuracy contract with this adapter's results to this markdown file
        /// (docs/accuracy.md), keeping other adapters' sections.
        #[arg(long, value_name = "FILE")]
        write: Option<std::path::PathBuf>,
        /// Compose the kernels with naga_oil, or with wesl from the generated WESL package.
        #[arg(long, default_value = "naga_oil", value_name = "naga_oil|wesl")]
        composer: candela::gpu::Composer,
        /// Run the kernels in a headless Chromium's WebGPU (Tint, Dawn, and the browser's
        /// adapter: SwiftShader without a GPU) instead of on a wgpu adapter: `CANDELA_BROWSER`
        /// or the first of chromium, chromium-browser, google-chrome on the PATH.
        #[arg(long)]
        browser: bool,
        /// The browser sweep's time limit in seconds, after which the browser is stopped.
        #[arg(long, default_value_t = 3600, value_name = "SECONDS")]
        browser_timeout: u64,
    },
    /// Time every variant against its error on the current adapter (what `cargo bench` runs);
    /// write a markdown table and a time-against-error plot (SVG and PNG beside it).
    Bench {
        /// The markdown file to write; the plot goes beside it as .svg and .png
        /// [default: target/candela-bench/<adapter>-<backend>.md].
        #[arg(long, value_name = "FILE")]
        out: Option<std::path::PathBuf>,
        /// A quick run (64 Ki elements, 3 rounds, small grids) that checks the benchmark works.
        #[arg(long)]
        quick: bool,
        /// Elements per dispatch, on any adapter [default: 4194304 on a CPU adapter and 33554432
        /// on others, so the data does not fit in a GPU's cache; 65536 with --quick].
        #[arg(long)]
        elements: Option<usize>,
        /// Interleaved rounds [default: 11, or 3 with --quick].
        #[arg(long)]
        rounds: Option<usize>,
        /// Seed of the inputs.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Leave out the waves frame-time sweep.
        #[arg(long)]
        no_frames: bool,
        /// Run only this group (`lights`, `attenuation`, `specular`, ...; repeat for more),
        /// without the composition and frame-time measurements.
        #[arg(long = "group", value_name = "KEY")]
        groups: Vec<String>,
        /// Also rewrite the benchmark block of this markdown file (README.md) with the summary,
        /// the plot and a link to the full tables.
        #[arg(long, value_name = "FILE")]
        readme: Option<std::path::PathBuf>,
        /// Run the kernels in a headless Chromium-family browser's WebGPU instead (Tint, Dawn;
        /// `CANDELA_BROWSER` or `chromium` on the PATH), without the waves frame-time sweep.
        #[arg(long)]
        browser: bool,
        /// The browser run's time limit in seconds, after which the browser is stopped.
        #[arg(long, default_value_t = 7200, value_name = "SECONDS")]
        browser_timeout: u64,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Modules => {
            modules();
            Ok(true)
        }
        Command::Compose {
            file,
            defs,
            decorated,
            lang,
            entry,
            glsl_version,
            out,
        } => compose(
            &file,
            &defs,
            decorated,
            lang,
            entry,
            glsl_version.as_deref(),
            out.as_deref(),
        ),
        Command::Verify {
            samples,
            seed,
            write,
            composer,
            browser,
            browser_timeout,
        } => verify(
            samples,
            seed,
            write.as_deref(),
            composer,
            browser.then_some(std::time::Duration::from_secs(browser_timeout)),
        ),
        Command::Generate { check } => generate::run(check),
        Command::Variants { pipeline } => variants(pipeline.as_deref()),
        Command::Bench {
            out,
            quick,
            elements,
            rounds,
            seed,
            no_frames,
            groups,
            readme,
            browser,
            browser_timeout,
        } => {
            let mut config = if quick {
                candela_bench::Config::quick()
            } else {
                candela_bench::Config::full()
            };
            if let Some(n) = elements {
                config.elements = n;
                config.gpu_elements = n;
            }
            config.rounds = rounds.unwrap_or(config.rounds);
            config.seed = seed;
            if no_frames || !groups.is_empty() {
                config.grids.clear();
            }
            config.compose &= groups.is_empty();
            config.groups = groups;
            config.progress = std::io::IsTerminal::is_terminal(&std::io::stderr());
            let browser = browser.then_some(std::time::Duration::from_secs(browser_timeout));
            bench(&config, out, readme, browser)
        }
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::FAILURE,
        Err(e) => {
            // naga_oil's reports already start with `error:`.
            let message = e.to_string();
            if message.starts_with("error") {
                eprintln!("{message}");
            } else {
                eprintln!("error: {message}");
            }
            ExitCode::from(2)
        }
    }
}

/// The browser `--browser` runs in, or an error that says how to get one.
fn find_browser() -> Result<candela::browser::Browser, candela::Error> {
    candela::browser::Browser::find().ok_or_else(|| {
        candela::Error::Browser(format!(
            "no browser: set CANDELA_BROWSER or install one of {} (Debian: apt-get install chromium)",
            candela::browser::BROWSER_NAMES.join(", ")
        ))
    })
}

/// `println!` through [`emit`].
macro_rules! out {
    ($($t:tt)*) => {
        emit(format_args!($($t)*))
    };
}

/// Prints a line; a closed pipe (`candela variants | head`) ends the program quietly.
fn emit(line: impl Display) {
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{line}") {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("error: cannot write to stdout: {e}");
        std::process::exit(2);
    }
}

fn bench(
    config: &candela_bench::Config,
    out: Option<std::path::PathBuf>,
    readme: Option<std::path::PathBuf>,
    browser: Option<std::time::Duration>,
) -> Result<bool, candela::Error> {
    // A README that cannot take the table is refused before the run, not after it.
    let readme_text = match &readme {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|source| candela::Error::Io {
                path: path.display().to_string(),
                source,
            })?;
            candela_bench::replace_readme_block(&text, "")?;
            Some(text)
        }
        None => None,
    };
    let report = match browser {
        Some(timeout) => {
            let browser = find_browser()?.with_timeout(timeout);
            eprintln!("benchmarking in {}", browser.program.display());
            candela_bench::run_in_browser(&browser, config)?
        }
        None => {
            let gpu = candela::gpu::Gpu::new()?;
            eprintln!("benchmarking on {}", gpu.describe());
            candela_bench::run(&gpu, config)?
        }
    };
    let path = out.unwrap_or_else(|| candela_bench::default_path(&report));
    let written = report.write(&path)?;
    emit(report.markdown());
    for path in &written {
        eprintln!("wrote {}", path.display());
    }
    if let (Some(readme), Some(text)) = (readme, readme_text) {
        let shown = readme.display().to_string();
        let base = readme.parent().unwrap_or(std::path::Path::new(""));
        let link = |p: &std::path::Path| relative_link(base, p);
        let block = format!(
            "{}\n![time against error on {}]({})\n\nEvery table, with composition and frame \
             times: [{}]({}).\n",
            report.summary(),
            report.name,
            link(&written[2]),
            link(&written[0]),
            link(&written[0]),
        );
        let updated = candela_bench::replace_readme_block(&text, &block)?;
        std::fs::write(&readme, updated).map_err(|source| candela::Error::Write {
            path: shown.clone(),
            source,
        })?;
        eprintln!("updated {shown}");
    }
    Ok(true)
}

/// `to` as a markdown link from the folder `from`: relative (`../docs/x.png`) where both
/// resolve, the path as given otherwise.
fn relative_link(from: &std::path::Path, to: &std::path::Path) -> String {
    let absolute = |p: &std::path::Path| {
        let p = if p.as_os_str().is_empty() {
            std::path::Path::new(".")
        } else {
            p
        };
        std::fs::canonicalize(p).ok()
    };
    let text = match (absolute(from), absolute(to)) {
        (Some(from), Some(to)) => {
            let (a, b): (Vec<_>, Vec<_>) = (from.components().collect(), to.components().collect());
            let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count();
            let mut parts: Vec<String> = vec!["..".to_string(); a.len() - common];
            parts.extend(
                b[common..]
                    .iter()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned()),
            );
            parts.join("/")
        }
        _ => to.display().to_string(),
    };
    text.replace('\\', "/")
}

fn modules() {
    for module in candela::MODULES {
        out!("{}  ({})", module.import_path, module.file_name);
        for item in candela::items(module) {
            out!("    {}", item.signature);
        }
    }
}

fn variants(only: Option<&str>) -> Result<bool, candela::Error> {
    for line in generate::variants_table(only)? {
        emit(line);
    }
    Ok(true)
}

fn parse_lang(s: &str) -> Result<candela::lang::Lang, candela::Error> {
    s.parse()
}

fn compose(
    file: &std::path::Path,
    defs: &[String],
    decorated: bool,
    lang: candela::lang::Lang,
    entry_point: Option<String>,
    glsl_version: Option<&str>,
    out: Option<&std::path::Path>,
) -> Result<bool, candela::Error> {
    use candela::lang::{self, Lang, Translated};
    let path = file.display().to_string();
    let mut options = lang::Options {
        entry_point,
        ..Default::default()
    };
    if let Some(version) = glsl_version {
        if lang != Lang::Glsl {
            return Err(candela::Error::Input(format!(
                "--glsl-version is for --lang glsl, not {lang}"
            )));
        }
        options.glsl_version = lang::parse_glsl_version(version)?;
    }
    // A binary on a terminal is noise and can upset it: refused before any work is done.
    if lang == Lang::Spirv && out.is_none() && std::io::IsTerminal::is_terminal(&std::io::stdout())
    {
        return Err(candela::Error::Input(
            "SPIR-V is binary: write it with --out FILE.spv, or pipe stdout into a tool \
             (spirv-dis, spirv-val)"
                .to_string(),
        ));
    }
    let source = std::fs::read_to_string(file).map_err(|source| candela::Error::Io {
        path: path.clone(),
        source,
    })?;
    let defs = defs
        .iter()
        .map(|d| candela::parse_def(d))
        .collect::<Result<Vec<_>, _>>()?;
    let composed = candela::Shaders::new()?.compose(&path, &source, &defs)?;
    let translated = if decorated {
        lang::translate(&path, &composed.module, &composed.info, lang, &options)?
    } else {
        lang::translate_composed(&path, &composed, lang, &options)?
    };
    match (out, translated) {
        (Some(out), translated) => {
            std::fs::write(out, translated.bytes()).map_err(|source| candela::Error::Write {
                path: out.display().to_string(),
                source,
            })?
        }
        (None, Translated::Text(text)) => emit(text.trim_end()),
        (None, binary) => {
            let mut stdout = std::io::stdout().lock();
            if let Err(e) = stdout
                .write_all(binary.bytes())
                .and_then(|()| stdout.flush())
                && e.kind() != std::io::ErrorKind::BrokenPipe
            {
                eprintln!("error: cannot write to stdout: {e}");
                std::process::exit(2);
            }
        }
    }
    Ok(true)
}

fn verify(
    samples: usize,
    seed: u64,
    write: Option<&std::path::Path>,
    composer: candela::gpu::Composer,
    browser: Option<std::time::Duration>,
) -> Result<bool, candela::Error> {
    use candela::verify::{self, contract};
    if write.is_some() && composer != candela::gpu::Composer::NagaOil {
        return Err(candela::Error::Input(
            "--write records naga_oil's kernels in the accuracy contract; leave out --composer"
                .into(),
        ));
    }
    let mut cases = verify::cases();
    for case in &mut cases {
        case.call.composer = composer;
    }
    let start = Instant::now();
    let print = |report: &verify::Report| {
        out!("{}", report.table_row());
        if let Some(failure) = &report.first_failure {
            out!("|  first failure: {failure} |||||||||");
        }
    };
    let (adapter, reports) = if let Some(timeout) = browser {
        if composer != candela::gpu::Composer::NagaOil {
            return Err(candela::Error::Input(
                "--browser runs naga_oil's kernels as WGSL text; leave out --composer".into(),
            ));
        }
        let browser = find_browser()?;
        out!(
            "browser: {}, kernels composed by naga_oil and sent as WGSL text",
            browser.program.display()
        );
        out!("samples per function: {samples} random + edge and stress cases, seed {seed}\n");
        out!("{}", contract::TABLE_HEADER);
        let run = browser
            .with_timeout(timeout)
            .sweep(&cases, samples, seed, print)?;
        (run.adapter, run.reports)
    } else {
        let gpu = candela::gpu::Gpu::new()?;
        let adapter = gpu.describe();
        let composer_name = composer.name();
        out!("adapter: {adapter}, kernels composed by {composer_name}");
        out!("samples per function: {samples} random + edge and stress cases, seed {seed}\n");
        out!("{}", contract::TABLE_HEADER);
        let mut reports = Vec::new();
        for case in &cases {
            for report in verify::run_case(&gpu, case, samples, case.seed(seed))? {
                print(&report);
                reports.push(report);
            }
        }
        (adapter, reports)
    };
    let all_passed = reports.iter().all(|r| r.passed());
    out!(
        "\n{} in {:.1} s on {adapter}",
        if all_passed { "all passed" } else { "FAILED" },
        start.elapsed().as_secs_f64()
    );
    if let Some(path) = write {
        let shown = path.display().to_string();
        let existing = match std::fs::read_to_string(path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
            Err(source) => {
                return Err(candela::Error::Io {
                    path: shown,
                    source,
                });
            }
        };
        let section = contract::section(&adapter, samples, seed, &reports);
        let document = contract::document(&cases, &existing, &adapter, &section);
        std::fs::write(path, document).map_err(|source| candela::Error::Write {
            path: shown.clone(),
            source,
        })?;
        out!("wrote {shown}");
    }
    Ok(all_passed)
}
