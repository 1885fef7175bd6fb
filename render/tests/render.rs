//! Every lecture scene rendered headless on the GPU and checked pixel by pixel against the f64
//! twin: the CPU probe (`candela_render::probe`) rasterises the same geometry, interpolates as
//! the GPU does and shades with `candela::reference`; each probed pixel is within 2/255 per
//! channel of the twin's value (the lecture's colour as it is, the physically based radiance
//! tone-mapped and sRGB-encoded), whatever the target's format. The lamp is exactly white and the background the clear colour.
//! The scenes lit by light sources (`candela_render::light_scenes`) go through the light
//! pipeline and are probed against the twins of `candela::lights` and `candela::light_list`.
//! Every pipeline variant builds a render pipeline.

// The workspace's test helpers, shared with the library's tests.
#[path = "../../tests/common/mod.rs"]
mod common;

use candela::lights::{Falloff, LightCounts};
use candela::variant::{LightLayout, ListBuffer, Pipeline, Shading, Variant};
use candela_render::lecture::{self, Scene};
use candela_render::light_scenes::{self, LightCasters};
use candela_render::probe::{Expected, Probe};
use candela_render::{self as render, Image, Renderer};

const W: u32 = 320;
const H: u32 = 240;

fn draw(scene: &Scene) -> Image {
    draw_sized(scene, W, H)
}

fn draw_sized(scene: &Scene, width: u32, height: u32) -> Image {
    let gpu = common::gpu();
    let mut renderer = Renderer::new(gpu.device(), render::OFFSCREEN_FORMAT).unwrap();
    render::render(gpu, &mut renderer, scene, width, height).unwrap()
}

/// Whether the twin's colour is steady around (x, y): the pixel and its eight neighbours show the
/// same object with colours within 1/255, so the rasteriser's choice between triangles that meet
/// there cannot matter. Pixels well inside a triangle always qualify.
fn steady(probe: &Probe<'_>, e: &Expected, x: u32, y: u32) -> bool {
    if e.edge_distance >= 1.5 {
        return true;
    }
    let (w, h) = probe.size();
    if x == 0 || y == 0 || x + 1 >= w || y + 1 >= h {
        return false;
    }
    (-1i32..=1).all(|dy| {
        (-1i32..=1).all(|dx| {
            let n = probe.expected((x as i32 + dx) as u32, (y as i32 + dy) as u32);
            n.object == e.object && (0..3).all(|c| n.bytes[c].abs_diff(e.bytes[c]) <= 1)
        })
    })
}

/// Probes every 3rd pixel where the expected colour is steady; returns the probes per object.
fn check(name: &str, scene: &Scene) -> Vec<usize> {
    check_sized(name, scene, W, H)
}

fn check_sized(name: &str, scene: &Scene, w: u32, h: u32) -> Vec<usize> {
    let image = draw_sized(scene, w, h);
    let probe = Probe::new(scene, w, h);
    let mut per_object = vec![0; scene.objects.len()];
    let mut background = 0;
    let mut worst = 0;
    for y in (1..h).step_by(3) {
        for x in (1..w).step_by(3) {
            let e: Expected = probe.expected(x, y);
            if !steady(&probe, &e, x, y) {
                continue;
            }
            let got = image.pixel(x, y);
            let diff = (0..3)
                .map(|c| (i32::from(got[c]) - i32::from(e.bytes[c])).abs())
                .max()
                .unwrap();
            match e.object {
                None => {
                    background += 1;
                    // The lecture's clear colour, 0.1, is 25.5/255: a target may round it either way.
                    assert!(
                        (0..3).all(|c| got[c].abs_diff(e.bytes[c]) <= 1),
                        "{name}: background at ({x}, {y}) is {got:?}, the clear colour {:?}",
                        e.bytes
                    );
                }
                Some(i) if scene.objects[i].pipeline == Pipeline::Lamp => {
                    per_object[i] += 1;
                    assert_eq!(
                        &got[..3],
                        &[255, 255, 255],
                        "{name}: the lamp at ({x}, {y})"
                    );
                }
                Some(i) => {
                    per_object[i] += 1;
                    worst = worst.max(diff);
                    assert!(
                        diff <= 2,
                        "{name}: ({x}, {y}) on object {i} is {got:?}, the twin says {:?} (linear {})",
                        e.bytes,
                        e.value
                    );
                }
            }
        }
    }
    eprintln!(
        "{name}: {per_object:?} probes per object, {background} background, worst {worst}/255"
    );
    assert!(background > 100, "{name}: too little background probed");
    // Every lit object is probed (lamps where they are in view).
    for (i, n) in per_object.iter().enumerate() {
        if scene.objects[i].pipeline != Pipeline::Lamp {
            assert!(
                *n >= 10,
                "{name}: object {i} ({:?}) barely probed: {n}",
                scene.objects[i].label
            );
        }
    }
    per_object
}

