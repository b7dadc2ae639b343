//! Admissible motions: a basis of the nullspace of `J_φ(q)`, the dual of the internal forces.
//!
//! A joint velocity (or small displacement) `q̇` keeps the constraints satisfied to first order
//! when `J_φ(q) q̇ = 0`. With the full SVD `J_φᵀ = U Σ Vᵀ` (`n × k`, [`svd()`](super::svd())) and
//! numerical rank `p` (the rank rule of [`multipliers()`](super::multipliers()): singular values
//! above `max(n, k) · ε · σ_max` unless [`MultiplierOptions::rank_tolerance`] says otherwise),
//! columns `p..n` of `U` are an orthonormal basis `Z` of `ker J_φ`: the **admissible motions**,
//! `n − p` of them. Columns `p..k` of `V` are the internal forces of the same decomposition
//! ([`MultiplierSolution::internal_forces`](super::MultiplierSolution::internal_forces)), so
//!
//! ```text
//! count (admissible motions) = n − p,      nullity (internal forces) = k − p,
//! ```
//!
//! and by the principle of virtual work an internal force does no work on any admissible motion
//! (`(J_φ z)ᵀ λ = 0` for `z ∈ ker J_φ`, and `zᵀ J_φᵀ η = 0` for `η ∈ ker J_φᵀ`). A mechanism
//! (the four-bar) has `count ≥ 1`; a structure (the arm in a corner) has `count = 0`.

use super::error::SolveError;
use super::multipliers::MultiplierOptions;
use super::num::{check_eval, check_input};
use super::svd::svd;
use crate::ConstrainedStatics;
use nalgebra::{SMatrix, SVector};

/// A basis of the admissible motions `ker J_φ(q)`, from [`admissible_motions`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdmissibleMotions<const N: usize> {
    /// Orthonormal basis of `ker J_φ` in its first `count` columns (the rest are zero padding:
    /// [`iter`](Self::iter) gives the valid columns only).
    pub basis: SMatrix<f64, N, N>,
    /// Number of independent admissible motions, `n − rank` (the degrees of freedom the
    /// constraints leave at `q`).
    pub count: usize,
    /// Numerical rank of `J_φ` (the number of independent constraints at `q`).
    pub rank: usize,
    /// The singular-value tolerance that defined `rank`.
    pub rank_tolerance: f64,
}

impl<const N: usize> AdmissibleMotions<N> {
    /// The `count` orthonormal admissible motions (unit joint velocities with `J_φ z = 0`).
    pub fn iter(&self) -> impl ExactSizeIterator<Item = SVector<f64, N>> + '_ {
        (0..self.count.min(N)).map(move |j| self.basis.column(j).into_owned())
    }

    /// The admissible part `Z Zᵀ v` of a joint velocity `v`: its orthogonal projection onto
    /// `ker J_φ` (zero when `count = 0`).
    pub fn admissible_part(&self, v: &SVector<f64, N>) -> SVector<f64, N> {
        let mut out = SVector::<f64, N>::zeros();
        for z in self.iter() {
            out += z * z.dot(v);
        }
        out
    }
}

/// An orthonormal basis of the admissible motions `ker J_φ(q)` (see the [module docs](self)).
///
/// Only [`MultiplierOptions::rank_tolerance`] is used (the same rank rule as the multipliers,
/// so `count + rank = n` here and `nullity + rank = k` there); the balance tolerance is not.
///
/// # Errors
/// [`SolveError::NonFiniteInput`] for a non-finite `q`; [`SolveError::NonFiniteEvaluation`]
/// when `J_φ(q)` is non-finite; [`SolveError::InvalidOption`] for an invalid rank tolerance.
pub fn admissible_motions<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    options: &MultiplierOptions,
) -> Result<AdmissibleMotions<N>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    options.validate()?;
    check_input(q, "q")?;
    let jphi = robot.constraint_jacobian(q);
    check_eval(&jphi, "constraint_jacobian")?;
    let d = svd(&jphi.transpose())?;
    let tol = options
        .rank_tolerance
        .unwrap_or_else(|| d.default_tolerance());
    let rank = d.rank(tol).min(N);
    let mut basis = SMatrix::<f64, N, N>::zeros();
    for (col, j) in (rank..N).enumerate() {
        basis.set_column(col, &d.u.column(j));
    }
    Ok(AdmissibleMotions {
        basis,
        count: N - rank,
        rank,
        rank_tolerance: tol,
    })
}
