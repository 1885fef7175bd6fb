//! A composed shader in another shading language, through naga's back ends: GLSL for OpenGL (the
//! lecture's own API) or Vulkan, SPIR-V for Vulkan, MSL for Metal, HLSL for Direct3D
//! (`candela compose FILE --lang glsl`).
//!
//! What every back end keeps as the WGSL has it:
//! - The clip-space position is written exactly as the shader computes it; no back end flips Y
//!   or remaps depth. The convention lies in the matrices the application uploads (candela's
//!   `Camera::view_proj` is WebGPU's, depth in [0, 1], as Vulkan, Metal and Direct3D use; an
//!   OpenGL program passes its own projection, or sets `glClipControl(GL_LOWER_LEFT,
//!   GL_ZERO_TO_ONE)`).
//! - Bindings: SPIR-V keeps `@group(g) @binding(b)` as `DescriptorSet g, Binding b`; HLSL writes
//!   `register(.b, space g)`; GLSL (4.20 or 3.10 es and later) numbers every bound resource
//!   0, 1, 2, ... in (group, binding) order, one number each, which OpenGL's per-kind binding
//!   points and Vulkan's one set both accept (older GLSL binds blocks by name); MSL numbers each
//!   entry point's buffers, textures and samplers the same way, each kind from 0, with the array
//!   sizes buffer, if one is needed, after the last buffer.
//! - Names: [`translate_composed`] starts from the readable WGSL ([`Composed::wgsl`]), so a GLSL
//!   reader sees `shade`, not naga_oil's decorated name; a back end renames only what its language
//!   reserves (GLSL's entry point is always `main`).
//!
//! ```
//! use candela::lang::{Lang, Options, translate_composed};
//! let mut shaders = candela::Shaders::new()?;
//! let composed = shaders.compose("lambert.wgsl", "#import candela::diffuse::lambert\n\
//!     @fragment fn fs(@location(0) n: vec3<f32>) -> @location(0) vec4<f32> {\n\
//!         return vec4<f32>(lambert(n, vec3<f32>(0.0, 0.0, 1.0)));\n}\n", &[])?;
//! let glsl = translate_composed("lambert.wgsl", &composed, Lang::Glsl, &Options::default())?;
//! let glsl = glsl.text().unwrap();
//! assert!(glsl.starts_with("#version 450 core"));
//! assert!(glsl.contains("float lambert(") && glsl.contains("void main()"));
//! # Ok::<(), candela::Error>(())
//! ```

use std::fmt;
use std::str::FromStr;

use naga::back::glsl;
use naga::valid::ModuleInfo;
use naga::{Module, ShaderStage};

use crate::{Composed, Error};

/// A shading language that candela writes a composed shader in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Lang {
    /// WGSL, as [`Composed::wgsl`] has it.
    #[default]
    Wgsl,
    /// GLSL of one entry point ([`Options::entry_point`]) and version ([`Options::glsl_version`]).
    Glsl,
    /// A SPIR-V binary (little-endian words) with every entry point, or the one chosen.
    Spirv,
    /// Metal Shading Language 2.0 with every entry point, or the one chosen.
    Msl,
    /// HLSL for shader model 5.1 with every entry point, or the one chosen.
    Hlsl,
}

impl Lang {
    /// Every language, in the order `--lang` lists them.
    pub const ALL: [Lang; 5] = [Lang::Wgsl, Lang::Glsl, Lang::Spirv, Lang::Msl, Lang::Hlsl];

    /// The name `--lang` takes: `wgsl`, `glsl`, `spirv`, `msl` or `hlsl`.
    pub fn name(self) -> &'static str {
        match self {
            Lang::Wgsl => "wgsl",
            Lang::Glsl => "glsl",
            Lang::Spirv => "spirv",
            Lang::Msl => "msl",
            Lang::Hlsl => "hlsl",
        }
    }

    /// The language's own name, for messages: `WGSL`, `GLSL`, `SPIR-V`, `MSL`, `HLSL`.
    pub fn title(self) -> &'static str {
        match self {
            Lang::Wgsl => "WGSL",
            Lang::Glsl => "GLSL",
            Lang::Spirv => "SPIR-V",
            Lang::Msl => "MSL",
            Lang::Hlsl => "HLSL",
        }
    }
}

impl fmt::Display for Lang {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Lang {
    type Err = Error;