#[test]
fn colors() {
    check("colors", &lecture::colors());
}

#[test]
fn basic_lighting_with_each_term_alone_and_together() {
    let all = lecture::BasicLighting::default();
    for p in [
        all,
        lecture::BasicLighting {
            diffuse: false,
            specular: false,
            ..all
        },
        lecture::BasicLighting {
            ambient: false,
            specular: false,
            ..all
        },
        lecture::BasicLighting {
            ambient: false,
            diffuse: false,
            ..all
        },
        lecture::BasicLighting {
            shininess: 2.0,
            ..all
        },
        lecture::BasicLighting {
            shininess: 256.0,
            ..all
        },
    ] {
        check(
            &format!("basic_lighting {p:?}"),
            &lecture::basic_lighting(&p),
        );
    }
}

#[test]
fn normal_matrix() {
    check("normal_matrix", &lecture::normal_matrix());
}

#[test]
fn gouraud_vs_phong() {
    check("gouraud_vs_phong", &lecture::gouraud_vs_phong());
}

#[test]
fn materials() {
    // Small spheres: a larger image gives each enough steady pixels.
    check_sized(
        "materials (Blinn-Phong)",
        &lecture::materials(true),
        800,
        600,
    );
    check_sized("materials (Phong)", &lecture::materials(false), 800, 600);
}

#[test]
fn light_colors() {
    for t in [0.0, 1.0, 2.5, 4.0] {
        check(&format!("light_colors t = {t}"), &lecture::light_colors(t));
    }
}

#[test]
fn waves() {
    check("waves", &lecture::waves(0.5, 100, Shading::PerFragment));
    check(
        "waves (Gouraud)",
        &lecture::waves(0.5, 40, Shading::PerVertex),
    );
}

#[test]
fn the_centre_of_the_cubes_front_face_is_the_lectures_colour() {
    // The coral cube's +z face centre, (0, 0, 0.5) with normal +z, lit as in Basic Lighting.
    let scene = lecture::basic_lighting(&lecture::BasicLighting::default());
    let camera = scene.camera.uniform(W as f32 / H as f32);
    let clip = camera.view_proj * glam::Vec4::new(0.0, 0.0, 0.5, 1.0);
    let x = ((clip.x / clip.w + 1.0) * 0.5 * W as f32) as u32;
    let y = ((1.0 - clip.y / clip.w) * 0.5 * H as f32) as u32;
    let image = draw(&scene);
    let e = Probe::new(&scene, W, H).expected(x, y);
    assert!(
        (e.position - glam::DVec3::new(0.0, 0.0, 0.5)).length() < 0.05,
        "{}",
        e.position
    );
    // The lecture's formula at that point, written out.
    let n = glam::DVec3::Z;
    let l = (candela::stages::LIGHT_POS - e.position).normalize();
    let v = (camera.position.as_dvec3() - e.position).normalize();
    let diff = n.dot(l).max(0.0);
    let spec = v.dot(-l + 2.0 * n.dot(l) * n).max(0.0).powf(32.0);
    let lecture = (0.1 + diff + 0.5 * spec) * candela::stages::CORAL;
    // (The scene's uniforms are f32: coral's 0.31 and the light's 1.2 are rounded.)
    assert!(
        (lecture - e.value).abs().max_element() < 1e-6,
        "{lecture} vs {}",
        e.value
    );
    let got = image.pixel(x, y);
    for c in 0..3 {
        // The lecture's colour is the pixel's value, as in the lecture's window.
        let want = lecture[c].clamp(0.0, 1.0) * 255.0;
        assert!(
            (f64::from(got[c]) - want).abs() <= 2.0,
            "channel {c}: {} vs {want}",
            got[c]
        );
    }
}

