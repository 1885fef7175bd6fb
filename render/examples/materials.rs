//! The material table: all 24 materials at once, each labelled with its name.
//!
//! Key: `b` switches between Blinn-Phong (the table's exponents are OpenGL's) and Phong.
//! `cargo run --release --example materials [-- --screenshot PATH]`

mod common;

use candela_render::lecture::{self, Scene};

struct Materials {
    blinn: bool,
}

impl common::Example for Materials {
    fn title(&self) -> &'static str {
        "materials: the 24 of the table"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        Ok(lecture::materials(self.blinn))
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.checkbox(&mut self.blinn, "Blinn-Phong (b)");
        ui.label("shininess: the table's value x 128");
    }

    fn key(&mut self, key: &str) -> bool {
        if key == "b" {
            self.blinn = !self.blinn;
            return true;
        }
        false
    }

    fn keys(&self) -> &'static str {
        "b: Blinn-Phong or Phong"
    }
}

fn main() {
    common::run(Materials { blinn: true });
}
