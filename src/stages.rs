//! The lecture's earlier stages rebuilt from the one final model, `candela::phong::shade`: each
//! stage is a material and a light whose unused terms are zero, so every scene runs one shader.
//!
//! | stage (lecture section) | colour |
//! |---|---|
//! | [`colors`] (A Lighting Scene) | `lightColor * objectColor` |
//! | [`ambient_lighting`] | `0.1 lightColor * objectColor` |
//! | [`diffuse_lighting`] | `(0.1 + diff) lightColor * objectColor` |
//! | [`basic_lighting`] (Specular Lighting) | `(0.1 + diff + 0.5 spec) lightColor * objectColor`, shininess 32 |
//! | [`materials_full_intensity`] (Setting Materials) | `ambient + diff diffuse + spec specular` of the material |
//! | [`light_properties`] | the same with light intensities 0.2, 0.5, 1.0 |
//! | [`light_colors`] (Different DLight Colors) | diffuse `0.5 c(t)`, ambient `0.2` of that, `c(t) = (sin 2t, sin 0.7t, sin 1.3t)` |
//!
//! One difference from the lecture's shaders, by design: `shade` puts no highlight where
//! `diff == 0` (the lecture's Basic Lighting shader can light a back face with specular when the
//! viewer is behind it too).

use glam::DVec3;

use crate::reference::{DLight, DMaterial};

/// The lecture's object colour, coral.
pub const CORAL: DVec3 = DVec3::new(1.0, 0.5, 0.31);
/// The lecture's light position, `lightPos(1.2, 1.0, 2.0)`.
pub const LIGHT_POS: DVec3 = DVec3::new(1.2, 1.0, 2.0);
/// `ambientStrength` of Basic Lighting.
pub const AMBIENT_STRENGTH: f64 = 0.1;
/// `specularStrength` of Basic Lighting.
pub const SPECULAR_STRENGTH: f64 = 0.5;
/// The shininess of Basic Lighting.
pub const BASIC_SHININESS: f64 = 32.0;
/// DLight Properties: ambient, diffuse and specular intensity of a white light.
pub const LIGHT_INTENSITIES: [f64; 3] = [0.2, 0.5, 1.0];

/// A material and a light that together give one stage of the lecture through `shade`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lighting {
    /// The surface.
    pub material: DMaterial,
    /// The light.
    pub light: DLight,
}

impl Lighting {
    /// Both as uniform-buffer bytes (rounded to f32).
    pub fn gpu(&self) -> (crate::Material, crate::Light) {
        (self.material.into(), self.light.into())
    }
}

fn object(color: DVec3, shininess: f64) -> DMaterial {
    DMaterial {
        ambient: color,
        diffuse: color,
        specular: color,
        shininess,
    }
}

fn light(position: DVec3, ambient: DVec3, diffuse: DVec3, specular: DVec3) -> DLight {
    DLight {
        position,
        ambient,
        diffuse,
        specular,
    }
}

/// A Lighting Scene: the reflected colour `lightColor * objectColor`, the same everywhere.
pub fn colors(object_color: DVec3, light_color: DVec3) -> Lighting {
    Lighting {
        material: object(object_color, BASIC_SHININESS),
        light: light(LIGHT_POS, light_color, DVec3::ZERO, DVec3::ZERO),
    }
}

/// Ambient Lighting: `ambientStrength * lightColor * objectColor`, ambientStrength 0.1.
pub fn ambient_lighting(object_color: DVec3, light_color: DVec3, light_pos: DVec3) -> Lighting {
    Lighting {
        material: object(object_color, BASIC_SHININESS),
        light: light(
            light_pos,
            AMBIENT_STRENGTH * light_color,
            DVec3::ZERO,
            DVec3::ZERO,
        ),
    }
}

/// Diffuse Lighting: `(ambient + diff * lightColor) * objectColor`.
pub fn diffuse_lighting(object_color: DVec3, light_color: DVec3, light_pos: DVec3) -> Lighting {
    Lighting {
        material: object(object_color, BASIC_SHININESS),
        light: light(
            light_pos,
            AMBIENT_STRENGTH * light_color,
            light_color,
            DVec3::ZERO,
        ),
    }
}

/// Basic Lighting, the Phong model of the Specular Lighting section:
/// `(ambient + diffuse + specularStrength * spec * lightColor) * objectColor`,
/// specularStrength 0.5, shininess 32.
pub fn basic_lighting(object_color: DVec3, light_color: DVec3, light_pos: DVec3) -> Lighting {
    Lighting {
        material: object(object_color, BASIC_SHININESS),
        light: light(
            light_pos,
            AMBIENT_STRENGTH * light_color,
            light_color,
            SPECULAR_STRENGTH * light_color,
        ),
    }
}

/// Setting Materials: every component of the light at full intensity, `lightColor = vec3(1.0)`.
pub fn materials_full_intensity(material: DMaterial, light_pos: DVec3) -> Lighting {
    Lighting {
        material,
        light: light(light_pos, DVec3::ONE, DVec3::ONE, DVec3::ONE),
    }
}

/// DLight Properties: a white light with ambient 0.2, diffuse 0.5 and specular 1.0.
pub fn light_properties(material: DMaterial, light_pos: DVec3) -> Lighting {
    let [a, d, s] = LIGHT_INTENSITIES;
    Lighting {
        material,
        light: light(light_pos, DVec3::splat(a), DVec3::splat(d), DVec3::splat(s)),
    }
}

/// Different DLight Colors at time `t` seconds: `lightColor = (sin 2t, sin 0.7t, sin 1.3t)`,
/// `diffuse = 0.5 lightColor`, `ambient = 0.2 diffuse`, specular 1.0. The colours go negative
/// half of the time; `shade` is linear in them (see `candela::material::Light`).
pub fn light_colors(material: DMaterial, light_pos: DVec3, t: f64) -> Lighting {
    let color = DVec3::new((2.0 * t).sin(), (0.7 * t).sin(), (1.3 * t).sin());
    let diffuse = color * 0.5;
    Lighting {
        material,
        light: light(light_pos, diffuse * 0.2, diffuse, DVec3::ONE),
    }
}