/// The largest channel difference between two images over the pixels of `object`, by the probe.
fn differences(a: &Image, b: &Image, probe: &Probe<'_>, object: usize) -> (i32, usize) {
    let mut worst = 0;
    let mut count = 0;
    for y in 0..H {
        for x in 0..W {
            let e = probe.expected(x, y);
            if e.object != Some(object) || !steady(probe, &e, x, y) {
                continue;
            }
            count += 1;
            let (p, q) = (a.pixel(x, y), b.pixel(x, y));
            worst = worst.max(
                (0..3)
                    .map(|c| (i32::from(p[c]) - i32::from(q[c])).abs())
                    .max()
                    .unwrap(),
            );
        }
    }
    (worst, count)
}

#[test]
fn gouraud_and_phong_agree_on_flat_faces_and_differ_where_the_highlight_falls_between_vertices() {
    // Flat faces: the cube without its highlight, where the colour varies slowly across a face.
    let mut matte = lecture::basic_lighting(&lecture::BasicLighting {
        specular: false,
        ..Default::default()
    });
    let phong = draw(&matte);
    let phong_probe = Probe::new(&matte, W, H);
    let phong_twin: Vec<[u8; 3]> = (0..W * H)
        .map(|i| phong_probe.expected(i % W, i / W).bytes)
        .collect();
    matte.objects[0].variant.shading = Shading::PerVertex;
    let gouraud = draw(&matte);
    let probe = Probe::new(&matte, W, H);
    let (flat, count) = differences(&phong, &gouraud, &probe, 0);
    // What the geometry itself says: the twin's Gouraud colours against its Phong colours.
    let mut twin_flat = 0;
    for y in 0..H {
        for x in 0..W {
            let e = probe.expected(x, y);
            if e.object == Some(0) && steady(&probe, &e, x, y) {
                let p = phong_twin[(y * W + x) as usize];
                twin_flat = twin_flat.max(
                    (0..3)
                        .map(|c| i32::from(p[c].abs_diff(e.bytes[c])))
                        .max()
                        .unwrap(),
                );
            }
        }
    }
    eprintln!(
        "cube faces: Gouraud and Phong differ by at most {flat}/255 on the GPU, {twin_flat}/255 in the twin, over {count} pixels"
    );
    // Each image is within 2/255 of its twin, so their difference is the twin's within 4/255.
    assert!(
        count > 1000 && (flat - twin_flat).abs() <= 4,
        "{flat} vs {twin_flat}"
    );
    // The coarse sphere: its highlight sits between vertices, so per-vertex shading loses it.
    let scene = lecture::gouraud_vs_phong();
    let image = draw(&scene);
    let probe = Probe::new(&scene, W, H);
    let peak = |object: usize| {
        let mut best = 0;
        for y in 0..H {
            for x in 0..W {
                let e = probe.expected(x, y);
                if e.object == Some(object) {
                    best = best.max(image.pixel(x, y)[1]);
                }
            }
        }
        best
    };
    let (coarse_gouraud, coarse_phong) = (peak(0), peak(1));
    eprintln!("coarse sphere's brightest green: Gouraud {coarse_gouraud}, Phong {coarse_phong}");
    // Far beyond what separates them on the flat faces.
    assert!(
        i32::from(coarse_phong) - i32::from(coarse_gouraud) >= 10 * flat.max(1),
        "Gouraud {coarse_gouraud} vs Phong {coarse_phong}, flat faces {flat}"
    );
    // On the fine mesh vertices sample the highlight densely: the gap closes.
    let (fine_gouraud, fine_phong) = (peak(2), peak(3));
    eprintln!("fine sphere's brightest green: Gouraud {fine_gouraud}, Phong {fine_phong}");
    assert!(
        4 * fine_phong.abs_diff(fine_gouraud) < coarse_phong.abs_diff(coarse_gouraud),
        "fine: Gouraud {fine_gouraud} vs Phong {fine_phong}"
    );
}

