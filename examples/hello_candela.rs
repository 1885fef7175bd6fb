//! Hello, candela: the lecture's lit coral cube in one file, with all of its wgpu code in view.
//!
//! The shader is ours; the lighting is candela's. naga_oil composes the shader with candela's
//! modules (`#import candela::phong::shade`), the composed naga IR goes straight to wgpu, and
//! the material and the light are uploaded as `candela::Material` and `candela::Light`, whose
//! bytes match the WGSL structs. The cube is LearnOpenGL's Basic Lighting cube (36 vertices,
//! position and normal each), seen from a fixed camera with a depth buffer.
//!
//! `cargo run --release --example hello_candela` opens a window;
//! `cargo run --release --example hello_candela -- --screenshot cube.png [--size 800x600]`
//! renders one frame offscreen into a PNG instead (what `tests/hello_candela.rs` checks).

use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use glam::Vec3;
use naga_oil::compose::{Composer, NagaModuleDescriptor};
use wgpu::util::DeviceExt;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::window::{Window, WindowId};

const SHADER: &str = r#"
#import candela::phong::shade
#import candela::material::{Material, Light}

struct Camera { view_proj: mat4x4<f32>, position: vec3<f32> }
@group(0) @binding(0) var<uniform> camera: Camera;
@group(0) @binding(1) var<uniform> material: Material;
@group(0) @binding(2) var<uniform> light: Light;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world_pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
}

// The cube sits unrotated at the origin: its model space is world space, so positions and
// normals pass through without a model or normal matrix.
@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(1) normal: vec3<f32>) -> VertexOut {
    return VertexOut(camera.view_proj * vec4<f32>(position, 1.0), position, normal);
}

// Ambient + diffuse + specular at each fragment; `shade` normalizes the interpolated normal.
@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(material, light, in.normal, in.world_pos, camera.position), 1.0);
}
"#;

