//! The light pipeline (`wgsl/pipelines/lights.wgsl`) inside the [`super::Renderer`]: objects lit
//! by a scene's light sources ([`super::lecture::Lighting::Sources`]).
//!
//! Group 0 holds the camera and the specialised lights (`candela::lights::Lights`, whose size
//! follows the scene's counts), group 1 the object's uniforms as for the lecture's pipelines, and
//! group 2 the dynamic list (`candela::light_list`) in a storage or a uniform buffer. The light
//! buffers live as long as the renderer, grow to the largest scene drawn, and a frame only writes
//! its bytes into them.

use std::collections::HashMap;

use super::lecture::{Object, Scene};
use candela::Error;
use candela::pipelines::PipelineShaders;
use candela::variant::{LightLayout, ListBuffer, Pipeline, Variant};

/// Which pipeline layout an object lit by light sources needs: the dynamic list's buffer type
/// decides its group 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Source {
    Specialised,
    Storage,
    Uniform,
}

impl Source {
    fn of(layout: LightLayout) -> Self {
        match layout {
            LightLayout::Specialised(_) => Source::Specialised,
            LightLayout::Dynamic(ListBuffer::Uniform { .. }) => Source::Uniform,
            // The storage list, and any layout to come (refused before it is drawn, in `write`).
            _ => Source::Storage,
        }
    }
}

/// A buffer that grows to what a frame needs, and the bind group that binds it whole.
struct Grown {
    buffer: wgpu::Buffer,
    group: wgpu::BindGroup,
}

/// The dynamic list's group 2 in one buffer type.
struct List {
    layout: wgpu::BindGroupLayout,
    bound: Grown,
}

/// The light pipeline's layouts, buffers and render pipelines.
pub(super) struct Sources {
    camera: wgpu::Buffer,
    frame_layout: wgpu::BindGroupLayout,
    lights: Grown,
    lists: HashMap<Source, List>,
    layouts: HashMap<Source, wgpu::PipelineLayout>,
    pipelines: HashMap<(Pipeline, Variant), wgpu::RenderPipeline>,
}

/// The smallest light buffer: the specialised uniform without lights is 16 bytes, the storage
/// list with its one unused light 112.
const MIN_BYTES: u64 = 256;

fn buffer(
    device: &wgpu::Device,
    label: &str,
    size: u64,
    usage: wgpu::BufferUsages,
) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn entry(binding: u32, ty: wgpu::BufferBindingType) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

fn bind(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    label: &str,
    buffers: &[&wgpu::Buffer],
) -> wgpu::BindGroup {
    candela::gpu::bind_buffers(device, layout, label, buffers)
}

