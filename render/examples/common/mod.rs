//! What every example viewer shares: the command line, the headless screenshot path, and the
//! window with an orbit camera and an egui panel. Each example supplies its scene and controls.

#![allow(dead_code)]

mod window;

use std::path::PathBuf;

use candela_render::lecture::Scene;
use candela_render::{self as render, Renderer};

/// One lecture scene: its scene at a time, its panel, its keys.
pub trait Example {
    /// The window's title.
    fn title(&self) -> &'static str;
    /// The scene at `time` seconds, or why it cannot be built.
    fn scene(&self, time: f64) -> Result<Scene, String>;
    /// The example's own controls in the side panel.
    fn ui(&mut self, ui: &mut egui::Ui);
    /// A key press: the main toggles. Returns whether it did something.
    fn key(&mut self, _key: &str) -> bool {
        false
    }
    /// What the keys do, for the panel.
    fn keys(&self) -> &'static str {
        ""
    }
    /// Whether the scene changes with time (the window then redraws continuously).
    fn animated(&self) -> bool {
        false
    }
}

/// The command line every example accepts.
pub struct Args {
    /// `--screenshot PATH`: render one frame to this PNG without a window.
    pub screenshot: Option<PathBuf>,
    /// `--size WxH`, 800 x 600 by default.
    pub size: (u32, u32),
    /// `--time SECONDS`, 0 by default: the time of the screenshot, or the window's start.
    pub time: f64,
    /// `--frames N`: close the window after N frames (for tests).
    pub frames: Option<u32>,
    /// `--capture PATH`: write what the window shows in its last frame (with `--frames`) to this
    /// PNG, the clock held at `--time`; prints where in the window the scene is drawn.
    pub capture: Option<PathBuf>,
    /// `--gif PATH`: render `--seconds` of the scene from `--time` on, without a window, to an
    /// animated GIF.
    pub gif: Option<PathBuf>,
    /// `--seconds S`, 3 by default: the length of a `--gif`.
    pub seconds: f64,
}

const USAGE: &str = "usage: [--screenshot PATH | --gif PATH [--seconds S]] [--size WxH] \
                     [--time SECONDS] [--frames N [--capture PATH]]";

impl Args {
    /// Parses the process's arguments, or says what is wrong.
    pub fn parse() -> Result<Self, String> {
        Self::from(std::env::args().skip(1))
    }

    /// Parses `args`.
    pub fn from(args: impl IntoIterator<Item = String>) -> Result<Self, String> {
        let mut out = Args {
            screenshot: None,
            size: (800, 600),
            time: 0.0,
            frames: None,
            capture: None,
            gif: None,
            seconds: 3.0,
        };
        let mut args = args.into_iter();
        while let Some(arg) = args.next() {
            let mut value = |name: &str| {
                args.next()
                    .ok_or_else(|| format!("{name} needs a value\n{USAGE}"))
            };
            match arg.as_str() {
                "--screenshot" => out.screenshot = Some(PathBuf::from(value("--screenshot")?)),
                "--size" => {
                    let v = value("--size")?;
                    let parsed = v
                        .split_once('x')
                        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)));
                    match parsed {
                        Some((w, h)) if (1..=8192).contains(&w) && (1..=8192).contains(&h) => {
                            out.size = (w, h)
                        }
                        _ => {
                            return Err(format!(
                                "--size {v}: expected WIDTHxHEIGHT, each 1 to 8192, like 800x600"
                            ));
                        }
                    }
                }
                "--time" => {
                    let v = value("--time")?;
                    out.time = v
                        .parse()
                        .ok()
                        .filter(|t: &f64| t.is_finite())
                        .ok_or_else(|| format!("--time {v}: expected seconds, like 1.5"))?;
                }
                "--frames" => {
                    let v = value("--frames")?;
                    out.frames = Some(
                        v.parse()
                            .map_err(|_| format!("--frames {v}: expected a whole number"))?,
                    );
                }
                "--capture" => out.capture = Some(PathBuf::from(value("--capture")?)),
                "--gif" => out.gif = Some(PathBuf::from(value("--gif")?)),
                "--seconds" => {
                    let v = value("--seconds")?;
                    out.seconds = v
                        .parse()
                        .ok()
                        .filter(|s: &f64| (0.0..=60.0).contains(s) && *s > 0.0)
                        .ok_or_else(|| {
                            format!("--seconds {v}: expected 0 to 60 seconds, like 3")
                        })?;
                }
                "-h" | "--help" => return Err(USAGE.to_string()),
                other => return Err(format!("unknown argument `{other}`\n{USAGE}")),
            }
        }
        if out.capture.is_some() && out.frames.is_none() {
            return Err(format!(
                "--capture needs --frames N: the frame to capture\n{USAGE}"
            ));
        }
        Ok(out)
    }
}

