//! `candela::light_list`'s `PackedLight` and `LightList`.

use glam::{DVec3, Vec3};

use super::declare::uniform;
use super::{DirectionalLight, PointLight, SpotLight};
use crate::Error;

uniform! {
    /// The WGSL `candela::light_list::PackedLight`, a light of any kind in one layout:
    /// `position` at byte 0, `range` at 12, `direction` at 16, `cos_inner` at 28, `attenuation`
    /// at 32, `cos_outer` at 44, `ambient` at 48, `kind` at 60, `diffuse` at 64, `specular` at
    /// 80; 96 bytes.
    ///
    /// `kind` is [`crate::defs::LIGHT_DIRECTIONAL`], [`crate::defs::LIGHT_POINT`] or
    /// [`crate::defs::LIGHT_SPOT`]; the members a kind does not read are 0 when built with
    /// `From`.
    pub struct PackedLight;
    /// Twin of [`PackedLight`] in f64.
    pub struct DPackedLight;
    {
        /// World-space position (point and spot lights).
        position: Vec3,
        /// Where the light ends; 0 for nowhere (point and spot lights).
        range: f32,
        /// The direction the light shines in (directional and spot lights).
        direction: Vec3,
        /// Cosine of the inner cone's half-angle (spotlights).
        cos_inner: f32,
        /// `(Kc, Kl, Kq)` (point and spot lights).
        attenuation: Vec3,
        /// Cosine of the outer cone's half-angle (spotlights).
        cos_outer: f32,
        /// Ambient intensity.
        ambient: Vec3,
        /// The kind: 0 directional, 1 point, 2 spot; any other value gives no light.
        kind: u32,
        /// Diffuse intensity.
        diffuse: Vec3,
        /// Specular intensity.
        specular: Vec3,
    }
}

impl From<DirectionalLight> for PackedLight {
    fn from(l: DirectionalLight) -> Self {
        Self {
            direction: l.direction,
            ambient: l.ambient,
            kind: crate::defs::LIGHT_DIRECTIONAL,
            diffuse: l.diffuse,
            specular: l.specular,
            ..Self::default()
        }
    }
}

impl From<PointLight> for PackedLight {
    fn from(l: PointLight) -> Self {
        Self {
            position: l.position,
            range: l.range,
            attenuation: l.attenuation,
            ambient: l.ambient,
            kind: crate::defs::LIGHT_POINT,
            diffuse: l.diffuse,
            specular: l.specular,
            ..Self::default()
        }
    }
}

impl From<SpotLight> for PackedLight {
    fn from(l: SpotLight) -> Self {
        Self {
            position: l.position,
            range: l.range,
            direction: l.direction,
            cos_inner: l.cos_inner,
            attenuation: l.attenuation,
            cos_outer: l.cos_outer,
            ambient: l.ambient,
            kind: crate::defs::LIGHT_SPOT,
            diffuse: l.diffuse,
            specular: l.specular,
        }
    }
}

// One projection per kind, the twin's: f32 to f64 and back is exact.
impl PackedLight {
    /// The light as a spotlight (all of its members), whatever its kind.
    pub fn spot(&self) -> SpotLight {
        DPackedLight::from(*self).spot().into()
    }

    /// The light as a point light: its position, range, attenuation and intensities.
    pub fn point(&self) -> PointLight {
        DPackedLight::from(*self).point().into()
    }

    /// The light as a directional light: its direction and intensities.
    pub fn directional(&self) -> DirectionalLight {
        DPackedLight::from(*self).directional().into()
    }
}

uniform! {
    /// The header of the WGSL `candela::light_list::LightList`: `ambient` at byte 0, `count` at
    /// 12; the lights follow from byte 16.
    pub struct LightListHeader;
    {
        /// The scene's ambient light.
        ambient: Vec3,
        /// How many of the lights are in use.
        count: u32,
    }
}

