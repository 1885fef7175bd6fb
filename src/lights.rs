//! Light casters and many lights, as a scene describes them: directional, point and spot lights
//! ([`LightSource`]) with their intensities and falloff, checked where they are made, and the
//! scene's list of them ([`SceneLights`]), which gives the GPU buffers of both forms:
//!
//! - specialised ([`SceneLights::specialised`], WGSL `candela::lights`): the counts of each kind
//!   fixed when the shader is composed, from [`crate::variant::Variant::for_scene`] and
//!   [`crate::variant::Variant::light_defs`];
//! - dynamic ([`SceneLights::list`], WGSL `candela::light_list`): one shader for any list, in a
//!   storage buffer or, for adapters without storage buffers in fragment shaders, a uniform one.
//!
//! A parameter that cannot be used is an [`Error::InvalidLight`] naming the light and the field;
//! nothing is clamped in silence. The WGSL still gives a defined, finite value for any input
//! (its comments say which), so shaders that fill their buffers another way are safe too.
//!
//! ```
//! use candela::lights::{Falloff, Intensities, LightSource, SceneLights};
//! use glam::Vec3;
//!
//! let white = Intensities::new(Vec3::splat(0.05), Vec3::splat(0.8), Vec3::ONE);
//! let sun = LightSource::directional(Vec3::new(-0.2, -1.0, -0.3), white)?;
//! let lamp = LightSource::point(Vec3::new(0.7, 0.2, 2.0), Falloff::lecture(1.0, 0.09, 0.032)?, white)?;
//! let torch = LightSource::spot(
//!     Vec3::ZERO, Vec3::NEG_Z, 12.5f32.to_radians(), 15f32.to_radians(),
//!     Falloff::inverse_square(Some(20.0))?, white,
//! )?;
//! let scene = SceneLights::new(Vec3::ZERO, vec![sun, lamp, torch])?;
//! assert_eq!(scene.counts().to_string(), "1 directional, 1 point, 1 spot");
//! // A cone whose inner part is wider than the whole is refused, by name.
//! let e = LightSource::spot(Vec3::ZERO, Vec3::NEG_Z, 0.5, 0.3, Falloff::NONE, white).unwrap_err();
//! assert!(e.to_string().starts_with("spot light: `inner`"));
//! # Ok::<(), candela::Error>(())
//! ```

use glam::Vec3;

use crate::Error;
pub use crate::defs::{LightCounts, LightKind};
use crate::layout::{DirectionalLight, LightList, Lights, PackedLight, PointLight, SpotLight};
use crate::reference::{MAX_COEFFICIENT, MAX_RANGE};

/// A light's three intensities (LearnOpenGL's `light.ambient`, `light.diffuse`,
/// `light.specular`). Any finite values: negative ones subtract light, as the lecture's are
/// allowed to.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Intensities {
    /// Ambient intensity, usually low (0.05 to 0.2).
    pub ambient: Vec3,
    /// Diffuse intensity, usually the light's colour.
    pub diffuse: Vec3,
    /// Specular intensity, usually full (1.0).
    pub specular: Vec3,
}

impl Intensities {
    /// The three intensities.
    pub const fn new(ambient: Vec3, diffuse: Vec3, specular: Vec3) -> Self {
        Self {
            ambient,
            diffuse,
            specular,
        }
    }
}

/// How a point or spot light fades with distance d:
/// `range_window(d, range) / (Kc + Kl d + Kq d^2)` (WGSL `candela::attenuation`).
///
/// [`Falloff::lecture`] is the lecture family's form without a range, [`Falloff::inverse_square`]
/// the physically based one (glTF, three.js), and [`Falloff::with_range`] puts a range window on
/// either.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Falloff {
    /// Kc, the constant term.
    pub constant: f32,
    /// Kl, the linear term.
    pub linear: f32,
    /// Kq, the quadratic term.
    pub quadratic: f32,
    /// Where the light ends, smoothly (`range_window`); `None` for nowhere.
    pub range: Option<f32>,
}

impl Falloff {
    /// No fade: (Kc, Kl, Kq) = (1, 0, 0), no range (the lecture's light before attenuation).
    pub const NONE: Falloff = Falloff {
        constant: 1.0,
        linear: 0.0,
        quadratic: 0.0,
        range: None,
    };

