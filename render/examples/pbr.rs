//! Physically based shading: LearnOpenGL's grid of red spheres, metallic from bottom (0) to top
//! (1) and roughness from left (0.05) to right (1), under four white point lights that fall off
//! with the inverse square, shaded by `candela::pbr_lights` (Burley's diffuse, GGX, the
//! height-correlated Smith visibility, Schlick's Fresnel) in linear light and written through
//! Khronos PBR Neutral to an sRGB target. A second view puts the same sphere under the
//! lecture's Phong model and under physically based shading side by side.
//!
//! The rough spheres' specular lobe is compensated for multiple scattering (Filament's and
//! Bevy's default), so the rough metals keep their brightness.
//!
//! Keys: `c` switches the grid and the comparison; `l` the dynamic light list and the
//! specialised lights; `m` the compensation; `+` and `-` double and halve the lights' power.
//! `cargo run --release --example pbr [-- --screenshot PATH]`

mod common;

use candela_render::lecture::Scene;
use candela_render::light_scenes::{self, PbrSpheres};

struct Pbr(PbrSpheres);

impl common::Example for Pbr {
    fn title(&self) -> &'static str {
        "pbr: metallic by roughness, and Phong beside PBR"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        light_scenes::pbr_spheres(&self.0).map_err(|e| e.to_string())
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.checkbox(&mut self.0.compare, "Phong beside PBR (c)");
        ui.checkbox(&mut self.0.dynamic, "dynamic light list (l)");
        ui.checkbox(
            &mut self.0.multiscatter,
            "multiple-scattering compensation (m)",
        );
        ui.add(
            egui::Slider::new(&mut self.0.power, 10.0..=3000.0)
                .logarithmic(true)
                .text("light power"),
        );
        ui.label(if self.0.compare {
            "left: Phong (clipped); right: PBR (tone mapped)"
        } else {
            "metallic: bottom 0 to top 1; roughness: left 0.05 to right 1"
        });
    }

    fn key(&mut self, key: &str) -> bool {
        match key {
            "c" => self.0.compare = !self.0.compare,
            "l" => self.0.dynamic = !self.0.dynamic,
            "m" => self.0.multiscatter = !self.0.multiscatter,
            "+" | "=" => self.0.power = (self.0.power * 2.0).min(3000.0),
            "-" => self.0.power = (self.0.power / 2.0).max(10.0),
            _ => return false,
        }
        true
    }

    fn keys(&self) -> &'static str {
        "c: grid or comparison; l: dynamic list or specialised; m: compensation; +/-: power"
    }
}

fn main() {
    common::run(Pbr(PbrSpheres::default()));
}