/// The dynamic light list, `candela::light_list::LightList`, as buffer bytes: the header, then
/// the lights, 96 bytes each. Build it from a checked scene with
/// [`crate::lights::SceneLights::list`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LightList {
    /// The scene's ambient light.
    pub ambient: Vec3,
    /// The lights, of any kinds.
    pub lights: Vec<PackedLight>,
}

/// Twin of the buffer `candela::light_list::light_list` in f64: its ambient light and the lights
/// in use (`min(count, lights the buffer holds)` of them).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DLightList {
    /// The scene's ambient light.
    pub ambient: DVec3,
    /// The lights in use.
    pub lights: Vec<DPackedLight>,
}

impl From<&LightList> for DLightList {
    /// Each light in f64 (exact).
    fn from(list: &LightList) -> Self {
        Self {
            ambient: list.ambient.as_dvec3(),
            lights: list.lights.iter().map(|&light| light.into()).collect(),
        }
    }
}

/// The uniform form's capacity without `CANDELA_LIGHT_LIST_CAPACITY`: 16 + 512 * 96 = 49168
/// bytes, inside WebGPU's default 64 KiB of uniform buffer binding.
pub const DEFAULT_LIGHT_LIST_CAPACITY: u32 = 512;

impl LightList {
    fn header(&self) -> LightListHeader {
        LightListHeader {
            ambient: self.ambient,
            count: self.lights.len() as u32,
        }
    }

    /// The storage buffer's bytes (the default form): the header and every light. An empty list
    /// still holds one (unused) light, because a runtime-sized array binds with one element at
    /// least: `16 + 96 max(n, 1)` bytes.
    pub fn storage_bytes(&self) -> Vec<u8> {
        let mut bytes = self.header().to_bytes();
        bytes.extend(self.lights.iter().flat_map(PackedLight::to_bytes));
        if self.lights.is_empty() {
            bytes.extend(PackedLight::default().to_bytes());
        }
        bytes
    }

    /// The uniform buffer's bytes (`CANDELA_LIGHT_LIST_UNIFORM` with `capacity`, the value of
    /// `CANDELA_LIGHT_LIST_CAPACITY` or [`DEFAULT_LIGHT_LIST_CAPACITY`]): `16 + 96 capacity`
    /// bytes, the unused lights zero. More lights than the capacity is an [`Error::Input`]
    /// that says how many, not a list cut short; so is a capacity of 0 or one whose buffer
    /// would pass 4 GiB.
    pub fn uniform_bytes(&self, capacity: u32) -> Result<Vec<u8>, Error> {
        // A WGSL array holds one element at least, and a buffer binding's size is a u32.
        if capacity == 0 || u64::from(capacity) * 96 + 16 > u64::from(u32::MAX) {
            return Err(Error::Input(format!(
                "a uniform light list of {capacity} lights: the capacity must be 1 to {}",
                (u32::MAX - 16) / 96
            )));
        }
        if self.lights.len() > capacity as usize {
            return Err(Error::Input(format!(
                "{} lights do not fit a uniform light list of {capacity}: use the storage form or \
                 compose with CANDELA_LIGHT_LIST_CAPACITY = {} (at 96 bytes a light, within the \
                 adapter's max_uniform_buffer_binding_size)",
                self.lights.len(),
                self.lights.len()
            )));
        }
        let mut bytes = self.header().to_bytes();
        bytes.extend(self.lights.iter().flat_map(PackedLight::to_bytes));
        bytes.resize(16 + 96 * capacity as usize, 0);
        Ok(bytes)
    }

    /// The lights and header from a buffer's bytes: `count` lights after the header (the rest of
    /// the buffer is ignored, as by the shader). An [`Error::Input`] if the bytes are no list.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, Error> {
        let header = LightListHeader::from_bytes(bytes)?;
        let lights = bytes[LightListHeader::SIZE..].chunks_exact(PackedLight::SIZE);
        Ok(Self {
            ambient: header.ambient,
            lights: lights
                .take(header.count as usize)
                .map(PackedLight::from_bytes)
                .collect::<Result<_, _>>()?,
        })
    }
}
