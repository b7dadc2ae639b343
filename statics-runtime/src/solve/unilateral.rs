//! Unilateral contacts: which rows pull, and an internal force that makes them all push.
//!
//! A unilateral row (`R::UNILATERAL[i]`) is a contact that can only push: it holds when
//! `λᵢ ≥ 0`. When the multipliers are not unique (`nullity > 0`), internal forces `N η` can be
//! added without changing any joint torque, and [`feasible_internal_force`] looks for an `η` that
//! makes every unilateral row non-negative, by solving the linear program
//!
//! ```text
//! maximise t   subject to   (λ₀ + N η)ᵢ ≥ t  for unilateral rows i,   ‖η‖∞ ≤ B
//! ```
//!
//! exactly with a small dense simplex (Bland's rule, no phase 1 needed; see the `lp` module
//! source). The largest margin `t*` is returned with its `η`; `t* < 0` means no `η` in the box
//! keeps the contacts closed. The box keeps the problem bounded: when squeezing is possible the
//! margin grows with `B`, so choose `B` as the largest internal force you accept (per unit basis
//! direction, in the units of `λ`).

use super::error::SolveError;
use super::lp::max_margin;
use super::multipliers::MultiplierSolution;
use super::num::{check_input, norm_inf};
use nalgebra::SVector;

/// An internal force that keeps the unilateral rows closed, from [`feasible_internal_force`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InternalForce<const K: usize> {
    /// Coordinates in the nullspace basis (first `nullity` entries; the rest are zero padding:
    /// [`eta()`](Self::eta()) gives the `nullity` real ones).
    pub eta: SVector<f64, K>,
    /// Number of internal-force coordinates, the `nullity` of the [`MultiplierSolution`].
    pub nullity: usize,
    /// The resulting multipliers `λ₀ + N η`.
    pub lambda: SVector<f64, K>,
    /// `min` of the unilateral entries of `lambda` (`+∞` when there are no unilateral rows).
    pub margin: f64,
    /// Simplex pivots used.
    pub pivots: usize,
}

impl<const K: usize> InternalForce<K> {
    /// The `nullity` coordinates `η` (without the padding of the field `eta`), as
    /// [`MultiplierSolution::lambda_with`] takes them.
    pub fn eta(&self) -> &[f64] {
        &self.eta.as_slice()[..self.nullity.min(K)]
    }
}

/// Flags the unilateral rows of `sol.lambda` that pull (`λᵢ < 0`).
pub fn check_unilateral<const N: usize, const K: usize>(
    sol: &MultiplierSolution<N, K>,
) -> [bool; K] {
    unilateral_violations(&sol.unilateral, &sol.lambda, 0.0)
}

/// Flags the rows with `unilateral[i]` and `λᵢ < −tolerance`.
pub fn unilateral_violations<const K: usize>(
    unilateral: &[bool; K],
    lambda: &SVector<f64, K>,
    tolerance: f64,
) -> [bool; K] {
    let mut out = [false; K];
    for i in 0..K {
        out[i] = unilateral[i] && lambda[i] < -tolerance;
    }
    out
}

/// Finds `η` with `‖η‖∞ ≤ bound` maximising the smallest unilateral multiplier of
/// `λ₀ + N η` (see the [module docs](self)).
///
/// With `nullity = 0` there is nothing to choose: `η = 0` and the margin is that of `λ₀`.
///
/// # Errors
/// [`SolveError::Infeasible`] when the best margin is below `−τ` with
/// `τ = 64 ε (‖λ₀‖∞ + bound)`; [`SolveError::InvalidOption`] for a bound that is not positive
/// and at most `1e100` (the tableau must not overflow); [`SolveError::NonFiniteInput`] for
/// non-finite `λ₀`.
pub fn feasible_internal_force<const N: usize, const K: usize>(
    sol: &MultiplierSolution<N, K>,
    bound: f64,
) -> Result<InternalForce<K>, SolveError> {
    if !(bound > 0.0 && bound <= 1e100) {
        return Err(SolveError::InvalidOption {
            what: "bound must be positive and at most 1e100",
        });
    }
    check_input(&sol.lambda, "lambda")?;
    check_input(&sol.nullspace, "nullspace")?;
    let m = sol.nullity.min(K);
    let lp = max_margin(&sol.lambda, &sol.nullspace, m, &sol.unilateral, bound)?;
    let lambda = sol.lambda_with_padded(&lp.eta);
    let margin = (0..K)
        .filter(|&i| sol.unilateral[i])
        .fold(f64::INFINITY, |t, i| t.min(lambda[i]));
    let tol = 64.0 * f64::EPSILON * (norm_inf(&sol.lambda) + bound);
    if margin < -tol {
        return Err(SolveError::Infeasible {
            best_margin: margin,
            bound,
        });
    }
    Ok(InternalForce {
        eta: lp.eta,
        nullity: m,
        lambda,
        margin,
        pivots: lp.pivots,
    })
}
