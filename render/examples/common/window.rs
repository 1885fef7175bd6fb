//! The window: a winit event loop, a wgpu surface, the scene, an orbit camera on the mouse, and
//! an egui side panel with the example's controls, the active shader variants and the frame time.

use std::sync::Arc;
use std::time::Instant;

use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::keyboard::Key;
use winit::window::{Window, WindowId};

use super::{Args, Example, labels, variant_names};
use candela_render::{Renderer, Viewport};

/// The side panel's width in logical points: room for the longest slider with its caption.
const PANEL_WIDTH: f32 = 240.0;

/// The free part of the window, `rect` in logical points at `ppp` physical pixels a point, as
/// whole pixels of a `size` target (the whole target where the panel leaves nothing).
fn viewport_of(rect: egui::Rect, ppp: f32, size: (u32, u32)) -> Viewport {
    let pixel = |v: f32, max: u32| ((v * ppp).round().max(0.0) as u32).min(max);
    let (x0, y0) = (pixel(rect.min.x, size.0), pixel(rect.min.y, size.1));
    let (x1, y1) = (pixel(rect.max.x, size.0), pixel(rect.max.y, size.1));
    if !rect.is_positive() || x1 <= x0 || y1 <= y0 {
        return Viewport::whole(size);
    }
    Viewport {
        x: x0,
        y: y0,
        width: x1 - x0,
        height: y1 - y0,
    }
}

struct Gfx {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    renderer: Renderer,
    egui: egui_winit::State,
    egui_renderer: egui_wgpu::Renderer,
    adapter: String,
}

struct App<E: Example> {
    example: E,
    args: Args,
    instance: wgpu::Instance,
    gfx: Option<Gfx>,
    error: Option<String>,
    camera: Option<candela_render::camera::OrbitCamera>,
    dragging: bool,
    cursor: Option<(f64, f64)>,
    start: Instant,
    last: Instant,
    frame_ms: f64,
    frames: u32,
    paused: bool,
    time: f64,
}

/// Opens the window and runs until it is closed (or `--frames` frames have been shown).
pub fn run(example: impl Example + 'static, args: Args) -> Result<(), String> {
    let event_loop = EventLoop::new().map_err(|e| {
        format!("cannot open a window: {e} (is there a display? try --screenshot PATH)")
    })?;
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_with_display_handle_from_env(
        Box::new(event_loop.owned_display_handle()),
    ));
    let time = args.time;
    let mut app = App {
        example,
        args,
        instance,
        gfx: None,
        error: None,
        camera: None,
        dragging: false,
        cursor: None,
        start: Instant::now(),
        last: Instant::now(),
        frame_ms: 0.0,
        frames: 0,
        paused: false,
        time,
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| format!("the window's event loop failed: {e}"))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