// The scene. `tests/hello_candela.rs` includes this file and computes the expected pixels from
// these definitions (the public ones). The camera is below and left of the cube, where the front face mirrors the
// light into it (the highlight shows); the left and bottom faces turn away from the light:
// ambient alone.
pub const EYE: Vec3 = Vec3::new(-1.5, -1.2, 2.6);
const FOV_Y_DEGREES: f32 = 45.0;
const CORAL: Vec3 = Vec3::new(1.0, 0.5, 0.31);
const LIGHT_POS: Vec3 = Vec3::new(1.2, 1.0, 2.0);
/// Linear, like the shader's output: an sRGB target encodes both the same way.
pub const CLEAR: wgpu::Color = wgpu::Color {
    r: 0.1,
    g: 0.1,
    b: 0.1,
    a: 1.0,
};
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The WGSL `Camera` above. encase lays it out as WGSL does (80 bytes: a vec3 is aligned like a
/// vec4), as candela's own layouts are.
#[derive(Clone, Copy, Default, encase::ShaderType)]
struct CameraUniform {
    view_proj: glam::Mat4,
    position: Vec3,
}

impl CameraUniform {
    fn to_bytes(self) -> Vec<u8> {
        let mut buffer = encase::UniformBuffer::new(Vec::new());
        buffer.write(&self).expect("a Vec grows to hold the camera");
        buffer.into_inner()
    }
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Vertex {
    position: [f32; 3],
    normal: [f32; 3],
}

/// The cube's material, from the lecture's Light Properties: coral.
pub fn material() -> candela::Material {
    candela::Material::new(CORAL, CORAL, Vec3::splat(0.5), 32.0)
}

/// The light, from the same step: white, at `LIGHT_POS`.
pub fn light() -> candela::Light {
    candela::Light::new(LIGHT_POS, Vec3::splat(0.2), Vec3::splat(0.5), Vec3::ONE)
}

/// The camera's view and projection for a target of `width x height` pixels.
pub fn view_proj(width: u32, height: u32) -> glam::Mat4 {
    let view = glam::camera::rh::view::look_at_mat4(EYE, Vec3::ZERO, Vec3::Y);
    // WebGPU's clip depth is 0 to 1, as DirectX's.
    let aspect = width as f32 / height as f32;
    let fov = FOV_Y_DEGREES.to_radians();
    let projection = glam::camera::rh::proj::directx::perspective(fov, aspect, 0.1, 100.0);
    projection * view
}

/// Two axes across the cube's face with outward normal `n`, with u x v = n: a square traced from
/// u to v is counter-clockwise seen from outside, which is what back-face culling keeps.
fn face_axes(n: Vec3) -> (Vec3, Vec3) {
    let u = Vec3::new(n.y, n.z, n.x);
    (u, n.cross(u))
}

/// The point (a, b) of the face with outward normal `n`, its corners at a, b = +-1: the cube is
/// one unit wide, centred on the origin.
pub fn face_point(n: Vec3, a: f32, b: f32) -> Vec3 {
    let (u, v) = face_axes(n);
    0.5 * (n + a * u + b * v)
}

/// LearnOpenGL's cube, generated rather than typed out: per face two triangles whose six
/// vertices all carry the face's normal (a shared corner has three normals, hence 36 vertices).
fn cube_vertices() -> Vec<Vertex> {
    let faces = Vec3::AXES.into_iter().flat_map(|axis| [axis, -axis]);
    // A face's square, corners (a, b) in [-1, 1]^2, as two triangles.
    let square = [(-1., -1.), (1., -1.), (1., 1.), (-1., 1.)];
    let triangles = [0, 1, 2, 0, 2, 3].map(|i| square[i]);
    let vertex = |n: Vec3, (a, b): (f32, f32)| Vertex {
        position: face_point(n, a, b).into(),
        normal: n.into(),
    };
    faces
        .flat_map(|n| triangles.map(|c| vertex(n, c)))
        .collect()
}

/// Everything the cube needs on the GPU, for targets of one colour format.
struct Cube {
    pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    camera: wgpu::Buffer,
    vertices: wgpu::Buffer,
    vertex_count: u32,
}

impl Cube {
    fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Self, String> {
        // Compose: candela's modules first, so that our shader's imports resolve.
        let mut composer = Composer::default();
        candela::register(&mut composer).map_err(why("registering candela"))?;
        let module = composer
            .make_naga_module(NagaModuleDescriptor {
                source: SHADER,
                file_path: "hello_candela.wgsl",
                ..Default::default()
            })
            .map_err(|e| e.emit_to_string(&composer))?;
        // naga IR, not WGSL text: wgpu and naga_oil share naga 30, so nothing is re-parsed.
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("hello_candela"),
            source: wgpu::ShaderSource::Naga(Cow::Owned(module)),
        });

        let buffer = |label: &str, contents: &[u8], usage| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents,
                usage,
            })
        };
        let uniform = wgpu::BufferUsages::UNIFORM;
        let material = buffer("material", &material().to_bytes(), uniform);
        let light = buffer("light", &light().to_bytes(), uniform);
        // The camera changes with the target's aspect ratio: written by `aim`, so COPY_DST.
        let camera = buffer(
            "camera",
            &CameraUniform::default().to_bytes(),
            uniform | wgpu::BufferUsages::COPY_DST,
        );
        let vertices = cube_vertices();
        let vertex_count = vertices.len() as u32;
        let vertices = buffer(
            "cube",
            bytemuck::cast_slice(&vertices),
            wgpu::BufferUsages::VERTEX,
        );

        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("hello_candela"),
            // The bind group layout is derived from the shader's bindings.
            layout: None,
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
                })],
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..Default::default()
            },
            // The depth test keeps the nearest face at each pixel, whatever the drawing order.
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(format.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        // Binding i is the i-th buffer, in the order the shader declares them.
        let buffers = [&camera, &material, &light];
        let entries: Vec<_> = (0..)
            .zip(buffers)
            .map(|(binding, b)| wgpu::BindGroupEntry {
                binding,
                resource: b.as_entire_binding(),
            })
            .collect();
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("hello_candela"),
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        });
        Ok(Self {
            pipeline,
            bind_group,
            camera,
            vertices,
            vertex_count,
        })
    }

    /// Points the camera at the cube for a target of `width x height` pixels.
    fn aim(&self, queue: &wgpu::Queue, width: u32, height: u32) {
        let camera = CameraUniform {
            view_proj: view_proj(width, height),
            position: EYE,
        };
        queue.write_buffer(&self.camera, 0, &camera.to_bytes());
    }

    fn draw(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        depth: &wgpu::TextureView,
    ) {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("hello_candela"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(CLEAR),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Store,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.bind_group, &[]);
        pass.set_vertex_buffer(0, self.vertices.slice(..));
        pass.draw(0..self.vertex_count, 0..1);
    }
}

fn texture(
    device: &wgpu::Device,
    (width, height): (u32, u32),
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

fn depth_view(device: &wgpu::Device, size: (u32, u32)) -> wgpu::TextureView {
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
    texture(device, size, DEPTH_FORMAT, usage).create_view(&Default::default())
}

/// `map_err(why("doing this"))` says "doing this: " and what went wrong.
fn why<E: std::fmt::Display>(doing: &str) -> impl FnOnce(E) -> String + '_ {
    move |e| format!("{doing}: {e}")
}

