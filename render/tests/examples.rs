//! The example viewers as programs: each renders a headless screenshot of the right size, bad
//! arguments get a message and a non-zero exit, and under Xvfb each opens a real window whose
//! scene lies whole beside its panel: what the window shows there is the headless render of that
//! size. (CI installs Xvfb and fails without it; elsewhere a missing Xvfb is reported as a skip.)

// The workspace's test helpers, shared with the library's tests.
#[path = "../../tests/common/mod.rs"]
mod common;

use std::process::Command;

use candela::variant::{Pipeline, Shading};
use candela_render::lecture::{self, Scene};
use candela_render::light_scenes::{self, LightCasters};
use candela_render::probe::Probe;

const EXAMPLES: [&str; 10] = [
    "colors",
    "basic_lighting",
    "normal_matrix",
    "gouraud_vs_phong",
    "materials",
    "light_colors",
    "waves",
    "light_casters",
    "many_lights",
    "pbr",
];

#[test]
fn every_example_writes_a_screenshot_of_the_size_asked_for() {
    let dir = std::env::temp_dir().join(format!("candela-examples-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in EXAMPLES {
        let path = dir.join(format!("{name}.png"));
        let out = Command::new(common::example(name))
            .args([
                "--screenshot",
                path.to_str().unwrap(),
                "--size",
                "160x120",
                "--time",
                "0.5",
            ])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let image = image::open(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((image.width(), image.height()), (160, 120), "{name}");
    }
}

#[test]
fn bad_arguments_are_explained_and_exit_non_zero() {
    for (args, message) in [
        (vec!["--size", "big"], "expected WIDTHxHEIGHT"),
        (vec!["--size", "0x10"], "each 1 to 8192"),
        (vec!["--time", "soon"], "expected seconds"),
        (vec!["--screenshot"], "--screenshot needs a value"),
        (vec!["--frobnicate"], "unknown argument `--frobnicate`"),
    ] {
        let out = Command::new(common::example("colors"))
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(err.contains(message), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    let out = Command::new(common::example("colors"))
        .args(["--screenshot", "/nonexistent/dir/x.png"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("cannot write /nonexistent/dir/x.png"),
        "{err}"
    );
}

/// Asserts that `window`'s pixels in `rect` are those of `name`'s headless render of the rect's
/// size, within the render tests' tolerance (one GPU draws both, into targets of the same sRGB
/// encoding). Pixels within 1.5 pixels of a triangle's edge are left out, as the render tests
/// leave them out: shifted by the panel, the same edge can fall the other way of a pixel centre.
fn assert_scene_is_the_headless_render(
    name: &str,
    window: &image::RgbaImage,
    [x, y, w, h]: [u32; 4],
    dir: &std::path::Path,
) {
    let path = dir.join(format!("{name}-headless-{w}x{h}.png"));
    let out = Command::new(common::example(name))
        .arg("--screenshot")
        .arg(&path)
        .args(["--size", &format!("{w}x{h}"), "--time", "1"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let headless = image::open(&path).unwrap().to_rgba8();
    let scene = scene_of(name, 1.0);
    let probe = Probe::new(&scene, w, h);
    let mut worst = 0u8;
    let mut over = 0usize;
    let mut compared = 0usize;
    for j in 0..h {
        for i in 0..w {
            if probe.expected(i, j).edge_distance < 1.5 {
                continue;
            }
            compared += 1;
            let a = window.get_pixel(x + i, y + j).0;
            let b = headless.get_pixel(i, j).0;
            let d = (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap_or(0);
            worst = worst.max(d);
            over += usize::from(d > 2);
        }
    }
    assert!(
        over == 0,
        "{name}: {over} pixels of the window's scene differ from the headless render (worst {worst}/255)"
    );
    assert!(
        compared > (w * h / 2) as usize,
        "{name}: only {compared} pixels compared"
    );
}

/// Each example's scene at `time` as its window starts (default controls).
fn scene_of(name: &str, time: f64) -> Scene {
    match name {
        "colors" => lecture::colors(),
        "basic_lighting" => lecture::basic_lighting(&lecture::BasicLighting::default()),
        "normal_matrix" => lecture::normal_matrix(),
        "gouraud_vs_phong" => lecture::gouraud_vs_phong(),
        "materials" => lecture::materials(true),
        "light_colors" => lecture::light_colors(time),
        "waves" => lecture::waves(time, 100, Shading::PerFragment),
        "light_casters" => light_scenes::light_casters(&LightCasters::default()).unwrap(),
        "many_lights" => light_scenes::many_lights(time, 32, true).unwrap(),
        "pbr" => light_scenes::pbr_spheres(&light_scenes::PbrSpheres::default()).unwrap(),
        other => panic!("no scene for {other}"),
    }
}

/// A window's last frame and where in it the scene is drawn, `(x, y, width, height)`.
type Capture = (image::RgbaImage, [u32; 4]);

/// Opens `name`'s window (`size`) under Xvfb, lets it draw 3 frames and captures the last; `None`
/// where the backend's window surfaces cannot be read back (GL), after checking that the window
/// opens, draws and closes all the same.
fn capture_window(name: &str, size: &str, dir: &std::path::Path) -> Option<Capture> {
    capture_scaled_window(name, size, 1, dir)
}

/// [`capture_window`] on a screen of `scale` physical pixels a point (HiDPI).
fn capture_scaled_window(
    name: &str,
    size: &str,
    scale: u32,
    dir: &std::path::Path,
) -> Option<Capture> {
    let path = dir.join(format!("{name}-window-{scale}x.png"));
    let window = |capture: bool| {
        let mut command = Command::new("xvfb-run");
        command
            .args(["-a", "-s", "-screen 0 2000x1400x24"])
            .env("WINIT_X11_SCALE_FACTOR", scale.to_string())
            .arg(common::example(name))
            .args(["--frames", "3", "--size", size, "--time", "1"]);
        if capture {
            command.arg("--capture").arg(&path);
        }
        command.output().unwrap()
    };
    let out = window(true);
    let err = String::from_utf8_lossy(&out.stderr);
    if err.contains("cannot be read back") {
        let out = window(false);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{name} under Xvfb: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
        eprintln!(
            "SKIPPED the capture of {name}: this backend's window surfaces cannot be read back; \
             the window opened, drew 3 frames and closed"
        );
        return None;
    }
    assert!(out.status.success(), "{name} under Xvfb: {err}");
    assert!(!err.contains("panicked"), "{name}: {err}");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let rect: Vec<u32> = stdout
        .split_once("scene at ")
        .map(|(_, rest)| {
            rest.split_whitespace()
                .filter_map(|v| v.parse().ok())
                .collect()
        })
        .unwrap_or_default();
    assert_eq!(
        rect.len(),
        4,
        "{name} did not say where its scene is: {stdout}"
    );
    let image = image::open(&path)
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .to_rgba8();
    Some((image, [rect[0], rect[1], rect[2], rect[3]]))
}

#[test]
fn every_window_shows_its_whole_scene_beside_a_panel() {
    if !common::have_xvfb() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("candela-windows-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in EXAMPLES {
        let Some((window, [x, y, w, h])) = capture_window(name, "800x600", &dir) else {
            continue;
        };
        assert_eq!((window.width(), window.height()), (800, 600), "{name}");
        // The panel takes the left of the window, the scene all the rest.
        assert!(
            (150..=400).contains(&x),
            "{name}: the scene starts at x = {x}"
        );
        assert_eq!(
            (y, x + w, h),
            (0, 800, 600),
            "{name}: scene at {x} {y} {w} {h}"
        );

        // What the window shows there is the headless render of that size, labels included.
        assert_scene_is_the_headless_render(name, &window, [x, y, w, h], &dir);

        // And nothing of the scene is cut: every object but the waves' surface (a landscape
        // that runs out of the frame) lies inside the rect, off its edges, so the headless
        // render, and with it the window, shows each labelled object whole.
        let scene = scene_of(name, 1.0);
        let probe = Probe::new(&scene, w, h);
        let mut seen = vec![false; scene.objects.len()];
        // The edges pixel by pixel; inside, every 3rd pixel finds each object.
        let on_edge = |i: u32, j: u32| i == 0 || j == 0 || i + 1 == w || j + 1 == h;
        let pixels = (0..h).flat_map(|j| (0..w).map(move |i| (i, j)));
        for (i, j) in pixels.filter(|&(i, j)| on_edge(i, j) || (i % 3 == 1 && j % 3 == 1)) {
            let Some(object) = probe.expected(i, j).object else {
                continue;
            };
            seen[object] = true;
            let landscape = scene.objects[object].pipeline == Pipeline::Surface;
            assert!(
                !on_edge(i, j) || landscape,
                "{name}: object {object} ({:?}) is cut by the edge of the scene at {i}, {j}",
                scene.objects[object].label
            );
        }
        // The lamp marks where the light is and may lie outside the view; every lit object is seen.
        for (object, seen) in seen.iter().enumerate() {
            let o = &scene.objects[object];
            assert!(
                *seen || o.pipeline == Pipeline::Lamp,
                "{name}: object {object} ({:?}) is out of view",
                o.label
            );
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn on_a_hidpi_screen_the_panel_and_the_scene_scale_together() {
    if !common::have_xvfb() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("candela-hidpi-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // basic_lighting has no labels, whose text a screenshot draws at one pixel a point.
    let Some((one, [x1, ..])) = capture_window("basic_lighting", "800x600", &dir) else {
        return;
    };
    let Some((two, rect)) = capture_scaled_window("basic_lighting", "800x600", 2, &dir) else {
        return;
    };
    assert_eq!(
        (two.width(), two.height()),
        (2 * one.width(), 2 * one.height())
    );
    assert_eq!(
        rect,
        [2 * x1, 0, 1600 - 2 * x1, 1200],
        "the panel keeps its width in points"
    );
    assert_scene_is_the_headless_render("basic_lighting", &two, rect, &dir);
    std::fs::remove_dir_all(&dir).ok();
}
