//! The argument and result types of a [`super::Call`], with WGSL's buffer layout of each, and
//! the types of candela's structs read from the composed WGSL instead of restated here.

use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

use naga_oil::compose::Composer;

use super::kernel::Aliases;
use crate::Error;

/// The WGSL type of one argument or of the result, packed as consecutive f32s in the buffers.
#[derive(Clone, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ArgType {
    /// `f32`: 1 float.
    F32,
    /// `vec2<f32>`: 2 floats.
    Vec2,
    /// `vec3<f32>`: 3 floats.
    Vec3,
    /// `vec4<f32>`: 4 floats.
    Vec4,
    /// `mat3x3<f32>`: 9 floats, column by column.
    Mat3x3,
    /// `mat4x4<f32>`: 16 floats, column by column. Arguments only.
    Mat4x4,
    /// `u32`, passed as the bits of one f32 (`f32::from_bits`). Arguments only.
    U32,
    /// A struct built from its members in order, e.g. `candela::material::Material` with
    /// `[Vec3, Vec3, Vec3, F32]` (10 floats). Arguments only.
    Struct {
        /// The struct's full path, `module::path::Name`.
        path: String,
        /// The members' types, in declaration order.
        fields: Vec<ArgType>,
    },
    /// A fixed-size array, `array<element, len>`, such as a member of
    /// `candela::lights::Lights`. Arguments only.
    Array {
        /// The element type.
        element: Box<ArgType>,
        /// The number of elements.
        len: usize,
    },
}

impl ArgType {
    /// How many f32s one value takes in the packed buffers.
    pub fn floats(&self) -> usize {
        match self {
            ArgType::F32 => 1,
            ArgType::Vec2 => 2,
            ArgType::Vec3 => 3,
            ArgType::Vec4 => 4,
            ArgType::Mat3x3 => 9,
            ArgType::Mat4x4 => 16,
            ArgType::U32 => 1,
            ArgType::Struct { fields, .. } => fields.iter().map(ArgType::floats).sum(),
            ArgType::Array { element, len } => element.floats() * len,
        }
    }

    /// `candela::material::Material`, its members read from the composed `candela::material`.
    ///
    /// Should that fail (it cannot for the embedded modules, which the tests compose), the struct
    /// comes back without members, and a kernel taking it reports why instead of composing.
    pub fn material() -> Self {
        Self::derived("candela::material::Material")
    }

    /// `candela::scene::Camera`, its members read from the composed `candela::scene`.
    pub fn camera() -> Self {
        Self::derived("candela::scene::Camera")
    }

    /// `candela::material::Light`, its members read from the composed `candela::material`.
    pub fn light() -> Self {
        Self::derived("candela::material::Light")
    }

    /// The struct `path` (`candela::module::Name`) of one of candela's modules, with its members'
    /// types as naga reads them from the composed module, so that the argument layout follows
    /// the WGSL declaration rather than a copy of it. Derived once per path and cached.
    ///
    /// A struct whose members are not all [`ArgType`]s (arrays, atomics, other scalars) is an
    /// [`Error::Input`] naming the member.
    pub fn candela_struct(path: &str) -> Result<Self, Error> {
        Self::candela_struct_with_defs(path, &[])
    }

    /// [`ArgType::candela_struct`] as the module composes with `defs`: a struct whose members
    /// depend on shader defs (`candela::lights::Lights`, whose arrays have the lengths of
    /// `CANDELA_POINT_LIGHTS` and the like). Derived once per path and defs, and cached.
    pub fn candela_struct_with_defs(
        path: &str,
        defs: &[(String, naga_oil::compose::ShaderDefValue)],
    ) -> Result<Self, Error> {
        type Cache = HashMap<String, Result<ArgType, String>>;
        static DERIVED: OnceLock<Mutex<Cache>> = OnceLock::new();
        let cache = DERIVED.get_or_init(Default::default);
        let poisoned = || Error::Input("the struct cache was poisoned by a panic".into());
        let key = format!("{path} {defs:?}");
        if let Some(known) = cache.lock().map_err(|_| poisoned())?.get(&key) {
            return known.clone().map_err(Error::Input);
        }
        // Composed outside the lock: composition takes milliseconds, and a second thread
        // deriving the same struct only repeats the work.
        let derived = derive_struct(path, defs);
        cache
            .lock()
            .map_err(|_| poisoned())?
            .entry(key)
            .or_insert(derived)
            .clone()
            .map_err(Error::Input)
    }