    /// `1 / (Kc + Kl d + Kq d^2)`, no range: LearnOpenGL's table gives (1, 0.09, 0.032) for a
    /// distance of about 50, (1, 0.7, 1.8) for 7. Each coefficient must be finite, in
    /// [0, 2^40], and not all of them 0.
    pub fn lecture(constant: f32, linear: f32, quadratic: f32) -> Result<Self, Error> {
        let falloff = Falloff {
            constant,
            linear,
            quadratic,
            range: None,
        };
        falloff.check("falloff").map(|()| falloff)
    }

    /// The inverse-square law `1 / d^2`, with a smooth window that ends the light at `range`
    /// (`None`: nowhere). A range must be finite and in (0, 2^126].
    pub fn inverse_square(range: Option<f32>) -> Result<Self, Error> {
        let falloff = Falloff {
            constant: 0.0,
            linear: 0.0,
            quadratic: 1.0,
            range,
        };
        falloff.check("falloff").map(|()| falloff)
    }

    /// The same falloff ending at `range` (checked as for [`Falloff::inverse_square`]).
    pub fn with_range(self, range: f32) -> Result<Self, Error> {
        let falloff = Falloff {
            range: Some(range),
            ..self
        };
        falloff.check("falloff").map(|()| falloff)
    }

    /// `(Kc, Kl, Kq)` and the range as the shader takes them (0 for no range).
    fn gpu(&self) -> ([f32; 3], f32) {
        (
            [self.constant, self.linear, self.quadratic],
            self.range.unwrap_or(0.0),
        )
    }

    fn check(&self, light: &str) -> Result<(), Error> {
        let coefficients = [
            ("falloff.constant", self.constant),
            ("falloff.linear", self.linear),
            ("falloff.quadratic", self.quadratic),
        ];
        for (field, k) in coefficients {
            if !k.is_finite() {
                return Err(invalid(light, field, format!("is {k}: it must be finite")));
            }
            if k < 0.0 {
                return Err(invalid(
                    light,
                    field,
                    format!(
                        "is {k}: a negative coefficient would make the light grow with distance"
                    ),
                ));
            }
            if f64::from(k) > MAX_COEFFICIENT {
                return Err(invalid(
                    light,
                    field,
                    format!("is {k}: the shader takes coefficients up to 2^40 (1.1e12)"),
                ));
            }
        }
        if coefficients.iter().all(|(_, k)| *k == 0.0) {
            return Err(invalid(
                light,
                "falloff",
                "has every coefficient 0: 1 / 0 is no falloff (Falloff::NONE is (1, 0, 0))"
                    .to_string(),
            ));
        }
        if let Some(range) = self.range
            && (!range.is_finite() || range <= 0.0 || f64::from(range) > MAX_RANGE)
        {
            return Err(invalid(
                light,
                "falloff.range",
                format!(
                    "is {range}: a range must be finite, above 0 and at most 2^126 (None for no range)"
                ),
            ));
        }
        Ok(())
    }
}

/// One light of a scene. Make it with [`LightSource::directional`], [`LightSource::point`] or
/// [`LightSource::spot`], which check every parameter; a light built by hand is checked when it
/// joins a [`SceneLights`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum LightSource {
    /// A directional light (the sun).
    Directional {
        /// The direction the light shines in, from the light into the scene (any length but 0).
        direction: Vec3,
        /// Its intensities.
        intensities: Intensities,
    },
    /// A point light.
    Point {
        /// World-space position.
        position: Vec3,
        /// How it fades with distance.
        falloff: Falloff,
        /// Its intensities.
        intensities: Intensities,
    },
    /// A spotlight: a point light inside a cone around `direction`, full inside `inner`, none
    /// outside `outer`, smooth between.
    Spot {
        /// World-space position.
        position: Vec3,
        /// The cone's axis, from the light into the scene (any length but 0).
        direction: Vec3,
        /// The inner cone's half-angle in radians (LearnOpenGL's cutOff), in [0, outer].
        inner: f32,
        /// The outer cone's half-angle in radians (outerCutOff), in [inner, pi].
        outer: f32,
        /// How it fades with distance.
        falloff: Falloff,
        /// Its intensities.
        intensities: Intensities,
    },
}

