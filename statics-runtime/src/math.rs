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
//! is libm's, as before the kernel existed. There the kernel (even in the 4 AVX lanes it finds
//! at run time) is faster alone, but not in place in straight-line code, whose arithmetic
//! overlaps libm's calls: the Panda's `g` took 0.85 of the time, but its hand Jacobian 1.06,
//! the A1's foot Jacobian 1.10 and the G1's ankle Jacobian 1.21 (`docs/performance.md` §7).
//! Either way one build gives one answer per angle, in every function and every call.
//!
//! The kernel (for `f64`, and `f32` evaluated in `f64` and rounded) evaluates the angles in
//! SIMD lanes by the `wide` crate's vector types (which pick the instructions at compile time
//! from `target_feature`: 4 lanes with AVX, 2 × 2 lanes with the SSE2 baseline, NEON on
//! aarch64, scalar code elsewhere) running fdlibm's algorithm: a Cody–Waite reduction by π/2 in
//! four parts into a double-double, then fdlibm's minimax polynomials (evaluated by Estrin's
//! scheme, for a shorter chain of dependent operations). On an x86-64 `std` build without AVX
//! in its target features (the default build), a machine found at run time to have AVX runs the
//! same kernel in 4-lane AVX registers instead for arrays of 16 angles or more (`math/x86.rs`,
//! as glibc's `sincos` picks its FMA variant at run time): 29 and 48 angles in 0.72 and 0.68 of
//! the time of 2 lanes. Lane-wise these are the same IEEE operations, never fused, so an angle
//! gets the same bits whichever lane, array or function it is computed in, and whatever the
//! target features or the machine: `g(q)` and the Jacobians share their terms exactly, and
//! every call gives the same bits.
//!
//! Accuracy: at most 1 ulp over |x| ≤ [`TRIG_KERNEL_BOUND`] (measured against a double-double
//! reference by `statics-runtime/tests/trig_accuracy.rs`; the figure and the command are in
//! `docs/performance.md`). Beyond that bound, and for infinities and NaN, the element is
//! computed by libm ([`ComplexField::sin_cos`]) instead. Any other scalar (dual numbers) calls
//! [`ComplexField::sin_cos`] per element, which keeps derivatives exact.

use core::any::Any;
use nalgebra::{ComplexField, RealField};
use wide::{f64x2, f64x4};

/// The scalars generated code works with: any [`RealField`] that is `Copy` — `f32`, `f64`,
/// forward-mode dual numbers such as num-dual's `Dual64`.
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// A constant or an `f64` parameter as a `T` (the one conversion point of generated code).
#[inline(always)]
pub fn num<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// The largest |x| (radians) that [`sin_cos_array`] evaluates with its SIMD kernel for `f64`
/// and `f32`; larger arguments go to libm. The kernel's reduction is exact far beyond (its
/// first two parts of π/2 have 24 and 27 significant bits, so `k · part` is exact for
/// `k < 2²⁶`), but this is the range the accuracy test covers.
pub const TRIG_KERNEL_BOUND: f64 = 10000.0;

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
    if !SIMD_TRIG {
        return sin_cos_libm(x);
    }
    kernel::sin_cos_array(x)
}