    fn derived(path: &str) -> Self {
        Self::candela_struct(path).unwrap_or_else(|_| ArgType::Struct {
            path: path.to_string(),
            fields: Vec::new(),
        })
    }

    /// The type's alignment in bytes in a buffer, WGSL's `AlignOf`: a `vec3<f32>` aligns to 16, a
    /// struct to its most aligned member (a uniform buffer also rounds a struct member's
    /// alignment up to 16, which none of candela's structs need).
    pub fn align(&self) -> usize {
        match self {
            ArgType::F32 | ArgType::U32 => 4,
            ArgType::Vec2 => 8,
            ArgType::Vec3 | ArgType::Vec4 | ArgType::Mat3x3 | ArgType::Mat4x4 => 16,
            ArgType::Struct { fields, .. } => fields.iter().map(ArgType::align).max().unwrap_or(4),
            ArgType::Array { element, .. } => element.align(),
        }
    }

    /// The distance between an array's elements, WGSL's stride: the element's size rounded up
    /// to its alignment.
    fn stride(element: &ArgType) -> usize {
        element.size().next_multiple_of(element.align())
    }

    /// The type's size in bytes in a buffer, WGSL's `SizeOf`: a `mat3x3<f32>` is three columns of 16 bytes, a struct ends on its alignment.
    pub fn size(&self) -> usize {
        match self {
            ArgType::F32 | ArgType::U32 => 4,
            ArgType::Vec2 => 8,
            ArgType::Vec3 => 12,
            ArgType::Vec4 => 16,
            ArgType::Mat3x3 => 48,
            ArgType::Mat4x4 => 64,
            ArgType::Struct { fields, .. } => {
                let end = self.offsets().last().copied().unwrap_or(0)
                    + fields.last().map_or(0, ArgType::size);
                end.next_multiple_of(self.align())
            }
            ArgType::Array { element, len } => Self::stride(element) * len,
        }
    }

    /// The byte offsets of a struct's members in a buffer, by WGSL's layout rules (empty for
    /// other types).
    pub fn offsets(&self) -> Vec<usize> {
        let ArgType::Struct { fields, .. } = self else {
            return Vec::new();
        };
        let mut end = 0usize;
        fields
            .iter()
            .map(|f| {
                let at = end.next_multiple_of(f.align());
                end = at + f.size();
                at
            })
            .collect()
    }

