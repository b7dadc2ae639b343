//! SIMD lanes as a scalar: [`F64x4`] (four `f64`) and [`F32x8`] (eight `f32`) implement
//! nalgebra's [`RealField`], so they are a [`Real`](crate::Real) and every generated function
//! accepts them as `T`: one call evaluates four (eight) configurations.
//!
//! ```
//! use statics_runtime::nalgebra::{ComplexField, Vector2};
//! use statics_runtime::F64x4;
//!
//! let qs = [
//!     Vector2::new(0.1, 0.2),
//!     Vector2::new(-1.0, 0.5),
//!     Vector2::new(2.0, -0.3),
//!     Vector2::new(0.0, 1.5),
//! ];
//! let q = F64x4::pack(&qs); // SVector<F64x4, 2>: entry k holds entry k of the four vectors
//! assert_eq!(q[1].lanes(), [0.2, 0.5, -0.3, 1.5]);
//! let y = q.map(|x| ComplexField::sin(x) * x); // any arithmetic, lane by lane
//! let ys = F64x4::unpack(&y);
//! assert_eq!(ys[2][0], 2.0_f64.sin() * 2.0);
//! ```
//!
//! A derived robot takes lanes as any other scalar (the guide's "Generic scalars" has the
//! example): `F64x4::pack` the configurations, call, `F64x4::unpack` the result.
//!
//!
//! **Bits.** Every operation is lane-wise and the same as the scalar one: `+ − × ÷`, `√`
//! (correctly rounded in both), never fused; everything but the sine and cosine calls the `f64`
//! (`f32`) function of [`ComplexField`]/[`RealField`] lane by lane. Sines and cosines come from
//! the SIMD kernel of the scalar path ([`math::sin_cos_simd`](crate::math::sin_cos_simd)) on
//! **every** build, for all the lanes of all the angles of a call at once: a generated function's
//! `sin_cos_array` of `M` angles is `4 · M` (`8 · M`) angles for the kernel, which from 3 on runs
//! them in 4-lane AVX registers where the machine has them, even on the default build, and in
//! 8-lane AVX-512 ones in pairs of quads. So:
//! - a configuration gets the same bits in whichever lane it is, and from every function (`g`
//!   and the Jacobians share their sines exactly);
//! - lane `i` equals the scalar evaluation of configuration `i` **bit for bit** wherever the
//!   scalar path takes its sines from the kernel too: builds with AVX
//!   ([`math::SIMD_TRIG`](crate::math::SIMD_TRIG)), and robots with a loop form on any build;
//! - on the default build the scalar path of straight-line code calls libm per angle, and lane
//!   `i` agrees with it to rounding (each sine and cosine within 1 ulp of the true value on both
//!   sides).
//!
//! **Registers.** On the default x86-64 build (SSE2, `std`), a generated function called with
//! `F64x4` runs a second copy of itself compiled for AVX2 and FMA when the machine has them
//! (one test of three cached flags a call; `Real::in_widest_registers`): its four lanes are then one
//! AVX register, not two SSE2 ones. The same operations, so the same bits (a unit test compares
//! the two copies). The Panda's `g` per configuration, default build: 60 → 26 (the kernel) →
//! 17–18 (its AVX-512 lanes) → 13–14 ns (this), and 13 ns on a native AVX-512 build
//! (`docs/performance.md` §7). `F32x8` stays in the build's registers.
//!
//! `tests/lanes.rs` of the facade checks all three on the Panda (`g`, the TCP Jacobian, `τ_a` with
//! a wrench, `V`; and `F32x8` against `f32`).
//!
//! **What has no lane-wise meaning.** A `RealField` is ordered and answers single `bool`s; lanes
//! are not. Here `==` and `is_finite`, `is_sign_positive`, `is_positive` hold when they hold in
//! every lane; `partial_cmp` is `Some` only when all lanes compare the same way (so `<` means
//! "less in every lane"); `try_sqrt` is `Some` when every lane is non-negative; `max`, `min`,
//! `clamp`, `abs`, `signum` and `copysign` are lane-wise. Code that branches on such answers —
//! the solvers — would take one branch for all four configurations: use lanes for the generated
//! functions (straight-line code, no branches), and the solvers on `f64`. As nalgebra's
//! `SimdValue` these types are one lane (`LANES = 1`, `Element = Self`): nalgebra sees a scalar.

