//! The kernel in wider lanes than the build's target features allow, chosen at run time: 4
//! lanes (AVX) on an x86-64 `std` build for the SSE2 baseline (the default build), where the
//! build's own lanes are 2, fused (AVX and FMA) where the machine has FMA, and 8 fused lanes
//! (AVX-512F, the submodule `avx512`) where it has that too.
//!
//! glibc does the same for its own `sincos`, which the baseline build calls: on a machine with
//! FMA it runs `__sincos_fma`. The kernel is the same text as for the build's own lanes (the
//! `kernel!` macro of the parent module) on more vector types, `X4<FUSED>` and `avx512`'s `X8`:
//! - unfused (`X4<false>`, a machine with AVX but not FMA): every lane does the build's IEEE
//!   operations, so an angle gets the same bits from 2 or 4 lanes (the unit tests below compare
//!   them bit for bit, and `tests/trig_accuracy.rs` checks every lane position);
//! - fused (`X4<true>`, and `X8`, which does the same operations): one rounding per `mul_add`,
//!   so other bits than the build's lanes (within an ulp of them: a unit test). To keep one
//!   answer per angle, a machine with FMA sends every array there, whatever its length, and
//!   never to the build's lanes; its 4-lane vectors are the fastest at every length measured, 2
//!   angles included (`docs/performance.md` §7). With AVX-512F, arrays of 5 angles or more and
//!   quads in pairs take 8 lanes: the same bits as 4 (a unit test), in half the instructions
//!   (the Panda's 6 angles: 19.4 → 11.6–13.3 ns; `F64x4`'s `g`: 27 → 18–21 ns per
//!   configuration; `examples/min_time.rs`, old and new binaries in turn, 2026-12-24).
//!
//! A feature test is one load of a flag that `std` caches after its first `cpuid`. The lanes run
//! in a function compiled for the feature, which cannot be inlined into its caller: one call
//! per array; so only arrays of `WIDE_FROM` angles or more take this path. Measured
//! (`cargo bench -p statics-bench --bench trig`, `docs/performance.md` §7): from 3 to 48
//! angles in 0.63–0.82 of the time of two lanes (throughput).
//!
//! The 8 lanes need AVX-512F's intrinsics, stable from Rust 1.89, above the workspace's 1.85:
//! `build.rs` compiles them (`cfg(statics_avx512)`) only where the compiler has them; older
//! compilers keep the quads.

use super::{by_quads, fast_two_sum, put, two_diff};
use super::{C1, C2, C3, C4, C5, C6, PIO2_1, PIO2_2, PIO2_3, PIO2_3T, ROUNDER, TRIG_KERNEL_BOUND};
use super::{S1, S2, S3, S4, S5, S6};
use core::arch::x86_64::*;

// Only compiled by Rust 1.89 or later (`build.rs`), so Clippy checks it against that.
#[cfg(statics_avx512)]
#[clippy::msrv = "1.89"]
mod avx512;
use core::ops::{Add, BitAnd, BitOr, BitXor, Mul, Neg, Sub};

/// From this many angles on, 4 lanes on a machine with AVX but not FMA; 1 or 2 are one 2-lane
/// vector of the build's, inlined where it is used (the call into a function compiled for AVX
/// cannot be). On an AMD EPYC
/// (`benches/trig.rs`, 2026-12-24), after the loads were made lane by lane (`X4::load_lanes`),
/// 4 lanes took 0.63–0.82 of the time of the build's lanes for every size from 3 to 48 angles
/// (3: 12.6 against 17.8 ns; 6: 22.0 against 26.9; 12: 33.3 against 52.7), and 2 angles 1.2.
/// Before that fix each full quad was read by one wide load of narrow stores, which stalled
/// the store buffer, and this threshold was 16.
const WIDE_FROM: usize = 3;