impl Sources {
    /// Group 0's layout and a first, small specialised buffer beside `camera`.
    pub(super) fn new(device: &wgpu::Device, camera: &wgpu::Buffer) -> Self {
        let uniform = wgpu::BufferBindingType::Uniform;
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("candela lights frame"),
            entries: &[entry(0, uniform), entry(1, uniform)],
        });
        let lights = buffer(
            device,
            "candela lights",
            MIN_BYTES,
            wgpu::BufferUsages::UNIFORM,
        );
        let group = bind(
            device,
            &frame_layout,
            "candela lights frame",
            &[camera, &lights],
        );
        Self {
            camera: camera.clone(),
            frame_layout,
            lights: Grown {
                buffer: lights,
                group,
            },
            lists: HashMap::new(),
            layouts: HashMap::new(),
            pipelines: HashMap::new(),
        }
    }

    /// How many light pipelines have been built.
    pub(super) fn pipelines_built(&self) -> usize {
        self.pipelines.len()
    }

    /// The dynamic list's group for `source` (storage or uniform), made on first use: a device
    /// without storage buffers in fragment shaders gets an `Err` rather than a pipeline it
    /// cannot run.
    fn list(&mut self, device: &wgpu::Device, source: Source) -> Result<&mut List, Error> {
        match self.lists.entry(source) {
            std::collections::hash_map::Entry::Occupied(e) => Ok(e.into_mut()),
            std::collections::hash_map::Entry::Vacant(e) => Ok(e.insert(new_list(device, source)?)),
        }
    }

    /// Builds the light pipeline of `object` (composed once, cached); `object_layout` is group 1.
    pub(super) fn prepare(
        &mut self,
        device: &wgpu::Device,
        shaders: &mut PipelineShaders,
        object_layout: &wgpu::BindGroupLayout,
        format: wgpu::TextureFormat,
        object: &Object,
    ) -> Result<(), Error> {
        let key = (object.pipeline, object.drawn_variant());
        if self.pipelines.contains_key(&key) {
            return Ok(());
        }
        let composed = shaders.lights_with(key.0, key.1)?;
        let source = Source::of(key.1.lights);
        if source != Source::Specialised {
            self.list(device, source)?;
        }
        if !self.layouts.contains_key(&source) {
            let mut groups = vec![Some(&self.frame_layout), Some(object_layout)];
            if let Some(list) = self.lists.get(&source) {
                groups.push(Some(&list.layout));
            }
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("candela lights"),
                bind_group_layouts: &groups,
                immediate_size: 0,
            });
            self.layouts.insert(source, layout);
        }
        let pipeline = super::renderer::render_pipeline(
            device,
            &object.shader_name(),
            &self.layouts[&source],
            &composed,
            key.0,
            format,
        )?;
        self.pipelines.insert(key, pipeline);
        Ok(())
    }

    /// Writes the scene's light sources in each form its objects read them, growing a buffer
    /// (and rebinding it) where the frame needs more room. A scene without sources whose
    /// objects want them, a specialised shader composed for other counts than the scene has, or
    /// a list beyond the device's binding limits is an `Err` naming the object.
    pub(super) fn write(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
    ) -> Result<(), Error> {
        let mut written: Vec<LightLayout> = Vec::new();
        for (i, object) in scene.objects.iter().enumerate() {
            if !object.lit_by_sources() {
                continue;
            }
            let layout = object.drawn_variant().lights;
            if written.contains(&layout) {
                continue;
            }
            let name = || {
                format!(
                    "object {i} ({})",
                    object.label.as_deref().unwrap_or("unnamed")
                )
            };
            let sources = scene.sources.as_ref().ok_or_else(|| {
                Error::Input(format!(
                    "{} is lit by the scene's light sources, but the scene has none (Scene::sources)",
                    name()
                ))
            })?;
            let limits = device.limits();
            match layout {
                LightLayout::Specialised(counts) => {
                    if counts != sources.counts() {
                        return Err(Error::Input(format!(
                            "{}'s shader is composed for {counts}, but the scene has {}",
                            name(),
                            sources.counts()
                        )));
                    }
                    let bytes = sources.specialised().to_bytes();
                    let limit = limits.max_uniform_buffer_binding_size;
                    let fitted = fit(
                        device,
                        &mut self.lights,
                        bytes.len(),
                        limit,
                        wgpu::BufferUsages::UNIFORM,
                    )
                    .map_err(|room| {
                        too_big(&name(), &format!("{counts} specialised"), bytes.len(), room)
                    })?;
                    if fitted {
                        self.lights.group = bind(
                            device,
                            &self.frame_layout,
                            "candela lights frame",
                            &[&self.camera, &self.lights.buffer],
                        );
                    }
                    queue.write_buffer(&self.lights.buffer, 0, &bytes);
                }
                LightLayout::Dynamic(buffer_type) => {
                    let list = sources.list();
                    let (bytes, limit, usage) = match buffer_type {
                        ListBuffer::Storage => (
                            list.storage_bytes(),
                            limits.max_storage_buffer_binding_size,
                            wgpu::BufferUsages::STORAGE,
                        ),
                        ListBuffer::Uniform { capacity } => (
                            list.uniform_bytes(capacity)?,
                            limits.max_uniform_buffer_binding_size,
                            wgpu::BufferUsages::UNIFORM,
                        ),
                        _ => {
                            return Err(Error::Input(format!(
                                "{} uses a light list buffer this renderer does not draw \
                                 ({buffer_type:?})",
                                name()
                            )));
                        }
                    };
                    let entry = self.list(device, Source::of(layout))?;
                    let fitted = fit(device, &mut entry.bound, bytes.len(), limit, usage).map_err(
                        |room| {
                            too_big(
                                &name(),
                                &format!("a list of {} lights", list.lights.len()),
                                bytes.len(),
                                room,
                            )
                        },
                    )?;
                    if fitted {
                        entry.bound.group = bind(
                            device,
                            &entry.layout,
                            "candela light list",
                            &[&entry.bound.buffer],
                        );
                    }
                    queue.write_buffer(&entry.bound.buffer, 0, &bytes);
                }
                _ => {
                    return Err(Error::Input(format!(
                        "{} uses a light layout this renderer does not draw ({layout:?})",
                        name()
                    )));
                }
            }
            written.push(layout);
        }
        Ok(())
    }

    /// Sets `object`'s light pipeline and its groups 0 and 2 (group 1 is the object's own).
    pub(super) fn set(&self, pass: &mut wgpu::RenderPass<'_>, object: &Object) {
        let variant = object.drawn_variant();
        pass.set_pipeline(&self.pipelines[&(object.pipeline, variant)]);
        pass.set_bind_group(0, &self.lights.group, &[]);
        let source = Source::of(variant.lights);
        if source != Source::Specialised
            && let Some(list) = self.lists.get(&source)
        {
            pass.set_bind_group(2, &list.bound.group, &[]);
        }
    }
}