use crate::math::simd;
use approx::{AbsDiffEq, RelativeEq, UlpsEq};
use core::fmt;
use core::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};
use nalgebra::{ComplexField, Field, RealField, SMatrix, SimdValue};
use num_traits::{FromPrimitive, Num, One, Signed, Zero};
use simba::scalar::SubsetOf;

#[cfg(all(target_arch = "x86_64", not(target_feature = "avx")))]
mod quad;
/// `F64x4`'s lanes on x86-64 without AVX: plain scalar code that LLVM widens to the registers
/// of the function it is compiled in (`quad`), so `Real::in_widest_registers` can widen them.
#[cfg(all(target_arch = "x86_64", not(target_feature = "avx")))]
type Lanes4 = quad::Quad;
/// `F64x4`'s lanes: `wide`'s, in the build's own registers.
#[cfg(not(all(target_arch = "x86_64", not(target_feature = "avx"))))]
type Lanes4 = wide::f64x4;

/// `Real::in_widest_registers` where `F64x4` can be widened at run time.
#[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx")))]
pub(crate) mod wider {
    use super::F64x4;
    use crate::Real;
    use core::any::TypeId;
    use core::mem::{align_of, size_of};

    #[inline(always)]
    pub(crate) fn run<T: Real, R>(body: impl FnOnce() -> R) -> R {
        // A constant of `T` first, in an inline `const` block: where it is false (every
        // other scalar) the compiler does not instantiate `in_avx2` at all, so a derived
        // robot's `f64` functions compile once, as before.
        if const { size_of::<T>() == size_of::<F64x4>() && align_of::<T>() == align_of::<F64x4>() }
            && TypeId::of::<T>() == TypeId::of::<F64x4>()
            && avx2_fma()
        {
            // SAFETY: the machine has AVX, AVX2 and FMA, the features of `in_avx2`.
            return unsafe { in_avx2(body) };
        }
        body()
    }

    /// Whether this machine has AVX, AVX2 and FMA: three flags `std` caches.
    #[inline(always)]
    pub(super) fn avx2_fma() -> bool {
        std::is_x86_feature_detected!("avx")
            && std::is_x86_feature_detected!("avx2")
            && std::is_x86_feature_detected!("fma")
    }

    /// `body` compiled for AVX, AVX2 and FMA: generated code passes it as an `inline(always)`
    /// closure, so the whole generated function is compiled here a second time.
    ///
    /// # Safety
    /// The machine must have AVX, AVX2 and FMA.
    #[target_feature(enable = "avx,avx2,fma")]
    unsafe fn in_avx2<R>(body: impl FnOnce() -> R) -> R {
        body()
    }
}

/// `Real::in_widest_registers` elsewhere: the build's registers are the widest it uses.
#[cfg(not(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx"))))]
pub(crate) mod wider {
    use crate::Real;

    #[inline(always)]
    pub(crate) fn run<T: Real, R>(body: impl FnOnce() -> R) -> R {
        body()
    }
}

