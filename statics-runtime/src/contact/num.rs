//! Scalar helpers of the contact solvers (`no_std`-safe).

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