impl<E: Example> App<E> {
    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<Gfx, String> {
        let attributes = Window::default_attributes()
            .with_title(self.example.title())
            .with_inner_size(winit::dpi::LogicalSize::new(
                self.args.size.0,
                self.args.size.1,
            ));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| format!("cannot create a window: {e}"))?,
        );
        let surface = self
            .instance
            .create_surface(window.clone())
            .map_err(|e| format!("cannot draw into the window: {e}"))?;
        let adapter = pollster::block_on(self.instance.request_adapter(&wgpu::RequestAdapterOptions {
            compatible_surface: Some(&surface),
            power_preference: wgpu::PowerPreference::from_env().unwrap_or_default(),
            ..Default::default()
        }))
        .map_err(|e| format!("no GPU adapter can draw into this window ({e}); on a machine without a GPU install Mesa's software drivers: apt-get install mesa-vulkan-drivers libvulkan1"))?;
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
                .map_err(|e| format!("cannot open the GPU: {e}"))?;
        let size = window.inner_size();
        let mut config = surface
            .get_default_config(&adapter, size.width.max(1), size.height.max(1))
            .ok_or("the window's surface is not supported by this adapter")?;
        let caps = surface.get_capabilities(&adapter);
        // An sRGB format, so colours look as in the screenshots and the tests.
        if let Some(format) = caps.formats.iter().find(|f| f.is_srgb()) {
            config.format = *format;
        }
        if self.args.capture.is_some() {
            if !caps.usages.contains(wgpu::TextureUsages::COPY_SRC) {
                return Err("--capture: this window's surface cannot be read back".into());
            }
            config.usage |= wgpu::TextureUsages::COPY_SRC;
        }
        surface.configure(&device, &config);
        let renderer = Renderer::new(&device, config.format).map_err(|e| e.to_string())?;
        let ctx = egui::Context::default();
        super::fonts(&ctx);
        let egui = egui_winit::State::new(
            ctx,
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            None,
        );
        let egui_renderer = egui_wgpu::Renderer::new(&device, config.format, Default::default());
        let info = adapter.get_info();
        Ok(Gfx {
            window,
            surface,
            device,
            queue,
            config,
            renderer,
            egui,
            egui_renderer,
            adapter: format!("{} ({:?})", info.name, info.backend),
        })
    }

    fn frame(&mut self) -> Result<(), String> {
        let now = Instant::now();
        self.frame_ms = 0.9 * self.frame_ms + 0.1 * (now - self.last).as_secs_f64() * 1e3;
        self.last = now;
        // A capture shows the scene at `--time`, as the screenshot it is compared with does.
        if self.example.animated() && !self.paused && self.args.capture.is_none() {
            self.time = self.args.time + (now - self.start).as_secs_f64();
        }
        let Some(gfx) = self.gfx.as_mut() else {
            return Ok(());
        };
        let mut scene = self.example.scene(self.time)?;
        let camera = *self.camera.get_or_insert(scene.camera);
        scene.camera = camera;
        let frame = match gfx.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f)
            | wgpu::CurrentSurfaceTexture::Suboptimal(f) => f,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(());
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                gfx.surface.configure(&gfx.device, &gfx.config);
                return Ok(());
            }
            other => return Err(format!("the window's surface failed: {other:?}")),
        };
        let view = frame.texture.create_view(&Default::default());
        let size = (gfx.config.width, gfx.config.height);

        // The panel first: the scene goes into the part of the window it leaves free.
        let ppp = gfx.window.scale_factor() as f32;
        let input = gfx.egui.take_egui_input(&gfx.window);
        let (frame_ms, adapter, time) = (self.frame_ms, gfx.adapter.clone(), self.time);
        let example = &mut self.example;
        let paused = &mut self.paused;
        let capturing = self.args.capture.is_some();
        let mut free = egui::Rect::NOTHING;
        let output = gfx.egui.egui_ctx().clone().run_ui(input, |ui| {
            egui::Panel::left("controls")
                .resizable(false)
                .exact_size(PANEL_WIDTH)
                .show(ui, |ui| {
                    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Wrap);
                    ui.heading(example.title());
                    example.ui(ui);
                    if example.animated() && !capturing {
                        ui.checkbox(paused, "pause");
                    }
                    if example.animated() {
                        ui.label(format!("t = {time:.2} s"));
                    }
                    ui.separator();
                    ui.label("Shader variants:");
                    for name in variant_names(&scene) {
                        ui.add(egui::Label::new(egui::RichText::new(name).monospace()));
                    }
                    ui.separator();
                    ui.label(format!("{frame_ms:.1} ms a frame"));
                    ui.label(adapter.as_str());
                    ui.small("drag: rotate, wheel: zoom");
                    let keys = example.keys();
                    if !keys.is_empty() {
                        ui.small(keys);
                    }
                });
            free = ui.available_rect_before_wrap();
            let viewport = viewport_of(free, ppp, size);
            // Labels in logical points of the scene's own rect, as the screenshots place them.
            let logical = (viewport.width as f32 / ppp, viewport.height as f32 / ppp);
            let origin = egui::pos2(viewport.x as f32 / ppp, viewport.y as f32 / ppp);
            let painter = ui.ctx().layer_painter(egui::LayerId::new(
                egui::Order::Background,
                egui::Id::unique("labels"),
            ));
            let placed: Vec<_> = labels::positions(&scene, logical)
                .into_iter()
                .map(|(pos, text)| (pos + origin.to_vec2(), text))
                .collect();
            labels::paint(&painter.with_clip_rect(free), &placed);
        });
        let viewport = viewport_of(free, ppp, size);
        let mut encoder = gfx.device.create_command_encoder(&Default::default());
        gfx.renderer
            .draw_in(
                &gfx.device,
                &gfx.queue,
                &mut encoder,
                &view,
                size,
                viewport,
                &scene,
            )
            .map_err(|e| e.to_string())?;
        gfx.egui
            .handle_platform_output(&gfx.window, output.platform_output);
        let jobs = gfx
            .egui
            .egui_ctx()
            .tessellate(output.shapes, output.pixels_per_point);
        for (id, delta) in &output.textures_delta.set {
            for delta in delta {
                gfx.egui_renderer
                    .update_texture(&gfx.device, &gfx.queue, *id, delta);
            }
        }
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [size.0, size.1],
            pixels_per_point: output.pixels_per_point,
        };
        let extra = super::paint_egui(
            &gfx.device,
            &gfx.queue,
            &mut encoder,
            &view,
            &mut gfx.egui_renderer,
            &jobs,
            &screen,
        );
        for id in &output.textures_delta.free {
            gfx.egui_renderer.free_texture(id);
        }
        let mut deltas = output.textures_delta;
        deltas.clear();
        let last = self.args.frames.is_some_and(|n| self.frames + 1 >= n);
        let capture = match (&self.args.capture, last) {
            (Some(path), true) => Some((
                path.clone(),
                capture::record(gfx, &frame.texture, &mut encoder),
            )),
            _ => None,
        };
        gfx.queue
            .submit(extra.into_iter().chain([encoder.finish()]));
        if let Some((path, readback)) = capture {
            capture::save(gfx, readback, &path)?;
            println!(
                "captured {} ({} x {}): scene at {} {} {} {}",
                path.display(),
                size.0,
                size.1,
                viewport.x,
                viewport.y,
                viewport.width,
                viewport.height
            );
        }
        gfx.queue.present(frame);
        self.frames += 1;
        Ok(())
    }
}