/// The body of [`kernel::sin_cos_array`] (here for the kernel's private helpers).
#[inline]
fn sin_cos_lanes<T: Real, const M: usize>(x: [T; M]) -> ([T; M], [T; M]) {
    // The choice of kernel is a type test: `Real: RealField + Copy` makes `T: 'static`, so
    // `Any` can tell whether `[T; M]` is `[f64; M]`. The test compares two constant `TypeId`s
    // and folds away after monomorphisation (no run-time cost), and unlike `transmute_copy`
    // behind the same test it needs no `unsafe`; a helper trait on the scalar would need
    // specialisation, since `Real` has a blanket impl.
    let mut s = x;
    let mut c = x;
    if let Some(xf) = (&x as &dyn Any).downcast_ref::<[f64; M]>() {
        let (sf, cf) = sin_cos_f64(*xf);
        write_back(&mut s, sf);
        write_back(&mut c, cf);
    } else if let Some(xf) = (&x as &dyn Any).downcast_ref::<[f32; M]>() {
        // f32 through the f64 kernel, rounded once: within 0.5 ulp of the f64 result's
        // rounding, and the same kernel (so the same guarantees) as f64.
        let (sf, cf) = sin_cos_f64(xf.map(f64::from));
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
    sin_cos_f64(x)
}

/// Stores `v` into `out` when `[T; M]` is `[U; M]` (always, where it is called).
#[inline(always)]
fn write_back<T: 'static, U: 'static, const M: usize>(out: &mut [T; M], v: [U; M]) {
    if let Some(o) = (out as &mut dyn Any).downcast_mut::<[U; M]>() {
        *o = v;
    }
}

/// The f64 kernel: in the widest lanes the machine has (see `x86`), else in the build's lanes
/// ([`build_lanes`]); libm for the entries beyond [`TRIG_KERNEL_BOUND`].
#[inline]
fn sin_cos_f64<const M: usize>(x: [f64; M]) -> ([f64; M], [f64; M]) {
    let mut s = [0.0; M];
    let mut c = [0.0; M];
    if !x86::sin_cos(&x, &mut s, &mut c) {
        build_lanes(&x, &mut s, &mut c);
    }
    // Outside the tested range (and for ±∞, NaN): libm, element by element.
    for ((xi, si), ci) in x.iter().zip(s.iter_mut()).zip(c.iter_mut()) {
        if xi.abs() > TRIG_KERNEL_BOUND || xi.is_nan() {
            (*si, *ci) = ComplexField::sin_cos(*xi);
        }
    }
    (s, c)
}

/// The kernel in the build's own lanes, never in wider ones found at run time, and without
/// the libm fallback beyond [`TRIG_KERNEL_BOUND`]: for `statics-bench`'s comparison of the two
/// (`benches/trig.rs`).
#[doc(hidden)]
pub fn sin_cos_build_lanes<const M: usize>(x: [f64; M]) -> ([f64; M], [f64; M]) {
    let (mut s, mut c) = ([0.0; M], [0.0; M]);
    build_lanes(&x, &mut s, &mut c);
    (s, c)
}

/// The kernel in the build's lanes: chunks of 4 (`f64x4`: one AVX register, or two SSE2/NEON
/// registers), a rest of 1 or 2 in `f64x2`; the same operations lane by lane, so the same bits
/// for an angle whatever its position.
#[inline]
fn build_lanes<const M: usize>(x: &[f64; M], s: &mut [f64; M], c: &mut [f64; M]) {
    // Chunks of 4 (the last of 1 or 2 in 2 lanes), moved lane by lane at a constant length:
    // copying the slices of `chunks(4)` made a last chunk of 3 (M = 7, 11, …, 47) a loop of
    // variable-length `memset`/`memcpy` calls, 2–3× the time of M + 1 angles on SSE2.
    let mut at = 0;
    while at < M {
        if M - at <= 2 {
            let (vs, vc) = kernel_x2(f64x2::new(lanes(x, at)));
            put(s, at, &vs.to_array());
            put(c, at, &vc.to_array());
            at += 2;
        } else {
            let (vs, vc) = kernel_x4(f64x4::new(lanes(x, at)));
            put(s, at, &vs.to_array());
            put(c, at, &vc.to_array());
            at += 4;
        }
    }
}

// π/2 in three parts of 33 significant bits and a tail (fdlibm's `pio2_1`, `pio2_2`, `pio2_3`,
// `pio2_3t`): `k · part` is exact for every `k < 2²⁰`, which covers |x| ≤ TRIG_KERNEL_BOUND
// (k < 2¹³) with room to spare.
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487111665e-21;
const PIO2_3T: f64 = 8.4784276603689e-32;
/// `1.5 · 2⁵²`: adding and subtracting it rounds to the nearest integer (ties to even) for
/// |v| < 2⁵¹, in any lane, without an instruction beyond SSE2.
const ROUNDER: f64 = 6_755_399_441_055_744.0;

// fdlibm's `__kernel_sin` and `__kernel_cos` coefficients (minimax on |r| ≤ π/4, polynomial
// error below 2⁻⁵⁸), which take the reduced argument as a double-double `hi + lo`.
const S1: f64 = -0.16666666666666632;
const S2: f64 = 0.00833333333332249;
const S3: f64 = -0.0001984126982985795;
const S4: f64 = 2.7557313707070068e-06;
const S5: f64 = -2.5050760253406863e-08;
const S6: f64 = 1.58969099521155e-10;
const C1: f64 = 0.0416666666666666;
const C2: f64 = -0.001388888888887411;
const C3: f64 = 2.480158728947673e-05;
const C4: f64 = -2.7557314351390663e-07;
const C5: f64 = 2.087572321298175e-09;
const C6: f64 = -1.1359647557788195e-11;

/// The kernel on one SIMD vector type (the same text for `f64x2` and `f64x4`, so the same
/// operations in every lane). Plain `+`, `−`, `×` only — Rust never contracts them into fused
/// multiply-adds — so the bits do not depend on `target_feature` either.
///
/// Why not `wide`'s own `sin_cos`: its reduction rounds the last product `k · DP3`, an absolute
/// error of ~10⁻³⁰ that near a multiple of π/2 (where |sin x| can be ~10⁻¹⁸ for |x| ≤ 10⁴) is
/// more than 1 000 ulps (measured by `tests/trig_accuracy.rs`). Here the reduced argument is a
/// double-double (exact products, error-free sums), as in fdlibm's `__ieee754_rem_pio2`, and
/// fdlibm's kernels use its low part.
macro_rules! kernel {
    ($(#[$attr:meta])* $name:ident, $v:ty) => {
        $(#[$attr])*
        fn $name(x: $v) -> ($v, $v) {
            let splat = <$v>::splat;
            let xa = x.abs();
            // k = round(|x| · 2/π) and its quadrant k mod 4, both exact small integers.
            let k = (xa * splat(core::f64::consts::FRAC_2_PI) + splat(ROUNDER)) - splat(ROUNDER);
            let quarter = k * splat(0.25);
            // floor(k/4) = round(k/4 − 3/8): k/4 has a fraction of 0, ¼, ½ or ¾, never a tie.
            let floor = ((quarter - splat(0.375)) + splat(ROUNDER)) - splat(ROUNDER);
            let n = k - floor * splat(4.0);
            // r = |x| − k·π/2 as hi + lo: the first product and difference are exact, the
            // next two products are exact and their differences error-free (two-sum).
            let r1 = xa - k * splat(PIO2_1);
            let (h, e1) = two_sum(r1, -(k * splat(PIO2_2)));
            let (h, e2) = two_sum(h, -(k * splat(PIO2_3)));
            let l = (e1 + e2) - k * splat(PIO2_3T);
            let hi = h + l;
            let lo = l - (hi - h);
            // sin(hi + lo) and cos(hi + lo) on |hi| ≤ π/4 (fdlibm's kernels).
            let z = hi * hi;
            let v = z * hi;
            // The polynomials by Estrin's scheme (pairs, then powers z², z⁴), not Horner's:
            // the kernel is one chain of dependent operations for all its lanes, so its
            // latency is its cost when a function has few angles.
            let z2 = z * z;
            let z4 = z2 * z2;
            let rs = (splat(S2) + z * splat(S3))
                + z2 * ((splat(S4) + z * splat(S5)) + z2 * splat(S6));
            let sr = hi - ((z * (splat(0.5) * lo - v * rs) - lo) - v * splat(S1));
            let rc = z
                * (((splat(C1) + z * splat(C2)) + z2 * (splat(C3) + z * splat(C4)))
                    + z4 * (splat(C5) + z * splat(C6)));
            let hz = splat(0.5) * z;
            let w = splat(1.0) - hz;
            let cr = w + (((splat(1.0) - w) - hz) + (z * rc - hi * lo));
            // Quadrants: sin = sr, cr, −sr, −cr and cos = cr, −sr, −cr, sr for n = 0, 1, 2, 3;
            // sin is odd, cos even.
            let odd = n.simd_eq(splat(1.0)) | n.simd_eq(splat(3.0));
            let s = odd.select(cr, sr);
            let c = odd.select(sr, cr);
            let flip_s =
                (n.simd_eq(splat(2.0)) | n.simd_eq(splat(3.0))).select(splat(-1.0), splat(1.0));
            let flip_c =
                (n.simd_eq(splat(1.0)) | n.simd_eq(splat(2.0))).select(splat(-1.0), splat(1.0));
            (s.flip_signs(flip_s).flip_signs(x), c.flip_signs(flip_c))
        }
    };
}

/// `(a + b, error)` with `a + b = sum + error` exactly (Knuth's two-sum, any magnitudes).
#[inline(always)]
fn two_sum<V>(a: V, b: V) -> (V, V)
where
    V: Copy + core::ops::Add<Output = V> + core::ops::Sub<Output = V>,
{
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

kernel!(
    #[inline]
    kernel_x2,
    f64x2
);
kernel!(
    #[inline]
    kernel_x4,
    f64x4
);

#[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx")))]
mod x86;

/// Where `x86` is not compiled (another architecture, `no_std`, or AVX in the build's own
/// lanes already): no wider lanes to find.
#[cfg(not(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx"))))]
mod x86 {
    /// Never: the build's lanes do it.
    #[inline(always)]
    pub(super) fn sin_cos<const M: usize>(
        _: &[f64; M],
        _: &mut [f64; M],
        _: &mut [f64; M],
    ) -> bool {
        false
    }
}

/// `x[at..at + L]`, zero past the end (no bounds check to panic).
#[inline(always)]
fn lanes<const M: usize, const L: usize>(x: &[f64; M], at: usize) -> [f64; L] {
    let mut v = [0.0; L];
    for (i, l) in v.iter_mut().enumerate() {
        *l = x.get(at + i).copied().unwrap_or(0.0);
    }
    v
}

/// Stores `v` into `out[at..]`, as far as `out` goes (no bounds check to panic).
#[inline(always)]
fn put<const M: usize, const L: usize>(out: &mut [f64; M], at: usize, v: &[f64; L]) {
    for (i, x) in v.iter().enumerate() {
        if let Some(o) = out.get_mut(at + i) {
            *o = *x;
        }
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
/// whose functions is a loop over tables ([`crate::recursive`]): a loop computes all its angles
/// at once, where the kernel is 2–3× as fast as libm's `sincos` on the default build (29
/// angles: 153 against 322 ns, 48: 221 against 656 ns, `benches/trig.rs`), while
/// straight-line code overlaps libm's calls with its arithmetic. One robot's functions then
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