/// An adapter that can draw into `surface` (or offscreen, without one) and its device.
fn open_gpu(
    instance: &wgpu::Instance,
    surface: Option<&wgpu::Surface>,
) -> Result<(wgpu::Adapter, wgpu::Device, wgpu::Queue), String> {
    let options = wgpu::RequestAdapterOptions {
        compatible_surface: surface,
        ..Default::default()
    };
    let adapter = pollster::block_on(instance.request_adapter(&options)).map_err(why(
        "no GPU adapter (without a GPU: apt-get install mesa-vulkan-drivers)",
    ))?;
    let (device, queue) = pollster::block_on(adapter.request_device(&Default::default()))
        .map_err(why("cannot open the GPU"))?;
    Ok((adapter, device, queue))
}

/// One frame offscreen, read back and written to `path` as a PNG.
fn screenshot(path: &Path, (width, height): (u32, u32)) -> Result<(), String> {
    // `WGPU_BACKEND=vulkan|gl|...` picks a backend, as in every wgpu program.
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let (_, device, queue) = open_gpu(&instance, None)?;
    // An sRGB target: the shader's linear colour is encoded on store, as on an sRGB window.
    let format = wgpu::TextureFormat::Rgba8UnormSrgb;
    let cube = Cube::new(&device, format)?;
    cube.aim(&queue, width, height);
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC;
    let target = texture(&device, (width, height), format, usage);
    let mut encoder = device.create_command_encoder(&Default::default());
    cube.draw(
        &mut encoder,
        &target.create_view(&Default::default()),
        &depth_view(&device, (width, height)),
    );

    // Texture-to-buffer copies need rows padded to a multiple of 256 bytes.
    let row = (4 * width).next_multiple_of(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT);
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(row) * u64::from(height),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let layout = wgpu::TexelCopyBufferLayout {
        offset: 0,
        bytes_per_row: Some(row),
        rows_per_image: None,
    };
    encoder.copy_texture_to_buffer(
        target.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout,
        },
        target.size(),
    );
    queue.submit([encoder.finish()]);
    let (sender, receiver) = std::sync::mpsc::channel();
    let slice = readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, move |result| drop(sender.send(result)));
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(why("waiting for the GPU"))?;
    receiver
        .recv()
        .map_err(why("reading back"))?
        .map_err(why("reading back"))?;
    let padded = slice.get_mapped_range().map_err(why("reading back"))?;
    let rgba: Vec<u8> = padded
        .chunks(row as usize)
        .flat_map(|r| &r[..4 * width as usize])
        .copied()
        .collect();
    image::save_buffer(path, &rgba, width, height, image::ExtendedColorType::Rgba8)
        .map_err(why(&format!("cannot write {}", path.display())))
}

/// The window and what draws into it, once winit has let us create them.
struct Gfx {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    depth: wgpu::TextureView,
    cube: Cube,
}

struct App {
    instance: wgpu::Instance,
    size: (u32, u32),
    gfx: Option<Gfx>,
    error: Option<String>,
    /// `--frames N`: close after N frames (for tests); frames drawn so far.
    frames: (Option<u32>, u32),
}

impl App {
    fn open(&self, event_loop: &ActiveEventLoop) -> Result<Gfx, String> {
        let attributes = Window::default_attributes()
            .with_title("hello_candela")
            .with_inner_size(winit::dpi::LogicalSize::new(self.size.0, self.size.1));
        let window = event_loop
            .create_window(attributes)
            .map_err(why("cannot create a window"))?;
        let window = Arc::new(window);
        // The surface holds an Arc of the window, so it can be 'static.
        let surface = self
            .instance
            .create_surface(window.clone())
            .map_err(why("cannot draw into the window"))?;
        let (adapter, device, queue) = open_gpu(&self.instance, Some(&surface))?;
        let size = window.inner_size();
        let mut config = surface
            .get_default_config(&adapter, size.width.max(1), size.height.max(1))
            .ok_or("this adapter cannot draw into the window")?;
        // An sRGB format where there is one, so the window shows what the screenshot stores.
        if let Some(format) = surface
            .get_capabilities(&adapter)
            .formats
            .into_iter()
            .find(|f| f.is_srgb())
        {
            config.format = format;
        }
        surface.configure(&device, &config);
        let cube = Cube::new(&device, config.format)?;
        cube.aim(&queue, config.width, config.height);
        let depth = depth_view(&device, (config.width, config.height));
        Ok(Gfx {
            window,
            surface,
            device,
            queue,
            config,
            depth,
            cube,
        })
    }
}

