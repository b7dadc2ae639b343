//! The fused kernel in 8 lanes (AVX-512F), chosen at run time on the default build: the same
//! text (`kernel!`) on one more vector type, `X8`, so the same operations and roundings as the
//! fused 4 lanes (`X4<true>`) and the same bits for every angle (unit tests below). Half the
//! instructions of two quads: arrays of 5 angles or more, and the quads of `F64x4` in pairs.
//!
//! Compiled where the compiler has AVX-512F's intrinsics (Rust 1.89; `build.rs` sets
//! `statics_avx512`). Masks are vectors here, as in the other lane types (all ones or zero in a
//! lane), so the kernel's text needs nothing of AVX-512's mask registers.

use super::super::{fast_two_sum, two_diff, TRIG_KERNEL_BOUND};
use super::super::{put, S1, S2, S3, S4, S5, S6};
use super::super::{C1, C2, C3, C4, C5, C6, PIO2_1, PIO2_2, PIO2_3, PIO2_3T, ROUNDER};
use super::{fused_quads_from, kernel_x4_fused, X4};
use core::arch::x86_64::*;
use core::ops::{Add, BitAnd, BitOr, BitXor, Mul, Neg, Sub};

/// From this many angles on, an array takes 8 lanes (one octet, padded, from 5 to 7 angles);
/// below, the fused quads. The same bits either way, so this is only a question of speed:
/// 4 angles fill a quad, and an octet of 5 takes one chain of operations where a quad and a
/// rest take two.
pub(super) const OCTETS_FROM: usize = 5;

/// Whether this machine has AVX-512F (one cached flag). Only asked after the fused path's
/// AVX and FMA were found, which the functions below also use.
#[inline(always)]
pub(super) fn available() -> bool {
    std::is_x86_feature_detected!("avx512f")
}

/// The array in octets, a rest of 5–7 as one padded octet and a rest of 1–4 as one padded
/// fused quad; whether every angle was within the bound.
///
/// # Safety
/// The machine must have AVX-512F, AVX and FMA.
#[target_feature(enable = "avx512f,avx,fma")]
pub(super) unsafe fn sin_cos<const M: usize>(
    x: &[f64; M],
    s: &mut [f64; M],
    c: &mut [f64; M],
) -> bool {
    let (mut at, mut inside) = (0, true);
    while at + OCTETS_FROM <= M {
        let (vs, vc, octet_inside) = kernel_x8(X8::load_lanes(x, at));
        put(s, at, &vs.store());
        put(c, at, &vc.store());
        inside &= octet_inside;
        at += 8;
    }
    inside & fused_quads_from(x, s, c, at)
}

/// Quads (the lanes of `F64x4`) in pairs, one octet each, and a last odd one as a fused quad;
/// whether every angle was within the bound.
///
/// # Safety
/// The machine must have AVX-512F, AVX and FMA.
#[target_feature(enable = "avx512f,avx,fma")]
pub(super) unsafe fn sin_cos_quads<const M: usize>(
    x: &[[f64; 4]; M],
    s: &mut [[f64; 4]; M],
    c: &mut [[f64; 4]; M],
) -> bool {
    let mut inside = true;
    let (xs, ss, cs) = (x.chunks(2), s.chunks_mut(2), c.chunks_mut(2));
    for ((xi, si), ci) in xs.zip(ss).zip(cs) {
        match (xi, si, ci) {
            ([a, b], [sa, sb], [ca, cb]) => {
                let (vs, vc, pair_inside) = kernel_x8(X8::load_pair(a, b));
                [*sa, *sb] = vs.store_pair();
                [*ca, *cb] = vc.store_pair();
                inside &= pair_inside;
            }
            ([a, ..], [sa, ..], [ca, ..]) => {
                let (vs, vc, quad_inside) = kernel_x4_fused(X4::load_lanes(a, 0));
                (*sa, *ca) = (vs.store(), vc.store());
                inside &= quad_inside;
            }
            _ => {}
        }
    }
    inside
}

// As `X4`'s: an `inline(always)` function without the features, only ever inlined into the
// two functions above, which have them.
kernel!(
    #[inline(always)]
    kernel_x8,
    X8
);

/// Eight lanes in one AVX-512 register; `mul_add` is one FMA instruction (one rounding), as in
/// `X4<true>`.
#[derive(Clone, Copy)]
struct X8(__m512d);

// SAFETY (every `unsafe` block from here on): these are AVX-512F intrinsics, and `X8` is
// private to this module, whose only user is `kernel_x8`, inlined into the two functions above,
// which are compiled for AVX-512F and called only after the machine was found to have it.

