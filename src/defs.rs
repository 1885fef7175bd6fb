//! The shader defs that candela's modules and pipeline shaders test, one constant each.
//!
//! Without defs every module composes to the complete model; each def leaves something out or
//! picks an alternative. [`crate::variant::Variant::defs`] sets them from what a scene needs;
//! pass them yourself to `Shaders::compose` or naga_oil as `(NAME, ShaderDefValue::Bool(true))`.
//!
//! Beside the names, the choices they encode, at the bottom of candela so that the twins, the
//! bounds, the light sources and the variants all name them the same way: the numeric path
//! ([`NumericRange`]), the lobe and the terms ([`Lobe`], [`Terms`]), how normals reach world
//! space ([`NormalTransform`]), the light counts of a specialised shader ([`LightCounts`]), and
//! the constants shared with the WGSL (the light kinds of the packed list, the uber-shader's
//! flags).

use naga_oil::compose::ShaderDefValue;

/// Leaves out the ambient term (`candela::phong`, `candela::scene`).
pub const NO_AMBIENT: &str = "CANDELA_NO_AMBIENT";
/// Leaves out the diffuse term.
pub const NO_DIFFUSE: &str = "CANDELA_NO_DIFFUSE";
/// Leaves out the specular term.
pub const NO_SPECULAR: &str = "CANDELA_NO_SPECULAR";
/// Blinn-Phong's lobe `pow(max(dot(n, h), 0), s)` instead of Phong's (`candela::specular`).
pub const BLINN_PHONG: &str = "CANDELA_BLINN_PHONG";
/// Lighting per vertex, the colour interpolated (Gouraud shading), in the pipeline shaders.
pub const PER_VERTEX: &str = "CANDELA_PER_VERTEX";
/// Normals taken as they are: the model matrix is a translation (`candela::normal::world_normal`).
pub const NORMALS_NONE: &str = "CANDELA_NORMALS_NONE";
/// Normals by `M n`: the model matrix is a rotation times a uniform scale.
pub const NORMALS_RIGID: &str = "CANDELA_NORMALS_RIGID";
/// Normals by the normal matrix computed on the CPU in f64 and sent in `candela::scene::Model`.
pub const NORMALS_CPU_MATRIX: &str = "CANDELA_NORMALS_CPU_MATRIX";
/// Lighting in view space (`candela::scene::lit`): the same colours as in world space.
pub const VIEW_SPACE: &str = "CANDELA_VIEW_SPACE";
/// The lit pipeline draws the lecture's ripple surface instead of a mesh with normals.
pub const SURFACE: &str = "CANDELA_SURFACE";
/// The surface does not move: no phase uniform.
pub const STATIC_SURFACE: &str = "CANDELA_STATIC_SURFACE";
/// The full-range numeric path (`candela::vector`, `candela::normal`, `candela::surface`): a
/// power-of-two scaling before each normalize, exact over the whole f32 range, instead of the
/// ordinary path's clamp.
pub const FULL_RANGE: &str = "CANDELA_FULL_RANGE";

/// `candela::surface`'s ripple and its normal take sine and cosine from `candela::trig` (within
/// 2.6e-7 absolute on [-pi, pi]) instead of WGSL's built-ins (2^-11 by WGSL's rules): for drivers
/// that use all of that, accuracy bought with a few operations. No [`crate::variant::Variant`]
/// sets it: it is a choice about the driver, not something a scene's data implies; pass it to
/// `Shaders::compose` yourself.
pub const ACCURATE_TRIG: &str = "CANDELA_ACCURATE_TRIG";

/// The pipeline shaders' target encodes sRGB when written (an `...UnormSrgb` format): they
/// hand it linear values (`candela::transfer::srgb_to_linear` of the lecture's colours, the
/// tone-mapped radiance of the physically based pipeline). Without it the target stores what
/// it is given (`...Unorm`): the lecture's colours as they are, the radiance encoded by
/// `linear_to_srgb`. A property of the target, not of the scene: no
/// [`crate::variant::Variant`] sets it; [`crate::pipelines::PipelineShaders::for_target`] does.
pub const SRGB_TARGET: &str = "CANDELA_SRGB_TARGET";

/// Every def, in the order of this page.
pub const ALL: [&str; 13] = [
    NO_AMBIENT,
    NO_DIFFUSE,
    NO_SPECULAR,
    BLINN_PHONG,
    PER_VERTEX,
    NORMALS_NONE,
    NORMALS_RIGID,
    NORMALS_CPU_MATRIX,
    VIEW_SPACE,
    SURFACE,
    STATIC_SURFACE,
    FULL_RANGE,
    ACCURATE_TRIG,
];