    /// A value as a kernel takes it, from the value's bytes as WGSL lays it out in a buffer
    /// (e.g. `bytemuck::bytes_of(&material)`): the floats of every member in order, without
    /// padding. `bytes` must be [`ArgType::size`] long.
    pub fn pack(&self, bytes: &[u8]) -> Result<Vec<f32>, Error> {
        if bytes.len() != self.size() {
            return Err(Error::Input(format!(
                "{} bytes is not a {self:?} ({} bytes)",
                bytes.len(),
                self.size()
            )));
        }
        let mut out = Vec::with_capacity(self.floats());
        self.each_float(0, &mut |at| {
            let word = [bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]];
            out.push(f32::from_ne_bytes(word));
        });
        Ok(out)
    }

    /// The inverse of [`ArgType::pack`]: a value's buffer bytes from the floats a kernel takes,
    /// padding zero. `floats` must be [`ArgType::floats`] long.
    pub fn unpack(&self, floats: &[f32]) -> Result<Vec<u8>, Error> {
        if floats.len() != self.floats() {
            return Err(Error::Input(format!(
                "{} floats is not a {self:?} ({} floats)",
                floats.len(),
                self.floats()
            )));
        }
        let mut bytes = vec![0; self.size()];
        let mut next = floats.iter();
        self.each_float(0, &mut |at| {
            if let Some(x) = next.next() {
                bytes[at..at + 4].copy_from_slice(&x.to_ne_bytes());
            }
        });
        Ok(bytes)
    }

    /// Calls `f` with the byte offset of each of the value's floats, in packing order.
    fn each_float(&self, base: usize, f: &mut impl FnMut(usize)) {
        match self {
            ArgType::Mat3x3 => (0..9).for_each(|i| f(base + 16 * (i / 3) + 4 * (i % 3))),
            ArgType::Struct { fields, .. } => {
                for (field, at) in fields.iter().zip(self.offsets()) {
                    field.each_float(base + at, f);
                }
            }
            ArgType::Array { element, len } => {
                let stride = Self::stride(element);
                for i in 0..*len {
                    element.each_float(base + i * stride, f);
                }
            }
            _ => (0..self.floats()).for_each(|i| f(base + 4 * i)),
        }
    }

    pub(super) fn expr(&self, aliases: &Aliases, at: &mut usize) -> String {
        let mut read = |n: usize| {
            let parts: Vec<String> = (0..n)
                .map(|i| format!("input[base + {}u]", *at + i))
                .collect();
            *at += n;
            parts.join(", ")
        };
        match self {
            ArgType::F32 => read(1),
            ArgType::Vec2 => format!("vec2<f32>({})", read(2)),
            ArgType::Vec3 => format!("vec3<f32>({})", read(3)),
            ArgType::Vec4 => format!("vec4<f32>({})", read(4)),
            ArgType::Mat3x3 => format!("mat3x3<f32>({})", read(9)),
            ArgType::Mat4x4 => format!("mat4x4<f32>({})", read(16)),
            ArgType::U32 => format!("bitcast<u32>({})", read(1)),
            ArgType::Struct { path, fields } => {
                let members: Vec<String> = fields.iter().map(|f| f.expr(aliases, at)).collect();
                format!("{}({})", aliases.item(path), members.join(", "))
            }
            ArgType::Array { element, len } => {
                let elements: Vec<String> = (0..*len).map(|_| element.expr(aliases, at)).collect();
                format!("{}({})", self.wgsl_type(aliases), elements.join(", "))
            }
        }
    }

    /// The type as WGSL names it in the kernel (structs by their import alias).
    fn wgsl_type(&self, aliases: &Aliases) -> String {
        match self {
            ArgType::F32 => "f32".into(),
            ArgType::Vec2 => "vec2<f32>".into(),
            ArgType::Vec3 => "vec3<f32>".into(),
            ArgType::Vec4 => "vec4<f32>".into(),
            ArgType::Mat3x3 => "mat3x3<f32>".into(),
            ArgType::Mat4x4 => "mat4x4<f32>".into(),
            ArgType::U32 => "u32".into(),
            ArgType::Struct { path, .. } => aliases.item(path),
            ArgType::Array { element, len } => {
                format!("array<{}, {len}>", element.wgsl_type(aliases))
            }
        }
    }

    pub(super) fn components(&self) -> Result<Vec<String>, Error> {
        Ok(match self {
            ArgType::F32 => vec![String::new()],
            ArgType::Vec2 => [".x", ".y"].map(String::from).to_vec(),
            ArgType::Vec3 => [".x", ".y", ".z"].map(String::from).to_vec(),
            ArgType::Vec4 => [".x", ".y", ".z", ".w"].map(String::from).to_vec(),
            ArgType::Mat3x3 => (0..9)
                .map(|i| format!("[{}]{}", i / 3, [".x", ".y", ".z"][i % 3]))
                .collect(),
            ArgType::Struct { path, .. } => {
                return Err(Error::Input(format!(
                    "a kernel cannot return a struct ({path})"
                )));
            }
            ArgType::Mat4x4 | ArgType::U32 | ArgType::Array { .. } => {
                return Err(Error::Input(format!("a kernel cannot return {self:?}")));
            }
        })
    }

    pub(super) fn paths<'a>(&'a self, out: &mut Vec<&'a str>) -> Result<(), Error> {
        if let ArgType::Struct { path, fields } = self {
            if fields.is_empty() {
                // A struct left without members by a failed derivation: say why.
                let why = ArgType::candela_struct(path).err().map_or_else(
                    || "WGSL structs have at least one member".to_string(),
                    |e| e.to_string(),
                );
                return Err(Error::Input(format!("{path} has no members: {why}")));
            }
            out.push(path);
            for field in fields {
                field.paths(out)?;
            }
        }
        if let ArgType::Array { element, .. } = self {
            element.paths(out)?;
        }
        Ok(())
    }
}