    /// A language by [`Lang::name`], case-insensitively (`spv` is SPIR-V too).
    fn from_str(s: &str) -> Result<Self, Error> {
        let lower = s.to_ascii_lowercase();
        if lower == "spv" {
            return Ok(Lang::Spirv);
        }
        Lang::ALL
            .into_iter()
            .find(|l| l.name() == lower)
            .ok_or_else(|| {
                Error::Input(format!(
                    "unknown shading language `{s}`: expected wgsl, glsl, spirv, msl or hlsl"
                ))
            })
    }
}

/// How to translate: which entry point, and which GLSL.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The entry point to write, by its WGSL name. GLSL holds exactly one: without a name the
    /// shader's only entry point is taken, and a shader with several is refused with their list.
    /// For SPIR-V, MSL and HLSL a name keeps that entry point alone; without one all are written.
    /// WGSL always keeps every entry point, so a name is refused there.
    pub entry_point: Option<String>,
    /// The GLSL version: `450 core` by default, which both OpenGL 4.5 and Vulkan's GLSL
    /// (`glslangValidator -V`) accept. See [`parse_glsl_version`].
    pub glsl_version: glsl::Version,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            entry_point: None,
            glsl_version: glsl::Version::Desktop(450),
        }
    }
}

/// A GLSL version as `#version` writes it: `450`, `450 core`, `330 core` (OpenGL 3.3, the
/// lecture's), `300 es` or `300es` (OpenGL ES 3.0, WebGL 2), `310 es`, ... A version that naga
/// cannot write is refused with the ones it can.
pub fn parse_glsl_version(s: &str) -> Result<glsl::Version, Error> {
    let compact: String = s.split_whitespace().collect::<Vec<_>>().join(" ");
    let (number, es) = match compact.strip_suffix("es") {
        Some(number) => (number.trim_end(), true),
        None => (compact.strip_suffix(" core").unwrap_or(&compact), false),
    };
    let version = number.parse::<u16>().ok().map(|v| {
        if es {
            glsl::Version::new_gles(v)
        } else {
            glsl::Version::Desktop(v)
        }
    });
    match version {
        Some(v) if v.is_supported() => Ok(v),
        _ => Err(Error::Input(format!(
            "unsupported GLSL version `{s}`: naga writes core {} and es {}",
            list(glsl::SUPPORTED_CORE_VERSIONS),
            list(glsl::SUPPORTED_ES_VERSIONS)
        ))),
    }
}

