//! The waves scene's frame time as its grid grows, Gouraud against Phong shading.

use std::time::Instant;

use indicatif::ProgressBar;

use super::Config;
use super::stats::Spread;
use candela::Error;
use candela::gpu::Gpu;
use candela::variant::Shading;
use candela_render::{Renderer, lecture};

/// Frame times of one grid size, in seconds: the wall clock from recording the frame to the GPU
/// being idle, the median over interleaved rounds.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameTime {
    /// Vertices per side of the grid.
    pub grid: u32,
    /// Triangles drawn for the surface.
    pub triangles: u64,
    /// Per-fragment lighting (Phong shading).
    pub per_fragment: Spread,
    /// Per-vertex lighting (Gouraud shading).
    pub per_vertex: Spread,
}

/// Renders the waves at each of `config.grids`, both ways, `config.rounds` times each.
pub(crate) fn measure(
    gpu: &Gpu,
    config: &Config,
    progress: &ProgressBar,
) -> Result<Vec<FrameTime>, Error> {
    let device = gpu.device();
    let size = config.frame_size.clamp(1, 8192);
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("candela bench frame"),
        size: wgpu::Extent3d {
            width: size,
            height: size,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: candela_render::OFFSCREEN_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    let view = texture.create_view(&Default::default());
    let mut renderer = Renderer::new(device, candela_render::OFFSCREEN_FORMAT)?;
    let mut out = Vec::new();
    for &grid in &config.grids {
        let grid = grid.max(2);
        let scenes = [Shading::PerFragment, Shading::PerVertex]
            .map(|shading| lecture::waves(1000.0, grid, shading));
        let mut frame = |scene: &lecture::Scene| -> Result<f64, Error> {
            let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
            let start = Instant::now();
            let mut encoder = device.create_command_encoder(&Default::default());
            renderer.draw(
                device,
                gpu.queue(),
                &mut encoder,
                &view,
                (size, size),
                scene,
            )?;
            gpu.queue().submit([encoder.finish()]);
            device
                .poll(wgpu::PollType::wait_indefinitely())
                .map_err(|e| Error::Gpu(format!("waiting for a frame: {e}")))?;
            let t = start.elapsed().as_secs_f64();
            if let Some(e) = pollster::block_on(scope.pop()) {
                return Err(Error::Gpu(format!("rendering the waves: {e}")));
            }
            Ok(t)
        };
        // The first frame of each builds its pipeline and uploads the grid.
        for scene in &scenes {
            frame(scene)?;
        }
        let mut times = [Vec::new(), Vec::new()];
        for round in 0..config.rounds {
            for k in [round % 2, 1 - round % 2] {
                times[k].push(frame(&scenes[k])?);
                progress.inc(1);
            }
        }
        let cells = u64::from(grid - 1);
        out.push(FrameTime {
            grid,
            triangles: 2 * cells * cells,
            per_fragment: Spread::of(&times[0]),
            per_vertex: Spread::of(&times[1]),
        });
    }
    Ok(out)
}