impl LightSource {
    /// A directional light; the direction must be finite and not 0.
    pub fn directional(direction: Vec3, intensities: Intensities) -> Result<Self, Error> {
        checked(LightSource::Directional {
            direction,
            intensities,
        })
    }

    /// A point light; position and intensities finite, the falloff as [`Falloff`] checks it.
    pub fn point(
        position: Vec3,
        falloff: Falloff,
        intensities: Intensities,
    ) -> Result<Self, Error> {
        checked(LightSource::Point {
            position,
            falloff,
            intensities,
        })
    }

    /// A spotlight; as a point light, and a finite direction that is not 0, with
    /// `0 <= inner <= outer <= pi` (equal cones give a hard edge).
    pub fn spot(
        position: Vec3,
        direction: Vec3,
        inner: f32,
        outer: f32,
        falloff: Falloff,
        intensities: Intensities,
    ) -> Result<Self, Error> {
        checked(LightSource::Spot {
            position,
            direction,
            inner,
            outer,
            falloff,
            intensities,
        })
    }

    /// The light's kind.
    pub fn kind(&self) -> LightKind {
        match self {
            LightSource::Directional { .. } => LightKind::Directional,
            LightSource::Point { .. } => LightKind::Point,
            LightSource::Spot { .. } => LightKind::Spot,
        }
    }

    /// Its world-space position; none for a directional light.
    pub fn position(&self) -> Option<Vec3> {
        match self {
            LightSource::Directional { .. } => None,
            LightSource::Point { position, .. } | LightSource::Spot { position, .. } => {
                Some(*position)
            }
        }
    }

    /// Its intensities.
    pub fn intensities(&self) -> Intensities {
        match self {
            LightSource::Directional { intensities, .. }
            | LightSource::Point { intensities, .. }
            | LightSource::Spot { intensities, .. } => *intensities,
        }
    }

    /// Checks every parameter; `light` names the light in the error.
    pub fn check(&self, light: &str) -> Result<(), Error> {
        let intensities = self.intensities();
        finite(light, "intensities.ambient", intensities.ambient)?;
        finite(light, "intensities.diffuse", intensities.diffuse)?;
        finite(light, "intensities.specular", intensities.specular)?;
        match *self {
            LightSource::Directional { direction, .. } => direction_of(light, direction),
            LightSource::Point {
                position, falloff, ..
            } => {
                finite(light, "position", position)?;
                falloff.check(light)
            }
            LightSource::Spot {
                position,
                direction,
                inner,
                outer,
                falloff,
                ..
            } => {
                finite(light, "position", position)?;
                direction_of(light, direction)?;
                for (field, angle) in [("inner", inner), ("outer", outer)] {
                    if !angle.is_finite() || !(0.0..=std::f32::consts::PI).contains(&angle) {
                        return Err(invalid(
                            light,
                            field,
                            format!("is {angle} rad: a cone's half-angle is in [0, pi]"),
                        ));
                    }
                }
                if inner > outer {
                    return Err(invalid(
                        light,
                        "inner",
                        format!(
                            "({inner} rad) is wider than `outer` ({outer} rad): the inner cone \
                             lies inside the outer (equal angles give a hard edge)"
                        ),
                    ));
                }
                falloff.check(light)
            }
        }
    }

    /// The light as the dynamic list's `PackedLight`.
    pub fn packed(&self) -> PackedLight {
        match self.kind() {
            LightKind::Directional => self.gpu_directional().into(),
            LightKind::Point => self.gpu_point().into(),
            LightKind::Spot => self.gpu_spot().into(),
        }
    }

    fn gpu_directional(&self) -> DirectionalLight {
        let i = self.intensities();
        let direction = match *self {
            LightSource::Directional { direction, .. } | LightSource::Spot { direction, .. } => {
                direction
            }
            LightSource::Point { .. } => Vec3::ZERO,
        };
        DirectionalLight {
            direction,
            ambient: i.ambient,
            diffuse: i.diffuse,
            specular: i.specular,
        }
    }