/// A lane mask (all ones where set) as the integer vector AVX-512's tests take.
#[inline(always)]
fn bits(v: X8) -> __m512i {
    unsafe { _mm512_castpd_si512(v.0) }
}

/// A mask register as a vector mask: all ones in the lanes it sets, zero elsewhere.
#[inline(always)]
fn mask_vector(m: __mmask8) -> X8 {
    X8(unsafe { _mm512_castsi512_pd(_mm512_maskz_set1_epi64(m, -1)) })
}

impl X8 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Self(unsafe { _mm512_set1_pd(v) })
    }
    /// `self · a + b`, fused.
    #[inline(always)]
    fn mul_add(self, a: Self, b: Self) -> Self {
        Self(unsafe { _mm512_fmadd_pd(self.0, a.0, b.0) })
    }
    /// Lanes `at..at + 8` of `x` (zero past its end), read one by one, as `X4::load_lanes`
    /// does and for its reason (narrow stores just before).
    #[inline(always)]
    fn load_lanes<const M: usize>(x: &[f64; M], at: usize) -> Self {
        let lane = |i: usize| match x.get(at + i) {
            // SAFETY: a reference to an initialised `f64`.
            Some(v) => unsafe { core::ptr::read_volatile(v) },
            None => 0.0,
        };
        Self(unsafe {
            _mm512_set_pd(
                lane(7),
                lane(6),
                lane(5),
                lane(4),
                lane(3),
                lane(2),
                lane(1),
                lane(0),
            )
        })
    }
    /// Two quads as one octet (`a` in the low lanes), read lane by lane.
    #[inline(always)]
    fn load_pair(a: &[f64; 4], b: &[f64; 4]) -> Self {
        let (a, b) = (X4::<true>::load_lanes(a, 0), X4::<true>::load_lanes(b, 0));
        Self(unsafe { _mm512_insertf64x4::<1>(_mm512_castpd256_pd512(a.0), b.0) })
    }
    #[inline(always)]
    fn store(self) -> [f64; 8] {
        let mut v = [0.0; 8];
        unsafe { _mm512_storeu_pd(v.as_mut_ptr(), self.0) };
        v
    }
    /// The low and the high quad.
    #[inline(always)]
    fn store_pair(self) -> [[f64; 4]; 2] {
        let v = self.store();
        [[v[0], v[1], v[2], v[3]], [v[4], v[5], v[6], v[7]]]
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self(unsafe { _mm512_abs_pd(self.0) })
    }
    /// All ones where `self ≤ o` (not where either is NaN), as `X4`'s.
    #[inline(always)]
    fn simd_le(self, o: Self) -> Self {
        mask_vector(unsafe { _mm512_cmp_pd_mask::<_CMP_LE_OQ>(self.0, o.0) })
    }
    /// Whether every lane of this mask is set.
    #[inline(always)]
    fn all(self) -> bool {
        unsafe { _mm512_test_epi64_mask(bits(self), bits(self)) == 0xff }
    }
    /// All ones where the lanes differ (or either is NaN), as `X4`'s.
    #[inline(always)]
    fn simd_ne(self, o: Self) -> Self {
        mask_vector(unsafe { _mm512_cmp_pd_mask::<_CMP_NEQ_UQ>(self.0, o.0) })
    }
    /// `if_true` where this mask's lanes are set, `if_false` elsewhere.
    #[inline(always)]
    fn select(self, if_true: Self, if_false: Self) -> Self {
        let set = unsafe { _mm512_test_epi64_mask(bits(self), bits(self)) };
        Self(unsafe { _mm512_mask_blend_pd(set, if_false.0, if_true.0) })
    }
}

impl BitAnd for X8 {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        Self(unsafe { _mm512_castsi512_pd(_mm512_and_si512(bits(self), bits(o))) })
    }
}

impl BitXor for X8 {
    type Output = Self;
    #[inline(always)]
    fn bitxor(self, o: Self) -> Self {
        Self(unsafe { _mm512_castsi512_pd(_mm512_xor_si512(bits(self), bits(o))) })
    }
}

impl BitOr for X8 {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        Self(unsafe { _mm512_castsi512_pd(_mm512_or_si512(bits(self), bits(o))) })
    }
}

impl Neg for X8 {
    type Output = Self;
    /// The sign bit flipped (so `−0` from `+0`), as `X4`'s.
    #[inline(always)]
    fn neg(self) -> Self {
        self ^ Self::splat(-0.0)
    }
}

impl Add for X8 {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Self(unsafe { _mm512_add_pd(self.0, o.0) })
    }
}

impl Sub for X8 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Self(unsafe { _mm512_sub_pd(self.0, o.0) })
    }
}

impl Mul for X8 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self(unsafe { _mm512_mul_pd(self.0, o.0) })
    }
}
