//! The lecture's web page (`web/index.html`) in headless Chromium's WebGPU against candela's
//! headless render of the same scene, camera and size: every pixel away from an edge within
//! 2/255. The page reads its canvas back and posts the pixels (Chromium's headless
//! screenshots show WebGPU canvases blank on this kind of machine); `web/scenes.js` is the
//! generated scene data (`candela generate --check` keeps it current).
//!
//! Under CI (`CI` set) a missing browser fails; elsewhere the test prints SKIPPED.

#[path = "../../tests/common/chromium.rs"]
mod chromium;
#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::Path;
use std::time::Duration;

use candela::browser::Browser;
use candela::variant::Shading;
use candela_render::lecture::{self, BasicLighting, Scene};
use candela_render::probe::Probe;
use candela_render::{self as render, Renderer};

const W: u32 = 640;
const H: u32 = 480;
/// How far from an edge (a silhouette, a crease) a pixel must be to be compared: there the
/// two rasterisers may cover it with different triangles.
const MARGIN: i32 = 2;
/// The largest step of the twin's colour, per channel and in 1/255, between a compared pixel
/// and those within [`MARGIN`]: smooth shading stays under it, an edge does not.
const STEADY: u8 = 6;

fn browser() -> Option<Browser> {
    chromium::browser().map(|b| b.with_timeout(Duration::from_secs(180)))
}

/// The page's pixels for `query` against the headless render of `scene`: the pixels compared
/// and the largest channel difference, after asserting it is at most 2.
fn compare(browser: &Browser, query: &str, scene: &Scene) -> (usize, u8) {
    let web = Path::new(env!("CARGO_MANIFEST_DIR")).join("../web");
    let page = format!("/index.html?capture&size={W}x{H}&{query}");
    let capture = browser
        .capture(&web, &page)
        .unwrap_or_else(|e| panic!("{page}: {e}"));
    assert_eq!(capture.body.len(), (4 * W * H) as usize, "{page}");
    let gpu = common::gpu();
    let mut renderer = Renderer::new(gpu.device(), render::OFFSCREEN_FORMAT).unwrap();
    let image = render::render(gpu, &mut renderer, scene, W, H).unwrap();
    let probe = Probe::new(scene, W, H);
    let expected: Vec<(Option<usize>, [u8; 3])> = (0..H)
        .flat_map(|y| (0..W).map(move |x| (x, y)))
        .map(|(x, y)| {
            let e = probe.expected(x, y);
            (e.object, e.bytes)
        })
        .collect();
    let at = |x: i32, y: i32| expected[(y as u32 * W + x as u32) as usize];
    // Away from an edge: every pixel within MARGIN shows the same object with a colour near
    // this one's (not across a crease of the cube, or a crest of the waves over a trough).
    let steady = |x: i32, y: i32| {
        let (object, colour) = at(x, y);
        (-MARGIN..=MARGIN).all(|dy| {
            (-MARGIN..=MARGIN).all(|dx| {
                let (o, c) = at(x + dx, y + dy);
                o == object && (0..3).all(|k| c[k].abs_diff(colour[k]) <= STEADY)
            })
        })
    };
    let (mut compared, mut worst, mut outside) = (0, 0u8, Vec::new());
    for y in MARGIN..H as i32 - MARGIN {
        for x in MARGIN..W as i32 - MARGIN {
            if !steady(x, y) {
                continue;
            }
            let i = 4 * (y as u32 * W + x as u32) as usize;
            let page_pixel = &capture.body[i..i + 3];
            let ours = image.pixel(x as u32, y as u32);
            let diff = (0..3)
                .map(|c| page_pixel[c].abs_diff(ours[c]))
                .max()
                .unwrap();
            worst = worst.max(diff);
            compared += 1;
            if diff > 2 && outside.len() < 10 {
                outside.push(format!(
                    "({x}, {y}): page {page_pixel:?}, candela {:?}",
                    &ours[..3]
                ));
            }
        }
    }
    eprintln!(
        "{query}: {compared} pixels compared on {}, worst {worst}/255",
        capture.param("adapter").unwrap_or_default()
    );
    if !outside.is_empty() {
        // Both frames beside the test's output, to look at.
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("web");
        let _ = std::fs::create_dir_all(&dir);
        let name: String = query
            .chars()
            .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
            .collect();
        let save = |suffix: &str, rgba: &[u8]| {
            let path = dir.join(format!("{name}-{suffix}.png"));
            let _ = image::save_buffer(&path, rgba, W, H, image::ColorType::Rgba8);
            path.display().to_string()
        };
        let (a, b) = (save("page", &capture.body), save("candela", &image.rgba));
        panic!(
            "{query}: pixels more than 2/255 from candela's render (frames in {a} and {b}):\n{}",
            outside.join("\n")
        );
    }
    // Most of the frame is compared: the margins take only the edges.
    assert!(compared > (W * H) as usize * 3 / 4, "{compared} pixels");
    (compared, worst)
}

#[test]
fn the_web_pages_cube_and_lamp_are_candelas_render() {
    let Some(browser) = browser() else { return };
    compare(
        &browser,
        "scene=basic_lighting",
        &lecture::basic_lighting(&BasicLighting::default()),
    );
    // A term switched off is the page's other shader, and the shininess its own uniform.
    let matte = BasicLighting {
        specular: false,
        ..BasicLighting::default()
    };
    compare(
        &browser,
        "scene=basic_lighting&terms=ambient+diffuse",
        &lecture::basic_lighting(&matte),
    );
}

#[test]
fn the_web_pages_waves_are_candelas_render_at_the_same_time() {
    let Some(browser) = browser() else { return };
    for (shading, name) in [
        (Shading::PerFragment, "phong"),
        (Shading::PerVertex, "gouraud"),
    ] {
        let scene = lecture::waves(1.25, candela_render::web::WAVES_GRID, shading);
        compare(
            &browser,
            &format!("scene=waves&t=1.25&shading={name}"),
            &scene,
        );
    }
}
