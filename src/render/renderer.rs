//! Draws [`Scene`]s with the pipeline shaders: one render pipeline per (pipeline, variant), one
//! GPU copy per mesh, into a window's surface or an offscreen texture read back as RGBA8.

use std::collections::HashMap;

use wgpu::util::DeviceExt;

use super::lecture::{MeshKind, Object, Scene};
use super::mesh::Mesh;
use crate::layout::{Model, Wave};
use crate::pipelines::PipelineShaders;
use crate::variant::{Pipeline, Variant};
use crate::{Error, gpu::Gpu};

/// The depth buffer's format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The offscreen target's format: 8-bit sRGB, so colours are encoded as a display shows them.
pub const OFFSCREEN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: Option<(wgpu::Buffer, u32)>,
    count: u32,
}

/// An RGBA8 image, rows top to bottom, sRGB-encoded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `4 * width * height` bytes.
    pub rgba: Vec<u8>,
}

impl Image {
    /// The pixel at (x, y), x to the right and y down from the top-left corner.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = 4 * (y * self.width + x) as usize;
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }
}

/// Draws scenes into targets of one colour format.
pub struct Renderer {
    shaders: PipelineShaders,
    format: wgpu::TextureFormat,
    frame_layout: wgpu::BindGroupLayout,
    object_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    pipelines: HashMap<(Pipeline, Variant), wgpu::RenderPipeline>,
    meshes: HashMap<MeshKind, GpuMesh>,
    depth: Option<((u32, u32), wgpu::TextureView)>,
}

fn uniform_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

impl Renderer {
    /// A renderer for targets of `format`.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> Result<Self, Error> {
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("candela frame"),
            entries: &[uniform_entry(0), uniform_entry(1)],
        });
        let object_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("candela object"),
            entries: &[uniform_entry(0), uniform_entry(1), uniform_entry(2)],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("candela"),
            bind_group_layouts: &[Some(&frame_layout), Some(&object_layout)],
            immediate_size: 0,
        });
        Ok(Self {
            shaders: PipelineShaders::new()?,
            format,
            frame_layout,
            object_layout,
            pipeline_layout,
            pipelines: HashMap::new(),
            meshes: HashMap::new(),
            depth: None,
        })
    }

    /// How many render pipelines have been built (one per distinct variant drawn).
    pub fn pipelines_built(&self) -> usize {
        self.pipelines.len()
    }

    fn pipeline(&mut self, device: &wgpu::Device, object: &Object) -> Result<(), Error> {
        self.prepare(device, object.pipeline, object.variant)
    }

    /// Builds the render pipeline of `pipeline` for `variant` now rather than at its first draw
    /// (composed once, cached); a shader or pipeline error comes back as `Err`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        pipeline: Pipeline,
        variant: Variant,
    ) -> Result<(), Error> {
        let key = (pipeline, variant.canonical(pipeline));
        if self.pipelines.contains_key(&key) {
            return Ok(());
        }
        let composed = self.shaders.get(key.0, key.1)?;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&key.1.name(key.0)),
            source: wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(composed.module.clone())),
        });
        let lit = [
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x3,
                offset: 0,
                shader_location: 0,
            },
            wgpu::VertexAttribute {
                format: wgpu::VertexFormat::Float32x3,
                offset: 12,
                shader_location: 1,
            },
        ];
        let grid = [wgpu::VertexAttribute {
            format: wgpu::VertexFormat::Float32x2,
            offset: 0,
            shader_location: 0,
        }];
        let (stride, attributes): (u64, &[wgpu::VertexAttribute]) = match key.0 {
            Pipeline::Surface => (8, &grid),
            // The lamp reads the lit object's buffer and ignores the normals.
            Pipeline::Lamp => (24, &lit[..1]),
            _ => (24, &lit),
        };
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(&key.1.name(key.0)),
            layout: Some(&self.pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: stride,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes,
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(self.format.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(Error::Gpu(format!("pipeline {}: {e}", key.1.name(key.0))));
        }
        self.pipelines.insert(key, pipeline);
        Ok(())
    }

    fn mesh(&mut self, device: &wgpu::Device, kind: MeshKind) {
        if self.meshes.contains_key(&kind) {
            return;
        }
        let mesh = kind.build();
        let (vertices, indices, count): (&[u8], &[u32], usize) = match &mesh {
            Mesh::Lit { vertices, indices } => {
                (bytemuck::cast_slice(vertices), indices, vertices.len())
            }
            Mesh::Grid { points, indices } => (bytemuck::cast_slice(points), indices, points.len()),
        };
        let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("candela vertices"),
            contents: vertices,
            usage: wgpu::BufferUsages::VERTEX,
        });
        let index_buffer = (!indices.is_empty()).then(|| {
            let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("candela indices"),
                contents: bytemuck::cast_slice(indices),
                usage: wgpu::BufferUsages::INDEX,
            });
            (buffer, indices.len() as u32)
        });
        self.meshes.insert(
            kind,
            GpuMesh {
                vertices: vertex_buffer,
                indices: index_buffer,
                count: count as u32,
            },
        );
    }

    fn depth_view(&mut self, device: &wgpu::Device, size: (u32, u32)) -> wgpu::TextureView {
        if let Some((s, view)) = &self.depth
            && *s == size
        {
            return view.clone();
        }
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("candela depth"),
            size: wgpu::Extent3d {
                width: size.0,
                height: size.1,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let view = texture.create_view(&Default::default());
        self.depth = Some((size, view.clone()));
        view
    }

    /// Records a pass that clears `target` (of `size` pixels) and draws `scene` into it.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size: (u32, u32),
        scene: &Scene,
    ) -> Result<(), Error> {
        for object in &scene.objects {
            self.pipeline(device, object)?;
            self.mesh(device, object.mesh);
        }
        let aspect = size.0 as f32 / size.1.max(1) as f32;
        let buffer = |label: &str, bytes: &[u8]| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: bytes,
                usage: wgpu::BufferUsages::UNIFORM,
            })
        };
        let camera = buffer(
            "candela camera",
            bytemuck::bytes_of(&scene.camera.uniform(aspect)),
        );
        let light = buffer("candela light", bytemuck::bytes_of(&scene.light));
        let frame = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("candela frame"),
            layout: &self.frame_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: camera.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: light.as_entire_binding(),
                },
            ],
        });
        let wave = buffer(
            "candela wave",
            bytemuck::bytes_of(&Wave {
                phase: scene.phase.into(),
            }),
        );
        let objects: Vec<wgpu::BindGroup> = scene
            .objects
            .iter()
            .map(|o| {
                let material = buffer("candela material", bytemuck::bytes_of(&o.material));
                let model = buffer("candela model", bytemuck::bytes_of(&Model::new(o.model)));
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("candela object"),
                    layout: &self.object_layout,
                    entries: &[
                        wgpu::BindGroupEntry {
                            binding: 0,
                            resource: material.as_entire_binding(),
                        },
                        wgpu::BindGroupEntry {
                            binding: 1,
                            resource: model.as_entire_binding(),
                        },
                        wgpu::BindGroupEntry {
                            binding: 2,
                            resource: wave.as_entire_binding(),
                        },
                    ],
                })
            })
            .collect();
        let depth = self.depth_view(device, size);
        let [r, g, b, a] = scene.clear;
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("candela scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: target,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &depth,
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
        pass.set_bind_group(0, &frame, &[]);
        for (object, group) in scene.objects.iter().zip(&objects) {
            let key = (object.pipeline, object.variant.canonical(object.pipeline));
            let mesh = &self.meshes[&object.mesh];
            pass.set_pipeline(&self.pipelines[&key]);
            pass.set_bind_group(1, group, &[]);
            pass.set_vertex_buffer(0, mesh.vertices.slice(..));
            match &mesh.indices {
                Some((indices, count)) => {
                    pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
                    pass.draw_indexed(0..*count, 0, 0..1);
                }
                None => pass.draw(0..mesh.count, 0..1),
            }
        }
        Ok(())
    }
}