/// The dynamic list's group in `source`'s buffer type, with a first, small buffer.
fn new_list(device: &wgpu::Device, source: Source) -> Result<List, Error> {
    let (ty, usage) = match source {
        Source::Uniform => (
            wgpu::BufferBindingType::Uniform,
            wgpu::BufferUsages::UNIFORM,
        ),
        _ => {
            if device.limits().max_storage_buffers_per_shader_stage == 0 {
                return Err(Error::Gpu(
                    "this device has no storage buffers in fragment shaders: draw the \
                         light list from a uniform buffer (ListBuffer::Uniform)"
                        .into(),
                ));
            }
            (
                wgpu::BufferBindingType::Storage { read_only: true },
                wgpu::BufferUsages::STORAGE,
            )
        }
    };
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("candela light list"),
        entries: &[entry(0, ty)],
    });
    let list = buffer(device, "candela light list", MIN_BYTES, usage);
    let group = bind(device, &layout, "candela light list", &[&list]);
    Ok(List {
        layout,
        bound: Grown {
            buffer: list,
            group,
        },
    })
}

/// Makes `grown`'s buffer hold `needed` bytes, doubling it where it must grow but never past
/// `limit` (bound whole, the buffer is the binding); returns whether it was replaced, or the
/// room there is.
fn fit(
    device: &wgpu::Device,
    grown: &mut Grown,
    needed: usize,
    limit: u64,
    usage: wgpu::BufferUsages,
) -> Result<bool, u64> {
    let needed = needed as u64;
    if needed > limit {
        return Err(limit);
    }
    if needed <= grown.buffer.size() {
        return Ok(false);
    }
    let size = needed.next_power_of_two().min(limit);
    grown.buffer = buffer(device, "candela lights", size, usage);
    Ok(true)
}

fn too_big(object: &str, what: &str, bytes: usize, room: u64) -> Error {
    Error::Input(format!(
        "{object}: {what} lights take {bytes} bytes, beyond this device's binding limit of {room}: \
         use the dynamic list in a storage buffer (ListBuffer::Storage)"
    ))
}
