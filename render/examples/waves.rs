//! Animated Waves: the parametric surface (x, y, cos(2r + 2t)) on a grid (100 x 100 over
//! [-5, 5]^2 by default, two triangles a cell), its normals analytic, animated.
//!
//! Keys: `g` switches Gouraud and Phong shading; `+` and `-` double and halve the grid (2 to 1024).
//! `cargo run --release --example waves [-- --screenshot PATH --time SECONDS]`

mod common;

use candela::variant::Shading;
use candela_render::lecture::{self, Scene};

struct Waves {
    grid: u32,
    gouraud: bool,
}

impl common::Example for Waves {
    fn title(&self) -> &'static str {
        "waves: the animated ripple"
    }

    fn scene(&self, time: f64) -> Result<Scene, String> {
        let shading = if self.gouraud {
            Shading::PerVertex
        } else {
            Shading::PerFragment
        };
        Ok(lecture::waves(time, self.grid, shading))
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.add(
            egui::Slider::new(&mut self.grid, 2..=1024)
                .logarithmic(true)
                .text("grid"),
        );
        ui.checkbox(&mut self.gouraud, "Gouraud shading (g)");
        ui.label(format!(
            "{} triangles",
            2 * (self.grid - 1) * (self.grid - 1)
        ));
    }

    fn key(&mut self, key: &str) -> bool {
        match key {
            "g" => self.gouraud = !self.gouraud,
            "+" | "=" => self.grid = (self.grid * 2).min(1024),
            "-" => self.grid = (self.grid / 2).max(2),
            _ => return false,
        }
        true
    }

    fn keys(&self) -> &'static str {
        "g: Gouraud/Phong; +/-: grid size"
    }

    fn animated(&self) -> bool {
        true
    }
}

fn main() {
    common::run(Waves {
        grid: 100,
        gouraud: false,
    });
}
