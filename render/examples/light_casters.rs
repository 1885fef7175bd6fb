//! Light Casters: ten cubes under a directional, a point and a spot light, each switchable and
//! adjustable (the sun's direction; the point and spot light's falloff, the lecture's
//! `1 / (Kc + Kl d + Kq d^2)` or the inverse square with a range; the spotlight's cones), lit by
//! the specialised lights (`candela::lights`, recomposed for the lights that are on) or the
//! dynamic list (`candela::light_list`).
//!
//! Keys: `1`, `2`, `3` switch the directional, point and spot light; `l` the dynamic list.
//! `cargo run --release --example light_casters [-- --screenshot PATH]`

mod common;

use candela::lights::Falloff;
use candela_render::lecture::Scene;
use candela_render::light_scenes::{self, CASTERS_FALLOFF, LightCasters};

struct Casters {
    /// The parameters drawn: always a scene that builds.
    p: LightCasters,
    /// Why the last change in the panel was refused, if it was.
    refused: Option<String>,
}

/// The panel's controls of a point or spot light's falloff.
fn falloff(ui: &mut egui::Ui, id: &str, f: &mut Falloff, power: &mut f32) {
    let mut physical = f.range.is_some();
    ui.horizontal(|ui| {
        ui.radio_value(&mut physical, false, "1/(Kc+Kl d+Kq d²)");
        ui.radio_value(&mut physical, true, "1/d², range");
    });
    if physical != f.range.is_some() {
        // Each form starts from values that light the scene about as brightly.
        (*f, *power) = if physical {
            (
                Falloff {
                    constant: 0.0,
                    linear: 0.0,
                    quadratic: 1.0,
                    range: Some(12.0),
                },
                6.0,
            )
        } else {
            (CASTERS_FALLOFF, 1.0)
        };
    }
    egui::Grid::new(id).num_columns(2).show(ui, |ui| {
        if let Some(range) = f.range.as_mut() {
            ui.label("range");
            ui.add(egui::Slider::new(range, 0.5..=50.0).logarithmic(true));
            ui.end_row();
        } else {
            for (name, k, max) in [
                ("Kc", &mut f.constant, 2.0),
                ("Kl", &mut f.linear, 1.0),
                ("Kq", &mut f.quadratic, 2.0),
            ] {
                ui.label(name);
                ui.add(egui::Slider::new(k, 0.0..=max));
                ui.end_row();
            }
        }
        ui.label("power");
        ui.add(egui::Slider::new(power, 0.0..=20.0));
        ui.end_row();
    });
}

/// Degrees in the panel, radians in the scene.
fn angle(ui: &mut egui::Ui, name: &str, radians: &mut f32, max: f32) {
    let mut degrees = radians.to_degrees();
    ui.add(
        egui::Slider::new(&mut degrees, 0.0..=max)
            .text(name)
            .suffix("°"),
    );
    *radians = degrees.to_radians();
}

impl common::Example for Casters {
    fn title(&self) -> &'static str {
        "light_casters: directional, point, spot"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        light_scenes::light_casters(&self.p).map_err(|e| e.to_string())
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        let mut p = self.p;
        ui.checkbox(&mut p.dynamic, "dynamic light list (l)");
        ui.separator();
        ui.checkbox(&mut p.directional, "directional light (1)");
        if p.directional {
            // The direction by azimuth and elevation: no zero vector can be dialled.
            let d = p.direction.normalize_or(glam::Vec3::NEG_Y);
            let mut azimuth = d.z.atan2(d.x).to_degrees();
            let mut elevation = (-d.y).clamp(-1.0, 1.0).asin().to_degrees();
            ui.add(
                egui::Slider::new(&mut azimuth, -180.0..=180.0)
                    .text("azimuth")
                    .suffix("°"),
            );
            ui.add(
                egui::Slider::new(&mut elevation, -90.0..=90.0)
                    .text("down")
                    .suffix("°"),
            );
            let (a, e) = (azimuth.to_radians(), elevation.to_radians());
            let direction = glam::Vec3::new(e.cos() * a.cos(), -e.sin(), e.cos() * a.sin());
            if (direction - d).length() > 1e-4 {
                p.direction = direction;
            }
        }
        ui.separator();
        ui.checkbox(&mut p.point, "point light (2)");
        if p.point {
            egui::CollapsingHeader::new("point falloff").show(ui, |ui| {
                falloff(ui, "point", &mut p.point_falloff, &mut p.point_power);
            });
        }
        ui.separator();
        ui.checkbox(&mut p.spot, "spotlight (3)");
        if p.spot {
            angle(ui, "outer", &mut p.outer, 60.0);
            let outer = p.outer.to_degrees();
            angle(ui, "inner", &mut p.inner, outer);
            p.inner = p.inner.min(p.outer);
            egui::CollapsingHeader::new("spot falloff").show(ui, |ui| {
                falloff(ui, "spot", &mut p.spot_falloff, &mut p.spot_power);
            });
        }
        if p != self.p {
            match light_scenes::light_casters(&p) {
                Ok(_) => {
                    self.p = p;
                    self.refused = None;
                }
                Err(e) => self.refused = Some(e.to_string()),
            }
        }
        if let Some(e) = &self.refused {
            ui.colored_label(egui::Color32::LIGHT_RED, e);
        }
        if let Ok(sources) = self.p.sources() {
            ui.label(format!("{}", sources.counts()));
        }
    }

    fn key(&mut self, key: &str) -> bool {
        let p = &mut self.p;
        match key {
            "1" => p.directional = !p.directional,
            "2" => p.point = !p.point,
            "3" => p.spot = !p.spot,
            "l" => p.dynamic = !p.dynamic,
            _ => return false,
        }
        true
    }

    fn keys(&self) -> &'static str {
        "1, 2, 3: directional, point, spot; l: dynamic list"
    }
}

fn main() {
    common::run(Casters {
        p: LightCasters::default(),
        refused: None,
    });
}
