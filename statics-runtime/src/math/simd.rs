//! The SIMD sine and cosine kernel on `f64` arrays (fdlibm's algorithm in `wide`'s lanes, and in
//! wider lanes found at run time: `x86`): what [`sin_cos_array`](super::sin_cos_array) runs for
//! `f64` and `f32` with AVX, [`kernel`](super::kernel) on every build, and the lane types
//! ([`crate::lanes`]) for all their lanes at once. It knows nothing of generic scalars, so both
//! `math` and `lanes` can use it.

use nalgebra::ComplexField;
use wide::{f64x2, f64x4, f64x8};

/// The largest |x| (radians) that [`sin_cos_array`](super::sin_cos_array) evaluates with its
/// SIMD kernel for `f64` and `f32`; larger arguments go to libm. The kernel's reduction is
/// exact far beyond (its parts of π/2 have 33 significant bits, so `k · part` is exact for
/// `k < 2²⁰`: |x| < 1.6 · 10⁶), but this is the range the accuracy test covers.
pub const TRIG_KERNEL_BOUND: f64 = 10000.0;

/// The f64 kernel: in the widest lanes the machine has (see `x86`), else in the build's lanes
/// ([`build_lanes`]); libm for the entries beyond [`TRIG_KERNEL_BOUND`].
// Forced inline in release builds, as `math::sin_cos_lanes` (why: there); so are the build's
// lanes where they are the kernel's path (everywhere but the default x86-64 build, where they
// are the fallback for machines without AVX).
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn sin_cos<const M: usize>(x: [f64; M]) -> ([f64; M], [f64; M]) {
    let mut s = [0.0; M];
    let mut c = [0.0; M];
    let inside = match x86::sin_cos(&x, &mut s, &mut c) {
        Some(inside) => inside,
        None => build_lanes(&x, &mut s, &mut c),
    };
    if !inside {
        libm_where_beyond(&x, &mut s, &mut c);
    }
    (s, c)
}

/// `|x| > bound` or NaN; `|` rather than `||` keeps it free of branches.
#[inline(always)]
fn beyond_bound(x: f64) -> bool {
    (x.abs() > TRIG_KERNEL_BOUND) | x.is_nan()
}

/// Outside the tested range (and for ±∞, NaN): libm, element by element, over the kernel's
/// answers. The kernel tells whether any angle is there (one compare a vector, `inside`), and
/// the calls are out of line: a call to libm inside the loop made every caller keep its sines
/// and cosines in memory across it (3 angles: 21.4 against 16.9 ns for the kernel alone), and
/// a scalar test over the array cost 1–6 ns (native build, 2–6 angles).
#[cold]
#[inline(never)]
fn libm_where_beyond(x: &[f64], s: &mut [f64], c: &mut [f64]) {
    for ((xi, si), ci) in x.iter().zip(s.iter_mut()).zip(c.iter_mut()) {
        if beyond_bound(*xi) {
            (*si, *ci) = ComplexField::sin_cos(*xi);
        }
    }
}

/// The kernel on `4 · M` angles given as `M` quads (the lanes of `F64x4`), libm beyond the
/// bound. In the build's lanes the quads stay in registers: through memory, each quad stored
/// as two halves and loaded whole (or a pair of quads loaded as one AVX-512 vector) waits for
/// its stores, which stalled the native build's `F64x4` Panda `g`.
#[cfg_attr(not(debug_assertions), inline(always))]
#[cfg_attr(debug_assertions, inline)]
pub(crate) fn sin_cos_quads<const M: usize>(x: &[f64x4; M]) -> ([f64x4; M], [f64x4; M]) {
    let (mut s, mut c) = ([f64x4::ZERO; M], [f64x4::ZERO; M]);
    let inside = match quads_in_x86_lanes(x, &mut s, &mut c) {
        Some(inside) => inside,
        None => quads_in_build_lanes(x, &mut s, &mut c),
    };
    if !inside {
        libm_where_beyond(
            bytemuck::cast_slice(x),
            bytemuck::cast_slice_mut(&mut s),
            bytemuck::cast_slice_mut(&mut c),
        );
    }
    (s, c)
}

/// The quads in `x86`'s lanes found at run time, or `None` where `x86` has no wider lanes
/// than the build's. By reference, as arrays of the same layout: `x86`'s functions have
/// features the caller has not, so nothing crosses in registers, and copies of the arrays
/// were calls to `memcpy`.
#[inline(always)]
fn quads_in_x86_lanes<const M: usize>(
    x: &[f64x4; M],
    s: &mut [f64x4; M],
    c: &mut [f64x4; M],
) -> Option<bool> {
    x86::sin_cos_quads::<M>(
        bytemuck::cast_ref(x),
        bytemuck::cast_mut(s),
        bytemuck::cast_mut(c),
    )
}

