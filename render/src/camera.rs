//! An orbit camera: it circles a target at a distance, dragged to rotate, scrolled to zoom.

use glam::{Mat4, Vec3};

/// The aspect ratio the lecture's scenes are framed for (4:3): narrower viewports widen the
/// vertical field of view so that the horizontal one stays.
pub const FRAMED_ASPECT: f32 = 4.0 / 3.0;

/// Yaw and pitch around `target` at `distance`, with a vertical field of view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// The point looked at.
    pub target: Vec3,
    /// Distance from the target.
    pub distance: f32,
    /// Rotation about the world y axis, radians (0 looks down -z).
    pub yaw: f32,
    /// Elevation, radians (positive looks down on the target).
    pub pitch: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl OrbitCamera {
    /// A camera at `eye` looking at `target`.
    pub fn looking_at(eye: Vec3, target: Vec3) -> Self {
        let d = eye - target;
        let distance = d.length().max(1e-3);
        Self {
            target,
            distance,
            yaw: d.x.atan2(d.z),
            pitch: (d.y / distance).clamp(-1.0, 1.0).asin(),
            fov_y: 45f32.to_radians(),
        }
    }

    /// The camera's world-space position.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * Vec3::new(sy * cp, sp, cy * cp)
    }

    /// The view matrix (right-handed, y up).
    pub fn view(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y)
    }

    /// The projection for a viewport of this aspect ratio (WebGPU's depth range [0, 1]).
    ///
    /// `fov_y` holds from [`FRAMED_ASPECT`] (4:3) up; a narrower viewport (a window beside a side
    /// panel, a portrait window) keeps the horizontal field of view of a 4:3 one instead,
    /// `tan(fov_y' / 2) = tan(fov_y / 2) (4/3) / aspect`, so a scene framed for 4:3 stays whole.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let aspect = aspect.max(1e-3);
        let fov_y = if aspect < FRAMED_ASPECT {
            2.0 * ((self.fov_y * 0.5).tan() * FRAMED_ASPECT / aspect).atan()
        } else {
            self.fov_y
        };
        glam::camera::rh::proj::directx::perspective(fov_y, aspect, 0.1, 100.0)
    }

    /// Turns the camera by a mouse drag of (dx, dy) pixels.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * 0.01;
        self.pitch = (self.pitch + dy * 0.01).clamp(-1.5, 1.5);
    }

    /// Zooms by `steps` wheel notches (positive moves closer).
    pub fn zoom(&mut self, steps: f32) {
        self.distance = (self.distance * 0.9f32.powf(steps)).clamp(0.2, 80.0);
    }

    /// The uniform for a viewport of this aspect ratio.
    pub fn uniform(&self, aspect: f32) -> candela::layout::Camera {
        candela::layout::Camera::new(self.view(), self.projection(aspect), self.eye())
    }
}
