//! The normal matrix: a sphere squashed to (1.6, 0.5, 1), lit without the normal matrix (left,
//! `M n`: the normals tilt and the lighting is distorted) and with it (right, `(M^-1)^T n`).
//!
//! `cargo run --release --example normal_matrix [-- --screenshot PATH]`

mod common;

use candela_render::lecture::{self, Scene};

struct NormalMatrix;

impl common::Example for NormalMatrix {
    fn title(&self) -> &'static str {
        "normal_matrix: without (left) and with (right)"
    }

    fn scene(&self, _time: f64) -> Result<Scene, String> {
        Ok(lecture::normal_matrix())
    }

    fn ui(&mut self, ui: &mut egui::Ui) {
        ui.label("left: Normal = mat3(model) * aNormal");
        ui.label(
            "right: Normal = transpose(inverse(mat3(model))) * aNormal, computed on the CPU in f64",
        );
    }
}

fn main() {
    common::run(NormalMatrix);
}