    fn gpu_point(&self) -> PointLight {
        let i = self.intensities();
        let (position, falloff) = match *self {
            LightSource::Point {
                position, falloff, ..
            }
            | LightSource::Spot {
                position, falloff, ..
            } => (position, falloff),
            LightSource::Directional { .. } => (Vec3::ZERO, Falloff::NONE),
        };
        let (attenuation, range) = falloff.gpu();
        PointLight {
            position,
            range,
            attenuation: attenuation.into(),
            ambient: i.ambient,
            diffuse: i.diffuse,
            specular: i.specular,
        }
    }

    fn gpu_spot(&self) -> SpotLight {
        let point = self.gpu_point();
        let (inner, outer) = match *self {
            LightSource::Spot { inner, outer, .. } => (inner, outer),
            _ => (std::f32::consts::PI, std::f32::consts::PI),
        };
        // The cosines in f64, rounded once.
        let cos = |angle: f32| f64::from(angle).cos() as f32;
        SpotLight {
            position: point.position,
            range: point.range,
            direction: self.gpu_directional().direction,
            cos_inner: cos(inner),
            attenuation: point.attenuation,
            cos_outer: cos(outer),
            ambient: point.ambient,
            diffuse: point.diffuse,
            specular: point.specular,
        }
    }
}

/// A scene's lights: its ambient light (reflected by every material's ambient colour, OpenGL's
/// light-model ambient; zero for the lecture's model) and its light sources, every one checked.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneLights {
    ambient: Vec3,
    lights: Vec<LightSource>,
}

impl SceneLights {
    /// The scene's lights. Each is checked ([`LightSource::check`]) and named by its place in
    /// the list in an error, `light 2 (spot)`; the ambient light must be finite. Any number of
    /// lights, none included.
    pub fn new(ambient: Vec3, lights: Vec<LightSource>) -> Result<Self, Error> {
        finite("scene lights", "ambient", ambient)?;
        for (i, light) in lights.iter().enumerate() {
            light.check(&format!("light {i} ({})", light.kind().name()))?;
        }
        Ok(Self { ambient, lights })
    }

    /// The ambient light.
    pub fn ambient(&self) -> Vec3 {
        self.ambient
    }

    /// The light sources, in the order given.
    pub fn lights(&self) -> &[LightSource] {
        &self.lights
    }

    /// How many of each kind.
    pub fn counts(&self) -> LightCounts {
        let count = |kind| self.lights.iter().filter(|l| l.kind() == kind).count() as u32;
        LightCounts {
            directional: count(LightKind::Directional),
            point: count(LightKind::Point),
            spot: count(LightKind::Spot),
        }
    }

    /// The specialised uniform (`candela::lights::Lights`, composed for [`Self::counts`]): each
    /// kind's lights in the scene's order.
    pub fn specialised(&self) -> Lights {
        let of = |kind| self.lights.iter().filter(move |l| l.kind() == kind);
        Lights {
            ambient: self.ambient,
            directional: of(LightKind::Directional)
                .map(LightSource::gpu_directional)
                .collect(),
            point: of(LightKind::Point).map(LightSource::gpu_point).collect(),
            spot: of(LightKind::Spot).map(LightSource::gpu_spot).collect(),
        }
    }

    /// The dynamic list (`candela::light_list::LightList`), in the scene's order.
    pub fn list(&self) -> LightList {
        LightList {
            ambient: self.ambient,
            lights: self.lights.iter().map(LightSource::packed).collect(),
        }
    }
}

fn checked(light: LightSource) -> Result<LightSource, Error> {
    light
        .check(&format!("{} light", light.kind().name()))
        .map(|()| light)
}

fn invalid(light: &str, field: &'static str, problem: String) -> Error {
    Error::InvalidLight {
        light: light.to_string(),
        field,
        problem,
    }
}

fn finite(light: &str, field: &'static str, v: Vec3) -> Result<(), Error> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(invalid(light, field, format!("is {v}: it must be finite")))
    }
}

/// A direction: finite, and not 0 (the shader counts vectors below 2^-126 as 0).
fn direction_of(light: &str, direction: Vec3) -> Result<(), Error> {
    finite(light, "direction", direction)?;
    if direction.abs().max_element() < f32::MIN_POSITIVE {
        return Err(invalid(
            light,
            "direction",
            format!("is {direction}: a zero vector points nowhere"),
        ));
    }
    Ok(())
}