/// Computes `(sin, cos)` of every entry of `x` into `s` and `c` in lanes wider than the
/// build's, if this machine has them, and then says whether every angle was within
/// `TRIG_KERNEL_BOUND`; `None` if it has not (the caller's lanes do it). With FMA, every array, whatever its length, takes the fused kernel: an angle must
/// get the same bits in every array, and the build's lanes are not fused.
#[inline]
pub(super) fn sin_cos<const M: usize>(
    x: &[f64; M],
    s: &mut [f64; M],
    c: &mut [f64; M],
) -> Option<bool> {
    if fused() {
        if let Some(inside) = octets(x, s, c) {
            return Some(inside);
        }
        // SAFETY: the machine has AVX and FMA, the features `sin_cos_fused` is compiled for.
        Some(unsafe { sin_cos_fused(x, s, c) })
    } else if M >= WIDE_FROM && std::is_x86_feature_detected!("avx") {
        // SAFETY: the machine has AVX, the only feature `sin_cos_x4` is compiled for.
        Some(unsafe { sin_cos_x4(x, s, c) })
    } else {
        None
    }
}

/// The array in 8 lanes (`avx512`), if it has enough angles and this machine has AVX-512F;
/// only asked where it has AVX and FMA (`fused`).
#[cfg(statics_avx512)]
#[inline(always)]
fn octets<const M: usize>(x: &[f64; M], s: &mut [f64; M], c: &mut [f64; M]) -> Option<bool> {
    // SAFETY: the machine has AVX-512F, and AVX and FMA (the caller's test).
    (M >= avx512::OCTETS_FROM && avx512::available()).then(|| unsafe { avx512::sin_cos(x, s, c) })
}

/// The quads in pairs in 8 lanes (`avx512`), if there are two or more and this machine has
/// AVX-512F; only asked where it has AVX and FMA (`fused`).
#[cfg(statics_avx512)]
#[inline(always)]
fn octets_of_quads<const M: usize>(
    x: &[[f64; 4]; M],
    s: &mut [[f64; 4]; M],
    c: &mut [[f64; 4]; M],
) -> Option<bool> {
    // SAFETY: the machine has AVX-512F, and AVX and FMA (the caller's test).
    (M >= 2 && avx512::available()).then(|| unsafe { avx512::sin_cos_quads(x, s, c) })
}

/// Never, where the compiler has no AVX-512F intrinsics (before Rust 1.89).
#[cfg(not(statics_avx512))]
#[inline(always)]
fn octets<const M: usize>(_: &[f64; M], _: &mut [f64; M], _: &mut [f64; M]) -> Option<bool> {
    None
}

/// Never, where the compiler has no AVX-512F intrinsics (before Rust 1.89).
#[cfg(not(statics_avx512))]
#[inline(always)]
fn octets_of_quads<const M: usize>(
    _: &[[f64; 4]; M],
    _: &mut [[f64; 4]; M],
    _: &mut [[f64; 4]; M],
) -> Option<bool> {
    None
}

/// Whether this machine runs the fused kernel (AVX and FMA): two cached flags.
#[inline(always)]
fn fused() -> bool {
    std::is_x86_feature_detected!("avx") && std::is_x86_feature_detected!("fma")
}

/// # Safety
/// The machine must have AVX.
#[target_feature(enable = "avx")]
unsafe fn sin_cos_x4<const M: usize>(x: &[f64; M], s: &mut [f64; M], c: &mut [f64; M]) -> bool {
    // A rest of 1 or 2 in 2 lanes, as the build's lanes do it (VEX-encoded here).
    by_quads(x, s, c, 0, |at| {
        let (vs, vc, inside) = kernel_x4(X4::load_lanes(x, at));
        (vs.store(), vc.store(), inside)
    })
}

/// # Safety
/// The machine must have AVX and FMA.
#[target_feature(enable = "avx,fma")]
unsafe fn sin_cos_fused<const M: usize>(x: &[f64; M], s: &mut [f64; M], c: &mut [f64; M]) -> bool {
    // Every chunk in 4 lanes, the last one padded: a rest in 2 lanes would need a fused
    // 2-lane type of its own for a gain of about 3% (measured unfused, at 5 angles).
    fused_quads_from(x, s, c, 0)
}

/// The fused kernel on `x[at..]` in quads, the last one padded; whether every angle was within
/// the bound. Only inlined into functions compiled for AVX and FMA (this one and `avx512`'s).
#[inline(always)]
fn fused_quads_from<const M: usize>(
    x: &[f64; M],
    s: &mut [f64; M],
    c: &mut [f64; M],
    mut at: usize,
) -> bool {
    let mut inside = true;
    while at < M {
        let (vs, vc, quad_inside) = kernel_x4_fused(X4::load_lanes(x, at));
        put(s, at, &vs.store());
        put(c, at, &vc.store());
        inside &= quad_inside;
        at += 4;
    }
    inside
}

