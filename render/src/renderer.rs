//! Draws [`Scene`]s with the pipeline shaders: one render pipeline per (pipeline, variant), one
//! GPU copy per mesh, into a window's surface or an offscreen texture read back as RGBA8. Objects
//! lit by the scene's light sources go through the light pipeline ([`super::sources`]).
//!
//! The uniform buffers and their bind groups live as long as the renderer: the frame's (camera,
//! light, wave) from the start, one slot per object drawn at once, added when a scene has more
//! objects than any before it. A frame only writes the new bytes into them.

use std::collections::HashMap;

use wgpu::util::DeviceExt;

use super::lecture::{MeshKind, Object, Scene};
use super::mesh::Mesh;
use super::sources::Sources;
use candela::layout::{Camera, Model, Wave};
use candela::pipelines::PipelineShaders;
use candela::variant::{Pipeline, Variant};
use candela::{Composed, Error, gpu::Gpu, reference};

/// The depth buffer's format.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The offscreen target's format: 8-bit sRGB, as a window's surface usually is. The renderer
/// draws the same pixel values into any 8-bit target, sRGB or not: the lecture's colours as they
/// are, the physically based radiance tone-mapped and sRGB-encoded.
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

/// The uniforms every object shares: group 0 (camera, light) and the wave, which each object's
/// group 1 binds too.
struct FrameUniforms {
    camera: wgpu::Buffer,
    light: wgpu::Buffer,
    wave: wgpu::Buffer,
    group: wgpu::BindGroup,
}

/// One object's uniforms (group 1): its material and model, and the shared wave.
struct ObjectUniforms {
    material: wgpu::Buffer,
    model: wgpu::Buffer,
    group: wgpu::BindGroup,
}

/// Draws scenes into targets of one colour format.
pub struct Renderer {
    shaders: PipelineShaders,
    format: wgpu::TextureFormat,
    object_layout: wgpu::BindGroupLayout,
    pipeline_layout: wgpu::PipelineLayout,
    pipelines: HashMap<(Pipeline, Variant), wgpu::RenderPipeline>,
    meshes: HashMap<MeshKind, GpuMesh>,
    depth: Option<((u32, u32), wgpu::TextureView)>,
    frame: FrameUniforms,
    objects: Vec<ObjectUniforms>,
    sources: Sources,
}

/// A rectangle of a render target in pixels, where a scene is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Viewport {
    /// Left edge, pixels from the target's left.
    pub x: u32,
    /// Top edge, pixels from the target's top.
    pub y: u32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

impl Viewport {
    /// The whole of a `size` target.
    pub fn whole(size: (u32, u32)) -> Self {
        Self {
            x: 0,
            y: 0,
            width: size.0.max(1),
            height: size.1.max(1),
        }
    }

    /// The part of this rectangle inside a `size` target, at least one pixel: a viewport that
    /// would reach past the target (a window resized under it) is cut to fit.
    pub fn within(self, size: (u32, u32)) -> Self {
        let x = self.x.min(size.0.saturating_sub(1));
        let y = self.y.min(size.1.saturating_sub(1));
        Self {
            x,
            y,
            width: self.width.min(size.0.saturating_sub(x)).max(1),
            height: self.height.min(size.1.saturating_sub(y)).max(1),
        }
    }
}

