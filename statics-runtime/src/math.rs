//! Scalar functions called by generated code.
//!
//! Generated code calls these instead of inherent `f64` methods so that it compiles under
//! `no_std` (through nalgebra's `libm` back end) and stays generic over any
//! [`nalgebra::RealField`] scalar without changing the emitter.
//!
//! # Trigonometry
//!
//! Every sine and cosine of generated code goes through one function: [`sin_cos_array`],
//! which a generated function calls once with all the distinct angles whose sine and cosine it
//! needs (`sin_cos`, `sin` and `cos` call it with one angle). Built with AVX
//! ([`SIMD_TRIG`]: `-C target-cpu=native` on a recent x86-64, or `-C target-feature=+avx`), it
//! runs the SIMD kernel [`sin_cos_simd`] for `f64` and `f32`; on the SSE2 baseline every angle
//! is libm's, as before the kernel existed, except in robots that call [`kernel`] instead: a
//! loop form, or any function of 3 angles or more, which is every robot but the smallest (the
//! seed's 2R keeps libm). There the kernel runs in the 4 AVX lanes it finds at run time, and on
//! an AMD EPYC it is faster even in place in straight-line code, whose arithmetic overlaps
//! libm's calls: the Panda's `g` took 0.68 of the time of its copy with libm and its hand
//! Jacobian 0.77 (`docs/performance.md` §7). Either way one build gives one answer per angle,
//! in every function and every call. Arrays of lane types ([`F64x4`], [`F32x8`]) take the
//! kernel on every build, for all their lanes at once ([`crate::lanes`]).
//!
//! The kernel (for `f64`, and `f32` evaluated in `f64` and rounded) evaluates the angles in
//! SIMD lanes by the `wide` crate's vector types (which pick the instructions at compile time
//! from `target_feature`: 4 lanes with AVX, 2 × 2 lanes with the SSE2 baseline, NEON on
//! aarch64, scalar code elsewhere) running fdlibm's algorithm: a Cody–Waite reduction by π/2 in
//! four parts into a double-double, then fdlibm's minimax polynomials (evaluated by Estrin's
//! scheme, for a shorter chain of dependent operations). On an x86-64 `std` build without AVX
//! in its target features (the default build), the lanes are chosen at run time
//! (`math/simd/x86.rs`, as glibc's `sincos` picks its FMA variant): a machine with AVX and FMA
//! runs the kernel fused (one rounding per multiply-add) in 4-lane AVX registers for every
//! array, and one with AVX only runs it unfused in 4 lanes for arrays of 3 angles or more. The
//! build's own lanes fuse where the build has FMA (`-C target-cpu=native` on a recent x86-64;
//! aarch64). So the kernel has two sets of bits, fused and unfused, each within an ulp; one
//! build on one machine gives an angle the same bits whichever lane, array or function it is
//! computed in: `g(q)` and the Jacobians share their terms exactly, and every call gives the
//! same bits. (Until 2026-12-24 the kernel was never fused, and its bits were the same on every
//! build and machine; `docs/performance.md` §7 has the measurements of both.)
//!
//! Accuracy: at most 1 ulp over |x| ≤ [`TRIG_KERNEL_BOUND`] (measured against a double-double
//! reference by `statics-runtime/tests/trig_accuracy.rs`; the figure and the command are in
//! `docs/performance.md`). Beyond that bound, and for infinities and NaN, the element is
//! computed by libm ([`ComplexField::sin_cos`]) instead. Any other scalar (dual numbers) calls
//! [`ComplexField::sin_cos`] per element, which keeps derivatives exact.

use crate::lanes::{self, F32x8, F64x4};
use core::any::Any;
use nalgebra::{ComplexField, RealField};

pub(crate) mod simd;

#[doc(hidden)]
pub use simd::sin_cos_build_lanes;