#[test]
fn waves_move_with_time_and_repeat_at_the_same_time() {
    let a = draw(&lecture::waves(1.0, 100, Shading::PerFragment));
    let b = draw(&lecture::waves(1.0, 100, Shading::PerFragment));
    let c = draw(&lecture::waves(1.4, 100, Shading::PerFragment));
    assert_eq!(a, b, "the same time gives the same image");
    let changed = a
        .rgba
        .chunks(4)
        .zip(c.rgba.chunks(4))
        .filter(|(p, q)| p != q)
        .count();
    assert!(
        changed > 1000,
        "only {changed} pixels changed between t = 1 and t = 1.4"
    );
}

#[test]
fn an_impossible_size_is_an_error() {
    let gpu = common::gpu();
    let mut renderer = Renderer::new(gpu.device(), render::OFFSCREEN_FORMAT).unwrap();
    let e = render::render(gpu, &mut renderer, &lecture::colors(), 0, 10).unwrap_err();
    assert!(e.to_string().contains("cannot render 0 x 10"), "{e}");
}

#[test]
fn light_casters_each_light_alone_together_and_through_the_list() {
    let all = LightCasters::default();
    let none = LightCasters {
        directional: false,
        point: false,
        spot: false,
        ..all
    };
    let inverse_square = Falloff::inverse_square(Some(12.0)).unwrap();
    for (name, p, counts) in [
        ("all three", all, (1, 1, 1)),
        (
            "directional",
            LightCasters {
                directional: true,
                ..none
            },
            (1, 0, 0),
        ),
        (
            "point",
            LightCasters {
                point: true,
                ..none
            },
            (0, 1, 0),
        ),
        ("spot", LightCasters { spot: true, ..none }, (0, 0, 1)),
        ("none", none, (0, 0, 0)),
        (
            "inverse square with a range",
            LightCasters {
                point_falloff: inverse_square,
                point_power: 6.0,
                spot_falloff: inverse_square,
                spot_power: 6.0,
                ..all
            },
            (1, 1, 1),
        ),
        (
            "hard-edged cone",
            LightCasters {
                inner: all.outer,
                ..all
            },
            (1, 1, 1),
        ),
    ] {
        let scene = light_scenes::light_casters(&p).unwrap();
        // Each light switched off leaves its kind out of the specialised shader.
        let (directional, point, spot) = counts;
        let counts = LightCounts {
            directional,
            point,
            spot,
        };
        assert_eq!(
            scene.objects[0].drawn_variant().lights,
            LightLayout::Specialised(counts),
            "{name}"
        );
        // The far cubes are small: a larger image gives each enough steady pixels.
        check_sized(&format!("light_casters, {name}"), &scene, 640, 480);
        let dynamic = light_scenes::light_casters(&LightCasters { dynamic: true, ..p }).unwrap();
        assert_eq!(
            dynamic.objects[0].drawn_variant().lights,
            LightLayout::Dynamic(ListBuffer::Storage)
        );
        check_sized(
            &format!("light_casters, {name}, dynamic list"),
            &dynamic,
            640,
            480,
        );
    }
}

#[test]
fn the_spotlight_lights_inside_its_cone_only() {
    let p = LightCasters {
        directional: false,
        point: false,
        ..LightCasters::default()
    };
    let scene = light_scenes::light_casters(&p).unwrap();
    let image = draw(&scene);
    let probe = Probe::new(&scene, W, H);
    // On the cubes, the spot's pixels are bright and the rest black (no ambient anywhere).
    let (mut lit, mut dark) = (0, 0);
    for y in 0..H {
        for x in 0..W {
            let e = probe.expected(x, y);
            if e.object
                .is_none_or(|i| scene.objects[i].pipeline == Pipeline::Lamp)
            {
                continue;
            }
            let red = image.pixel(x, y)[0];
            lit += usize::from(e.value.x > 0.5 && red > 120);
            dark += usize::from(e.value.x == 0.0 && red == 0);
        }
    }
    eprintln!("spotlight: {lit} lit pixels, {dark} dark ones");
    assert!(lit > 500 && dark > 5000, "{lit} lit, {dark} dark");
}