/// [`sin_cos`] for arrays of 4-lane values (`[F64x4; M]`'s lanes): `4 · M` angles.
#[inline]
pub(super) fn sin_cos_quads<const M: usize>(
    x: &[[f64; 4]; M],
    s: &mut [[f64; 4]; M],
    c: &mut [[f64; 4]; M],
) -> Option<bool> {
    if fused() {
        if let Some(inside) = octets_of_quads(x, s, c) {
            return Some(inside);
        }
        // SAFETY: the machine has AVX and FMA, the features `sin_cos_quads_fused` is
        // compiled for.
        Some(unsafe { sin_cos_quads_fused(x, s, c) })
    } else if 4 * M >= WIDE_FROM && std::is_x86_feature_detected!("avx") {
        // SAFETY: the machine has AVX, the only feature `sin_cos_quads_x4` is compiled for.
        Some(unsafe { sin_cos_quads_x4(x, s, c) })
    } else {
        None
    }
}

/// # Safety
/// The machine must have AVX.
#[target_feature(enable = "avx")]
unsafe fn sin_cos_quads_x4<const M: usize>(
    x: &[[f64; 4]; M],
    s: &mut [[f64; 4]; M],
    c: &mut [[f64; 4]; M],
) -> bool {
    // A closure, not the function item: see `each_quad`.
    #[allow(clippy::redundant_closure)]
    each_quad(x, s, c, |v| kernel_x4(v))
}

/// # Safety
/// The machine must have AVX and FMA.
#[target_feature(enable = "avx,fma")]
unsafe fn sin_cos_quads_fused<const M: usize>(
    x: &[[f64; 4]; M],
    s: &mut [[f64; 4]; M],
    c: &mut [[f64; 4]; M],
) -> bool {
    // A closure, not the function item: see `each_quad`.
    #[allow(clippy::redundant_closure)]
    each_quad(x, s, c, |v| kernel_x4_fused(v))
}

/// `kernel` on every quad; whether every angle was within the bound. Given a closure written
/// in the function with the features (as `by_quads` is), which is inlined there: a kernel passed
/// as a function item went through `Fn::call`, a shim without the features, and was not
/// (`check_no_panic.py` found the call).
#[inline(always)]
fn each_quad<const M: usize, const F: bool>(
    x: &[[f64; 4]; M],
    s: &mut [[f64; 4]; M],
    c: &mut [[f64; 4]; M],
    kernel: impl Fn(X4<F>) -> (X4<F>, X4<F>, bool),
) -> bool {
    let mut inside = true;
    for ((xi, si), ci) in x.iter().zip(s.iter_mut()).zip(c.iter_mut()) {
        let (vs, vc, quad_inside) = kernel(X4::load_lanes(xi, 0));
        *si = vs.store();
        *ci = vc.store();
        inside &= quad_inside;
    }
    inside
}

// The kernel on `X4`, unfused and fused. They and the operations of `X4` below are
// `inline(always)` functions without the features: they are only ever inlined into the
// functions above, which have them.
kernel!(
    #[inline(always)]
    kernel_x4,
    X4<false>
);
kernel!(
    #[inline(always)]
    kernel_x4_fused,
    X4<true>
);

/// Four lanes in one AVX register; `FUSED`: whether `mul_add` is one FMA instruction (one
/// rounding) or a product and a sum, as the build's lanes without FMA compute it.
#[derive(Clone, Copy)]
struct X4<const FUSED: bool>(__m256d);

// SAFETY (every `unsafe` block from here on): these are AVX intrinsics (and FMA's, in `X4<true>`
// only), and `X4` is private to this module, whose only users are `kernel_x4` and
// `kernel_x4_fused`, inlined into the functions above, which are compiled for AVX (and FMA for
// the fused ones) and called only after the machine was found to have them.