/// Directional lights in the specialised list (`candela::lights`): `ShaderDefValue::UInt(n)`,
/// n >= 1. Without it (and without [`NO_DIRECTIONAL_LIGHTS`]) there is one.
pub const DIRECTIONAL_LIGHTS: &str = "CANDELA_DIRECTIONAL_LIGHTS";
/// Point lights in the specialised list, as [`DIRECTIONAL_LIGHTS`].
pub const POINT_LIGHTS: &str = "CANDELA_POINT_LIGHTS";
/// Spotlights in the specialised list, as [`DIRECTIONAL_LIGHTS`].
pub const SPOT_LIGHTS: &str = "CANDELA_SPOT_LIGHTS";
/// No directional lights in the specialised list: their array and loop are left out.
pub const NO_DIRECTIONAL_LIGHTS: &str = "CANDELA_NO_DIRECTIONAL_LIGHTS";
/// No point lights in the specialised list.
pub const NO_POINT_LIGHTS: &str = "CANDELA_NO_POINT_LIGHTS";
/// No spotlights in the specialised list.
pub const NO_SPOT_LIGHTS: &str = "CANDELA_NO_SPOT_LIGHTS";
/// The specialised lights' bind group (`ShaderDefValue::UInt(g)`); 2 without it.
pub const LIGHTS_GROUP: &str = "CANDELA_LIGHTS_GROUP";
/// The specialised lights' binding in their group (`ShaderDefValue::UInt(b)`); 0 without it.
pub const LIGHTS_BINDING: &str = "CANDELA_LIGHTS_BINDING";
/// The dynamic list (`candela::light_list`) in a uniform buffer instead of a storage buffer.
pub const LIGHT_LIST_UNIFORM: &str = "CANDELA_LIGHT_LIST_UNIFORM";
/// The uniform list's capacity in lights (`ShaderDefValue::UInt(n)`, n >= 1); 512 without it.
pub const LIGHT_LIST_CAPACITY: &str = "CANDELA_LIGHT_LIST_CAPACITY";
/// The dynamic list's bind group (`ShaderDefValue::UInt(g)`); 2 without it.
pub const LIGHT_LIST_GROUP: &str = "CANDELA_LIGHT_LIST_GROUP";
/// The dynamic list's binding in its group (`ShaderDefValue::UInt(b)`); 0 without it.
pub const LIGHT_LIST_BINDING: &str = "CANDELA_LIGHT_LIST_BINDING";
/// The light pipeline (`wgsl/pipelines/lights.wgsl`) reads the dynamic list instead of the
/// specialised one.
pub const LIGHT_LIST: &str = "CANDELA_LIGHT_LIST";
/// The light pipeline shades physically (`candela::pbr_lights` or `candela::pbr_light_list`):
/// its material is a `candela::pbr::PbrMaterial`, and it writes the radiance through Khronos PBR
/// Neutral (`candela::transfer::tonemap_pbr_neutral`).
pub const PBR: &str = "CANDELA_PBR";
/// Multiple-scattering energy compensation on the physically based specular lobe
/// (`candela::pbr`): the lobe times `candela::microfacet::energy_compensation(f0,
/// specular_albedo(n.v, alpha))`, which gives back the energy single scattering loses on rough
/// materials. A physically based [`crate::variant::Variant`] with `multiscatter` sets it, and
/// [`crate::variant::Variant::for_scene`] keeps it only where some material's lobe needs it.
pub const MULTISCATTER: &str = "CANDELA_MULTISCATTER";

/// Every def of the light modules (the physically based ones' included) and the light
/// pipeline, in the order of this page. (They set
/// up scenes lit by [`crate::lights`]; [`ALL`] are the defs of the lecture's pipelines.)
pub const LIGHTS: [&str; 15] = [
    DIRECTIONAL_LIGHTS,
    POINT_LIGHTS,
    SPOT_LIGHTS,
    NO_DIRECTIONAL_LIGHTS,
    NO_POINT_LIGHTS,
    NO_SPOT_LIGHTS,
    LIGHTS_GROUP,
    LIGHTS_BINDING,
    LIGHT_LIST_UNIFORM,
    LIGHT_LIST_CAPACITY,
    LIGHT_LIST_GROUP,
    LIGHT_LIST_BINDING,
    LIGHT_LIST,
    PBR,
    MULTISCATTER,
];