macro_rules! lanes {
    ($(#[$doc:meta])* $name:ident, $wide:ty, $e:ty, $n:literal, $other:ty, $trig:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug)]
        #[repr(transparent)]
        pub struct $name($wide);

        impl $name {
            /// The number of lanes.
            pub const LANES: usize = $n;

            /// Lanes from their values.
            #[inline(always)]
            pub fn from_lanes(lanes: [$e; $n]) -> Self {
                Self(<$wide>::new(lanes))
            }

            /// Every lane `v`.
            #[inline(always)]
            pub fn splat(v: $e) -> Self {
                Self(<$wide>::splat(v))
            }

            /// The values of the lanes.
            #[inline(always)]
            pub fn lanes(self) -> [$e; $n] {
                self.0.to_array()
            }

            /// Lane `i` (panics if `i` is not below the number of lanes).
            #[inline(always)]
            pub fn lane(self, i: usize) -> $e {
                self.lanes()[i]
            }

            /// A vector (or matrix) of lanes from one per lane: lane `i` of entry `k` is entry
            /// `k` of `values[i]`.
            pub fn pack<const R: usize, const C: usize>(
                values: &[SMatrix<$e, R, C>; $n],
            ) -> SMatrix<Self, R, C> {
                SMatrix::from_fn(|r, c| Self::from_lanes(core::array::from_fn(|i| values[i][(r, c)])))
            }

            /// The inverse of [`pack`](Self::pack): one vector (matrix) per lane.
            pub fn unpack<const R: usize, const C: usize>(
                m: &SMatrix<Self, R, C>,
            ) -> [SMatrix<$e, R, C>; $n] {
                core::array::from_fn(|i| m.map(|v| v.lane(i)))
            }

            #[inline(always)]
            fn map(self, f: impl Fn($e) -> $e) -> Self {
                Self::from_lanes(self.lanes().map(f))
            }

            #[inline(always)]
            fn zip_map(self, o: Self, f: impl Fn($e, $e) -> $e) -> Self {
                let (a, b) = (self.lanes(), o.lanes());
                Self::from_lanes(core::array::from_fn(|i| f(a[i], b[i])))
            }

            #[inline(always)]
            fn all(self, f: impl Fn($e) -> bool) -> bool {
                self.lanes().into_iter().all(f)
            }
        }

        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "[")?;
                for (i, v) in self.lanes().iter().enumerate() {
                    if i > 0 {
                        write!(f, ", ")?;
                    }
                    fmt::Display::fmt(v, f)?;
                }
                write!(f, "]")
            }
        }

        impl PartialEq for $name {
            /// Equal in every lane.
            fn eq(&self, o: &Self) -> bool {
                self.lanes() == o.lanes()
            }
        }

        impl PartialOrd for $name {
            /// `Some` when every lane compares the same way.
            fn partial_cmp(&self, o: &Self) -> Option<core::cmp::Ordering> {
                let (a, b) = (self.lanes(), o.lanes());
                let first = a[0].partial_cmp(&b[0])?;
                a.iter()
                    .zip(&b)
                    .all(|(x, y)| x.partial_cmp(y) == Some(first))
                    .then_some(first)
            }
        }

        impl Add for $name {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                Self(self.0 + o.0)
            }
        }
        impl Sub for $name {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                Self(self.0 - o.0)
            }
        }
        impl Mul for $name {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                Self(self.0 * o.0)
            }
        }
        impl Div for $name {
            type Output = Self;
            #[inline(always)]
            fn div(self, o: Self) -> Self {
                Self(self.0 / o.0)
            }
        }
        impl Rem for $name {
            type Output = Self;
            #[inline(always)]
            fn rem(self, o: Self) -> Self {
                self.zip_map(o, |a, b| a % b)
            }
        }
        impl Neg for $name {
            type Output = Self;
            #[inline(always)]
            fn neg(self) -> Self {
                Self(-self.0)
            }
        }
        impl AddAssign for $name {
            #[inline(always)]
            fn add_assign(&mut self, o: Self) {
                *self = *self + o;
            }
        }
        impl SubAssign for $name {
            #[inline(always)]
            fn sub_assign(&mut self, o: Self) {
                *self = *self - o;
            }
        }
        impl MulAssign for $name {
            #[inline(always)]
            fn mul_assign(&mut self, o: Self) {
                *self = *self * o;
            }
        }
        impl DivAssign for $name {
            #[inline(always)]
            fn div_assign(&mut self, o: Self) {
                *self = *self / o;
            }
        }
        impl RemAssign for $name {
            #[inline(always)]
            fn rem_assign(&mut self, o: Self) {
                *self = *self % o;
            }
        }

        impl Zero for $name {
            #[inline(always)]
            fn zero() -> Self {
                Self::splat(0.0)
            }
            fn is_zero(&self) -> bool {
                self.all(|v| v == 0.0)
            }
        }
        impl One for $name {
            #[inline(always)]
            fn one() -> Self {
                Self::splat(1.0)
            }
        }
        impl Num for $name {
            type FromStrRadixErr = <$e as Num>::FromStrRadixErr;
            fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
                <$e as Num>::from_str_radix(s, radix).map(Self::splat)
            }
        }
        impl FromPrimitive for $name {
            fn from_i64(n: i64) -> Option<Self> {
                <$e as FromPrimitive>::from_i64(n).map(Self::splat)
            }
            fn from_u64(n: u64) -> Option<Self> {
                <$e as FromPrimitive>::from_u64(n).map(Self::splat)
            }
            fn from_f64(n: f64) -> Option<Self> {
                <$e as FromPrimitive>::from_f64(n).map(Self::splat)
            }
        }
        impl Signed for $name {
            fn abs(&self) -> Self {
                Self(self.0.abs())
            }
            fn abs_sub(&self, o: &Self) -> Self {
                self.zip_map(*o, |a, b| Signed::abs_sub(&a, &b))
            }
            fn signum(&self) -> Self {
                self.map(|v| Signed::signum(&v))
            }
            fn is_positive(&self) -> bool {
                self.all(|v| Signed::is_positive(&v))
            }
            fn is_negative(&self) -> bool {
                self.all(|v| Signed::is_negative(&v))
            }
        }

        impl AbsDiffEq for $name {
            type Epsilon = Self;
            fn default_epsilon() -> Self {
                Self::splat(<$e as AbsDiffEq>::default_epsilon())
            }
            fn abs_diff_eq(&self, o: &Self, eps: Self) -> bool {
                let (a, b, e) = (self.lanes(), o.lanes(), eps.lanes());
                (0..$n).all(|i| a[i].abs_diff_eq(&b[i], e[i]))
            }
        }
        impl RelativeEq for $name {
            fn default_max_relative() -> Self {
                Self::splat(<$e as RelativeEq>::default_max_relative())
            }
            fn relative_eq(&self, o: &Self, eps: Self, rel: Self) -> bool {
                let (a, b, e, r) = (self.lanes(), o.lanes(), eps.lanes(), rel.lanes());
                (0..$n).all(|i| a[i].relative_eq(&b[i], e[i], r[i]))
            }
        }
        impl UlpsEq for $name {
            fn default_max_ulps() -> u32 {
                <$e as UlpsEq>::default_max_ulps()
            }
            fn ulps_eq(&self, o: &Self, eps: Self, ulps: u32) -> bool {
                let (a, b, e) = (self.lanes(), o.lanes(), eps.lanes());
                (0..$n).all(|i| a[i].ulps_eq(&b[i], e[i], ulps))
            }
        }

        impl SimdValue for $name {
            const LANES: usize = 1;
            type Element = Self;
            type SimdBool = bool;
            #[inline(always)]
            fn splat(v: Self) -> Self {
                v
            }
            #[inline(always)]
            fn extract(&self, _: usize) -> Self {
                *self
            }
            #[inline(always)]
            unsafe fn extract_unchecked(&self, _: usize) -> Self {
                *self
            }
            #[inline(always)]
            fn replace(&mut self, _: usize, v: Self) {
                *self = v
            }
            #[inline(always)]
            unsafe fn replace_unchecked(&mut self, _: usize, v: Self) {
                *self = v
            }
            #[inline(always)]
            fn select(self, cond: bool, other: Self) -> Self {
                if cond {
                    self
                } else {
                    other
                }
            }
        }
        impl Field for $name {}

        impl SubsetOf<$name> for $name {
            #[inline(always)]
            fn to_superset(&self) -> Self {
                *self
            }
            #[inline(always)]
            fn from_superset_unchecked(v: &Self) -> Self {
                *v
            }
            #[inline(always)]
            fn is_in_subset(_: &Self) -> bool {
                true
            }
        }
        /// A number is every lane that value (the conversion of generated code's constants).
        impl SubsetOf<$name> for $e {
            #[inline(always)]
            fn to_superset(&self) -> $name {
                $name::splat(*self)
            }
            #[inline(always)]
            fn from_superset_unchecked(v: &$name) -> $e {
                v.lane(0)
            }
            #[inline(always)]
            fn is_in_subset(v: &$name) -> bool {
                v.all(|x| x == v.lane(0))
            }
        }
        /// The other float type converts as it converts to this lane's type (`as`).
        impl SubsetOf<$name> for $other {
            #[inline(always)]
            fn to_superset(&self) -> $name {
                $name::splat(*self as $e)
            }
            #[inline(always)]
            fn from_superset_unchecked(v: &$name) -> $other {
                v.lane(0) as $other
            }
            #[inline(always)]
            fn is_in_subset(v: &$name) -> bool {
                v.all(|x| x == v.lane(0))
            }
        }

        impl ComplexField for $name {
            type RealField = Self;
            #[inline(always)]
            fn from_real(re: Self) -> Self {
                re
            }
            #[inline(always)]
            fn real(self) -> Self {
                self
            }
            #[inline(always)]
            fn imaginary(self) -> Self {
                Self::zero()
            }
            #[inline(always)]
            fn modulus(self) -> Self {
                Self(self.0.abs())
            }
            #[inline(always)]
            fn modulus_squared(self) -> Self {
                self * self
            }
            fn argument(self) -> Self {
                self.map(ComplexField::argument)
            }
            #[inline(always)]
            fn norm1(self) -> Self {
                Self(self.0.abs())
            }
            #[inline(always)]
            fn scale(self, factor: Self) -> Self {
                self * factor
            }
            #[inline(always)]
            fn unscale(self, factor: Self) -> Self {
                self / factor
            }
            fn floor(self) -> Self {
                self.map(ComplexField::floor)
            }
            fn ceil(self) -> Self {
                self.map(ComplexField::ceil)
            }
            fn round(self) -> Self {
                self.map(ComplexField::round)
            }
            fn trunc(self) -> Self {
                self.map(ComplexField::trunc)
            }
            fn fract(self) -> Self {
                self.map(ComplexField::fract)
            }
            fn mul_add(self, a: Self, b: Self) -> Self {
                let (x, y, z) = (self.lanes(), a.lanes(), b.lanes());
                Self::from_lanes(core::array::from_fn(|i| ComplexField::mul_add(x[i], y[i], z[i])))
            }
            #[inline(always)]
            fn abs(self) -> Self {
                Self(self.0.abs())
            }
            fn hypot(self, o: Self) -> Self {
                self.zip_map(o, ComplexField::hypot)
            }
            #[inline(always)]
            fn recip(self) -> Self {
                Self::one() / self
            }
            #[inline(always)]
            fn conjugate(self) -> Self {
                self
            }
            #[inline(always)]
            fn sin(self) -> Self {
                self.sin_cos().0
            }
            #[inline(always)]
            fn cos(self) -> Self {
                self.sin_cos().1
            }
            /// The lanes through the SIMD kernel, on every build (see the module docs).
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                let ([s], [c]) = $trig(&[self]);
                (s, c)
            }
            fn tan(self) -> Self {
                self.map(ComplexField::tan)
            }
            fn asin(self) -> Self {
                self.map(ComplexField::asin)
            }
            fn acos(self) -> Self {
                self.map(ComplexField::acos)
            }
            fn atan(self) -> Self {
                self.map(ComplexField::atan)
            }
            fn sinh(self) -> Self {
                self.map(ComplexField::sinh)
            }
            fn cosh(self) -> Self {
                self.map(ComplexField::cosh)
            }
            fn tanh(self) -> Self {
                self.map(ComplexField::tanh)
            }
            fn asinh(self) -> Self {
                self.map(ComplexField::asinh)
            }
            fn acosh(self) -> Self {
                self.map(ComplexField::acosh)
            }
            fn atanh(self) -> Self {
                self.map(ComplexField::atanh)
            }
            fn log(self, base: Self) -> Self {
                self.zip_map(base, ComplexField::log)
            }
            fn log2(self) -> Self {
                self.map(ComplexField::log2)
            }
            fn log10(self) -> Self {
                self.map(ComplexField::log10)
            }
            fn ln(self) -> Self {
                self.map(ComplexField::ln)
            }
            fn ln_1p(self) -> Self {
                self.map(ComplexField::ln_1p)
            }
            /// Lane-wise and correctly rounded, as the scalar square root.
            #[inline(always)]
            fn sqrt(self) -> Self {
                Self(self.0.sqrt())
            }
            fn exp(self) -> Self {
                self.map(ComplexField::exp)
            }
            fn exp2(self) -> Self {
                self.map(ComplexField::exp2)
            }
            fn exp_m1(self) -> Self {
                self.map(ComplexField::exp_m1)
            }
            fn powi(self, n: i32) -> Self {
                self.map(|v| ComplexField::powi(v, n))
            }
            fn powf(self, n: Self) -> Self {
                self.zip_map(n, ComplexField::powf)
            }
            fn powc(self, n: Self) -> Self {
                self.zip_map(n, ComplexField::powc)
            }
            fn cbrt(self) -> Self {
                self.map(ComplexField::cbrt)
            }
            /// Finite in every lane.
            fn is_finite(&self) -> bool {
                self.all(|v| v.is_finite())
            }
            /// `Some` when every lane is non-negative.
            fn try_sqrt(self) -> Option<Self> {
                self.all(|v| v >= 0.0).then(|| ComplexField::sqrt(self))
            }
        }

        impl RealField for $name {
            fn is_sign_positive(&self) -> bool {
                self.all(|v| v.is_sign_positive())
            }
            fn is_sign_negative(&self) -> bool {
                self.all(|v| v.is_sign_negative())
            }
            fn copysign(self, sign: Self) -> Self {
                self.zip_map(sign, RealField::copysign)
            }
            fn max(self, o: Self) -> Self {
                self.zip_map(o, RealField::max)
            }
            fn min(self, o: Self) -> Self {
                self.zip_map(o, RealField::min)
            }
            fn clamp(self, min: Self, max: Self) -> Self {
                RealField::min(RealField::max(self, min), max)
            }
            fn atan2(self, o: Self) -> Self {
                self.zip_map(o, RealField::atan2)
            }
            fn min_value() -> Option<Self> {
                <$e as RealField>::min_value().map(Self::splat)
            }
            fn max_value() -> Option<Self> {
                <$e as RealField>::max_value().map(Self::splat)
            }
            fn pi() -> Self {
                Self::splat(<$e as RealField>::pi())
            }
            fn two_pi() -> Self {
                Self::splat(<$e as RealField>::two_pi())
            }
            fn frac_pi_2() -> Self {
                Self::splat(<$e as RealField>::frac_pi_2())
            }
            fn frac_pi_3() -> Self {
                Self::splat(<$e as RealField>::frac_pi_3())
            }
            fn frac_pi_4() -> Self {
                Self::splat(<$e as RealField>::frac_pi_4())
            }
            fn frac_pi_6() -> Self {
                Self::splat(<$e as RealField>::frac_pi_6())
            }
            fn frac_pi_8() -> Self {
                Self::splat(<$e as RealField>::frac_pi_8())
            }
            fn frac_1_pi() -> Self {
                Self::splat(<$e as RealField>::frac_1_pi())
            }
            fn frac_2_pi() -> Self {
                Self::splat(<$e as RealField>::frac_2_pi())
            }
            fn frac_2_sqrt_pi() -> Self {
                Self::splat(<$e as RealField>::frac_2_sqrt_pi())
            }
            fn e() -> Self {
                Self::splat(<$e as RealField>::e())
            }
            fn log2_e() -> Self {
                Self::splat(<$e as RealField>::log2_e())
            }
            fn log10_e() -> Self {
                Self::splat(<$e as RealField>::log10_e())
            }
            fn ln_2() -> Self {
                Self::splat(<$e as RealField>::ln_2())
            }
            fn ln_10() -> Self {
                Self::splat(<$e as RealField>::ln_10())
            }
        }
    };
}