impl<const F: bool> X4<F> {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Self(unsafe { _mm256_set1_pd(v) })
    }
    /// `self · a + b`: fused in `X4<true>`, a product and a sum in `X4<false>`.
    #[inline(always)]
    fn mul_add(self, a: Self, b: Self) -> Self {
        if F {
            Self(unsafe { _mm256_fmadd_pd(self.0, a.0, b.0) })
        } else {
            self * a + b
        }
    }
    /// Lanes `at..at + 4` of `x` (zero past its end), read one by one: the caller has just
    /// stored the angles in narrower stores, and one wide load of several narrow stores cannot
    /// be forwarded from the store buffer (a stall). The reads are volatile because LLVM
    /// otherwise merges four consecutive reads into that one wide load: 4 angles took 26.6 ns,
    /// against 14.1 for 3, whose reads it could not merge.
    #[inline(always)]
    fn load_lanes<const M: usize>(x: &[f64; M], at: usize) -> Self {
        let lane = |i: usize| match x.get(at + i) {
            // SAFETY: a reference to an initialised `f64`.
            Some(v) => unsafe { core::ptr::read_volatile(v) },
            None => 0.0,
        };
        Self(unsafe { _mm256_set_pd(lane(3), lane(2), lane(1), lane(0)) })
    }
    #[inline(always)]
    fn store(self) -> [f64; 4] {
        let mut v = [0.0; 4];
        unsafe { _mm256_storeu_pd(v.as_mut_ptr(), self.0) };
        v
    }
    #[inline(always)]
    fn xor(self, o: Self) -> Self {
        Self(unsafe { _mm256_xor_pd(self.0, o.0) })
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }
    /// All ones where `self ≤ o` (not where either is NaN), as `wide`'s `simd_le`.
    #[inline(always)]
    fn simd_le(self, o: Self) -> Self {
        Self(unsafe { _mm256_cmp_pd::<_CMP_LE_OQ>(self.0, o.0) })
    }
    /// Whether every lane of this mask is set, as `wide`'s `all`.
    #[inline(always)]
    fn all(self) -> bool {
        unsafe { _mm256_movemask_pd(self.0) == 0b1111 }
    }
    /// All ones where the lanes differ (or either is NaN), as `wide`'s `simd_ne`.
    #[inline(always)]
    fn simd_ne(self, o: Self) -> Self {
        Self(unsafe { _mm256_cmp_pd::<_CMP_NEQ_UQ>(self.0, o.0) })
    }
    /// `if_true` where this mask's lanes are set, `if_false` elsewhere.
    #[inline(always)]
    fn select(self, if_true: Self, if_false: Self) -> Self {
        Self(unsafe { _mm256_blendv_pd(if_false.0, if_true.0, self.0) })
    }
}

impl<const F: bool> BitAnd for X4<F> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        Self(unsafe { _mm256_and_pd(self.0, o.0) })
    }
}

impl<const F: bool> BitXor for X4<F> {
    type Output = Self;
    #[inline(always)]
    fn bitxor(self, o: Self) -> Self {
        self.xor(o)
    }
}

impl<const F: bool> BitOr for X4<F> {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        Self(unsafe { _mm256_or_pd(self.0, o.0) })
    }
}

impl<const F: bool> Neg for X4<F> {
    type Output = Self;
    /// The sign bit flipped, as `wide`'s negation (so `−0` from `+0`).
    #[inline(always)]
    fn neg(self) -> Self {
        self.xor(Self::splat(-0.0))
    }
}

impl<const F: bool> Add for X4<F> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self(unsafe { _mm256_add_pd(self.0, o.0) })
    }
}

impl<const F: bool> Sub for X4<F> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self(unsafe { _mm256_sub_pd(self.0, o.0) })
    }
}

impl<const F: bool> Mul for X4<F> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self(unsafe { _mm256_mul_pd(self.0, o.0) })
    }
}

#[cfg(test)]
mod tests {
    use super::super::{build_lanes, TRIG_KERNEL_BOUND};
    #[cfg(statics_avx512)]
    use super::avx512;
    use super::{sin_cos_fused, sin_cos_quads_fused, sin_cos_quads_x4, sin_cos_x4};
    use core::f64::consts::FRAC_PI_2;

    /// Random angles over the kernel's range, the floating-point neighbours of multiples of
    /// π/2 (where the reduction cancels), signed zeros, tiny values and the bound itself.
    fn arguments() -> Vec<f64> {
        let mut state = 0x9E37_79B9_7F4A_7C15_u64;
        let mut v: Vec<f64> = (0..20_000)
            .map(|_| {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            })
            .map(|u| u * TRIG_KERNEL_BOUND)
            .collect();
        // Not k = 0: its neighbours are the tiny values below (and 0 has no lower bit pattern).
        for k in (-6400..=6400_i32).filter(|k| *k != 0) {
            let m = f64::from(k) * FRAC_PI_2;
            v.extend([
                m,
                f64::from_bits(m.to_bits() + 1),
                f64::from_bits(m.to_bits() - 1),
            ]);
        }
        v.extend([
            0.0,
            -0.0,
            1e-300,
            -1e-20,
            TRIG_KERNEL_BOUND,
            -TRIG_KERNEL_BOUND,
        ]);
        v
    }

