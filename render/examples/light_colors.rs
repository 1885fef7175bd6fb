//! Different Light Colors: the light's colour changes with time, (sin 2t, sin 0.7t, sin 1.3t),
//! diffuse 0.5 of it and ambient 0.2 of that; the lamp stays white.
//!
//! `cargo run --release --example light_colors [-- --screenshot PATH --time SECONDS]`

mod common;

use candela_render::lecture::{self, Scene};

struct LightColors;

impl common::Example for LightColors {
    fn title(&self) -> &'static str {
        "light_colors: a light that changes colour"
    }

    fn scene(&self, time: f64) -> Result<Scene, String> {
        Ok(lecture::light_colors(time))
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.label("lightColor = (sin 2t, sin 0.7t, sin 1.3t)");
        ui.label("diffuse = 0.5 lightColor, ambient = 0.2 diffuse");
    }

    fn animated(&self) -> bool {
        true
    }
}

fn main() {
    common::run(LightColors);
}