impl Gfx {
    fn redraw(&mut self) -> Result<(), String> {
        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f)
            | wgpu::CurrentSurfaceTexture::Suboptimal(f) => f,
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(());
            }
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.device, &self.config);
                self.window.request_redraw();
                return Ok(());
            }
            other => return Err(format!("the window's surface failed: {other:?}")),
        };
        let mut encoder = self.device.create_command_encoder(&Default::default());
        self.cube.draw(
            &mut encoder,
            &frame.texture.create_view(&Default::default()),
            &self.depth,
        );
        self.queue.submit([encoder.finish()]);
        self.queue.present(frame);
        Ok(())
    }
}

impl ApplicationHandler for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gfx.is_none() {
            match self.open(event_loop) {
                Ok(gfx) => {
                    // The first frame; after it, only a resize or the system asks for another.
                    gfx.window.request_redraw();
                    self.gfx = Some(gfx);
                }
                Err(e) => {
                    self.error = Some(e);
                    event_loop.exit();
                }
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(gfx) = self.gfx.as_mut() else { return };
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            // A new size needs a new surface configuration, depth buffer and aspect ratio.
            WindowEvent::Resized(size) => {
                gfx.config.width = size.width.max(1);
                gfx.config.height = size.height.max(1);
                gfx.surface.configure(&gfx.device, &gfx.config);
                gfx.depth = depth_view(&gfx.device, (gfx.config.width, gfx.config.height));
                gfx.cube
                    .aim(&gfx.queue, gfx.config.width, gfx.config.height);
                gfx.window.request_redraw();
            }
            WindowEvent::RedrawRequested => {
                if let Err(e) = gfx.redraw() {
                    self.error = Some(e);
                    event_loop.exit();
                    return;
                }
                self.frames.1 += 1;
                match self.frames.0 {
                    Some(n) if self.frames.1 >= n => event_loop.exit(),
                    Some(_) => gfx.window.request_redraw(),
                    None => {}
                }
            }
            _ => {}
        }
    }
}

fn window(size: (u32, u32), frames: Option<u32>) -> Result<(), String> {
    let event_loop = EventLoop::new().map_err(why(
        "cannot open a window (no display? try --screenshot PATH)",
    ))?;
    let display = Box::new(event_loop.owned_display_handle());
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_with_display_handle_from_env(
        display,
    ));
    let mut app = App {
        instance,
        size,
        gfx: None,
        error: None,
        frames: (frames, 0),
    };
    event_loop
        .run_app(&mut app)
        .map_err(why("the event loop failed"))?;
    app.error.map_or(Ok(()), Err)
}

const USAGE: &str = "usage: hello_candela [--screenshot PATH] [--size WxH] [--frames N]";

/// The command line: a screenshot's path, the size, and how many frames the window shows.
struct Args {
    screenshot: Option<PathBuf>,
    size: (u32, u32),
    frames: Option<u32>,
}

/// `--screenshot PATH`, `--size WxH` (800 x 600 unless given) and `--frames N`, or what is wrong
/// with them.
fn parse(mut args: impl Iterator<Item = String>) -> Result<Args, String> {
    let (mut screenshot, mut size, mut frames) = (None, (800, 600), None);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or(format!("{arg} needs a value\n{USAGE}"));
        match arg.as_str() {
            "--screenshot" => screenshot = Some(PathBuf::from(value()?)),
            "--size" => {
                let v = value()?;
                size = v
                    .split_once('x')
                    .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
                    .filter(|&(w, h)| (1..=8192).contains(&w) && (1..=8192).contains(&h))
                    .ok_or(format!(
                        "--size {v}: expected WIDTHxHEIGHT, each 1 to 8192, like 800x600"
                    ))?;
            }
            "--frames" => {
                let v = value()?;
                frames = Some(
                    v.parse()
                        .map_err(|_| format!("--frames {v}: expected a whole number"))?,
                );
            }
            _ => return Err(format!("unknown argument `{arg}`\n{USAGE}")),
        }
    }
    Ok(Args {
        screenshot,
        size,
        frames,
    })
}

fn main() {
    let result = parse(std::env::args().skip(1)).and_then(|args| match args.screenshot {
        Some(path) => screenshot(&path, args.size),
        None => window(args.size, args.frames),
    });
    if let Err(e) = result {
        eprintln!("hello_candela: {e}");
        std::process::exit(1);
    }
}