/// `PackedLight::kind` of a directional light (`candela::light_list`'s `LIGHT_DIRECTIONAL`).
pub const LIGHT_DIRECTIONAL: u32 = 0;
/// `PackedLight::kind` of a point light.
pub const LIGHT_POINT: u32 = 1;
/// `PackedLight::kind` of a spotlight.
pub const LIGHT_SPOT: u32 = 2;

/// The ambient term's flag of `candela::uber`.
pub const UBER_AMBIENT: u32 = 1;
/// The diffuse term's flag.
pub const UBER_DIFFUSE: u32 = 2;
/// The specular term's flag.
pub const UBER_SPECULAR: u32 = 4;
/// Blinn-Phong's lobe instead of Phong's.
pub const UBER_BLINN_PHONG: u32 = 8;

/// The specular lobe: the one type that names it from the shader def to the twin
/// ([`crate::reference`]'s `Lobe::twin`), the bound (`Lobe::bound`) and the uber-shader's flag.
/// A new lobe is its WGSL function, its declaration and a variant here.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Lobe {
    /// Phong's, `pow(max(dot(v, reflect(-l, n)), 0), s)`: the lecture's.
    Phong,
    /// Blinn-Phong's, `pow(max(dot(n, normalize(l + v)), 0), s)`.
    BlinnPhong,
}

impl Lobe {
    /// Every lobe.
    pub const ALL: [Lobe; 2] = [Lobe::Phong, Lobe::BlinnPhong];

    /// The shader def that picks the lobe in `candela::specular::specular` (none for Phong's,
    /// the modules' default).
    pub fn def(self) -> Option<&'static str> {
        match self {
            Lobe::Phong => None,
            Lobe::BlinnPhong => Some(BLINN_PHONG),
        }
    }

    /// Its bit in `candela::uber::shade_uber`'s flags (0 for Phong's).
    pub fn uber_flag(self) -> u32 {
        match self {
            Lobe::Phong => 0,
            Lobe::BlinnPhong => UBER_BLINN_PHONG,
        }
    }

    /// `phong` or `blinn_phong`, as in variant names.
    pub fn name(self) -> &'static str {
        match self {
            Lobe::Phong => "phong",
            Lobe::BlinnPhong => "blinn",
        }
    }
}

/// The lighting model's terms a shader computes: ambient, diffuse and the specular lobe, each
/// left out (its colour zero) or in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Terms {
    /// The ambient term.
    pub ambient: bool,
    /// The diffuse term.
    pub diffuse: bool,
    /// The specular term and its lobe, or none.
    pub specular: Option<Lobe>,
}

impl Terms {
    /// Every term with Phong's lobe: the modules without defs.
    pub const COMPLETE: Terms = Terms {
        ambient: true,
        diffuse: true,
        specular: Some(Lobe::Phong),
    };

    /// The terms `candela::uber::shade_uber`'s `flags` switch on.
    pub fn from_uber_flags(flags: u32) -> Terms {
        let lobe = if flags & UBER_BLINN_PHONG != 0 {
            Lobe::BlinnPhong
        } else {
            Lobe::Phong
        };
        Terms {
            ambient: flags & UBER_AMBIENT != 0,
            diffuse: flags & UBER_DIFFUSE != 0,
            specular: (flags & UBER_SPECULAR != 0).then_some(lobe),
        }
    }

    /// The flags of `candela::uber::shade_uber` that compute these terms.
    pub fn uber_flags(self) -> u32 {
        let mut flags = 0;
        if self.ambient {
            flags |= UBER_AMBIENT;
        }
        if self.diffuse {
            flags |= UBER_DIFFUSE;
        }
        if let Some(lobe) = self.specular {
            flags |= UBER_SPECULAR | lobe.uber_flag();
        }
        flags
    }
}

/// What the physically based shade (`candela::pbr`) computes: its terms, each left out or in,
/// and whether its specular lobe is compensated for multiple scattering. Without defs the
/// modules compute [`PbrTerms::COMPLETE`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PbrTerms {
    /// The ambient term, `light_ambient base_color`.
    pub ambient: bool,
    /// Burley's diffuse lobe.
    pub diffuse: bool,
    /// The Cook-Torrance specular lobe.
    pub specular: bool,
    /// The lobe times `energy_compensation(f0, specular_albedo(n.v, alpha))`
    /// ([`MULTISCATTER`]); only read with `specular`.
    pub multiscatter: bool,
}

