//! Gouraud against Phong shading: a coarse (top) and a fine (bottom) sphere, lit per vertex
//! (left) and per fragment (right). On the coarse mesh the highlight falls between vertices.
//!
//! `cargo run --release --example gouraud_vs_phong [-- --screenshot PATH]`

mod common;

use candela_render::lecture::{self, Scene};

struct GouraudVsPhong;

impl common::Example for GouraudVsPhong {
    fn title(&self) -> &'static str {
        "gouraud_vs_phong: per vertex (left), per fragment (right)"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        Ok(lecture::gouraud_vs_phong())
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.label("top: 6 x 8 sphere, bottom: 48 x 96");
        ui.label("left: Gouraud (colour per vertex), right: Phong (per fragment)");
    }
}

fn main() {
    common::run(GouraudVsPhong);
}