/// A uniform buffer of `T`'s size as WGSL lays it out, that frames write into.
fn uniform_buffer<T: candela::layout::WgslLayout>(
    device: &wgpu::Device,
    label: &str,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: T::SIZE as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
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
        let camera = uniform_buffer::<Camera>(device, "candela camera");
        let light = uniform_buffer::<candela::Light>(device, "candela light");
        let wave = uniform_buffer::<Wave>(device, "candela wave");
        let group =
            candela::gpu::bind_buffers(device, &frame_layout, "candela frame", &[&camera, &light]);
        let sources = Sources::new(device, &camera);
        Ok(Self {
            shaders: PipelineShaders::for_target(format.is_srgb())?,
            format,
            object_layout,
            pipeline_layout,
            pipelines: HashMap::new(),
            meshes: HashMap::new(),
            depth: None,
            frame: FrameUniforms {
                camera,
                light,
                wave,
                group,
            },
            objects: Vec::new(),
            sources,
        })
    }

    /// The format of the targets it draws into.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// How many render pipelines have been built (one per distinct variant drawn, light
    /// pipelines included).
    pub fn pipelines_built(&self) -> usize {
        self.pipelines.len() + self.sources.pipelines_built()
    }

    fn pipeline(&mut self, device: &wgpu::Device, object: &Object) -> Result<(), Error> {
        if object.lit_by_sources() {
            let (shaders, layout) = (&mut self.shaders, &self.object_layout);
            return self
                .sources
                .prepare(device, shaders, layout, self.format, object);
        }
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
        let name = key.1.name(key.0);
        let pipeline = render_pipeline(
            device,
            &name,
            &self.pipeline_layout,
            &composed,
            key.0,
            self.format,
        )?;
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

    /// Records a pass that clears `target` (of `size` pixels) and draws `scene` into all of it:
    /// [`Renderer::draw_in`] the whole target. Submit `encoder` before drawing again with this
    /// renderer: each draw rewrites its uniform buffers.
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size: (u32, u32),
        scene: &Scene,
    ) -> Result<(), Error> {
        let whole = Viewport::whole(size);
        self.draw_in(device, queue, encoder, target, size, whole, scene)
    }

    /// Records a pass that clears `target` (of `size` pixels) and draws `scene` into `viewport`,
    /// with the projection's aspect ratio that of the viewport: a scene beside a side panel. The
    /// pixels inside are those of a [`render`] of the viewport's size. Submit `encoder` before
    /// drawing again with this renderer.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_in(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size: (u32, u32),
        viewport: Viewport,
        scene: &Scene,
    ) -> Result<(), Error> {
        let viewport = viewport.within(size);
        for object in &scene.objects {
            self.pipeline(device, object)?;
            self.mesh(device, object.mesh);
        }
        // One material buffer serves both kinds of material.
        const _: () = assert!(candela::layout::PbrMaterial::SIZE == candela::Material::SIZE);
        while self.objects.len() < scene.objects.len() {
            let material = uniform_buffer::<candela::Material>(device, "candela material");
            let model = uniform_buffer::<Model>(device, "candela model");
            let group = candela::gpu::bind_buffers(
                device,
                &self.object_layout,
                "candela object",
                &[&material, &model, &self.frame.wave],
            );
            self.objects.push(ObjectUniforms {
                material,
                model,
                group,
            });
        }
        let aspect = viewport.width as f32 / viewport.height as f32;
        let frame = &self.frame;
        let camera = scene.camera.uniform(aspect);
        queue.write_buffer(&frame.camera, 0, &camera.to_bytes());
        queue.write_buffer(&frame.light, 0, &scene.light.to_bytes());
        let wave = Wave { phase: scene.phase };
        queue.write_buffer(&frame.wave, 0, &wave.to_bytes());
        self.sources.write(device, queue, scene)?;
        for (object, slot) in scene.objects.iter().zip(&self.objects) {
            let material = match &object.pbr {
                Some(pbr) if object.lit_by_sources() => pbr.to_bytes(),
                _ => object.material.to_bytes(),
            };
            queue.write_buffer(&slot.material, 0, &material);
            let model = Model::new(object.model);
            queue.write_buffer(&slot.model, 0, &model.to_bytes());
        }
        let depth = self.depth_view(device, size);
        // The clear colour is the pixel's value, as the lecture's colours are: a target that
        // encodes sRGB is cleared with the linear value its encode turns into it.
        let [r, g, b, a] = scene.clear;
        let [r, g, b] = if self.format.is_srgb() {
            reference::srgb_to_linear(glam::DVec3::new(r, g, b)).to_array()
        } else {
            [r, g, b]
        };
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
        let (x, y, w, h) = (viewport.x, viewport.y, viewport.width, viewport.height);
        pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
        pass.set_scissor_rect(x, y, w, h);
        for (object, slot) in scene.objects.iter().zip(&self.objects) {
            let mesh = &self.meshes[&object.mesh];
            if object.lit_by_sources() {
                self.sources.set(&mut pass, object);
            } else {
                let key = (object.pipeline, object.variant.canonical(object.pipeline));
                pass.set_pipeline(&self.pipelines[&key]);
                pass.set_bind_group(0, &self.frame.group, &[]);
            }
            pass.set_bind_group(1, &slot.group, &[]);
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

/// A render pipeline of `composed` for `geometry`'s vertex buffer (the surface's grid points,
/// or positions and normals, of which the lamp reads only the positions), drawing into `format`
/// with depth; a shader or pipeline the device refuses comes back as `Err` naming `label`.
pub(super) fn render_pipeline(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::PipelineLayout,
    composed: &Composed,
    geometry: Pipeline,
    format: wgpu::TextureFormat,
) -> Result<wgpu::RenderPipeline, Error> {
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(label),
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
    let (stride, attributes): (u64, &[wgpu::VertexAttribute]) = match geometry {
        Pipeline::Surface => (8, &grid),
        // The lamp reads the lit object's buffer and ignores the normals.
        Pipeline::Lamp => (24, &lit[..1]),
        _ => (24, &lit),
    };
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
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
            targets: &[Some(format.into())],
        }),
        multiview_mask: None,
        cache: None,
    });
    if let Some(e) = pollster::block_on(scope.pop()) {
        return Err(Error::Gpu(format!("pipeline {label}: {e}")));
    }
    Ok(pipeline)
}

/// Renders `scene` offscreen at `width x height` into a target of the renderer's format (an
/// RGBA8 or BGRA8 one, whose bytes come back in its own order) and reads it back: the headless
/// path of every example, and what the render tests probe.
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
        format: renderer.format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    renderer.draw(
        device,
        gpu.queue(),
        &mut encoder,
        &view,
        (width, height),
        scene,
    )?;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lecture;

    /// The uniforms persist between frames, so a frame must not see its predecessor's: a
    /// renderer that drew a bigger scene in between draws the same pixels as a fresh one, and
    /// keeps one slot per object of the biggest scene it drew, however many frames.
    #[test]
    fn a_reused_renderer_draws_what_a_fresh_one_draws() {
        let gpu = Gpu::shared().unwrap();
        let (w, h) = (96, 72);
        let fresh = |scene: &Scene| {
            let mut renderer = Renderer::new(gpu.device(), OFFSCREEN_FORMAT).unwrap();
            render(gpu, &mut renderer, scene, w, h).unwrap()
        };
        let (small, big) = (lecture::colors(), lecture::materials(false));
        assert!(small.objects.len() < big.objects.len());
        let (want_small, want_big) = (fresh(&small), fresh(&big));
        assert_ne!(want_small, want_big);
        let mut renderer = Renderer::new(gpu.device(), OFFSCREEN_FORMAT).unwrap();
        let mut most = 0;
        for scene in [&small, &big, &small, &big, &small] {
            most = most.max(scene.objects.len());
            let image = render(gpu, &mut renderer, scene, w, h).unwrap();
            let want = if scene.objects.len() == small.objects.len() {
                &want_small
            } else {
                &want_big
            };
            assert!(&image == want, "a reused renderer drew a different image");
            assert_eq!(renderer.objects.len(), most);
        }
    }
}
