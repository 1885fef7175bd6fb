//! The hello_candela example as a program: its screenshot shows the lecture's coral cube as the
//! f64 twin shades it, on the background of its clear colour, and bad arguments get a message.
//!
//! The expected colour at a pixel comes from the example's own scene (its camera, cube, material,
//! light and clear colour, from the example's source, included here): the pixel centre's ray is
//! intersected with the face's plane, and `candela::reference::shade` lights that point. A face
//! is flat, so its world position interpolates exactly and its normal is constant; what is left
//! is f32 shading against f64 and the target's 8-bit sRGB rounding, within 2/255 per channel
//! after the encode, as in `render/tests/render.rs`.

mod common;

// The example itself, for its scene; its window and GPU code go unused here.
#[allow(dead_code)]
#[path = "../examples/hello_candela.rs"]
mod example;

use std::process::Command;

use glam::{DMat4, DVec3, DVec4};

// The size of the screenshot this test asks for.
const W: u32 = 320;
const H: u32 = 240;

/// The sRGB transfer function, as the example's `Rgba8UnormSrgb` target applies it: the test
/// depends on candela and the example alone, as the example does.
fn srgb_encode(linear: f64) -> f64 {
    let c = linear.clamp(0.0, 1.0);
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

fn srgb(linear: DVec3) -> [u8; 3] {
    [linear.x, linear.y, linear.z].map(|c| (srgb_encode(c) * 255.0).round() as u8)
}

/// The example's `view_proj` for a `W x H` target: computed in f32 as the GPU gets it, then
/// widened to f64.
fn view_proj() -> DMat4 {
    example::view_proj(W, H).as_dmat4()
}

/// The centre of the cube's face with outward normal `n`.
fn face_centre(n: DVec3) -> DVec3 {
    example::face_point(n.as_vec3(), 0.0, 0.0).as_dvec3()
}

/// Where the centre of pixel (x, y) sees the plane of the face with outward normal `n`.
fn on_face(x: u32, y: u32, n: DVec3) -> DVec3 {
    let inverse = view_proj().inverse();
    let ndc_x = (f64::from(x) + 0.5) / f64::from(W) * 2.0 - 1.0;
    let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(H) * 2.0;
    let unproject = |z: f64| {
        let p = inverse * DVec4::new(ndc_x, ndc_y, z, 1.0);
        p.truncate() / p.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    let t = n.dot(face_centre(n) - near) / n.dot(far - near);
    near + t * (far - near)
}

/// The pixel whose centre is nearest the projection of `p`.
fn pixel_of(p: DVec3) -> (u32, u32) {
    let clip = view_proj() * p.extend(1.0);
    let x = (clip.x / clip.w + 1.0) * 0.5 * f64::from(W);
    let y = (1.0 - clip.y / clip.w) * 0.5 * f64::from(H);
    (x.floor() as u32, y.floor() as u32)
}

#[test]
fn the_screenshot_is_the_coral_cube_as_the_twin_shades_it() {
    let path = std::env::temp_dir().join(format!("candela-hello-{}.png", std::process::id()));
    let out = Command::new(common::example("hello_candela"))
        .args([
            "--screenshot",
            path.to_str().unwrap(),
            "--size",
            &format!("{W}x{H}"),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let image = image::open(&path).unwrap().to_rgba8();
    assert_eq!(image.dimensions(), (W, H));

    // The clear colour is linear, encoded on store like any other colour: exact, no shading.
    let clear = example::CLEAR;
    let background = srgb(DVec3::new(clear.r, clear.g, clear.b));
    for (x, y) in [(2, 2), (W - 3, 2), (2, H - 3), (W - 3, H - 3)] {
        assert_eq!(
            &image.get_pixel(x, y).0[..3],
            &background,
            "background at ({x}, {y})"
        );
    }

    let material = candela::reference::DMaterial::from(example::material());
    let light = candela::reference::DLight::from(example::light());
    let matte = candela::reference::DMaterial {
        specular: DVec3::ZERO,
        ..material
    };
    let eye = example::EYE.as_dvec3();
    let mut face_centres = Vec::new();
    let mut most_specular = 0.0f64;
    // The three faces the camera sees, each on a 9 x 9 grid of points inside it: the front lit
    // by all three terms, the left and bottom faces by the ambient term alone.
    let grid: Vec<f64> = (-4..=4).map(|i| f64::from(i) * 0.2).collect();
    for n in [DVec3::Z, DVec3::NEG_X, DVec3::NEG_Y] {
        let centre = face_centre(n);
        // Half the cube's width: the distance from its centre to a face's.
        let half = centre.length();
        for (&a, &b) in grid.iter().flat_map(|a| grid.iter().map(move |b| (a, b))) {
            let (x, y) = pixel_of(example::face_point(n.as_vec3(), a as f32, b as f32).as_dvec3());
            let p = on_face(x, y, n);
            // Still inside the face, a pixel or more from its edges: no other face, no
            // rasteriser tie.
            assert!(
                (p - centre).abs().max_element() < half - 0.03,
                "({x}, {y}) sees {p}, off the face"
            );
            let linear = candela::reference::shade(material, light, n, p, eye);
            let specular = linear - candela::reference::shade(matte, light, n, p, eye);
            most_specular = most_specular.max(specular.max_element());
            let want = srgb(linear);
            let got = image.get_pixel(x, y).0;
            let diff = (0..3).map(|c| got[c].abs_diff(want[c])).max().unwrap();
            assert!(
                diff <= 2,
                "({x}, {y}) on the {n} face is {got:?}, the twin says {want:?} (linear {linear})"
            );
            if a == 0.0 && b == 0.0 {
                face_centres.push(want);
            }
        }
    }
    // The highlight is among the probes, so the specular term and the shininess are checked
    // too: 0.1 in linear light is well over 2/255 after the encode at these colours.
    eprintln!("the largest specular term probed: {most_specular:.3}");
    assert!(
        most_specular > 0.1,
        "no probe near the highlight: {most_specular}"
    );
    // The lit face is not the unlit ones' colour: a flat-coloured cube would not pass.
    let [front, left, bottom] = [0, 1, 2].map(|i| face_centres[i]);
    assert_eq!(left, bottom, "two faces in the light's shadow");
    assert!(
        (0..3).all(|c| front[c] > left[c] + 20),
        "the lit face {front:?} against the unlit {left:?}"
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn bad_arguments_are_explained_and_exit_non_zero() {
    for (args, message) in [
        (vec!["--size", "big"], "expected WIDTHxHEIGHT"),
        (vec!["--size", "0x10"], "each 1 to 8192"),
        (vec!["--screenshot"], "--screenshot needs a value"),
        (vec!["--frobnicate"], "unknown argument `--frobnicate`"),
    ] {
        let out = Command::new(common::example("hello_candela"))
            .args(&args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.contains(message) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    let out = Command::new(common::example("hello_candela"))
        .args(["--screenshot", "/nonexistent/dir/x.png"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("cannot write /nonexistent/dir/x.png"), "{err}");
}

#[test]
fn its_window_opens_draws_and_closes_under_xvfb() {
    if !common::have_xvfb() {
        return;
    }
    let out = Command::new("xvfb-run")
        .args(["-a", "-s", "-screen 0 1280x1024x24"])
        .arg(common::example("hello_candela"))
        .args(["--frames", "3", "--size", "640x480"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "hello_candela under Xvfb: {err}");
    assert!(!err.contains("panicked"), "{err}");
}
