//! Scalar functions called by generated code.
//!
//! Generated code calls these instead of inherent `f64` methods so that it compiles under
//! `no_std` (through nalgebra's `libm` back end) and can later be made generic over any
//! [`nalgebra::RealField`] scalar without changing the emitter.

use nalgebra::{ComplexField, RealField};

/// `(sin x, cos x)` in one call.
#[inline(always)]
pub fn sin_cos<T: RealField + Copy>(x: T) -> (T, T) {
    ComplexField::sin_cos(x)
}

/// `sin x`.
#[inline(always)]
pub fn sin<T: RealField + Copy>(x: T) -> T {
    ComplexField::sin(x)
}

/// `cos x`.
#[inline(always)]
pub fn cos<T: RealField + Copy>(x: T) -> T {
    ComplexField::cos(x)
}

/// `√x`.
#[inline(always)]
pub fn sqrt<T: RealField + Copy>(x: T) -> T {
    ComplexField::sqrt(x)
}

/// `xⁿ` for an integer `n`.
#[inline(always)]
pub fn powi<T: RealField + Copy>(x: T, n: i32) -> T {
    ComplexField::powi(x, n)
}