/// The scalars generated code works with: any [`RealField`] that is `Copy` — `f32`, `f64`,
/// forward-mode dual numbers such as num-dual's `Dual64`.
pub trait Real: RealField + Copy {
    /// Runs `body`, the body of a generated function with scalar `T`: as it is, or, for
    /// [`F64x4`] on an x86-64 `std` build without AVX (the default build) on a machine with AVX2
    /// and FMA, in a second copy of it compiled for those features, where its four lanes are one
    /// AVX register instead of two SSE2 ones.
    ///
    /// The same operations either way, each correctly rounded, so the same bits (`tests/lanes.rs`
    /// compares lanes with the scalar evaluation on both paths); the trigonometry picks its own
    /// lanes at run time as before (`math::sin_cos_array`). Measured on the Panda, default build,
    /// per configuration: `g` 17.2–17.5 → 13.0–13.9 ns, the flange Jacobian 22.8–23.3 → 16.9–18.5
    /// (`examples/min_time.rs`, binaries in turn; `docs/performance.md` §7). For every other
    /// scalar, and on other builds, this is `body()` and nothing more: the test is a constant of
    /// `T`, and the second copy is not even compiled.
    ///
    /// Generated code calls it (`T::in_widest_registers(…)`); the blanket impl below is the
    /// only one, so no scalar can change it.
    #[doc(hidden)]
    #[inline(always)]
    fn in_widest_registers<R>(body: impl FnOnce() -> R) -> R {
        lanes::wider::run::<Self, R>(body)
    }
}

impl<T: RealField + Copy> Real for T {}

/// A constant or an `f64` parameter as a `T` (the one conversion point of generated code).
#[inline(always)]
pub fn num<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

pub use simd::TRIG_KERNEL_BOUND;

/// `(sin x, cos x)` of every entry of `x`, in one call: what generated code calls with all the
/// angles of a function.
///
/// With AVX ([`SIMD_TRIG`]), `f64` and `f32` entries are evaluated in SIMD lanes by
/// [`sin_cos_simd`] (see the [module docs](self)): deterministic, at most 1 ulp for
/// |x| ≤ [`TRIG_KERNEL_BOUND`], libm beyond. Otherwise, and for any other scalar, every entry
/// is [`ComplexField::sin_cos`].
///
/// ```
/// use statics_runtime::math::sin_cos_array;
/// let (s, c) = sin_cos_array([0.5_f64, 1.0, 2.0]);
/// assert!((s[1] - 1.0_f64.sin()).abs() <= f64::EPSILON);
/// assert!((c[2] - 2.0_f64.cos()).abs() <= f64::EPSILON);
/// ```
// `#[inline]`, not `inline(always)`: forced inlining into every generated function made debug
// builds of many derived robots (the 320 of `tests/random_robots.rs`) take over 13 GB; release
// builds still inline where it pays.
#[inline]
pub fn sin_cos_array<T: Real, const M: usize>(x: [T; M]) -> ([T; M], [T; M]) {
    if let Some(sc) = sin_cos_of_lanes(&x) {
        return sc;
    }
    if !SIMD_TRIG {
        return sin_cos_libm(x);
    }
    kernel::sin_cos_array(x)
}

/// `Some` for arrays of lane types (`[F64x4; M]`, `[F32x8; M]`): every lane of every entry by
/// the SIMD kernel at once, on every build (`4 · M` or `8 · M` angles, so wide lanes pay even
/// on the default build: [`crate::lanes`]).
// Forced inline in release builds (for other scalars it is no code): out of line, the lanes
// went through memory (native `F64x4` Panda `g`: 62% of its time in this function).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn sin_cos_of_lanes<T: Real, const M: usize>(x: &[T; M]) -> Option<([T; M], [T; M])> {
    let (mut s, mut c) = (*x, *x);
    if let Some(v) = (x as &dyn Any).downcast_ref::<[F64x4; M]>() {
        let (vs, vc) = lanes::sin_cos_f64x4(v);
        write_back(&mut s, vs);
        write_back(&mut c, vc);
    } else if let Some(v) = (x as &dyn Any).downcast_ref::<[F32x8; M]>() {
        let (vs, vc) = lanes::sin_cos_f32x8(v);
        write_back(&mut s, vs);
        write_back(&mut c, vc);
    } else {
        return None;
    }
    Some((s, c))
}

