//! One declaration per WGSL struct: its uniform layout in f32 and its f64 twin, from one list
//! of members.
//!
//! The layout derives encase's `ShaderType`, so WGSL's alignment rules (a `vec3` on 16 bytes, a
//! scalar packing into the slot after a `vec3`, a `mat3x3` as three 16-byte columns) place
//! every member and no padding is counted by hand; `tests/layout.rs` checks each layout's
//! offsets against naga's layouter for the WGSL struct. The twin has the same members in the
//! same order, glam's `DVec3`/`DMat4` and `f64` where the layout has `Vec3`/`Mat4` and `f32`,
//! named as glam names its f64 types (`DMaterial` for `Material`).

use glam::{DMat3, DMat4, DVec3, DVec4, Mat3, Mat4, Vec3, Vec4};

use crate::Error;

/// A member type of a layout and of its twin: exact from f32 to f64, rounding each component to
/// the nearest f32 the other way.
pub(crate) trait Widen: Copy {
    /// The member's type in the twin.
    type Wide: Copy;
    /// The same value in f64 (exact).
    fn widen(self) -> Self::Wide;
    /// The nearest f32 value.
    fn narrow(wide: Self::Wide) -> Self;
}

macro_rules! widen_as {
    ($($narrow:ty => $wide:ty, $to_wide:ident, $to_narrow:ident;)*) => {$(
        impl Widen for $narrow {
            type Wide = $wide;
            fn widen(self) -> $wide {
                self.$to_wide()
            }
            fn narrow(wide: $wide) -> Self {
                wide.$to_narrow()
            }
        }
    )*};
}

widen_as! {
    Vec3 => DVec3, as_dvec3, as_vec3;
    Vec4 => DVec4, as_dvec4, as_vec4;
    Mat3 => DMat3, as_dmat3, as_mat3;
    Mat4 => DMat4, as_dmat4, as_mat4;
}

impl Widen for f32 {
    type Wide = f64;
    fn widen(self) -> f64 {
        f64::from(self)
    }
    fn narrow(wide: f64) -> Self {
        wide as f32
    }
}

impl Widen for u32 {
    type Wide = u32;
    fn widen(self) -> u32 {
        self
    }
    fn narrow(wide: u32) -> Self {
        wide
    }
}

/// The twin's type for a layout member's type, spelled out so the documentation shows it.
macro_rules! wide {
    (Vec3) => {
        glam::DVec3
    };
    (Vec4) => {
        glam::DVec4
    };
    (Mat3) => {
        glam::DMat3
    };
    (Mat4) => {
        glam::DMat4
    };
    (f32) => {
        f64
    };
    (u32) => {
        u32
    };
}
pub(crate) use wide;

/// A struct laid out as WGSL lays it out in a uniform or storage buffer: each of candela's
/// layouts, for code that takes any of them (the GPU harness's struct arguments).
pub trait WgslLayout: Sized {
    /// Bytes of one value in a buffer, padding included.
    const SIZE: usize;
    /// The value's bytes as the shader reads them, [`WgslLayout::SIZE`] of them, padding zero.
    fn to_bytes(&self) -> Vec<u8>;
    /// The value from the first [`WgslLayout::SIZE`] bytes of a buffer (the inverse of
    /// [`WgslLayout::to_bytes`]); an [`Error::Input`] if there are fewer.
    fn from_bytes(bytes: &[u8]) -> Result<Self, Error>;
}

/// The bytes of any value that derives encase's `ShaderType`, as WGSL lays it out in a
/// storage buffer (the same as a uniform for every struct of candela's), padding zero: for a
/// struct of one's own that holds candela's layouts, as the benchmark's uniform does.
pub fn to_bytes<T>(value: &T) -> Vec<u8>
where
    T: encase::ShaderType + encase::internal::WriteInto,
{
    let mut buffer = encase::StorageBuffer::new(Vec::new());
    // Writing into a Vec cannot fail: it grows to what the value needs.
    match buffer.write(value) {
        Ok(()) => buffer.into_inner(),
        Err(_) => Vec::new(),
    }
}