/// Renders `scene` offscreen at `width x height` and reads it back: the headless path of every
/// example, and what the render tests probe.
pub fn render(
    gpu: &Gpu,
    renderer: &mut Renderer,
    scene: &Scene,
    width: u32,
    height: u32,
) -> Result<Image, Error> {
    if width == 0 || height == 0 || width > 8192 || height > 8192 {
        return Err(Error::Input(format!(
            "cannot render {width} x {height}: each side must be 1 to 8192"
        )));
    }
    let device = gpu.device();
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("candela offscreen"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: OFFSCREEN_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    renderer.draw(device, &mut encoder, &view, (width, height), scene)?;
    let rgba = read_texture(gpu, &texture, encoder, Vec::new());
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(Error::Gpu(format!("rendering: {e}")));
    }
    Ok(Image {
        width,
        height,
        rgba: rgba?,
    })
}

/// Copies `texture` (RGBA8, `width x height`) into a new buffer and reads it back, rows top to
/// bottom without padding, after the work already submitted (and `commands`) are done.
pub fn read_texture(
    gpu: &Gpu,
    texture: &wgpu::Texture,
    mut encoder: wgpu::CommandEncoder,
    commands: Vec<wgpu::CommandBuffer>,
) -> Result<Vec<u8>, Error> {
    let (width, height) = (texture.width(), texture.height());
    let row = (4 * width).div_ceil(256) * 256;
    let readback = gpu.device().create_buffer(&wgpu::BufferDescriptor {
        label: Some("candela readback"),
        size: u64::from(row) * u64::from(height),
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    gpu.queue()
        .submit(commands.into_iter().chain([encoder.finish()]));
    read_rows(gpu, &readback, row, width, height)
}

fn read_rows(
    gpu: &Gpu,
    readback: &wgpu::Buffer,
    row: u32,
    width: u32,
    height: u32,
) -> Result<Vec<u8>, Error> {
    let data = gpu.read_buffer(readback, readback.size())?;
    let mut rgba = Vec::with_capacity((4 * width * height) as usize);
    for y in 0..height as usize {
        let start = y * row as usize;
        rgba.extend_from_slice(&data[start..start + 4 * width as usize]);
    }
    Ok(rgba)
}
