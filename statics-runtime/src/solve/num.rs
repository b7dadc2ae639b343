//! Small scalar and matrix helpers shared by the solvers (`no_std`-safe).

use nalgebra::{SMatrix, SVector};

/// `|x|`.
#[inline]
pub(crate) fn abs(x: f64) -> f64 {
    if x < 0.0 {
        -x
    } else {
        x
    }
}

/// `√x` through nalgebra's back end (libm under `no_std`).
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    crate::math::sqrt(x)
}

/// `√(1 + x²)` without overflow for large `|x|`.
#[inline]
pub(crate) fn hypot1(x: f64) -> f64 {
    let a = abs(x);
    if a > 1.0 {
        a * sqrt(1.0 + 1.0 / (a * a))
    } else {
        sqrt(1.0 + a * a)
    }
}

/// `true` when every entry is finite.
#[inline]
pub(crate) fn finite<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> bool {
    m.iter().all(|x| x.is_finite())
}

/// `‖v‖∞` (0 for an empty vector).
#[inline]
pub(crate) fn norm_inf<const R: usize>(v: &SVector<f64, R>) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(abs(*x)))
}

/// Returns `Err(NonFiniteInput)` unless every entry is finite.
#[inline]
pub(crate) fn check_input<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    what: &'static str,
) -> Result<(), super::SolveError> {
    if finite(m) {
        Ok(())
    } else {
        Err(super::SolveError::NonFiniteInput { what })
    }
}

/// Returns `Err(NonFiniteEvaluation)` unless every entry is finite.
#[inline]
pub(crate) fn check_eval<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    what: &'static str,
) -> Result<(), super::SolveError> {
    if finite(m) {
        Ok(())
    } else {
        Err(super::SolveError::NonFiniteEvaluation { what })
    }
}

/// Returns `Err(NonFiniteInput)` unless every wrench is finite.
#[inline]
pub(crate) fn check_wrenches<const W: usize>(
    wrenches: &[crate::Wrench; W],
) -> Result<(), super::SolveError> {
    if wrenches.iter().all(|w| w.is_finite()) {
        Ok(())
    } else {
        Err(super::SolveError::NonFiniteInput { what: "wrenches" })
    }
}