/// The body of [`kernel::sin_cos_array`] (here for the kernel's private helpers).
// Forced inline in release builds, not in debug ones (see `sin_cos_array`). LLVM stopped
// inlining it when the chunk loop became a closure (`simd::by_quads`), and out of line the
// native build's Panda `g` took 53 against 36 ns (`docs/performance.md` §7): a generated
// function stores its angles one by one and the kernel reads them as vectors, which the store
// buffer cannot forward (the stall `x86`'s lane-by-lane loads avoid) — the likely cause.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
fn sin_cos_lanes<T: Real, const M: usize>(x: [T; M]) -> ([T; M], [T; M]) {
    if let Some(sc) = sin_cos_of_lanes(&x) {
        return sc;
    }
    // The choice of kernel is a type test: `Real: RealField + Copy` makes `T: 'static`, so
    // `Any` can tell whether `[T; M]` is `[f64; M]`. The test compares two constant `TypeId`s
    // and folds away after monomorphisation (no run-time cost), and unlike `transmute_copy`
    // behind the same test it needs no `unsafe`; a helper trait on the scalar would need
    // specialisation, since `Real` has a blanket impl.
    let mut s = x;
    let mut c = x;
    if let Some(xf) = (&x as &dyn Any).downcast_ref::<[f64; M]>() {
        let (sf, cf) = simd::sin_cos(*xf);
        write_back(&mut s, sf);
        write_back(&mut c, cf);
    } else if let Some(xf) = (&x as &dyn Any).downcast_ref::<[f32; M]>() {
        // f32 through the f64 kernel, rounded once: within 0.5 ulp of the f64 result's
        // rounding, and the same kernel (so the same guarantees) as f64.
        let (sf, cf) = simd::sin_cos(xf.map(f64::from));
        write_back(&mut s, sf.map(|v| v as f32));
        write_back(&mut c, cf.map(|v| v as f32));
    } else {
        for ((si, ci), xi) in s.iter_mut().zip(c.iter_mut()).zip(x) {
            (*si, *ci) = ComplexField::sin_cos(xi);
        }
    }
    (s, c)
}

/// Whether [`sin_cos_array`] runs the SIMD kernel for `f64` and `f32`: with AVX (4 lanes), where
/// it is faster than libm; not on the SSE2 baseline, where it is slower.
pub const SIMD_TRIG: bool = cfg!(target_feature = "avx");

/// libm's `(sin x, cos x)` of every entry (any scalar).
#[inline]
fn sin_cos_libm<T: Real, const M: usize>(x: [T; M]) -> ([T; M], [T; M]) {
    let mut s = x;
    let mut c = x;
    for ((si, ci), xi) in s.iter_mut().zip(c.iter_mut()).zip(x) {
        (*si, *ci) = ComplexField::sin_cos(xi);
    }
    (s, c)
}

/// The SIMD kernel itself (what [`sin_cos_array`] runs with AVX), on any build: fdlibm's
/// algorithm in `wide`'s lanes, at most 1 ulp for |x| ≤ [`TRIG_KERNEL_BOUND`], libm beyond.
///
/// ```
/// use statics_runtime::math::sin_cos_simd;
/// let (s, c) = sin_cos_simd([0.5, 1.0, 2.0]);
/// assert!((s[1] - 1.0_f64.sin()).abs() <= f64::EPSILON);
/// assert!((c[2] - 2.0_f64.cos()).abs() <= f64::EPSILON);
/// ```
#[inline]
pub fn sin_cos_simd<const M: usize>(x: [f64; M]) -> ([f64; M], [f64; M]) {
    simd::sin_cos(x)
}

/// Stores `v` into `out` when `[T; M]` is `[U; M]` (always, where it is called).
#[inline(always)]
fn write_back<T: 'static, U: 'static, const M: usize>(out: &mut [T; M], v: [U; M]) {
    if let Some(o) = (out as &mut dyn Any).downcast_mut::<[U; M]>() {
        *o = v;
    }
}