/// Quads in the build's lanes: in pairs, as one 8-lane vector, where the build has AVX-512
/// (`f64x8` is one register there, and two quads in one vector are half the instructions),
/// else one by one. Whether every angle was within the bound.
#[inline(always)]
fn quads_in_build_lanes<const M: usize>(
    x: &[f64x4; M],
    s: &mut [f64x4; M],
    c: &mut [f64x4; M],
) -> bool {
    let pairs = if cfg!(target_feature = "avx512f") {
        2
    } else {
        1
    };
    let mut inside = true;
    for ((xi, si), ci) in x
        .chunks(pairs)
        .zip(s.chunks_mut(pairs))
        .zip(c.chunks_mut(pairs))
    {
        match (xi, si, ci) {
            ([a, b], [sa, sb], [ca, cb]) => {
                // Two quads as one vector and back: the same layout (`wide`'s own casts).
                let (vs, vc, pair_inside) = kernel_x8(bytemuck::cast([*a, *b]));
                [*sa, *sb] = bytemuck::cast(vs);
                [*ca, *cb] = bytemuck::cast(vc);
                inside &= pair_inside;
            }
            ([a, ..], [sa, ..], [ca, ..]) => {
                let (vs, vc, quad_inside) = kernel_x4(*a);
                (*sa, *ca) = (vs, vc);
                inside &= quad_inside;
            }
            _ => {}
        }
    }
    inside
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

/// The kernel in the build's lanes: chunks of 8 (`f64x8`) where the build has AVX-512, then
/// chunks of 4 (`f64x4`: one AVX register, or two SSE2/NEON registers), a rest of 1 or 2 in
/// `f64x2`; the same operations lane by lane, so the same bits for an angle whatever its
/// position. Says whether every angle was within the bound.
#[cfg_attr(
    not(any(
        debug_assertions,
        all(target_arch = "x86_64", feature = "std", not(target_feature = "avx"))
    )),
    inline(always)
)]
#[cfg_attr(
    any(
        debug_assertions,
        all(target_arch = "x86_64", feature = "std", not(target_feature = "avx"))
    ),
    inline
)]
fn build_lanes<const M: usize>(x: &[f64; M], s: &mut [f64; M], c: &mut [f64; M]) -> bool {
    let (mut from, mut inside) = (0, true);
    if cfg!(target_feature = "avx512f") {
        let mut octet = |from: usize| {
            let (vs, vc, octet_inside) = kernel_x8(f64x8::new(lanes(x, from)));
            put(s, from, &vs.to_array());
            put(c, from, &vc.to_array());
            inside &= octet_inside;
        };
        while M - from >= 8 {
            octet(from);
            from += 8;
        }
        // A rest of 5 to 7 in one padded octet too: one chain of operations, where a quad and
        // a pair are two (5–7 angles: 9.4–10.9 against 13.7–16.2 ns).
        if M - from >= 5 {
            octet(from);
            from = M;
        }
    }
    inside
        & by_quads(x, s, c, from, |at| {
            let (vs, vc, inside) = kernel_x4(f64x4::new(lanes(x, at)));
            (vs.to_array(), vc.to_array(), inside)
        })
}