    /// Every argument through `lanes` in arrays of `M` (so in every lane position) and
    /// through `reference` in arrays of its own length `R`: the same bits.
    /// Both say whether every argument is within the bound.
    fn same_bits_as<const M: usize, const R: usize>(
        lanes: impl Fn(&[f64; M], &mut [f64; M], &mut [f64; M]) -> bool,
        reference: impl Fn(&[f64; R], &mut [f64; R], &mut [f64; R]) -> bool,
    ) {
        let args = arguments();
        for (i, chunk) in args.chunks(M).enumerate() {
            let mut x = [0.5; M];
            // Rotate the chunk by its index so every argument visits several positions.
            for (j, a) in chunk.iter().enumerate() {
                x[(j + i) % M] = *a;
            }
            let (mut s, mut c) = ([0.0; M], [0.0; M]);
            let within = |x: &[f64]| x.iter().all(|v| v.abs() <= TRIG_KERNEL_BOUND);
            assert_eq!(lanes(&x, &mut s, &mut c), within(&x), "{x:?}");
            for (j, part) in x.chunks(R).enumerate() {
                let mut y = [0.5; R];
                y[..part.len()].copy_from_slice(part);
                let (mut s2, mut c2) = ([0.0; R], [0.0; R]);
                assert_eq!(reference(&y, &mut s2, &mut c2), within(&y), "{y:?}");
                for k in 0..part.len() {
                    let at = j * R + k;
                    assert_eq!(s[at].to_bits(), s2[k].to_bits(), "sin {:e}", x[at]);
                    assert_eq!(c[at].to_bits(), c2[k].to_bits(), "cos {:e}", x[at]);
                }
            }
        }
    }

    /// Quads of `kernel` as an array: entry `4k + i` of `x` is lane `i` of quad `k` (the lanes of
    /// `F64x4` flattened), and the answers come back the same way.
    fn through_quads<const M: usize, const Q: usize>(
        kernel: impl Fn(&[[f64; 4]; Q], &mut [[f64; 4]; Q], &mut [[f64; 4]; Q]) -> bool,
        x: &[f64; M],
        s: &mut [f64; M],
        c: &mut [f64; M],
    ) -> bool {
        let q: [[f64; 4]; Q] = core::array::from_fn(|k| core::array::from_fn(|i| x[4 * k + i]));
        let (mut qs, mut qc) = ([[0.0; 4]; Q], [[0.0; 4]; Q]);
        let inside = kernel(&q, &mut qs, &mut qc);
        for k in 0..M {
            (s[k], c[k]) = (qs[k / 4][k % 4], qc[k / 4][k % 4]);
        }
        inside
    }

    /// [`same_bits_as`] the build's lanes, in arrays of the same length.
    fn same_bits<const M: usize>(lanes: impl Fn(&[f64; M], &mut [f64; M], &mut [f64; M]) -> bool) {
        same_bits_as::<M, M>(lanes, build_lanes);
    }

    #[test]
    fn four_lanes_give_the_bits_of_the_builds_lanes() {
        if !std::is_x86_feature_detected!("avx") {
            eprintln!("this machine has no AVX: nothing to compare");
            return;
        }
        // SAFETY (every call): the machine has AVX.
        // Every shape of the last vector: a rest of 1 or 2 in 2 lanes (1, 2, 5, 6), of 3 in a
        // part-filled quad (3, 7), full quads (4, 8), and a long array.
        same_bits::<1>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<2>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<3>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<4>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<5>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<6>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<7>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<8>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
        same_bits::<29>(|x, s, c| unsafe { sin_cos_x4(x, s, c) });
    }