fn list(versions: &[u16]) -> String {
    versions
        .iter()
        .map(u16::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A translated shader: text, or SPIR-V's binary.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Translated {
    /// WGSL, GLSL, MSL or HLSL source.
    Text(String),
    /// A SPIR-V module: its 32-bit words in little-endian byte order, as a `.spv` file holds them.
    Binary(Vec<u8>),
}

impl Translated {
    /// The source text, or `None` for SPIR-V.
    pub fn text(&self) -> Option<&str> {
        match self {
            Translated::Text(text) => Some(text),
            Translated::Binary(_) => None,
        }
    }

    /// The bytes to write to a file: the text as UTF-8, or the SPIR-V binary.
    pub fn bytes(&self) -> &[u8] {
        match self {
            Translated::Text(text) => text.as_bytes(),
            Translated::Binary(bytes) => bytes,
        }
    }
}

/// [`translate`] with the readable names of [`Composed::wgsl`]: the readable text is parsed and
/// validated again (it is valid on its own), so the output names items as the modules do.
/// `file` names the shader in errors.
pub fn translate_composed(
    file: &str,
    composed: &Composed,
    lang: Lang,
    options: &Options,
) -> Result<Translated, Error> {
    if lang == Lang::Wgsl {
        refuse_entry_for_wgsl(options)?;
        return Ok(Translated::Text(composed.wgsl.clone()));
    }
    let module = naga::front::wgsl::parse_str(&composed.wgsl).map_err(|e| Error::Validation {
        file: file.to_string(),
        message: format!(
            "its readable WGSL does not parse again: {}",
            e.emit_to_string(&composed.wgsl)
        ),
    })?;
    let readable = crate::validate(file, module)?;
    translate(file, &readable.module, &readable.info, lang, options)
}

/// Writes a validated module (and naga's `info` for it) in `lang`. `file` names the shader in
/// errors: a back end that cannot express something in the shader, an entry point that is not
/// there, or an `override` without a value is an [`Error::Translate`] naming the file, the
/// language and naga's reason.
///
/// Names are the module's own; for a module composed by naga_oil that means decorated names
/// (use [`translate_composed`] for readable ones).
pub fn translate(
    file: &str,
    module: &Module,
    info: &ModuleInfo,
    lang: Lang,
    options: &Options,
) -> Result<Translated, Error> {
    let fail = |message: String| Error::Translate {
        file: file.to_string(),
        lang: lang.title(),
        message,
    };
    if lang == Lang::Wgsl {
        refuse_entry_for_wgsl(options)?;
        return write_wgsl(module, info).map_err(fail);
    }
    let entry = match &options.entry_point {
        Some(name) => Some(
            module
                .entry_points
                .iter()
                .find(|ep| &ep.name == name)
                .ok_or_else(|| {
                    fail(format!(
                        "no entry point `{name}` (entry points: {})",
                        entry_points(module)
                    ))
                })?,
        ),
        None if lang == Lang::Glsl && module.entry_points.len() == 1 => module.entry_points.first(),
        None => None,
    };
    let entry = entry.map(|ep| (ep.stage, ep.name.clone()));
    // The back ends other than WGSL's take no `override`: give each its default value, as a
    // pipeline that sets no constants would.
    let (module, info) = naga::back::pipeline_constants::process_overrides(
        module,
        info,
        entry.as_ref().map(|(stage, name)| (*stage, name.as_str())),
        &Default::default(),
    )
    .map_err(|e| fail(crate::compose::error_chain(&e)))?;
    let (module, info) = (module.as_ref(), info.as_ref());
    match (lang, entry) {
        (Lang::Glsl, Some((stage, name))) => {
            write_glsl(module, info, stage, name, options.glsl_version)
        }
        (Lang::Glsl, None) => Err(format!(
            "GLSL holds one entry point; choose one (`--entry NAME`) of: {}",
            entry_points(module)
        )),
        (Lang::Spirv, entry) => write_spirv(module, info, entry),
        (Lang::Msl, entry) => write_msl(module, info, entry),
        (Lang::Hlsl, entry) => write_hlsl(module, info, entry),
        (Lang::Wgsl, _) => write_wgsl(module, info),
    }
    .map_err(fail)
}

fn write_wgsl(module: &Module, info: &ModuleInfo) -> Result<Translated, String> {
    naga::back::wgsl::write_string(module, info, naga::back::wgsl::WriterFlags::EXPLICIT_TYPES)
        .map(Translated::Text)
        .map_err(|e| crate::compose::error_chain(&e))
}

fn refuse_entry_for_wgsl(options: &Options) -> Result<(), Error> {
    match &options.entry_point {
        Some(name) => Err(Error::Input(format!(
            "WGSL keeps every entry point; `{name}` can only be chosen for glsl, spirv, msl or hlsl"
        ))),
        None => Ok(()),
    }
}

/// `vs (vertex), fs (fragment)`: the entry points for a message.
fn entry_points(module: &Module) -> String {
    if module.entry_points.is_empty() {
        return "none".to_string();
    }
    module
        .entry_points
        .iter()
        .map(|ep| format!("{} ({})", ep.name, stage_name(ep.stage)))
        .collect::<Vec<_>>()
        .join(", ")
}

fn stage_name(stage: ShaderStage) -> &'static str {
    match stage {
        ShaderStage::Vertex => "vertex",
        ShaderStage::Fragment => "fragment",
        ShaderStage::Compute => "compute",
        _ => "other stage",
    }
}

/// The module's bound globals in (group, binding) order.
fn bound_globals(
    module: &Module,
) -> Vec<(
    naga::Handle<naga::GlobalVariable>,
    &naga::GlobalVariable,
    naga::ResourceBinding,
)> {
    let mut bound: Vec<_> = module
        .global_variables
        .iter()
        .filter_map(|(handle, global)| global.binding.map(|b| (handle, global, b)))
        .collect();
    bound.sort_by_key(|&(_, _, b)| (b.group, b.binding));
    bound
}

fn write_glsl(
    module: &Module,
    info: &ModuleInfo,
    shader_stage: ShaderStage,
    entry_point: String,
    version: glsl::Version,
) -> Result<Translated, String> {
    let mut binding_map = glsl::BindingMap::default();
    for (i, (_, _, binding)) in bound_globals(module).into_iter().enumerate() {
        let slot = u8::try_from(i).map_err(|_| "more than 256 bound resources".to_string())?;
        binding_map.insert(binding, slot);
    }
    let options = glsl::Options {
        version,
        // The clip position as the shader computes it (the module docs say why).
        writer_flags: glsl::WriterFlags::empty(),
        binding_map,
        ..Default::default()
    };
    let pipeline = glsl::PipelineOptions {
        shader_stage,
        entry_point,
        multiview: None,
    };
    let mut text = String::new();
    glsl::Writer::new(
        &mut text,
        module,
        info,
        &options,
        &pipeline,
        naga::proc::BoundsCheckPolicies::default(),
    )
    .and_then(|mut w| w.write())
    .map_err(|e| format!("#version {version}: {}", crate::compose::error_chain(&e)))?;
    Ok(Translated::Text(text))
}

