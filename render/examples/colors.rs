//! A Lighting Scene: the coral cube in white light and the lamp, each with its own shader.
//!
//! `cargo run --release --example colors`, or with `--screenshot colors.png` for a PNG.

mod common;

use candela_render::lecture::{self, Scene};

struct Colors;

impl common::Example for Colors {
    fn title(&self) -> &'static str {
        "colors: the coral cube and the lamp"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        Ok(lecture::colors())
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.label("lightColor * objectColor = (1, 0.5, 0.31)");
    }
}

fn main() {
    common::run(Colors);
}