    /// The fused kernel gives an angle the same bits in every lane and array (its accuracy
    /// is `tests/trig_accuracy.rs`'s, which runs it on a machine with FMA).
    #[test]
    fn the_fused_kernel_gives_the_same_bits_in_every_lane_and_array() {
        if !super::fused() {
            eprintln!("this machine has no AVX and FMA: nothing to compare");
            return;
        }
        // SAFETY (every call): the machine has AVX and FMA.
        let one =
            |x: &[f64; 1], s: &mut [f64; 1], c: &mut [f64; 1]| unsafe { sin_cos_fused(x, s, c) };
        same_bits_as::<2, 1>(|x, s, c| unsafe { sin_cos_fused(x, s, c) }, one);
        same_bits_as::<3, 1>(|x, s, c| unsafe { sin_cos_fused(x, s, c) }, one);
        same_bits_as::<4, 1>(|x, s, c| unsafe { sin_cos_fused(x, s, c) }, one);
        same_bits_as::<5, 1>(|x, s, c| unsafe { sin_cos_fused(x, s, c) }, one);
        same_bits_as::<7, 1>(|x, s, c| unsafe { sin_cos_fused(x, s, c) }, one);
        same_bits_as::<29, 1>(|x, s, c| unsafe { sin_cos_fused(x, s, c) }, one);
        let quads = |x: &[f64; 8], s: &mut [f64; 8], c: &mut [f64; 8]| {
            let q = [[x[0], x[1], x[2], x[3]], [x[4], x[5], x[6], x[7]]];
            let (mut qs, mut qc) = ([[0.0; 4]; 2], [[0.0; 4]; 2]);
            let inside = unsafe { sin_cos_quads_fused(&q, &mut qs, &mut qc) };
            (*s, *c) = (
                qs.concat().try_into().unwrap(),
                qc.concat().try_into().unwrap(),
            );
            inside
        };
        same_bits_as::<8, 1>(quads, one);
    }

    /// AVX-512F's 8 lanes give every angle the fused quads' bits: arrays of every shape of
    /// the last octet (a padded rest of 5–7, full octets, octets then a quad) and quads in pairs
    /// (an odd one last included), against arrays of one angle in the fused kernel.
    #[cfg(statics_avx512)]
    #[test]
    fn eight_lanes_give_the_bits_of_the_fused_kernel() {
        if !(super::fused() && avx512::available()) {
            eprintln!("this machine has no AVX-512F, AVX and FMA: nothing to compare");
            return;
        }
        // SAFETY (every call): the machine has AVX-512F, AVX and FMA.
        let one =
            |x: &[f64; 1], s: &mut [f64; 1], c: &mut [f64; 1]| unsafe { sin_cos_fused(x, s, c) };
        same_bits_as::<5, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<6, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<7, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<8, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<11, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<12, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<13, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        same_bits_as::<29, 1>(|x, s, c| unsafe { avx512::sin_cos(x, s, c) }, one);
        // SAFETY (in `quads`): the machine has AVX-512F, AVX and FMA (tested above).
        fn quads<const M: usize, const Q: usize>(
            x: &[f64; M],
            s: &mut [f64; M],
            c: &mut [f64; M],
        ) -> bool {
            through_quads::<M, Q>(
                |q, qs, qc| unsafe { avx512::sin_cos_quads(q, qs, qc) },
                x,
                s,
                c,
            )
        }
        same_bits_as::<8, 1>(quads::<8, 2>, one);
        same_bits_as::<12, 1>(quads::<12, 3>, one);
        same_bits_as::<28, 1>(quads::<28, 7>, one);
    }

    /// The fused kernel differs from the unfused one by at most an ulp (each is within an
    /// ulp of the exact value, and they differ only by the roundings FMA leaves out).
    #[test]
    fn the_fused_kernel_is_within_an_ulp_of_the_unfused_one() {
        if !super::fused() {
            eprintln!("this machine has no AVX and FMA: nothing to compare");
            return;
        }
        let (mut differ, args) = (0, arguments());
        for chunk in args.chunks_exact(4) {
            let x: [f64; 4] = core::array::from_fn(|i| chunk[i]);
            let ((mut s, mut c), (mut s2, mut c2)) = (([0.0; 4], [0.0; 4]), ([0.0; 4], [0.0; 4]));
            // SAFETY: the machine has AVX and FMA.
            unsafe { sin_cos_fused(&x, &mut s, &mut c) };
            build_lanes(&x, &mut s2, &mut c2);
            for (v, w) in s.iter().chain(&c).zip(s2.iter().chain(&c2)) {
                let ulp = f64::from_bits(w.abs().to_bits() + 1) - w.abs();
                assert!((v - w).abs() <= ulp, "fused {v:e} against {w:e}");
                differ += usize::from(v != w);
            }
        }
        // The two kernels are not the same code under another name.
        assert!(
            differ > 0,
            "the fused kernel gave the unfused bits everywhere"
        );
    }