/// The names of the shader variants `scene` draws with, each once, in order.
pub fn variant_names(scene: &Scene) -> Vec<String> {
    let names: std::collections::BTreeSet<String> =
        scene.objects.iter().map(|o| o.shader_name()).collect();
    names.into_iter().collect()
}

/// Runs an example: a screenshot if asked for, the window otherwise. Errors are printed in plain
/// words and end the process with status 1.
pub fn run(example: impl Example + 'static) {
    let result = Args::parse().and_then(|args| match (&args.screenshot, &args.gif) {
        (Some(path), _) => screenshot(&example, &args, path),
        (None, Some(path)) => animation(&example, &args, path),
        (None, None) => window::run(example, args),
    });
    if let Err(e) = result {
        eprintln!("{e}");
        std::process::exit(1);
    }
}

/// The GPU and renderer of the windowless paths, which draw labelled frames.
struct Headless {
    gpu: candela::gpu::Gpu,
    renderer: Renderer,
}

impl Headless {
    fn new() -> Result<Self, String> {
        let gpu = candela::gpu::Gpu::new().map_err(|e| e.to_string())?;
        let renderer =
            Renderer::new(gpu.device(), render::OFFSCREEN_FORMAT).map_err(|e| e.to_string())?;
        Ok(Self { gpu, renderer })
    }

    /// `scene` rendered at `size`, labels included, as RGBA bytes.
    fn frame(&mut self, scene: &Scene, (width, height): (u32, u32)) -> Result<Vec<u8>, String> {
        let mut image = render::render(&self.gpu, &mut self.renderer, scene, width, height)
            .map_err(|e| e.to_string())?;
        labels::draw(&self.gpu, scene, &mut image).map_err(|e| e.to_string())?;
        Ok(image.rgba)
    }
}

/// Renders one frame of `example` at `args.time` into a PNG, labels included.
pub fn screenshot(
    example: &impl Example,
    args: &Args,
    path: &std::path::Path,
) -> Result<(), String> {
    let rgba = Headless::new()?.frame(&example.scene(args.time)?, args.size)?;
    let (width, height) = args.size;
    image::save_buffer(path, &rgba, width, height, image::ExtendedColorType::Rgba8)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    println!(
        "wrote {} ({width} x {height}, t = {} s)",
        path.display(),
        args.time
    );
    Ok(())
}

/// Frames a second of a `--gif`.
const GIF_FPS: u32 = 12;

/// Renders `args.seconds` of `example` from `args.time` on into an animated GIF that loops.
pub fn animation(
    example: &impl Example,
    args: &Args,
    path: &std::path::Path,
) -> Result<(), String> {
    let mut headless = Headless::new()?;
    let (width, height) = args.size;
    let count = (args.seconds * f64::from(GIF_FPS)).round().max(1.0) as u32;
    let cannot = |e: image::ImageError| format!("cannot write {}: {e}", path.display());
    let file =
        std::fs::File::create(path).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    let mut encoder = image::codecs::gif::GifEncoder::new_with_speed(file, 10);
    encoder
        .set_repeat(image::codecs::gif::Repeat::Infinite)
        .map_err(cannot)?;
    for i in 0..count {
        let scene = example.scene(args.time + f64::from(i) / f64::from(GIF_FPS))?;
        let frame = image::RgbaImage::from_raw(width, height, headless.frame(&scene, args.size)?)
            .ok_or("the rendered frame has the wrong size")?;
        let delay = image::Delay::from_numer_denom_ms(1000, GIF_FPS);
        encoder
            .encode_frame(image::Frame::from_parts(frame, 0, 0, delay))
            .map_err(cannot)?;
    }
    println!(
        "wrote {} ({width} x {height}, {count} frames from t = {} s)",
        path.display(),
        args.time
    );
    Ok(())
}

/// Records egui's paint jobs into `view` over what it holds; returns the command buffers egui's
/// renderer needs submitted first.
pub fn paint_egui(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    encoder: &mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    renderer: &mut egui_wgpu::Renderer,
    jobs: &[egui::ClippedPrimitive],
    screen: &egui_wgpu::ScreenDescriptor,
) -> Vec<wgpu::CommandBuffer> {
    let extra = renderer.update_buffers(device, queue, encoder, jobs, screen);
    let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("egui"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Load,
                store: wgpu::StoreOp::Store,
            },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
    renderer.render(&mut pass.forget_lifetime(), jobs, screen);
    extra
}