impl<E: Example> ApplicationHandler for App<E> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gfx.is_some() {
            return;
        }
        match self.open(event_loop) {
            Ok(gfx) => {
                gfx.window.request_redraw();
                self.gfx = Some(gfx);
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(gfx) = self.gfx.as_mut() else { return };
        let consumed = gfx.egui.on_window_event(&gfx.window, &event).consumed;
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => {
                gfx.config.width = size.width.max(1);
                gfx.config.height = size.height.max(1);
                gfx.surface.configure(&gfx.device, &gfx.config);
                gfx.window.request_redraw();
            }
            WindowEvent::ScaleFactorChanged { .. } => gfx.window.request_redraw(),
            WindowEvent::MouseInput {
                state,
                button: MouseButton::Left,
                ..
            } if !consumed || state == ElementState::Released => {
                self.dragging = state == ElementState::Pressed;
            }
            WindowEvent::CursorMoved { position, .. } => {
                if let (true, Some((x, y)), Some(camera)) =
                    (self.dragging, self.cursor, self.camera.as_mut())
                {
                    camera.drag((position.x - x) as f32, (position.y - y) as f32);
                    gfx.window.request_redraw();
                }
                self.cursor = Some((position.x, position.y));
            }
            WindowEvent::MouseWheel { delta, .. } if !consumed => {
                let steps = match delta {
                    MouseScrollDelta::LineDelta(_, y) => y,
                    MouseScrollDelta::PixelDelta(p) => p.y as f32 / 40.0,
                };
                if let Some(camera) = self.camera.as_mut() {
                    camera.zoom(steps);
                }
                gfx.window.request_redraw();
            }
            WindowEvent::KeyboardInput { event, .. }
                if !consumed && event.state == ElementState::Pressed =>
            {
                match &event.logical_key {
                    Key::Named(winit::keyboard::NamedKey::Escape) => event_loop.exit(),
                    Key::Character(c) if self.example.key(c.as_str()) => {
                        gfx.window.request_redraw()
                    }
                    _ => {}
                }
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = self.frame() {
                    self.error = Some(e);
                    event_loop.exit();
                    return;
                }
                if self.args.frames.is_some_and(|n| self.frames >= n) {
                    event_loop.exit();
                    return;
                }
                if let Some(gfx) = &self.gfx
                    && (self.example.animated() || self.args.frames.is_some())
                {
                    gfx.window.request_redraw();
                }
            }
            _ => {}
        }
        if let Some(gfx) = &self.gfx
            && consumed
        {
            gfx.window.request_redraw();
        }
    }
}

mod capture {
    //! `--capture PATH`: the window's last frame read back from its surface texture, as the
    //! window shows it, panel and all.

    use super::Gfx;

    /// The frame's bytes on their way to the CPU.
    pub struct Readback {
        buffer: wgpu::Buffer,
        width: u32,
        height: u32,
        padded_row: u32,
    }

    /// Copies `texture` into a buffer after everything `encoder` draws.
    pub fn record(
        gfx: &Gfx,
        texture: &wgpu::Texture,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Readback {
        let (width, height) = (texture.width(), texture.height());
        let padded_row = (4 * width).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
        let buffer = gfx.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("window capture"),
            size: u64::from(padded_row * height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(height),
                },
            },
            texture.size(),
        );
        Readback {
            buffer,
            width,
            height,
            padded_row,
        }
    }

    /// Waits for the copy and writes it to `path` as an RGBA PNG.
    pub fn save(gfx: &Gfx, readback: Readback, path: &std::path::Path) -> Result<(), String> {
        let slice = readback.buffer.slice(..);
        let (tx, rx) = std::sync::mpsc::channel();
        slice.map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        gfx.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| format!("--capture: {e}"))?;
        rx.recv()
            .map_err(|e| format!("--capture: {e}"))?
            .map_err(|e| format!("--capture: {e}"))?;
        let bgra = matches!(
            gfx.config.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        );
        let mut rgba = Vec::with_capacity(4 * (readback.width * readback.height) as usize);
        {
            let bytes = slice
                .get_mapped_range()
                .map_err(|e| format!("--capture: {e}"))?;
            for row in bytes.chunks(readback.padded_row as usize) {
                for px in row[..4 * readback.width as usize].chunks(4) {
                    let (r, b) = if bgra { (px[2], px[0]) } else { (px[0], px[2]) };
                    // The window is opaque whatever the surface's alpha says.
                    rgba.extend_from_slice(&[r, px[1], b, 255]);
                }
            }
        }
        readback.buffer.unmap();
        image::save_buffer(
            path,
            &rgba,
            readback.width,
            readback.height,
            image::ExtendedColorType::Rgba8,
        )
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}
