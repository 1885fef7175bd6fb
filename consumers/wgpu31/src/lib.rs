//! candela's lighting in a program whose wgpu (and so whose naga) is not candela's.
//!
//! candela composes with naga_oil on naga 30, and hands out the composed module as naga IR
//! (which only a wgpu on the same naga accepts) and as WGSL text (which any WGSL consumer
//! accepts). This crate takes the text: it composes a shader that imports `candela::phong::shade`,
//! gives the text to this crate's own wgpu as `ShaderSource::Wgsl`, draws one lit point per pixel
//! on the software adapter, reads the pixels back and compares each with the f64 twin of `shade`
//! within its bound from WGSL's rules and the 8-bit target's rounding.

use std::borrow::Cow;

use candela::accuracy;
use candela::variant::NumericRange;
use candela::{Light, Material, reference};
use glam::Vec3;
use wgpu::util::DeviceExt;

/// The side of the square target, in pixels.
pub const SIZE: u32 = 16;

/// The shader: a point list, one point a pixel, each carrying its normal and world position flat
/// so that the fragment sees exactly the f32 values the twin is given.
pub const SHADER: &str = r#"
#import candela::phong::shade
#import candela::material::{Material, Light}

@group(0) @binding(0) var<uniform> material: Material;
@group(0) @binding(1) var<uniform> light: Light;
@group(0) @binding(2) var<uniform> view_pos: vec4<f32>;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) @interpolate(flat) normal: vec3<f32>,
    @location(1) @interpolate(flat) world_pos: vec3<f32>,
}

@vertex
fn vs_main(@location(0) pixel: vec2<f32>, @location(1) normal: vec3<f32>, @location(2) world_pos: vec3<f32>) -> VertexOut {
    let clip = vec2<f32>(pixel.x, -pixel.y) * (2.0 / SIZE) + vec2<f32>(-1.0, 1.0);
    return VertexOut(vec4<f32>(clip, 0.0, 1.0), normal, world_pos);
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(material, light, in.normal, in.world_pos, view_pos.xyz), 1.0);
}
"#;

/// One vertex: the pixel's centre, the normal and the world position at it.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Vertex {
    pixel: [f32; 2],
    normal: [f32; 3],
    world_pos: [f32; 3],
}

/// What [`render_and_check`] found.
#[derive(Debug)]
pub struct Report {
    /// The adapter, as wgpu names it.
    pub adapter: String,
    /// The backend it ran on.
    pub backend: String,
    /// Pixels on the sphere, each checked.
    pub pixels: usize,
    /// Pixels whose colour is not within the bound of the twin.
    pub failures: Vec<String>,
    /// The largest |pixel - twin| over the channels of every pixel.
    pub max_error: f64,
    /// The pixel at the centre of the lit sphere, 0..255 per channel.
    pub centre: [u8; 4],
}

/// candela's composed WGSL text for [`SHADER`] (the `SIZE` constant prepended).
pub fn composed_text() -> Result<String, candela::Error> {
    let source = format!("const SIZE: f32 = {SIZE}.0;\n{SHADER}");
    Ok(candela::Shaders::new()?
        .compose("wgpu31.wgsl", &source, &[])?
        .wgsl)
}

/// The unit sphere seen down -z: the normal at each pixel's centre (and the point, which is the
/// normal), or `None` off the sphere.
fn sphere_points() -> Vec<(u32, u32, Vec3)> {
    let mut out = Vec::new();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let s = SIZE as f32;
            let p = Vec3::new(
                (x as f32 + 0.5) / s * 2.0 - 1.0,
                1.0 - (y as f32 + 0.5) / s * 2.0,
                0.0,
            );
            let r2 = p.x * p.x + p.y * p.y;
            if r2 < 1.0 {
                out.push((x, y, Vec3::new(p.x, p.y, (1.0 - r2).sqrt())));
            }
        }
    }
    out
}

fn material() -> Material {
    // The lecture's coral.
    Material::new(
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::new(1.0, 0.5, 0.31),
        Vec3::splat(0.5),
        32.0,
    )
}

fn light() -> Light {
    Light::new(
        Vec3::new(1.2, 1.0, 2.0),
        Vec3::splat(0.2),
        Vec3::splat(0.5),
        Vec3::ONE,
    )
}

const VIEW_POS: [f32; 4] = [0.0, 0.0, 3.0, 0.0];

/// Renders the sphere with candela's text on this crate's wgpu and checks every pixel.
pub fn render_and_check() -> Result<Report, String> {
    let wgsl = composed_text().map_err(|e| format!("composing: {e}"))?;
    pollster::block_on(run(&wgsl))
}