/// Installs egui's usual fonts (Ubuntu Light, Hack) in `ctx`.
pub fn fonts(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::empty();
    for (name, bytes, family) in [
        (
            "ubuntu",
            epaint_default_fonts::UBUNTU_LIGHT,
            egui::FontFamily::Proportional,
        ),
        (
            "hack",
            epaint_default_fonts::HACK_REGULAR,
            egui::FontFamily::Monospace,
        ),
    ] {
        fonts.font_data.insert(
            name.into(),
            std::sync::Arc::new(egui::FontData::from_static(bytes)),
        );
        fonts.families.entry(family).or_default().push(name.into());
    }
    ctx.set_fonts(fonts);
}

pub mod labels {
    //! Object labels, drawn with egui over the scene in the window and in screenshots alike.

    use candela_render::lecture::Scene;
    use glam::Vec3;

    /// Where each labelled object's origin lands, in logical pixels of a `size` viewport.
    pub fn positions(scene: &Scene, size: (f32, f32)) -> Vec<(egui::Pos2, String)> {
        let camera = scene.camera.uniform(size.0 / size.1.max(1.0));
        let view_proj = camera.view_proj;
        scene
            .objects
            .iter()
            .filter(|o| o.pipeline != candela::variant::Pipeline::Lamp && scene.objects.len() > 2)
            .filter_map(|o| {
                let label = o.label.clone()?;
                let base = o.model.transform_point3(Vec3::new(0.0, -0.62, 0.0));
                let clip = view_proj * base.extend(1.0);
                (clip.w > 0.0).then(|| {
                    let x = (clip.x / clip.w + 1.0) * 0.5 * size.0;
                    let y = (1.0 - clip.y / clip.w) * 0.5 * size.1;
                    (egui::pos2(x, y), label)
                })
            })
            .collect()
    }

    /// Paints the labels with `painter`.
    pub fn paint(painter: &egui::Painter, labels: &[(egui::Pos2, String)]) {
        for (pos, text) in labels {
            painter.text(
                *pos,
                egui::Align2::CENTER_TOP,
                text,
                // Small enough that neighbours' names (`white plastic`, `yellow plastic`) stay apart.
                egui::FontId::proportional(11.0),
                egui::Color32::from_gray(230),
            );
        }
    }

    /// Draws the scene's labels onto a rendered image (nothing for scenes without them).
    pub fn draw(
        gpu: &candela::gpu::Gpu,
        scene: &Scene,
        image: &mut candela_render::Image,
    ) -> Result<(), String> {
        let size = (image.width as f32, image.height as f32);
        let labels = positions(scene, size);
        if labels.is_empty() {
            return Ok(());
        }
        super::overlay::draw(gpu, image, |ctx| {
            let painter = ctx.layer_painter(egui::LayerId::new(
                egui::Order::Foreground,
                egui::Id::unique("labels"),
            ));
            paint(&painter, &labels);
        })
    }
}

pub mod overlay {
    //! egui drawn into an offscreen image: the screenshots' labels.

    use candela_render::Image;

    /// Runs `ui` for one egui frame the size of `image` and composites it over the image.
    pub fn draw(
        gpu: &candela::gpu::Gpu,
        image: &mut Image,
        mut ui: impl FnMut(&egui::Context),
    ) -> Result<(), String> {
        let (device, queue) = (gpu.device(), gpu.queue());
        let (w, h) = (image.width, image.height);
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("labels"),
            size: wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: candela_render::OFFSCREEN_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        // Start from the rendered image so egui blends over it.
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            &image.rgba,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * w),
                rows_per_image: Some(h),
            },
            wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
        );
        let ctx = egui::Context::default();
        super::fonts(&ctx);
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(w as f32, h as f32),
            )),
            ..Default::default()
        };
        let output = ctx.run_ui(input, |ui_root| ui(ui_root.ctx()));
        let jobs = ctx.tessellate(output.shapes, 1.0);
        let mut renderer =
            egui_wgpu::Renderer::new(device, candela_render::OFFSCREEN_FORMAT, Default::default());
        for (id, delta) in &output.textures_delta.set {
            for delta in delta {
                renderer.update_texture(device, queue, *id, delta);
            }
        }
        let mut deltas = output.textures_delta;
        deltas.clear();
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [w, h],
            pixels_per_point: 1.0,
        };
        let view = texture.create_view(&Default::default());
        let mut encoder = device.create_command_encoder(&Default::default());
        let extra = super::paint_egui(
            device,
            queue,
            &mut encoder,
            &view,
            &mut renderer,
            &jobs,
            &screen,
        );
        image.rgba = candela_render::read_texture(gpu, &texture, encoder, extra)
            .map_err(|e| e.to_string())?;
        Ok(())
    }
}