    /// Runs `f` with the MXCSR's flush-to-zero and denormals-are-zero bits set, as some
    /// real-time code runs, then restores the MXCSR. `f` must be out of line: LLVM does not
    /// order floating-point operations after a write to the MXCSR, only calls.
    fn with_denormals_zero<R>(f: impl FnOnce() -> R) -> R {
        let mut saved = 0_u32;
        // SAFETY: `stmxcsr` and `ldmxcsr` read and write the 4 bytes of a live `u32`.
        unsafe { core::arch::asm!("stmxcsr [{}]", in(reg) &mut saved) };
        let flushing = saved | 0x8040;
        unsafe { core::arch::asm!("ldmxcsr [{}]", in(reg) &flushing) };
        let r = f();
        unsafe { core::arch::asm!("ldmxcsr [{}]", in(reg) &saved) };
        r
    }

    #[inline(never)]
    fn build_lanes_out_of_line<const M: usize>(x: &[f64; M]) -> ([f64; M], [f64; M]) {
        let (mut s, mut c) = ([0.0; M], [0.0; M]);
        build_lanes(x, &mut s, &mut c);
        (s, c)
    }

    #[inline(never)]
    fn four_lanes_out_of_line<const M: usize>(x: &[f64; M]) -> ([f64; M], [f64; M]) {
        let (mut s, mut c) = ([0.0; M], [0.0; M]);
        // SAFETY: only called after the machine was found to have AVX.
        unsafe { sin_cos_x4(x, &mut s, &mut c) };
        (s, c)
    }

    #[inline(never)]
    fn fused_out_of_line<const M: usize>(x: &[f64; M]) -> ([f64; M], [f64; M]) {
        let (mut s, mut c) = ([0.0; M], [0.0; M]);
        if super::fused() {
            // SAFETY: the machine has AVX and FMA.
            unsafe { sin_cos_fused(x, &mut s, &mut c) };
        }
        (s, c)
    }

    /// Asserts that `run` gives the same bits with the MXCSR's denormals-are-zero bits set as
    /// without, on every chunk of `M` arguments whose sines and cosines are normal numbers.
    /// `run` must do its arithmetic out of line (see `with_denormals_zero`).
    fn unchanged_by_denormals_zero<const M: usize>(run: impl Fn(&[f64; M]) -> Vec<u64>) {
        let args: Vec<f64> = arguments()
            .into_iter()
            .filter(|x| x.abs() >= 1e-3)
            .collect();
        for chunk in args.chunks_exact(M) {
            let x: [f64; M] = core::array::from_fn(|i| chunk[i]);
            let plain = run(&x);
            let flushed = with_denormals_zero(|| run(&x));
            assert_eq!(plain, flushed, "angles {x:?}");
        }
    }

    /// The bits of sines and cosines, in order.
    fn bits_of<const M: usize>(sc: &[([f64; M], [f64; M])]) -> Vec<u64> {
        sc.iter()
            .flat_map(|(s, c)| s.iter().chain(c))
            .map(|v| v.to_bits())
            .collect()
    }

    /// The quadrant is read from the bits of a rounded value, never from a subnormal, so a
    /// denormals-are-zero mode changes nothing: the same bits with it as without, in the
    /// build's lanes, in AVX's and in the fused kernel's (where the machine has FMA), for
    /// every argument whose sine and cosine are normal numbers.
    #[test]
    fn denormals_are_zero_changes_no_bit() {
        if !std::is_x86_feature_detected!("avx") {
            eprintln!("this machine has no AVX: nothing to compare");
            return;
        }
        unchanged_by_denormals_zero::<7>(|x| {
            let x4: [f64; 4] = core::array::from_fn(|i| x[i]);
            let mut all = bits_of(&[build_lanes_out_of_line(x), fused_out_of_line(x)]);
            all.extend(bits_of(&[four_lanes_out_of_line(&x4)]));
            all
        });
    }