/// The kernel over `x[from..]` in chunks of 4 angles, `quad(at)` computing the one at `at`
/// (in the build's `f64x4`, or in AVX lanes: `x86`), and a rest of 1 or 2 in the build's `f64x2`;
/// whether every angle was within [`TRIG_KERNEL_BOUND`].
/// Chunks are moved lane by lane at a constant length: copying the slices of `chunks(4)` made
/// a last chunk of 3 (M = 7, 11, …, 47) a loop of variable-length `memset`/`memcpy` calls,
/// 2–3× the time of M + 1 angles on SSE2.
#[inline(always)]
fn by_quads<const M: usize>(
    x: &[f64; M],
    s: &mut [f64; M],
    c: &mut [f64; M],
    from: usize,
    quad: impl Fn(usize) -> ([f64; 4], [f64; 4], bool),
) -> bool {
    let (mut at, mut inside) = (from, true);
    while at < M {
        if M - at <= 2 {
            let (vs, vc, pair_inside) = kernel_x2(f64x2::new(lanes(x, at)));
            put(s, at, &vs.to_array());
            put(c, at, &vc.to_array());
            inside &= pair_inside;
        } else {
            let (vs, vc, quad_inside) = quad(at);
            put(s, at, &vs);
            put(c, at, &vc);
            inside &= quad_inside;
        }
        at += 4;
    }
    inside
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

/// The kernel on one SIMD vector type (the same text for `f64x2` and `f64x4`, and for `x86`'s
/// AVX lanes, so the same operations in every lane). Every product that is summed goes through
/// `mul_add`, which is one fused multiply-add (one rounding) where the lanes have FMA and a
/// product then a sum where they do not: `wide`'s types fuse when the build has FMA
/// (`target_feature`, and always on aarch64's NEON), `x86`'s `X4<true>` always, `X4<false>`
/// never. So there are two sets of bits, fused and unfused, each within an ulp; one build on
/// one machine has one of them, for every angle in every lane, array and function.
///
/// Why not `wide`'s own `sin_cos`: its reduction rounds the last product `k · DP3`, an absolute
/// error of ~10⁻³⁰ that near a multiple of π/2 (where |sin x| can be ~10⁻¹⁸ for |x| ≤ 10⁴) is
/// more than 1 000 ulps (measured by `tests/trig_accuracy.rs`). Here the reduced argument is a
/// double-double (exact products, error-free sums), as in fdlibm's `__ieee754_rem_pio2`, and
/// fdlibm's kernels use its low part.
macro_rules! kernel {
    ($(#[$attr:meta])* $name:ident, $v:ty) => {
        $(#[$attr])*
        fn $name(x: $v) -> ($v, $v, bool) {
            let splat = <$v>::splat;
            let xa = x.abs();
            // Whether every lane is within the bound (NaN is not): the caller's libm fallback.
            let inside = xa.simd_le(splat(TRIG_KERNEL_BOUND)).all();
            // k = round(|x| · 2/π), an exact small integer. `t`'s ulp is 1, so its two lowest
            // bits are those of k: the quadrant, read as masks (`odd`: bit 0, `high`: bit 1).
            // Each bit is OR-ed into 1.0 and compared with it, not compared as a subnormal,
            // which a denormals-are-zero mode would read as 0.
            let t = xa.mul_add(splat(core::f64::consts::FRAC_2_PI), splat(ROUNDER));
            let k = t - splat(ROUNDER);
            // A nested function, not a closure: LLVM left the closure out of line for `x86`'s
            // AVX-512 lanes, without their features (so every intrinsic in it a call).
            #[inline(always)]
            fn bit(t: $v, b: u64) -> $v {
                let splat = <$v>::splat;
                ((t & splat(f64::from_bits(b))) | splat(1.0)).simd_ne(splat(1.0))
            }
            let (odd, high) = (bit(t, 1), bit(t, 2));
            // r = |x| − k·π/2 as hi + lo: the first product and difference are exact; the
            // next two products are exact, and their sum, off the critical path, is the
            // double-double t (Fast2Sum: |k·PIO2_2| ≥ |k·PIO2_3|); one error-free difference
            // takes t's high part from the first difference, and lo is its error less t's
            // and the last part's. Not renormalised (fdlibm's hi = h + l, lo = l − (hi − h),
            // two dependent steps more): |lo| ≤ ulp(hi)/2 + 6·10⁻²⁸, so hi is already the
            // rounded sum but in ties and where hi is tiny (x within 10⁻⁶ of a multiple of
            // π/2), and there the kernels take lo as the first-order term it is (sin(hi + lo) =
            // sin hi + lo·cos hi − lo²·sin(hi)/2…, the last below 10⁻⁵⁰). The same bits on
            // every output compared (10.2 M, near multiples of π/2 included) and the same
            // accuracy over 10⁸ arguments (`tests/trig_accuracy.rs`).
            let r1 = k.mul_add(splat(-PIO2_1), xa);
            let (t, t_err) = fast_two_sum(k * splat(PIO2_2), k * splat(PIO2_3));
            let (hi, e) = two_diff(r1, t);
            let lo = e - k.mul_add(splat(PIO2_3T), t_err);
            // sin(hi + lo) and cos(hi + lo) on |hi| ≤ π/4: fdlibm's kernels, their small terms
            // summed in an order with fewer dependent steps (hi and w still added last).
            let z = hi * hi;
            let v = z * hi;
            let zv = z * v;
            // −z/2 (fdlibm's hz, negated: it is only ever subtracted).
            let nhz = splat(-0.5) * z;
            // The polynomials by Estrin's scheme (pairs, then powers z², z⁴), not Horner's:
            // the kernel is one chain of dependent operations for all its lanes, so its
            // latency is its cost when a function has few angles.
            let z2 = z * z;
            let z4 = z2 * z2;
            let rs = z2.mul_add(
                z2.mul_add(splat(S6), z.mul_add(splat(S5), splat(S4))),
                z.mul_add(splat(S3), splat(S2)),
            );
            // fdlibm: hi − ((z·(lo/2 − v·rs) − lo) − v·S1) = hi + ((v·S1 + (lo − hz·lo)) + zv·rs).
            let sr = hi + zv.mul_add(rs, v.mul_add(splat(S1), nhz.mul_add(lo, lo)));
            let rc = z4.mul_add(
                z.mul_add(splat(C6), splat(C5)),
                z2.mul_add(z.mul_add(splat(C4), splat(C3)), z.mul_add(splat(C2), splat(C1))),
            );
            let w = splat(1.0) + nhz;
            // fdlibm: w + (((1 − w) − hz) + (z·(z·rc) − hi·lo)), z·(z·rc) as z²·rc.
            let cr = w + z2.mul_add(rc, (-hi).mul_add(lo, (splat(1.0) - w) + nhz));
            // Quadrants: sin = sr, cr, −sr, −cr and cos = cr, −sr, −cr, sr for k mod 4 = 0, 1,
            // 2, 3: sin's sign flips with `high` (and with x's: sin is odd), cos's with
            // `odd ^ high`; a mask XOR-ed into a value and AND-ed with −0 is its sign bit.
            let sign = splat(-0.0);
            let s = odd.select(cr, sr) ^ ((high ^ x) & sign);
            let c = odd.select(sr, cr) ^ ((odd ^ high) & sign);
            (s, c, inside)
        }
    };
}

/// `(a + b, error)` with `a + b = sum + error` exactly when |a| ≥ |b| (Dekker's Fast2Sum).
#[inline(always)]
fn fast_two_sum<V>(a: V, b: V) -> (V, V)
where
    V: Copy + core::ops::Add<Output = V> + core::ops::Sub<Output = V>,
{
    let s = a + b;
    (s, b - (s - a))
}

/// `(a − b, error)` with `a − b = difference + error` exactly, in the kernel's one use (`a` is
/// `r1 = |x| − k·PIO2_1`, `b` is `t ≈ k·(PIO2_2 + PIO2_3)`, so 0 ≤ b < 6.5·10⁻⁷): Dekker's
/// Fast2Sum of `a` and `−b`, three dependent operations where Knuth's two-sum (exact for any
/// magnitudes) takes five. Why it is exact here, with `u` the ulp of `b`:
/// - |a| ≥ |b|: Fast2Sum's own condition.
/// - |a| < |b|: then k ≥ 1 (k = 0 gives b = 0), so |x| > 0.78 and its ulp is ≥ 2⁻⁵³, and
///   `k·PIO2_1` is a multiple of 2⁻³² (33 significant bits, exponent 0): `a` is a multiple of
///   2⁻⁵³, so of `u` (≤ 2⁻⁷²). If `a` and `b` have the same sign, |a − b| < |b| is a multiple of
///   `u` below 2⁵³·u: exact, and so is the error, 0. If not, |d| < 2|b| (so ulp(d) ≤ 2u) and
///   `a − d = b + (a − b − d)` is a multiple of `u` of size ≤ |b| + u ≤ 2⁵³·u, so exact; then
///   `(a − d) − b`, a multiple of `u` of size ≤ u, is exact too.
///
/// The unit test `fast_two_diff_is_exact_in_the_reduction` checks it against Knuth's two-sum.
#[inline(always)]
fn two_diff<V>(a: V, b: V) -> (V, V)
where
    V: Copy + core::ops::Sub<Output = V>,
{
    let d = a - b;
    (d, (a - d) - b)
}

// `inline(always)`: they are only called by the loops of this module and `lanes`, once per
// array length, never from generated code directly, so debug builds do not grow with them.
kernel!(
    #[inline(always)]
    kernel_x2,
    f64x2
);
kernel!(
    #[inline(always)]
    kernel_x4,
    f64x4
);
kernel!(
    #[inline(always)]
    kernel_x8,
    f64x8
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
    ) -> Option<bool> {
        None
    }

    /// Never: the build's lanes do it.
    #[inline(always)]
    pub(super) fn sin_cos_quads<const M: usize>(
        _: &[[f64; 4]; M],
        _: &mut [[f64; 4]; M],
        _: &mut [[f64; 4]; M],
    ) -> Option<bool> {
        None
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

#[cfg(test)]
mod tests {
    use super::{
        fast_two_sum, kernel_x4, kernel_x8, quads_in_build_lanes, two_diff, PIO2_1, PIO2_2, PIO2_3,
        TRIG_KERNEL_BOUND,
    };
    use wide::{f64x4, f64x8};

    /// Marsaglia's xorshift64 from `state`: the tests' fixed-seed draws.
    fn xorshift(mut state: u64) -> impl FnMut() -> u64 {
        move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        }
    }

    /// Knuth's two-sum of `a` and `−b`: exact for any magnitudes.
    fn knuth_two_diff(a: f64, b: f64) -> (f64, f64) {
        let d = a - b;
        let bb = d - a;
        (d, (a - (d - bb)) - (b + bb))
    }

    /// The kernel's reduction step by the three-operation difference gives Knuth's exact
    /// error, on random angles and on angles within a few ulps of multiples of π/2 and of
    /// `k · PIO2_1` (where |r1| < |t|, the case Fast2Sum's own condition does not cover).
    #[test]
    fn fast_two_diff_is_exact_in_the_reduction() {
        let mut next = xorshift(0x853C_49E6_748F_EA9B);
        let mut below = 0;
        for i in 0..400_000 {
            let r = next();
            let u = (r >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            let k = (u * TRIG_KERNEL_BOUND / core::f64::consts::FRAC_PI_2).round();
            let centre = match i % 3 {
                0 => u * TRIG_KERNEL_BOUND,
                1 => k * core::f64::consts::FRAC_PI_2,
                _ => k * PIO2_1,
            };
            let step = (r & 0x3ff) as i64 - 512;
            let x = f64::from_bits(centre.abs().to_bits().wrapping_add_signed(step));
            let k = (x * core::f64::consts::FRAC_2_PI).round();
            let r1 = k.mul_add(-PIO2_1, x);
            let (t, _) = fast_two_sum(k * PIO2_2, k * PIO2_3);
            below += usize::from(r1.abs() < t.abs());
            let (fast, knuth) = (two_diff(r1, t), knuth_two_diff(r1, t));
            assert_eq!(
                (fast.0.to_bits(), fast.1.to_bits()),
                (knuth.0.to_bits(), knuth.1.to_bits()),
                "x = {x:e}"
            );
        }
        assert!(below > 50_000, "only {below} angles with |r1| < |t|");
    }

    /// 8 lanes (one AVX-512 register on a build that has it; two `f64x4` elsewhere) give every
    /// angle the bits of 4, and so do pairs of quads in the build's lanes, whatever the count
    /// of quads.
    #[test]
    fn eight_lanes_give_the_bits_of_four() {
        let mut bits = xorshift(0x2545_F491_4F6C_DD1D);
        let mut next =
            || ((bits() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * TRIG_KERNEL_BOUND;
        for _ in 0..20_000 {
            let (a, b): ([f64; 4], [f64; 4]) = (
                core::array::from_fn(|_| next()),
                core::array::from_fn(|_| next()),
            );
            let (s8, c8, in8) =
                kernel_x8(f64x8::new([a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]]));
            let ((sa, ca, ina), (sb, cb, inb)) =
                (kernel_x4(f64x4::new(a)), kernel_x4(f64x4::new(b)));
            let four = [sa.to_array(), sb.to_array(), ca.to_array(), cb.to_array()];
            let eight = (s8.to_array(), c8.to_array());
            assert_eq!(
                eight.0.map(f64::to_bits).to_vec(),
                four[..2]
                    .concat()
                    .into_iter()
                    .map(f64::to_bits)
                    .collect::<Vec<_>>()
            );
            assert_eq!(
                eight.1.map(f64::to_bits).to_vec(),
                four[2..]
                    .concat()
                    .into_iter()
                    .map(f64::to_bits)
                    .collect::<Vec<_>>()
            );
            assert_eq!(in8, ina & inb);
            let x = [a, b, a].map(f64x4::new);
            let (mut s, mut c) = (x, x);
            assert!(quads_in_build_lanes(&x, &mut s, &mut c));
            assert_eq!(
                s[0].to_array().map(f64::to_bits),
                sa.to_array().map(f64::to_bits)
            );
            assert_eq!(
                s[1].to_array().map(f64::to_bits),
                sb.to_array().map(f64::to_bits)
            );
            assert_eq!(
                c[2].to_array().map(f64::to_bits),
                ca.to_array().map(f64::to_bits)
            );
        }
    }
}