#[test]
fn many_lights_dynamic_and_specialised() {
    for (count, dynamic) in [
        (32, true),
        (32, false),
        (1, true),
        (256, true),
        (256, false),
    ] {
        let scene = light_scenes::many_lights(1.0, count, dynamic).unwrap();
        assert_eq!(scene.objects.len(), 1 + count as usize);
        check(
            &format!(
                "many_lights, {count} lights, {}",
                if dynamic { "dynamic" } else { "specialised" }
            ),
            &scene,
        );
    }
    let e = light_scenes::many_lights(0.0, light_scenes::MAX_MANY_LIGHTS + 1, true).unwrap_err();
    assert!(e.to_string().contains("at most 512"), "{e}");
}

#[test]
fn pbr_spheres_specialised_dynamic_and_beside_phong() {
    for dynamic in [false, true] {
        for compare in [false, true] {
            let p = light_scenes::PbrSpheres {
                dynamic,
                compare,
                ..Default::default()
            };
            let scene = light_scenes::pbr_spheres(&p).unwrap();
            // Large enough that each of the grid's 25 spheres spans many whole triangles.
            check_sized(
                &format!("pbr (dynamic {dynamic}, compare {compare})"),
                &scene,
                1280,
                960,
            );
        }
    }
    // The grid's metals need the compensation, so its variant has it; without it asked for, the
    // single-scattering lobe is drawn, and also matches its twin.
    let grid = light_scenes::pbr_spheres(&light_scenes::PbrSpheres::default()).unwrap();
    assert!(
        grid.objects
            .iter()
            .all(|o| o.shader_name().contains("+cook_torrance+multiscatter.")),
        "{}",
        grid.objects[0].shader_name()
    );
    let single = light_scenes::PbrSpheres {
        multiscatter: false,
        ..Default::default()
    };
    let scene = light_scenes::pbr_spheres(&single).unwrap();
    assert!(!scene.objects[0].shader_name().contains("multiscatter"));
    check_sized("pbr (single scattering)", &scene, 1280, 960);
    // Brighter than the tone map's knee everywhere the spheres face a light, darker elsewhere: the
    // comparison's PBR sphere is not clipped where its Phong twin is.
    let p = light_scenes::PbrSpheres {
        compare: true,
        power: 3000.0,
        ..Default::default()
    };
    check_sized(
        "pbr (compare, power 3000)",
        &light_scenes::pbr_spheres(&p).unwrap(),
        1280,
        960,
    );
}

#[test]
fn an_object_lit_by_sources_in_a_scene_without_them_is_an_error() {
    let mut scene = light_scenes::light_casters(&LightCasters::default()).unwrap();
    scene.sources = None;
    let gpu = common::gpu();
    let mut renderer = Renderer::new(gpu.device(), render::OFFSCREEN_FORMAT).unwrap();
    let e = render::render(gpu, &mut renderer, &scene, W, H).unwrap_err();
    assert!(e.to_string().contains("the scene has none"), "{e}");
    // A specialised shader composed for other counts than the scene's is refused too.
    let mut scene = light_scenes::light_casters(&LightCasters::default()).unwrap();
    let fewer = light_scenes::light_casters(&LightCasters {
        spot: false,
        ..LightCasters::default()
    })
    .unwrap();
    scene.sources = fewer.sources;
    let e = render::render(gpu, &mut renderer, &scene, W, H).unwrap_err();
    assert!(
        e.to_string()
            .contains("composed for 1 directional, 1 point, 1 spot"),
        "{e}"
    );
}

