//! The window: a winit event loop, a wgpu surface, the scene, an orbit camera on the mouse, and
//! an egui side panel with the example's controls, the active shader variants and the frame time.

use std::sync::Arc;
use std::time::Instant;

use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::keyboard::Key;
use winit::window::{Window, WindowId};

use super::{Args, Example, labels};
use candela::render::Renderer;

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
    camera: Option<candela::render::camera::OrbitCamera>,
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
        if self.example.animated() && !self.paused {
            self.time = self.args.time + (now - self.start).as_secs_f64();
        }
        let Some(gfx) = self.gfx.as_mut() else {
            return Ok(());
        };
        let mut scene = self.example.scene(self.time);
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
        let mut encoder = gfx.device.create_command_encoder(&Default::default());
        gfx.renderer
            .draw(&gfx.device, &gfx.queue, &mut encoder, &view, size, &scene)
            .map_err(|e| e.to_string())?;

        // The panel.
        let ppp = gfx.window.scale_factor() as f32;
        let logical = (size.0 as f32 / ppp, size.1 as f32 / ppp);
        let label_positions = labels::positions(&scene, logical);
        let input = gfx.egui.take_egui_input(&gfx.window);
        let (frame_ms, adapter, time) = (self.frame_ms, gfx.adapter.clone(), self.time);
        let example = &mut self.example;
        let paused = &mut self.paused;
        let output = gfx.egui.egui_ctx().clone().run_ui(input, |ui| {
            let painter = ui.ctx().layer_painter(egui::LayerId::new(
                egui::Order::Background,
                egui::Id::unique("labels"),
            ));
            labels::paint(&painter, &label_positions);
            egui::Panel::left("controls").show(ui, |ui| {
                ui.heading(example.title());
                example.ui(ui);
                if example.animated() {
                    ui.checkbox(paused, "pause");
                    ui.label(format!("t = {time:.2} s"));
                }
                ui.separator();
                ui.label("Shader variants:");
                let mut names: Vec<String> = scene
                    .objects
                    .iter()
                    .map(|o| o.variant.name(o.pipeline))
                    .collect();
                names.dedup();
                for name in names {
                    ui.monospace(name);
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
        });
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
        gfx.queue
            .submit(extra.into_iter().chain([encoder.finish()]));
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
