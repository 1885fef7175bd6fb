//! A small wgpu harness that runs a WGSL function on the GPU once per input element, so that
//! candela's modules, and your own, can be compared with an f64 reference.
//!
//! ```no_run
//! use candela::gpu::{ArgType, Call, Gpu};
//! let gpu = Gpu::new()?;
//! let call = Call::new("candela::diffuse::lambert", [ArgType::Vec3, ArgType::Vec3], ArgType::F32);
//! let kernel = gpu.kernel(&call)?;
//! // one element: n = (0, 0, 1), l = (0, 0.6, 0.8)
//! let out = kernel.run(&gpu, &[0.0, 0.0, 1.0, 0.0, 0.6, 0.8])?;
//! assert!((out[0] - 0.8).abs() < 1e-6);
//! # Ok::<(), candela::Error>(())
//! ```

mod arg_type;
mod device;
mod kernel;

pub use arg_type::ArgType;
pub use device::Gpu;
pub use kernel::{Binding, Call, Composer, Kernel};

/// Invocations per workgroup of every compute kernel candela builds (`@workgroup_size(64)`); a
/// kernel of your own that declares the same size can be dispatched with [`dispatch_size`].
pub const WORKGROUP: u32 = 64;
/// The most workgroups WebGPU allows in one dimension of a dispatch.
pub const MAX_GROUPS_PER_DIM: u32 = 65_535;

/// Workgroups in x and y that cover `invocations` (at least one) of a kernel with
/// `@workgroup_size(64)` ([`WORKGROUP`]): a 2-D dispatch past 65535 workgroups. A kernel finds its
/// element as `id.x + id.y * x * WORKGROUP` and skips the ids past the end.
///
/// ```
/// use candela::gpu::{MAX_GROUPS_PER_DIM, WORKGROUP, dispatch_size};
/// assert_eq!(dispatch_size(0), (1, 1));
/// assert_eq!(dispatch_size(WORKGROUP + 1), (2, 1));
/// assert_eq!(dispatch_size(WORKGROUP * (MAX_GROUPS_PER_DIM + 1)), (MAX_GROUPS_PER_DIM, 2));
/// ```
pub fn dispatch_size(invocations: u32) -> (u32, u32) {
    let groups = invocations.div_ceil(WORKGROUP).max(1);
    let x = groups.min(MAX_GROUPS_PER_DIM);
    (x, groups.div_ceil(x))
}

/// A bind group of `layout` with `buffers` bound whole at bindings 0, 1, 2, ..., as candela's
/// kernels and renderers bind their uniforms and storage buffers.
pub fn bind_buffers(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    label: &str,
    buffers: &[&wgpu::Buffer],
) -> wgpu::BindGroup {
    let entries: Vec<wgpu::BindGroupEntry<'_>> = buffers
        .iter()
        .zip(0..)
        .map(|(buffer, binding)| wgpu::BindGroupEntry {
            binding,
            resource: buffer.as_entire_binding(),
        })
        .collect();
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(label),
        layout,
        entries: &entries,
    })
}
