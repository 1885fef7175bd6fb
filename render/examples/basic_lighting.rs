//! Basic Lighting: ambient, diffuse and specular on the coral cube, one at a time or together,
//! with the shininess (2 to 256) and the ambient and specular strengths adjustable.
//!
//! Keys: `a`, `d`, `s` toggle the terms; `1` to `7` pick shininess 2, 4, 16, 32, 64, 128, 256.
//! `cargo run --release --example basic_lighting [-- --screenshot PATH]`

mod common;

use candela_render::lecture::{self, BasicLighting, Scene};

struct Basic(BasicLighting);

impl common::Example for Basic {
    fn title(&self) -> &'static str {
        "basic_lighting: ambient + diffuse + specular"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        Ok(lecture::basic_lighting(&self.0))
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        let p = &mut self.0;
        ui.checkbox(&mut p.ambient, "ambient (a)");
        ui.checkbox(&mut p.diffuse, "diffuse (d)");
        ui.checkbox(&mut p.specular, "specular (s)");
        // Each caption on its own line: the lecture's names are longer than a slider leaves room for.
        ui.label("shininess");
        ui.add(egui::Slider::new(&mut p.shininess, 2.0..=256.0).logarithmic(true));
        ui.label("ambientStrength");
        ui.add(egui::Slider::new(&mut p.ambient_strength, 0.0..=1.0));
        ui.label("specularStrength");
        ui.add(egui::Slider::new(&mut p.specular_strength, 0.0..=1.0));
    }

    fn key(&mut self, key: &str) -> bool {
        let p = &mut self.0;
        match key {
            "a" => p.ambient = !p.ambient,
            "d" => p.diffuse = !p.diffuse,
            "s" => p.specular = !p.specular,
            k => match k.parse::<usize>() {
                Ok(i @ 1..=7) => p.shininess = [2.0, 4.0, 16.0, 32.0, 64.0, 128.0, 256.0][i - 1],
                _ => return false,
            },
        }
        true
    }

    fn keys(&self) -> &'static str {
        "a, d, s: terms; 1-7: shininess 2 ... 256"
    }
}

fn main() {
    common::run(Basic(BasicLighting::default()));
}