impl PbrTerms {
    /// Every term, single scattering: the modules without defs.
    pub const COMPLETE: PbrTerms = PbrTerms {
        ambient: true,
        diffuse: true,
        specular: true,
        multiscatter: false,
    };

    /// Every term with the compensated lobe: the modules under [`MULTISCATTER`].
    pub const MULTISCATTER: PbrTerms = PbrTerms {
        multiscatter: true,
        ..PbrTerms::COMPLETE
    };
}

/// Where the lighting is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Shading {
    /// Per fragment: Phong shading.
    PerFragment,
    /// Per vertex, the colour interpolated: Gouraud shading.
    PerVertex,
}

/// How normals reach world space.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum NormalTransform {
    /// Not at all: the model matrix is a translation (or the identity).
    None,
    /// `M n`: the model matrix is a rotation times a uniform scale.
    Rigid,
    /// `N n` with N computed on the CPU in f64 and sent as a uniform (the lecture's advice).
    CpuMatrix,
    /// `normal_matrix(M) n` in the shader: the cofactor, for any M, nothing from the CPU.
    Cofactor,
}

/// The numeric path: the range of magnitudes over which the guards keep every result within its
/// bound. Both paths are finite for every finite input.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum NumericRange {
    /// The default: vectors with components below 2^63 and lengths of 2^-50 or more (or 0),
    /// model scales from 2^-20 to 2^20; `v * inverseSqrt(max(dot(v, v), 2^-126))` after a clamp.
    /// Every scene anyone draws: coordinates below 2^60 ([`ORDINARY_COORDINATE`]), distinct
    /// points more than 2^-49 apart.
    Ordinary,
    /// `CANDELA_FULL_RANGE`: a power-of-two scaling before each normalize and in the normal
    /// matrix, exact from 2^-126 to the largest f32.
    Full,
}

impl NumericRange {
    /// Both paths, the default first.
    pub const ALL: [NumericRange; 2] = [NumericRange::Ordinary, NumericRange::Full];

    /// The path's shader defs: none for the ordinary path, `CANDELA_FULL_RANGE` for the full one.
    pub fn defs(self) -> Vec<(String, ShaderDefValue)> {
        match self {
            NumericRange::Ordinary => Vec::new(),
            NumericRange::Full => vec![(FULL_RANGE.to_string(), ShaderDefValue::Bool(true))],
        }
    }

    /// `ordinary` or `full range`.
    pub fn label(self) -> &'static str {
        match self {
            NumericRange::Ordinary => "ordinary",
            NumericRange::Full => "full range",
        }
    }
}

/// The largest coordinate magnitude of the ordinary numeric path, 2^60: positions, lights and
/// the camera below it keep every difference that gets normalized inside that path's domain.
pub const ORDINARY_COORDINATE: f32 = 1.152_921_5e18;
/// The ordinary path's range of model scales (the nonzero singular values of the model matrix's
/// upper 3 x 3): 2^-20 to 2^20.
pub const ORDINARY_SCALES: (f64, f64) = (1.0 / 1_048_576.0, 1_048_576.0);

/// The kinds of light.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum LightKind {
    /// A direction, no position, no fade (`candela::directional`).
    Directional,
    /// A position, light in every direction, a falloff (`candela::point`).
    Point,
    /// A point light inside a cone (`candela::spot`).
    Spot,
}

impl LightKind {
    /// `directional`, `point` or `spot`.
    pub fn name(self) -> &'static str {
        match self {
            LightKind::Directional => "directional",
            LightKind::Point => "point",
            LightKind::Spot => "spot",
        }
    }
}

/// How many lights of each kind a specialised shader is composed for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct LightCounts {
    /// Directional lights.
    pub directional: u32,
    /// Point lights.
    pub point: u32,
    /// Spotlights.
    pub spot: u32,
}

impl LightCounts {
    /// One light of each kind: `candela::lights` without defs.
    pub const ONE_EACH: LightCounts = LightCounts {
        directional: 1,
        point: 1,
        spot: 1,
    };

    /// Every light.
    pub fn total(&self) -> u32 {
        self.directional + self.point + self.spot
    }

    /// The count of `kind`.
    pub fn of(&self, kind: LightKind) -> u32 {
        match kind {
            LightKind::Directional => self.directional,
            LightKind::Point => self.point,
            LightKind::Spot => self.spot,
        }
    }
}

impl std::fmt::Display for LightCounts {
    /// `2 directional, 0 point, 1 spot`.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} directional, {} point, {} spot",
            self.directional, self.point, self.spot
        )
    }
}