fn write_spirv(
    module: &Module,
    info: &ModuleInfo,
    entry: Option<(ShaderStage, String)>,
) -> Result<Translated, String> {
    use naga::back::spv;
    let options = spv::Options {
        // Names on everything, the same in debug and release builds; no clip-space flip.
        flags: spv::WriterFlags::DEBUG | spv::WriterFlags::LABEL_VARYINGS,
        // Bindings come from `@group` / `@binding` as they are.
        fake_missing_bindings: true,
        ..Default::default()
    };
    let pipeline = entry.map(|(shader_stage, entry_point)| spv::PipelineOptions {
        shader_stage,
        entry_point,
    });
    let words = spv::write_vec(module, info, &options, pipeline.as_ref())
        .map_err(|e| crate::compose::error_chain(&e))?;
    Ok(Translated::Binary(
        words.iter().flat_map(|w| w.to_le_bytes()).collect(),
    ))
}

fn write_msl(
    module: &Module,
    info: &ModuleInfo,
    entry: Option<(ShaderStage, String)>,
) -> Result<Translated, String> {
    use naga::back::msl;
    let mut per_entry_point_map = msl::EntryPointResourceMap::default();
    for (index, ep) in module.entry_points.iter().enumerate() {
        let used = info.get_entry_point(index);
        let mut resources = msl::EntryPointResources::default();
        let (mut buffers, mut textures, mut samplers) = (0u8, 0u8, 0u8);
        let next = |counter: &mut u8| {
            let slot = *counter;
            *counter = counter
                .checked_add(1)
                .ok_or_else(|| format!("entry point `{}` binds too many resources", ep.name))?;
            Ok::<u8, String>(slot)
        };
        for (handle, global, binding) in bound_globals(module) {
            if used[handle].is_empty() {
                continue;
            }
            let mut target = msl::BindTarget::default();
            match module.types[global.ty].inner {
                naga::TypeInner::Image { class, .. } => {
                    target.texture = Some(next(&mut textures)?);
                    target.mutable = matches!(class, naga::ImageClass::Storage { .. });
                }
                naga::TypeInner::Sampler { .. } => {
                    target.sampler = Some(msl::BindSamplerTarget::Resource(next(&mut samplers)?));
                }
                _ => {
                    target.buffer = Some(next(&mut buffers)?);
                    target.mutable = matches!(
                        global.space,
                        naga::AddressSpace::Storage { access }
                            if access.contains(naga::StorageAccess::STORE)
                    );
                }
            }
            resources.resources.insert(binding, target);
        }
        resources.sizes_buffer = Some(next(&mut buffers)?);
        per_entry_point_map.insert(ep.name.clone(), resources);
    }
    let options = msl::Options {
        lang_version: (2, 0),
        per_entry_point_map,
        fake_missing_bindings: false,
        ..Default::default()
    };
    let pipeline = msl::PipelineOptions {
        entry_point: entry,
        ..Default::default()
    };
    let (text, _) = msl::write_string(module, info, &options, &pipeline)
        .map_err(|e| crate::compose::error_chain(&e))?;
    Ok(Translated::Text(text))
}

fn write_hlsl(
    module: &Module,
    info: &ModuleInfo,
    entry: Option<(ShaderStage, String)>,
) -> Result<Translated, String> {
    use naga::back::hlsl;
    let options = hlsl::Options {
        // `register(bN, spaceG)` from `@group(G) @binding(N)`.
        fake_missing_bindings: true,
        ..Default::default()
    };
    let pipeline = hlsl::PipelineOptions { entry_point: entry };
    let mut text = String::new();
    let reflection = hlsl::Writer::new(&mut text, &options, &pipeline)
        .write(module, info, None)
        .map_err(|e| crate::compose::error_chain(&e))?;
    // The writer reports an entry point it could not write here rather than failing.
    for name in reflection.entry_point_names {
        name.map_err(|e| crate::compose::error_chain(&e))?;
    }
    Ok(Translated::Text(text))
}
