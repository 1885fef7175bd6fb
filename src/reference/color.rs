use glam::DVec3;

/// The perceived colour, `light * surface` per channel. Twin of `candela::color::reflected`.
pub fn reflected(light: DVec3, surface: DVec3) -> DVec3 {
    light * surface
}
