//! `candela::lights::Lights`, the specialised light list, as uniform-buffer bytes.

use super::{DirectionalLight, PointLight, SpotLight};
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
    pub ambient: [f32; 3],
    /// The directional lights.
    pub directional: Vec<DirectionalLight>,
    /// The point lights.
    pub point: Vec<PointLight>,
    /// The spotlights.
    pub spot: Vec<SpotLight>,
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
            + counts.directional as usize * size_of::<DirectionalLight>()
            + counts.point as usize * size_of::<PointLight>()
            + counts.spot as usize * size_of::<SpotLight>()
    }

    /// The uniform's bytes, [`Lights::size`] of them.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut bytes = Vec::with_capacity(Self::size(self.counts()));
        bytes.extend_from_slice(bytemuck::cast_slice(&self.ambient));
        bytes.extend_from_slice(&[0; 4]);
        bytes.extend_from_slice(bytemuck::cast_slice(&self.directional));
        bytes.extend_from_slice(bytemuck::cast_slice(&self.point));
        bytes.extend_from_slice(bytemuck::cast_slice(&self.spot));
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
            part
        };
        let directional = bytemuck::pod_collect_to_vec(take(counts.directional, 64));
        let point = bytemuck::pod_collect_to_vec(take(counts.point, 80));
        let spot = bytemuck::pod_collect_to_vec(take(counts.spot, 96));
        Ok(Self {
            ambient: bytemuck::pod_read_unaligned(&bytes[..12]),
            directional,
            point,
            spot,
        })
    }
}
