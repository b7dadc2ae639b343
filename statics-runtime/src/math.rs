//! Scalar functions called by generated code.
//!
//! Generated code calls these instead of inherent `f64` methods so that it compiles under
//! `no_std` (through nalgebra's `libm` back end) and can later be made generic over any
//! [`nalgebra::RealField`] scalar without changing the emitter.

use nalgebra::{ComplexField, RealField};

/// The scalars generated code works with: any [`RealField`] that is `Copy` — `f32`, `f64`,
/// forward-mode dual numbers such as num-dual's `Dual64`.
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// A constant or an `f64` parameter as a `T` (the one conversion point of generated code).
#[inline(always)]
pub fn num<T: Real>(x: f64) -> T {
    nalgebra::convert(x)
}

/// `(sin x, cos x)` in one call.
#[inline(always)]
pub fn sin_cos<T: Real>(x: T) -> (T, T) {
    ComplexField::sin_cos(x)
}

/// `sin x`.
#[inline(always)]
pub fn sin<T: Real>(x: T) -> T {
    ComplexField::sin(x)
}

/// `cos x`.
#[inline(always)]
pub fn cos<T: Real>(x: T) -> T {
    ComplexField::cos(x)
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

/// A matrix from its rows, written as in mathematics (used by generated code).
#[doc(hidden)]
#[inline(always)]
pub fn matrix<T: nalgebra::Scalar, const R: usize, const C: usize>(
    rows: [[T; C]; R],
) -> nalgebra::SMatrix<T, R, C> {
    // Column-major storage of the transpose is row-major storage of the matrix.
    nalgebra::SMatrix::<T, C, R>::from_array_storage(nalgebra::ArrayStorage(rows)).transpose()
}