lanes!(
    /// Four `f64` lanes as one scalar: a generated function called with `T = F64x4` evaluates
    /// four configurations (one AVX register, or two SSE2/NEON registers, chosen at compile
    /// time by `wide`; on the default x86-64 build, AVX at run time where the machine has
    /// AVX2). See the [module docs](self) for packing and what has no lane-wise meaning.
    F64x4,
    Lanes4,
    f64,
    4,
    f32,
    sin_cos_f64x4
);

lanes!(
    /// Eight `f32` lanes as one scalar: a generated function called with `T = F32x8`
    /// evaluates eight configurations. Its sines and cosines go through the `f64` kernel, as
    /// `f32`'s do. See the [module docs](self).
    F32x8,
    wide::f32x8,
    f32,
    8,
    f64,
    sin_cos_f32x8
);

/// `(sin, cos)` of every lane of every entry, by the SIMD kernel: all `4 · M` angles in one
/// call (so in 4-lane AVX registers, where the machine has them).
// Loops, not `array::map`: LLVM left `map`'s monomorphisations out of line. Forced inline in
// release builds, as the scalars' `math::sin_cos_lanes`: LLVM left it out of line, and the
// lanes went through memory.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn sin_cos_f64x4<const M: usize>(x: &[F64x4; M]) -> ([F64x4; M], [F64x4; M]) {
    let mut quads = [wide::f64x4::ZERO; M];
    for (q, v) in quads.iter_mut().zip(x) {
        *q = bytemuck::cast(v.0);
    }
    let (sq, cq) = simd::sin_cos_quads(&quads);
    let (mut s, mut c) = (*x, *x);
    for (((si, ci), sv), cv) in s.iter_mut().zip(c.iter_mut()).zip(&sq).zip(&cq) {
        (*si, *ci) = (F64x4(bytemuck::cast(*sv)), F64x4(bytemuck::cast(*cv)));
    }
    (s, c)
}

