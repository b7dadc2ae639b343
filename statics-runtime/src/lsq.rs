//! Streaming least squares shared by the design and identification routines: the Givens QR of
//! a stacked problem accumulated one row at a time, and the scalar helpers it needs
//! (`no_std`-safe).

use nalgebra::{SMatrix, SVector};

/// `|x|` (`no_std`-safe).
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

/// `√(a² + b²)` without overflow or underflow.
#[inline]
pub(crate) fn hypot(a: f64, b: f64) -> f64 {
    let (a, b) = (abs(a), abs(b));
    let (big, small) = if a >= b { (a, b) } else { (b, a) };
    if big == 0.0 {
        0.0
    } else {
        let t = small / big;
        big * sqrt(1.0 + t * t)
    }
}

/// `true` when every entry is finite.
#[inline]
pub(crate) fn finite<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> bool {
    m.iter().all(|x| x.is_finite())
}

/// The QR factorisation of a stacked least-squares problem `min ‖A x − y‖`, accumulated one
/// row at a time by Givens rotations: `Qᵀ [A y] = [R z; 0 e]`, so
/// `‖A x − y‖² = ‖R x − z‖² + remainder`.
///
/// The storage is `P(P+1)/2 + P + 1` numbers whatever the number of rows. Rotations are
/// orthogonal, so `R` has the singular values of `A` to working precision (the normal
/// equations would square its condition number).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Triangle<const P: usize> {
    /// Upper-triangular `R` (`P × P`), with the singular values of `A`.
    pub r: SMatrix<f64, P, P>,
    /// The projected right-hand side `z` (first `P` entries of `Qᵀ y`).
    pub z: SVector<f64, P>,
    /// `‖e‖²`: the part of `‖y‖²` that no `x` can fit.
    pub remainder: f64,
    /// Rows added.
    pub rows: usize,
}

impl<const P: usize> Triangle<P> {
    /// The factorisation of no rows.
    pub fn new() -> Self {
        Triangle {
            r: SMatrix::zeros(),
            z: SVector::zeros(),
            remainder: 0.0,
            rows: 0,
        }
    }

    /// Adds the row `aᵀ x ≈ y`: rotates it into `R` column by column until it is zero, and
    /// adds what is left of `y` to the remainder.
    pub fn add_row(&mut self, mut a: SVector<f64, P>, mut y: f64) {
        self.rows += 1;
        for k in 0..P {
            let ak = a[k];
            if ak == 0.0 {
                continue;
            }
            let rkk = self.r[(k, k)];
            let h = hypot(rkk, ak);
            let (c, s) = (rkk / h, ak / h);
            self.r[(k, k)] = h;
            a[k] = 0.0;
            for j in (k + 1)..P {
                let (x, w) = (self.r[(k, j)], a[j]);
                self.r[(k, j)] = c * x + s * w;
                a[j] = c * w - s * x;
            }
            let x = self.z[k];
            self.z[k] = c * x + s * y;
            y = c * y - s * x;
        }
        self.remainder += y * y;
    }
}
