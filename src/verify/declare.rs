//! A function's GPU case declared with the Rust types of its WGSL arguments and result.
//!
//! A [`Declaration`] names the WGSL function and gives its domain's sampler, its edge and stress
//! sets and its check, each over a tuple of Rust values (`(Vec3, Vec3)` for
//! `lambert(normal: vec3<f32>, light_dir: vec3<f32>)`). The call's argument and result types, the
//! packing of every input and the reading of every result follow from those types, so no case
//! lists a type or counts a float by hand, and a tuple that disagrees with the WGSL signature is
//! found on the CPU (the cases' signature test) before any GPU runs.

use glam::{Mat3, Mat4, Vec2, Vec3, Vec4};
use rand::rngs::StdRng;

use super::{Args, Case, Measure};
use crate::gpu::{ArgType, Call};
use crate::variant::NumericRange;

/// A Rust value that stands for one WGSL argument or result: its type and how it travels.
pub trait Arg: Clone + Send + Sync + 'static {
    /// The WGSL type.
    fn arg_type() -> ArgType;
    /// Appends the value's packed floats (see [`ArgType::pack`]).
    fn pack_into(&self, out: &mut Vec<f32>);
    /// Reads the next argument of this type.
    fn read(args: &mut Args<'_>) -> Self;
}

macro_rules! plain_arg {
    ($t:ty, $ty:ident, $read:ident, |$v:ident, $out:ident| $pack:expr) => {
        impl Arg for $t {
            fn arg_type() -> ArgType {
                ArgType::$ty
            }
            fn pack_into(&self, $out: &mut Vec<f32>) {
                let $v = self;
                $pack
            }
            fn read(args: &mut Args<'_>) -> Self {
                args.$read()
            }
        }
    };
}

plain_arg!(f32, F32, f32, |v, out| out.push(*v));
plain_arg!(u32, U32, u32, |v, out| out.push(f32::from_bits(*v)));
plain_arg!(Vec2, Vec2, vec2, |v, out| out.extend(v.to_array()));
plain_arg!(Vec3, Vec3, vec3, |v, out| out.extend(v.to_array()));
plain_arg!(Vec4, Vec4, vec4, |v, out| out.extend(v.to_array()));
plain_arg!(Mat3, Mat3x3, mat3, |v, out| out.extend(v.to_cols_array()));
plain_arg!(Mat4, Mat4x4, mat4, |v, out| out.extend(v.to_cols_array()));

/// One of candela's structs, whose Rust layout type's bytes are its buffer layout.
macro_rules! struct_arg {
    ($t:ty, $path:literal) => {
        impl Arg for $t {
            fn arg_type() -> ArgType {
                crate::verify::cases::strukt($path)
            }
            fn pack_into(&self, out: &mut Vec<f32>) {
                out.extend(crate::verify::cases::packed(&Self::arg_type(), self));
            }
            fn read(args: &mut Args<'_>) -> Self {
                args.uniform()
            }
        }
    };
}

struct_arg!(crate::layout::Material, "candela::material::Material");
struct_arg!(crate::layout::Light, "candela::material::Light");
struct_arg!(crate::layout::PbrMaterial, "candela::pbr::PbrMaterial");
struct_arg!(crate::layout::Camera, "candela::scene::Camera");
struct_arg!(
    crate::layout::DirectionalLight,
    "candela::directional::DirectionalLight"
);
struct_arg!(crate::layout::PointLight, "candela::point::PointLight");
struct_arg!(crate::layout::SpotLight, "candela::spot::SpotLight");
struct_arg!(
    crate::layout::PackedLight,
    "candela::light_list::PackedLight"
);

/// A function's arguments: a tuple of [`Arg`]s in the WGSL signature's order.
pub trait ArgList: Clone + Send + Sync + 'static {
    /// The WGSL types, in order.
    fn arg_types() -> Vec<ArgType>;
    /// The packed floats of every argument, in order.
    fn pack(&self) -> Vec<f32>;
    /// Reads every argument, in order.
    fn read(args: &mut Args<'_>) -> Self;
}

macro_rules! arg_list {
    ($($t:ident $v:ident),+) => {
        impl<$($t: Arg),+> ArgList for ($($t,)+) {
            fn arg_types() -> Vec<ArgType> {
                vec![$($t::arg_type()),+]
            }
            fn pack(&self) -> Vec<f32> {
                let ($($v,)+) = self;
                let mut out = Vec::new();
                $($v.pack_into(&mut out);)+
                out
            }
            fn read(args: &mut Args<'_>) -> Self {
                ($($t::read(args),)+)
            }
        }
    };
}

arg_list!(A a);
arg_list!(A a, B b);
arg_list!(A a, B b, C c);
arg_list!(A a, B b, C c, D d);
arg_list!(A a, B b, C c, D d, E e);
arg_list!(A a, B b, C c, D d, E e, F f);
arg_list!(A a, B b, C c, D d, E e, F f, G g);
arg_list!(A a, B b, C c, D d, E e, F f, G g, H h);

/// One public WGSL function's GPU case, over its arguments `A` and its result `R`.
pub struct Declaration<A: ArgList, R: Arg> {
    /// The function's full path, `candela::<module>::<name>`.
    pub function: &'static str,
    /// The domain the random inputs come from, on each numeric path where they differ.
    pub domain: &'static str,
    /// Which WGSL accuracy rules the bound is built from.
    pub rule: &'static str,
    /// One random element from the domain of the numeric path.
    pub sample: fn(&mut StdRng, NumericRange) -> A,
    /// Hand-picked elements: degenerate, extreme and textbook inputs.
    pub edges: fn() -> Vec<A>,
    /// Stress elements: adversarial sets built from the degenerate cases of each argument.
    pub stress: fn() -> Vec<A>,
    /// Compares the GPU's result for one element with the twin, within the bound, on the
    /// numeric path the kernel was composed for.
    pub check: fn(A, R, NumericRange) -> Measure,
}

impl<A: ArgList, R: Arg> Declaration<A, R> {
    /// The untyped case the sweep runs: the call's types from `A` and `R`, every element packed
    /// by them and every result read by them.
    pub fn case(self) -> Case {
        let Declaration {
            function,
            domain,
            rule,
            sample,
            edges,
            stress,
            check,
        } = self;
        Case {
            call: Call::new(function, A::arg_types(), R::arg_type()),
            domain,
            rule,
            sample: Box::new(move |rng, range| sample(rng, range).pack()),
            edges: Box::new(move || edges().iter().map(ArgList::pack).collect()),
            stress: Box::new(move || stress().iter().map(ArgList::pack).collect()),
            check: Box::new(move |args, gpu, range| {
                let ret = [R::arg_type()];
                let mut result = Args::new(&ret, gpu);
                let value = R::read(&mut result);
                let measure = check(A::read(args), value, range);
                match result.finish() {
                    Ok(()) => measure,
                    // A result of the wrong size measured nothing.
                    Err(_) => Measure {
                        ratio: f64::NAN,
                        ..measure
                    },
                }
            }),
        }
    }
}
