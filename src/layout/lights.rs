//! `candela::lights::Lights`, the specialised light list.

use glam::{DVec3, Vec3};

use super::{DDirectionalLight, DPointLight, DSpotLight, DirectionalLight, PointLight, SpotLight};
use crate::Error;
use crate::defs::LightCounts;

/// The WGSL `candela::lights::Lights` as it sits in a uniform buffer, for the counts it is
/// composed with ([`Lights::counts`], which [`crate::variant::Variant::for_scene`] derives and
/// [`crate::variant::Variant::light_defs`] turns into shader defs): `ambient` at byte 0, then
/// from byte 16 the directional lights (64 bytes each), the point lights (80 each) and the
/// spotlights (96 each), a kind with no lights taking no room. Upload [`Lights::to_bytes`].
///
/// Build it from a checked scene with [`crate::lights::SceneLights::specialised`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Lights {
    /// The scene's ambient light, reflected by every material's ambient colour.
    pub ambient: Vec3,
    /// The directional lights.
    pub directional: Vec<DirectionalLight>,
    /// The point lights.
    pub point: Vec<PointLight>,
    /// The spotlights.
    pub spot: Vec<SpotLight>,
}

/// Twin of [`Lights`] in f64, for the counts it holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DLights {
    /// The scene's ambient light.
    pub ambient: DVec3,
    /// The directional lights.
    pub directional: Vec<DDirectionalLight>,
    /// The point lights.
    pub point: Vec<DPointLight>,
    /// The spotlights.
    pub spot: Vec<DSpotLight>,
}

impl From<&Lights> for DLights {
    /// Each light in f64 (exact).
    fn from(lights: &Lights) -> Self {
        Self {
            ambient: lights.ambient.as_dvec3(),
            directional: lights.directional.iter().map(|&l| l.into()).collect(),
            point: lights.point.iter().map(|&l| l.into()).collect(),
            spot: lights.spot.iter().map(|&l| l.into()).collect(),
        }
    }
}

/// Bytes before the first array: `ambient` and its padding to the arrays' 16-byte alignment.
pub const LIGHTS_HEADER: usize = 16;

impl Lights {
    /// How many lights of each kind: what the shader must be composed for.
    pub fn counts(&self) -> LightCounts {
        LightCounts {
            directional: self.directional.len() as u32,
            point: self.point.len() as u32,
            spot: self.spot.len() as u32,
        }
    }

    /// The uniform's size in bytes for `counts`: `16 + 64 nd + 80 np + 96 ns`.
    pub fn size(counts: LightCounts) -> usize {
        LIGHTS_HEADER
            + counts.directional as usize * DirectionalLight::SIZE
            + counts.point as usize * PointLight::SIZE
            + counts.spot as usize * SpotLight::SIZE
    }

    /// The uniform's bytes, [`Lights::size`] of them.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(Self::size(self.counts()));
        bytes.extend(self.ambient.to_array().iter().flat_map(|x| x.to_le_bytes()));
        bytes.resize(LIGHTS_HEADER, 0);
        bytes.extend(self.directional.iter().flat_map(DirectionalLight::to_bytes));
        bytes.extend(self.point.iter().flat_map(PointLight::to_bytes));
        bytes.extend(self.spot.iter().flat_map(SpotLight::to_bytes));
        bytes
    }

    /// The lights from a uniform's bytes for `counts` (the inverse of [`Lights::to_bytes`]); an
    /// [`Error::Input`] if the length is not [`Lights::size`].
    pub fn from_bytes(counts: LightCounts, bytes: &[u8]) -> Result<Self, Error> {
        let size = Self::size(counts);
        if bytes.len() != size {
            return Err(Error::Input(format!(
                "{} bytes are not candela::lights::Lights for {counts} ({size} bytes)",
                bytes.len()
            )));
        }
        let mut at = LIGHTS_HEADER;
        let mut take = |n: u32, each: usize| {
            let part = &bytes[at..at + n as usize * each];
            at += part.len();
            part.chunks_exact(each)
        };
        let directional = take(counts.directional, DirectionalLight::SIZE)
            .map(DirectionalLight::from_bytes)
            .collect::<Result<_, _>>()?;
        let point = take(counts.point, PointLight::SIZE)
            .map(PointLight::from_bytes)
            .collect::<Result<_, _>>()?;
        let spot = take(counts.spot, SpotLight::SIZE)
            .map(SpotLight::from_bytes)
            .collect::<Result<_, _>>()?;
        let float = |i: usize| f32::from_le_bytes([0, 1, 2, 3].map(|b| bytes[4 * i + b]));
        Ok(Self {
            ambient: Vec3::new(float(0), float(1), float(2)),
            directional,
            point,
            spot,
        })
    }
}
