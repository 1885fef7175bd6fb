//! Reading one element's packed arguments by the call's argument types, instead of by offsets.

use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};

use crate::gpu::ArgType;
use crate::layout::{Camera, WgslLayout};
use crate::{Error, Light, Material};

/// A cursor over one element's packed arguments, driven by the [`crate::gpu::Call`]'s argument
/// types: each method returns the next argument, so a check reads its inputs in the call's order
/// without counting floats.
///
/// Asking for a type other than the call's at that position, or for more arguments than the
/// call has, gives zeros and records the mistake; [`Args::finish`] reports it (and arguments left
/// unread), and the sweep counts the element as failed with that message.
///
/// ```
/// use candela::gpu::ArgType;
/// use candela::verify::Args;
/// let types = [ArgType::Vec3, ArgType::F32];
/// let mut a = Args::new(&types, &[0.0, 0.6, 0.8, 32.0]);
/// let (l, s) = (a.vec3(), a.f32());
/// assert_eq!((l.y, s), (0.6, 32.0));
/// assert!(a.finish().is_ok());
/// ```
#[derive(Debug)]
pub struct Args<'a> {
    types: &'a [ArgType],
    floats: &'a [f32],
    /// The next argument's index and its first float.
    next: usize,
    at: usize,
    error: Option<String>,
}

impl<'a> Args<'a> {
    /// A cursor at the first of the arguments `types`, packed in `floats`.
    pub fn new(types: &'a [ArgType], floats: &'a [f32]) -> Self {
        Self {
            types,
            floats,
            next: 0,
            at: 0,
            error: None,
        }
    }

    /// The next argument's floats if its type is `wanted` (named `name` in the error), else
    /// `None`, the mistake recorded.
    fn take(&mut self, wanted: impl Fn(&ArgType) -> bool, name: &str) -> Option<&'a [f32]> {
        let Some(ty) = self.types.get(self.next) else {
            self.fail(format!(
                "read a {name} after the call's last argument ({} of them)",
                self.types.len()
            ));
            return None;
        };
        let Some(floats) = self.floats.get(self.at..self.at + ty.floats()) else {
            self.fail(format!(
                "argument {} ({ty:?}) runs past the element's {} floats",
                self.next,
                self.floats.len()
            ));
            return None;
        };
        if !wanted(ty) {
            self.fail(format!(
                "read argument {} as a {name}, but the call passes a {ty:?}",
                self.next
            ));
            return None;
        }
        self.next += 1;
        self.at += floats.len();
        Some(floats)
    }

    fn fail(&mut self, message: String) {
        self.error.get_or_insert(message);
    }

    fn exact(&mut self, ty: ArgType, name: &str) -> Option<&'a [f32]> {
        self.take(|t| *t == ty, name)
    }

    /// The next argument, an `f32`.
    pub fn f32(&mut self) -> f32 {
        self.exact(ArgType::F32, "f32").map_or(0.0, |f| f[0])
    }

    /// The next argument, a `u32` (passed as the bits of an f32).
    pub fn u32(&mut self) -> u32 {
        self.exact(ArgType::U32, "u32")
            .map_or(0, |f| f[0].to_bits())
    }

    /// The next argument, a `vec2<f32>`.
    pub fn vec2(&mut self) -> Vec2 {
        self.exact(ArgType::Vec2, "vec2<f32>")
            .map_or(Vec2::ZERO, Vec2::from_slice)
    }

    /// The next argument, a `vec3<f32>`.
    pub fn vec3(&mut self) -> Vec3 {
        self.exact(ArgType::Vec3, "vec3<f32>")
            .map_or(Vec3::ZERO, Vec3::from_slice)
    }

    /// The next argument, a `vec4<f32>`.
    pub fn vec4(&mut self) -> Vec4 {
        self.exact(ArgType::Vec4, "vec4<f32>")
            .map_or(Vec4::ZERO, Vec4::from_slice)
    }

    /// The next argument, a `mat3x3<f32>`.
    pub fn mat3(&mut self) -> Mat3 {
        self.exact(ArgType::Mat3x3, "mat3x3<f32>")
            .map_or(Mat3::ZERO, Mat3::from_cols_slice)
    }

    /// The next argument, a `mat4x4<f32>`.
    pub fn mat4(&mut self) -> Mat4 {
        self.exact(ArgType::Mat4x4, "mat4x4<f32>")
            .map_or(Mat4::ZERO, Mat4::from_cols_slice)
    }

    /// The next argument, a `candela::material::Material`.
    pub fn material(&mut self) -> Material {
        self.uniform_of(&ArgType::material())
    }

    /// The next argument, a `candela::material::Light`.
    pub fn light(&mut self) -> Light {
        self.uniform_of(&ArgType::light())
    }

    /// The next argument, a `candela::scene::Camera`.
    pub fn camera(&mut self) -> Camera {
        self.uniform_of(&ArgType::camera())
    }

    /// The next argument, a struct, as the Rust type `T` whose bytes are the struct's buffer
    /// layout (see [`ArgType::unpack`]); a `T` of another size is a mistake.
    pub fn uniform<T: WgslLayout + Default>(&mut self) -> T {
        let ty = self.types.get(self.next).cloned();
        match ty {
            Some(ty @ ArgType::Struct { .. }) => self.uniform_of(&ty),
            _ => {
                self.take(|_| false, "struct");
                T::default()
            }
        }
    }

    /// The next argument, a struct of any size, as its buffer bytes (see [`ArgType::unpack`]):
    /// for structs whose layout depends on shader defs, such as `candela::lights::Lights`.
    pub fn struct_bytes(&mut self) -> Vec<u8> {
        let ty = self.types.get(self.next).cloned();
        let Some(ty @ ArgType::Struct { .. }) = ty else {
            self.take(|_| false, "struct");
            return Vec::new();
        };
        let Some(floats) = self.exact(ty.clone(), "struct") else {
            return Vec::new();
        };
        ty.unpack(floats).unwrap_or_else(|e| {
            self.fail(e.to_string());
            Vec::new()
        })
    }

    fn uniform_of<T: WgslLayout + Default>(&mut self, ty: &ArgType) -> T {
        let ArgType::Struct { path, .. } = ty else {
            self.fail(format!("{ty:?} is not a struct"));
            return T::default();
        };
        let Some(floats) = self.exact(ty.clone(), path) else {
            return T::default();
        };
        match ty.unpack(floats) {
            Ok(bytes) if bytes.len() == T::SIZE => T::from_bytes(&bytes).unwrap_or_default(),
            Ok(bytes) => {
                self.fail(format!(
                    "{path} is {} bytes, the Rust type {} is {}",
                    bytes.len(),
                    std::any::type_name::<T>(),
                    T::SIZE
                ));
                T::default()
            }
            Err(e) => {
                self.fail(e.to_string());
                T::default()
            }
        }
    }

    /// Whether every argument was read, each as the call's type: the first mistake if not.
    pub fn finish(&self) -> Result<(), Error> {
        if let Some(error) = &self.error {
            return Err(Error::Input(error.clone()));
        }
        if self.next < self.types.len() {
            return Err(Error::Input(format!(
                "read {} of the call's {} arguments",
                self.next,
                self.types.len()
            )));
        }
        Ok(())
    }
}
