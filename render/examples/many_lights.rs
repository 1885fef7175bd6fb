//! Many Lights: dozens of coloured point lights (32 by default, up to 512) moving over the
//! lecture's animated ripple, each marked by a small lamp, lit through the dynamic light list
//! (`candela::light_list`, one shader for any count) or the specialised lights
//! (`candela::lights`, recomposed for each count).
//!
//! Keys: `l` switches the dynamic list and the specialised lights; `+` and `-` double and halve
//! the number of lights.
//! `cargo run --release --example many_lights [-- --screenshot PATH --time SECONDS]`

mod common;

use candela_render::lecture::Scene;
use candela_render::light_scenes::{self, MAX_MANY_LIGHTS};

struct ManyLights {
    count: u32,
    dynamic: bool,
}

impl common::Example for ManyLights {
    fn title(&self) -> &'static str {
        "many_lights: moving point lights over the ripple"
    }

    fn scene(&self, time: f64) -> Result<Scene, String> {
        light_scenes::many_lights(time, self.count, self.dynamic).map_err(|e| e.to_string())
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.add(
            egui::Slider::new(&mut self.count, 1..=MAX_MANY_LIGHTS)
                .logarithmic(true)
                .text("lights"),
        );
        ui.checkbox(&mut self.dynamic, "dynamic light list (l)");
        ui.label(if self.dynamic {
            "one shader for any count"
        } else {
            "a shader composed for this count"
        });
    }

    fn key(&mut self, key: &str) -> bool {
        match key {
            "l" => self.dynamic = !self.dynamic,
            "+" | "=" => self.count = (self.count * 2).min(MAX_MANY_LIGHTS),
            "-" => self.count = (self.count / 2).max(1),
            _ => return false,
        }
        true
    }

    fn keys(&self) -> &'static str {
        "l: dynamic list or specialised; +/-: lights"
    }

    fn animated(&self) -> bool {
        true
    }
}

fn main() {
    common::run(ManyLights {
        count: 32,
        dynamic: true,
    });
}