/// `sin_cos`, `sin` and `cos` of one angle as the one entry of `$array` (so the three agree with
/// it, and each other, bit for bit): written once for `math` and for [`kernel`].
macro_rules! one_angle {
    ($array:ident) => {
        /// `(sin x, cos x)` in one call: one entry of the array function of this module.
        #[inline]
        pub fn sin_cos<T: Real>(x: T) -> (T, T) {
            let ([s], [c]) = $array([x]);
            (s, c)
        }

        /// `sin x` (the bits of [`sin_cos`]).
        #[inline]
        pub fn sin<T: Real>(x: T) -> T {
            sin_cos(x).0
        }

        /// `cos x` (the bits of [`sin_cos`]).
        #[inline]
        pub fn cos<T: Real>(x: T) -> T {
            sin_cos(x).1
        }
    };
}

one_angle!(sin_cos_array);

/// The trigonometry of [`sin_cos_array`], [`sin_cos`], [`sin`] and [`cos`] taken from the SIMD
/// kernel on **every** build (AVX or not), for `f64` and `f32` (other scalars:
/// [`ComplexField::sin_cos`], as there).
///
/// The derive writes these instead of the functions above in every function of a robot any of
/// whose functions is a loop over tables ([`crate::recursive`]) or evaluates 3 angles or more
/// at once (every robot but the smallest): from 3 angles on, in the 4 AVX lanes it finds at run
/// time, the kernel is 2–3.5× as fast as libm's `sincos` on the default build (3 angles: 12.6
/// against 26 ns, 6: 22 against 50, 48: 132 against 435, `benches/trig.rs` on an AMD EPYC),
/// which pays even in straight-line code that overlaps libm's calls with its arithmetic.
/// One robot's functions then
/// share one kernel, so an angle's sine has the same bits in all of them (in `g` and in every
/// Jacobian); with AVX both paths are the kernel.
///
/// ```
/// use statics_runtime::math::{kernel, sin_cos_simd};
/// let (s, c) = kernel::sin_cos_array([0.5_f64, 2.0]);
/// assert_eq!((s, c), sin_cos_simd([0.5, 2.0]));
/// assert_eq!(kernel::sin(2.0_f64).to_bits(), s[1].to_bits());
/// ```
pub mod kernel {
    use super::Real;

    /// `(sin xᵢ, cos xᵢ)` of every entry, from the SIMD kernel.
    #[inline]
    pub fn sin_cos_array<T: Real, const M: usize>(x: [T; M]) -> ([T; M], [T; M]) {
        super::sin_cos_lanes(x)
    }

    one_angle!(sin_cos_array);
}

/// `√x`.
#[inline(always)]
pub fn sqrt<T: Real>(x: T) -> T {
    ComplexField::sqrt(x)
}

/// `xⁿ` for an integer `n`.
#[inline(always)]
pub fn powi<T: Real>(x: T, n: i32) -> T {
    ComplexField::powi(x, n)
}

/// A column vector from its entries (used by generated code).
#[doc(hidden)]
#[inline(always)]
pub fn vector<T: nalgebra::Scalar, const R: usize>(entries: [T; R]) -> nalgebra::SVector<T, R> {
    nalgebra::SVector::from_array_storage(nalgebra::ArrayStorage([entries]))
}

/// A matrix from its columns, which are its storage (used by a floating base's generated
/// matrices: [`matrix`]'s transpose of a wide `6 × (6 + n)` Jacobian was an out-of-line copy of
/// every entry after writing it).
#[doc(hidden)]
#[inline(always)]
pub fn matrix_from_columns<T: nalgebra::Scalar, const R: usize, const C: usize>(
    columns: [[T; R]; C],
) -> nalgebra::SMatrix<T, R, C> {
    nalgebra::SMatrix::from_array_storage(nalgebra::ArrayStorage(columns))
}

/// A matrix from its rows, written as in mathematics (used by generated code).
#[doc(hidden)]
#[inline(always)]
pub fn matrix<T: nalgebra::Scalar, const R: usize, const C: usize>(
    rows: [[T; C]; R],
) -> nalgebra::SMatrix<T, R, C> {
    // Column-major storage of the transpose is row-major storage of the matrix.
    nalgebra::SMatrix::<T, C, R>::from_array_storage(nalgebra::ArrayStorage(rows)).transpose()
}