/// `(sin, cos)` of every lane of every entry, as `f32`'s: through the `f64` kernel, rounded once,
/// in two calls of `4 · M` angles (the low and the high four lanes).
#[inline]
pub(crate) fn sin_cos_f32x8<const M: usize>(x: &[F32x8; M]) -> ([F32x8; M], [F32x8; M]) {
    let (mut low, mut high) = ([wide::f64x4::ZERO; M], [wide::f64x4::ZERO; M]);
    for ((l, h), v) in low.iter_mut().zip(high.iter_mut()).zip(x) {
        let v = v.lanes();
        let widen = |q: [f32; 4]| wide::f64x4::new(q.map(f64::from));
        (*l, *h) = (
            widen([v[0], v[1], v[2], v[3]]),
            widen([v[4], v[5], v[6], v[7]]),
        );
    }
    let ((sl, cl), (sh, ch)) = (simd::sin_cos_quads(&low), simd::sin_cos_quads(&high));
    let join = |low: &wide::f64x4, high: &wide::f64x4| {
        let (low, high) = (low.to_array(), high.to_array());
        let mut v = [0.0_f32; 8];
        for i in 0..4 {
            (v[i], v[4 + i]) = (low[i] as f32, high[i] as f32);
        }
        F32x8::from_lanes(v)
    };
    let (mut s, mut c) = (*x, *x);
    for (si, (a, b)) in s.iter_mut().zip(sl.iter().zip(&sh)) {
        *si = join(a, b);
    }
    for (ci, (a, b)) in c.iter_mut().zip(cl.iter().zip(&ch)) {
        *ci = join(a, b);
    }
    (s, c)
}