async fn run(wgsl: &str) -> Result<Report, String> {
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter = wgpu::util::initialize_adapter_from_env_or_default(&instance, None)
        .await
        .map_err(|e| format!("no adapter: {e}"))?;
    let info = adapter.get_info();
    let (device, queue) = adapter
        .request_device(&wgpu::DeviceDescriptor::default())
        .await
        .map_err(|e| format!("no device: {e}"))?;
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("candela text"),
        source: wgpu::ShaderSource::Wgsl(Cow::Borrowed(wgsl)),
    });
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("lit points"),
        layout: None,
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Vertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x2, 1 => Float32x3, 2 => Float32x3],
            })],
        },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(format.into())],
        }),
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::PointList,
            ..Default::default()
        },
        depth_stencil: None,
        multisample: Default::default(),
        multiview_mask: None,
        cache: None,
    });
    if let Some(e) = scope.pop().await {
        return Err(format!(
            "candela's text on wgpu {}: {e}",
            env!("CARGO_PKG_NAME")
        ));
    }

    let points = sphere_points();
    let vertices: Vec<Vertex> = points
        .iter()
        .map(|&(x, y, n)| Vertex {
            pixel: [x as f32 + 0.5, y as f32 + 0.5],
            normal: n.into(),
            world_pos: n.into(),
        })
        .collect();
    let uniform = |label, bytes: &[u8]| {
        device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytes,
            usage: wgpu::BufferUsages::UNIFORM,
        })
    };
    let (m, l) = (material(), light());
    let buffers = [
        uniform("material", &m.to_bytes()),
        uniform("light", &l.to_bytes()),
        uniform("view_pos", bytemuck::bytes_of(&VIEW_POS)),
    ];
    let layout = pipeline.get_bind_group_layout(0);
    let entries: Vec<wgpu::BindGroupEntry> = buffers
        .iter()
        .enumerate()
        .map(|(i, b)| wgpu::BindGroupEntry {
            binding: i as u32,
            resource: b.as_entire_binding(),
        })
        .collect();
    let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("lit points"),
        layout: &layout,
        entries: &entries,
    });
    let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("points"),
        contents: bytemuck::cast_slice(&vertices),
        usage: wgpu::BufferUsages::VERTEX,
    });
    let target = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("target"),
        size: wgpu::Extent3d {
            width: SIZE,
            height: SIZE,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
        texture_binding_view_dimension: None,
    });
    let view = target.create_view(&Default::default());
    // Rows padded to 256 bytes for the copy.
    let row = 256u32;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(row * SIZE),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("lit points"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                resolve_target: None,
                depth_slice: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &group, &[]);
        pass.set_vertex_buffer(0, vertex_buffer.slice(..));
        pass.draw(0..vertices.len() as u32, 0..1);
    }
    encoder.copy_texture_to_buffer(
        target.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(SIZE),
            },
        },
        wgpu::Extent3d {
            width: SIZE,
            height: SIZE,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let slice = readback.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| format!("waiting for the GPU: {e}"))?;
    let bytes = slice
        .get_mapped_range()
        .map_err(|e| format!("reading the pixels back: {e}"))?
        .to_vec();

    let (mut failures, mut max_error) = (Vec::new(), 0.0f64);
    let eye = Vec3::from_slice(&VIEW_POS[..3]);
    let pixel = |x: u32, y: u32| {
        let at = (y * row + 4 * x) as usize;
        [bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]
    };
    for &(x, y, n) in &points {
        let twin = reference::shade(
            m.into(),
            l.into(),
            n.as_dvec3(),
            n.as_dvec3(),
            eye.as_dvec3(),
        );
        let bound = accuracy::shade(&m, &l, n, n, eye, NumericRange::Ordinary);
        let got = pixel(x, y);
        for c in 0..3 {
            // An 8-bit unorm target stores the clamped value rounded to one of its two
            // neighbouring steps: 1/255.
            let expected = twin[c].clamp(0.0, 1.0);
            let error = (f64::from(got[c]) / 255.0 - expected).abs();
            max_error = max_error.max(error);
            if error > bound.error()[c] + 1.0 / 255.0 {
                failures.push(format!(
                    "pixel ({x}, {y}) channel {c}: {} against the twin's {expected:.5} (bound {:.2e} + 1/255)",
                    got[c],
                    bound.error()[c]
                ));
            }
        }
    }
    Ok(Report {
        adapter: info.name,
        backend: format!("{:?}", info.backend),
        pixels: points.len(),
        failures,
        max_error,
        centre: pixel(SIZE / 2, SIZE / 2),
    })
}