#[test]
fn every_variant_builds_a_render_pipeline() {
    let gpu = common::gpu();
    let all: Vec<(Pipeline, Variant)> = Pipeline::ALL
        .iter()
        .flat_map(|&p| Variant::all(p).into_iter().map(move |v| (p, v)))
        .collect();
    let mut renderer = Renderer::new(gpu.device(), render::OFFSCREEN_FORMAT).unwrap();
    for &(pipeline, variant) in &all {
        renderer
            .prepare(gpu.device(), pipeline, variant)
            .unwrap_or_else(|e| panic!("{}: {e}", variant.name(pipeline)));
    }
    assert_eq!(renderer.pipelines_built(), all.len());
}

/// The 8-bit formats a window's surface offers: sRGB-encoding ones and plain ones, in both byte
/// orders.
const TARGET_FORMATS: [wgpu::TextureFormat; 4] = [
    wgpu::TextureFormat::Rgba8UnormSrgb,
    wgpu::TextureFormat::Rgba8Unorm,
    wgpu::TextureFormat::Bgra8UnormSrgb,
    wgpu::TextureFormat::Bgra8Unorm,
];

/// `scene` drawn by a renderer for `format`, its bytes in RGBA order.
fn draw_in(scene: &Scene, format: wgpu::TextureFormat, w: u32, h: u32) -> Image {
    let gpu = common::gpu();
    let mut renderer = Renderer::new(gpu.device(), format).unwrap();
    let mut image = render::render(gpu, &mut renderer, scene, w, h).unwrap();
    if matches!(
        format,
        wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
    ) {
        for px in image.rgba.chunks_exact_mut(4) {
            px.swap(0, 2);
        }
    }
    image
}

/// The transfer is the same in every target: the lecture's colours are the pixels' values as the
/// lecture shows them (its coral cube under white light is (255, 128, 79), not the 255, 188, 150
/// that encoding it as linear light would give, nor darker), and the physically based scene is
/// its tone-mapped radiance, sRGB-encoded once. Every format holds the probe's bytes, none
/// encodes twice or not at all.
#[test]
fn every_target_format_holds_the_same_pixels_the_lecture_s_colours_as_they_are() {
    let colors = lecture::colors();
    let camera = colors.camera.uniform(W as f32 / H as f32);
    // The cube's +z face centre.
    let clip = camera.view_proj * glam::Vec4::new(0.0, 0.0, 0.5, 1.0);
    let x = ((clip.x / clip.w + 1.0) * 0.5 * W as f32) as u32;
    let y = ((1.0 - clip.y / clip.w) * 0.5 * H as f32) as u32;
    let pbr = light_scenes::pbr_spheres(&light_scenes::PbrSpheres {
        compare: true,
        ..Default::default()
    })
    .unwrap();
    // Twice the size, so that the spheres span whole triangles.
    let (pw, ph) = (2 * W, 2 * H);
    let pbr_probe = Probe::new(&pbr, pw, ph);
    let reference = draw_in(&pbr, TARGET_FORMATS[0], pw, ph);
    for format in TARGET_FORMATS {
        let got = draw_in(&colors, format, W, H).pixel(x, y);
        let coral = [255u8, 128, 79];
        assert!(
            (0..3).all(|c| got[c].abs_diff(coral[c]) <= 1),
            "{format:?}: the coral cube is {got:?}, the lecture's {coral:?}"
        );
        let image = draw_in(&pbr, format, pw, ph);
        let mut probed = 0;
        for j in (1..ph).step_by(3) {
            for i in (1..pw).step_by(3) {
                let e = pbr_probe.expected(i, j);
                if e.object.is_none() || !steady(&pbr_probe, &e, i, j) {
                    continue;
                }
                probed += 1;
                let (p, q) = (image.pixel(i, j), reference.pixel(i, j));
                assert!(
                    (0..3).all(|c| p[c].abs_diff(e.bytes[c]) <= 2 && p[c].abs_diff(q[c]) <= 1),
                    "{format:?} at ({i}, {j}): {p:?}, the twin {:?}, the sRGB target {q:?}",
                    e.bytes
                );
            }
        }
        assert!(probed > 100, "{format:?}: {probed} pixels probed");
    }
}