    #[cfg(statics_avx512)]
    #[inline(never)]
    fn eight_lanes_out_of_line<const M: usize>(x: &[f64; M]) -> ([f64; M], [f64; M]) {
        let (mut s, mut c) = ([0.0; M], [0.0; M]);
        // SAFETY: only called after the machine was found to have AVX-512F, AVX and FMA.
        unsafe { avx512::sin_cos(x, &mut s, &mut c) };
        (s, c)
    }

    /// As `denormals_are_zero_changes_no_bit`, in AVX-512F's 8 lanes (a full octet and a
    /// padded one).
    #[cfg(statics_avx512)]
    #[test]
    fn denormals_are_zero_changes_no_bit_in_eight_lanes() {
        if !(super::fused() && avx512::available()) {
            eprintln!("this machine has no AVX-512F, AVX and FMA: nothing to compare");
            return;
        }
        unchanged_by_denormals_zero::<14>(|x| bits_of(&[eight_lanes_out_of_line(x)]));
    }

    /// Every path says an angle beyond the bound, an infinity or a NaN is there, in every lane
    /// position of arrays of 1 to 8 and of quads; and not for the bound itself.
    #[test]
    fn every_path_finds_an_angle_beyond_the_bound() {
        fn check<const M: usize>() {
            for at in 0..M {
                for (bad, beyond) in [
                    (TRIG_KERNEL_BOUND, false),
                    (-TRIG_KERNEL_BOUND, false),
                    (TRIG_KERNEL_BOUND * (1.0 + f64::EPSILON), true),
                    (-2.0e5, true),
                    (f64::INFINITY, true),
                    (f64::NAN, true),
                ] {
                    let mut x = [0.5; M];
                    x[at] = bad;
                    let (mut s, mut c) = ([0.0; M], [0.0; M]);
                    assert_eq!(build_lanes(&x, &mut s, &mut c), !beyond, "{M} {at} {bad}");
                    if std::is_x86_feature_detected!("avx") {
                        // SAFETY: the machine has AVX.
                        let inside = unsafe { sin_cos_x4(&x, &mut s, &mut c) };
                        assert_eq!(inside, !beyond, "AVX {M} {at} {bad}");
                    }
                    if super::super::x86::fused() {
                        // SAFETY: the machine has AVX and FMA.
                        let inside = unsafe { sin_cos_fused(&x, &mut s, &mut c) };
                        assert_eq!(inside, !beyond, "fused {M} {at} {bad}");
                        let mut q = [[0.5; 4]; 2];
                        q[at / 4 % 2][at % 4] = bad;
                        let (mut qs, mut qc) = ([[0.0; 4]; 2], [[0.0; 4]; 2]);
                        let inside = unsafe { sin_cos_quads_fused(&q, &mut qs, &mut qc) };
                        assert_eq!(inside, !beyond, "fused quads {at} {bad}");
                        #[cfg(statics_avx512)]
                        if avx512::available() {
                            // SAFETY: the machine has AVX-512F, AVX and FMA.
                            let inside = unsafe { avx512::sin_cos(&x, &mut s, &mut c) };
                            assert_eq!(inside, !beyond, "AVX-512 {M} {at} {bad}");
                            let inside = unsafe { avx512::sin_cos_quads(&q, &mut qs, &mut qc) };
                            assert_eq!(inside, !beyond, "AVX-512 quads {at} {bad}");
                        }
                    }
                }
            }
        }
        check::<1>();
        check::<2>();
        check::<3>();
        check::<4>();
        check::<5>();
        check::<6>();
        check::<7>();
        check::<8>();
    }

    #[test]
    fn four_lanes_give_the_bits_of_the_builds_lanes_for_quads() {
        if !std::is_x86_feature_detected!("avx") {
            eprintln!("this machine has no AVX: nothing to compare");
            return;
        }
        // SAFETY (in `quads`): the machine has AVX (tested above).
        fn quads<const M: usize, const Q: usize>(
            x: &[f64; M],
            s: &mut [f64; M],
            c: &mut [f64; M],
        ) -> bool {
            through_quads::<M, Q>(|q, qs, qc| unsafe { sin_cos_quads_x4(q, qs, qc) }, x, s, c)
        }
        same_bits::<4>(quads::<4, 1>);
        same_bits::<28>(quads::<28, 7>);
    }
}