/// Composes a probe that declares a variable of the struct `path`, and reads the struct's members
/// from the naga module: naga_oil keeps only the imported items a shader uses.
fn derive_struct(
    path: &str,
    defs: &[(String, naga_oil::compose::ShaderDefValue)],
) -> Result<ArgType, String> {
    let (module, name) = path
        .rsplit_once("::")
        .ok_or_else(|| format!("`{path}` is not a struct path such as candela::material::Light"))?;
    if crate::find_module(module).is_none_or(|m| m.import_path != module) {
        return Err(format!("{module} is not one of candela's modules"));
    }
    let probe =
        format!("#import {module} as probed\nvar<private> candela_probe: probed::{name};\n");
    let composed = crate::Shaders::new()
        .and_then(|mut shaders| shaders.compose("candela_probe.wgsl", &probe, defs))
        .map_err(|e| format!("composing a probe of {path}: {e}"))?;
    let types = &composed.module.types;
    let decorated = Composer::decorated_name(Some(module), name);
    let (handle, _) = types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some(decorated.as_str()))
        .ok_or_else(|| format!("{path} is not a struct of {module}"))?;
    from_naga(types, handle, path)
}

/// The argument type of a naga type; `what` names it in errors.
fn from_naga(
    types: &naga::UniqueArena<naga::Type>,
    handle: naga::Handle<naga::Type>,
    what: &str,
) -> Result<ArgType, String> {
    use naga::{Scalar, TypeInner, VectorSize as S};
    let ty = &types[handle];
    Ok(match &ty.inner {
        TypeInner::Scalar(Scalar::F32) => ArgType::F32,
        TypeInner::Scalar(Scalar::U32) => ArgType::U32,
        TypeInner::Vector {
            size,
            scalar: Scalar::F32,
        } => match size {
            S::Bi => ArgType::Vec2,
            S::Tri => ArgType::Vec3,
            S::Quad => ArgType::Vec4,
        },
        TypeInner::Matrix {
            columns: S::Tri,
            rows: S::Tri,
            scalar: Scalar::F32,
        } => ArgType::Mat3x3,
        TypeInner::Matrix {
            columns: S::Quad,
            rows: S::Quad,
            scalar: Scalar::F32,
        } => ArgType::Mat4x4,
        TypeInner::Array {
            base,
            size: naga::ArraySize::Constant(len),
            ..
        } => ArgType::Array {
            element: Box::new(from_naga(types, *base, &format!("{what}[]"))?),
            len: len.get() as usize,
        },
        TypeInner::Struct { members, .. } => {
            let path = ty
                .name
                .as_deref()
                .and_then(undecorated)
                .ok_or_else(|| format!("{what}: a struct outside candela's modules"))?;
            let fields = members
                .iter()
                .map(|m| {
                    let member = format!("{path}.{}", m.name.as_deref().unwrap_or("?"));
                    from_naga(types, m.ty, &member)
                })
                .collect::<Result<_, _>>()?;
            ArgType::Struct { path, fields }
        }
        other => return Err(format!("{what}: {other:?} has no ArgType")),
    })
}

/// `candela::module::Name` for a struct name as naga_oil decorates it in a composed module.
fn undecorated(decorated: &str) -> Option<String> {
    crate::MODULES.iter().find_map(|m| {
        let suffix = Composer::decorated_name(Some(m.import_path), "");
        let name = decorated.strip_suffix(&suffix)?;
        Some(format!("{}::{name}", m.import_path))
    })
}