/// A layout from the first `T::SHADER_SIZE` of `bytes`; an [`Error::Input`] naming `what` if
/// there are fewer.
pub(crate) fn from_bytes<T>(what: &str, bytes: &[u8]) -> Result<T, Error>
where
    T: encase::ShaderType + encase::ShaderSize + encase::internal::CreateFrom,
{
    let size = T::SHADER_SIZE.get() as usize;
    let Some(bytes) = bytes.get(..size) else {
        return Err(Error::Input(format!(
            "{} bytes are no {what} ({size} bytes)",
            bytes.len()
        )));
    };
    encase::StorageBuffer::new(bytes)
        .create()
        .map_err(|e| Error::Input(format!("{what}: {e}")))
}

/// Declares a WGSL struct's uniform layout and its f64 twin from one list of members: the two
/// structs, the conversions between them and the layout's bytes.
///
/// ```ignore
/// uniform! {
///     /// Docs of the layout.
///     pub struct Material;
///     /// Docs of the twin.
///     pub struct DMaterial;
///     {
///         /// Colour reflected under ambient light.
///         ambient: Vec3,
///         shininess: f32,
///     }
/// }
/// ```
macro_rules! uniform {
    (
        $(#[$meta:meta])*
        pub struct $name:ident;
        $(#[$twin_meta:meta])*
        pub struct $twin:ident;
        {
            $( $(#[$field_meta:meta])* $field:ident : $ty:ident, )*
        }
    ) => {
        $crate::layout::declare::uniform! {
            $(#[$meta])*
            pub struct $name;
            { $( $(#[$field_meta])* $field: $ty, )* }
        }

        $(#[$twin_meta])*
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct $twin {
            $( $(#[$field_meta])* pub $field: $crate::layout::declare::wide!($ty), )*
        }

        impl From<$name> for $twin {
            /// Each member in f64 (exact).
            fn from(value: $name) -> Self {
                use $crate::layout::declare::Widen;
                Self { $( $field: value.$field.widen(), )* }
            }
        }

        impl From<$twin> for $name {
            /// Each member rounded to the nearest f32.
            fn from(value: $twin) -> Self {
                use $crate::layout::declare::Widen;
                Self { $( $field: Widen::narrow(value.$field), )* }
            }
        }
    };
    (
        $(#[$meta:meta])*
        pub struct $name:ident;
        {
            $( $(#[$field_meta:meta])* $field:ident : $ty:ty, )*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, encase::ShaderType)]
        pub struct $name {
            $( $(#[$field_meta])* pub $field: $ty, )*
        }

        impl $crate::layout::WgslLayout for $name {
            const SIZE: usize = <Self as encase::ShaderSize>::SHADER_SIZE.get() as usize;
            fn to_bytes(&self) -> Vec<u8> {
                $crate::layout::declare::to_bytes(self)
            }
            fn from_bytes(bytes: &[u8]) -> Result<Self, $crate::Error> {
                $crate::layout::declare::from_bytes(stringify!($name), bytes)
            }
        }

        // The same, without the trait in scope.
        impl $name {
            #[doc = concat!(
                "Bytes of one `", stringify!($name), "` in a uniform or storage buffer, as WGSL ",
                "lays the struct out, padding included."
            )]
            pub const SIZE: usize = <Self as $crate::layout::WgslLayout>::SIZE;

            /// The struct's bytes as the shader reads them ([`Self::SIZE`] of them), padding
            /// zero.
            pub fn to_bytes(&self) -> Vec<u8> {
                $crate::layout::WgslLayout::to_bytes(self)
            }

            /// The struct from the first [`Self::SIZE`] bytes of a buffer (the inverse of
            /// `to_bytes`); an [`crate::Error::Input`] if there are fewer.
            pub fn from_bytes(bytes: &[u8]) -> Result<Self, $crate::Error> {
                <Self as $crate::layout::WgslLayout>::from_bytes(bytes)
            }
        }
    };
}
pub(crate) use uniform;
