//! `F64x4`'s lanes on an x86-64 build without AVX: four `f64` in one 32-byte-aligned array,
//! every operation lane by lane in plain scalar code. LLVM turns the four lanes into SIMD
//! instructions as wide as the function they end up in: two SSE2 registers in the default
//! build's code, one AVX register in the copy compiled for AVX2 at run time
//! (`Real::in_widest_registers`). `wide::f64x4`, which picks its instructions when `wide` is
//! compiled, would stay two SSE2 registers there. Every operation is the IEEE one, lane by lane,
//! so the bits are those of `wide::f64x4` (and of `f64`).

use core::ops::{Add, Div, Mul, Neg, Sub};

/// Four `f64` lanes, computed lane by lane.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
pub struct Quad([f64; 4]);

// SAFETY: an array of `f64` with no padding (32 bytes, 32-aligned): every bit pattern is valid
// and zero is `[0.0; 4]`.
unsafe impl bytemuck::Zeroable for Quad {}
unsafe impl bytemuck::Pod for Quad {}

impl Quad {
    #[inline(always)]
    pub fn new(v: [f64; 4]) -> Self {
        Self(v)
    }
    #[inline(always)]
    pub fn splat(v: f64) -> Self {
        Self([v; 4])
    }
    #[inline(always)]
    pub fn to_array(self) -> [f64; 4] {
        self.0
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        let [a, b, c, d] = self.0;
        Self([f(a), f(b), f(c), f(d)])
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        let ([a, b, c, d], [e, g, h, i]) = (self.0, o.0);
        Self([f(a, e), f(b, g), f(c, h), f(d, i)])
    }
    #[inline(always)]
    pub fn abs(self) -> Self {
        self.map(|v| f64::from_bits(v.to_bits() & !(1 << 63)))
    }
    /// Correctly rounded in every lane (SSE2's `sqrtpd`, which AVX code widens).
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        use core::arch::x86_64::{_mm_loadu_pd, _mm_sqrt_pd, _mm_storeu_pd};
        let mut v = self.0;
        // SAFETY: SSE2 is in every x86-64 build; the pointers are to the live array `v`.
        unsafe {
            _mm_storeu_pd(v.as_mut_ptr(), _mm_sqrt_pd(_mm_loadu_pd(v.as_ptr())));
            _mm_storeu_pd(
                v.as_mut_ptr().add(2),
                _mm_sqrt_pd(_mm_loadu_pd(v.as_ptr().add(2))),
            );
        }
        Self(v)
    }
}

impl Add for Quad {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.zip(o, |a, b| a + b)
    }
}

impl Sub for Quad {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.zip(o, |a, b| a - b)
    }
}

impl Mul for Quad {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.zip(o, |a, b| a * b)
    }
}

impl Div for Quad {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        self.zip(o, |a, b| a / b)
    }
}

impl Neg for Quad {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|v| -v)
    }
}
