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

/// A column vector from its entries (used by generated code).
#[doc(hidden)]
#[inline(always)]
pub fn vector<T: nalgebra::Scalar, const R: usize>(entries: [T; R]) -> nalgebra::SVector<T, R> {
    nalgebra::SVector::from_array_storage(nalgebra::ArrayStorage([entries]))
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