#[cfg(all(
    test,
    target_arch = "x86_64",
    feature = "std",
    not(target_feature = "avx")
))]
mod tests {
    use super::F64x4;
    use nalgebra::{ComplexField, RealField};

    /// Every operation generated code uses, on lanes, sines and cosines included.
    #[inline(always)]
    fn arithmetic([a, b, c]: [F64x4; 3]) -> [F64x4; 7] {
        let (s, co) = crate::math::sin_cos_array([a, b, c, a + b, b * c, a - c]);
        [
            a * b + c,
            a / b - c * s[3],
            ComplexField::sqrt(ComplexField::abs(a) + b * b),
            -a * co[4] + RealField::max(b, c),
            ComplexField::powi(c, 3) - s[0] * co[1],
            s[2] * s[5] + co[0] * co[2] - co[3] * co[5],
            ComplexField::mul_add(a, b, c) + RealField::atan2(a, c),
        ]
    }

    /// The same bits from a function's second copy in AVX2 registers (the path generated code
    /// takes on this machine when it has AVX2 and FMA) as from the build's SSE2 registers.
    #[test]
    fn widened_registers_give_the_same_bits() {
        if !super::wider::avx2_fma() {
            eprintln!("this machine has no AVX2 and FMA: nothing to compare");
            return;
        }
        let mut state = 0x2545_F491_4F6C_DD1D_u64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 * 20.0 - 10.0
        };
        for _ in 0..20_000 {
            let x: [F64x4; 3] =
                core::array::from_fn(|_| F64x4::from_lanes(core::array::from_fn(|_| next())));
            let wide = <F64x4 as crate::Real>::in_widest_registers(
                #[inline(always)]
                move || arithmetic(x),
            );
            let build = arithmetic(x);
            for (w, b) in wide.iter().zip(&build) {
                let bits = |v: &F64x4| v.lanes().map(f64::to_bits);
                assert_eq!(bits(w), bits(b), "{x:?}");
            }
        }
    }
}
