//! Constraint multipliers `λ` for given torques, with their internal-force nullspace.
//!
//! At a configuration `q` the equilibrium relation is linear in `λ`:
//!
//! ```text
//! J_φ(q)ᵀ λ = b,     b = τ_a − g(q) − Σᵢ Jᵢ(q)ᵀ wᵢ.
//! ```
//!
//! With the full SVD `J_φᵀ = U Σ Vᵀ` (`n × k`) and numerical rank `p` (singular values above the
//! rank tolerance, by default `max(n, k) · ε · σ_max`), the minimum-norm solution is
//! `λ₀ = Σ_{j<p} vⱼ (uⱼᵀ b)/σⱼ`, the residual is `b − J_φᵀ λ₀`, and columns `p..k` of `V` are an
//! orthonormal basis `N` of the nullspace of `J_φᵀ`: the **internal forces**, multipliers that
//! produce no joint torque. Every solution is `λ = λ₀ + N η`.
//!
//! A residual above the balance tolerance means no `λ` reproduces `τ_a` (it is not statically
//! admissible): [`multipliers()`] reports [`SolveError::Unbalanceable`], while
//! [`multipliers_least_squares`] returns the least-squares fit with its residual.

use super::error::SolveError;
use super::num::{check_eval, check_input, check_wrenches};
use super::svd::svd;
use crate::{ConstrainedStatics, Wrench};
use nalgebra::{SMatrix, SVector};

/// Tolerances of [`multipliers_with_options`] and the other linear solvers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MultiplierOptions {
    /// Singular values at or below this are treated as zero. `None` (the default) uses
    /// `max(n, k) · ε · σ_max` of the matrix being decomposed.
    pub rank_tolerance: Option<f64>,
    /// Relative balance tolerance `ρ`: the residual must satisfy
    /// `‖r‖ ≤ ρ · (‖τ_a‖ + ‖g‖ + ‖Σ Jᵀw‖)` (the size of the terms whose rounding it absorbs).
    /// Default `1e-9`.
    pub balance_tolerance: f64,
}

impl Default for MultiplierOptions {
    fn default() -> Self {
        MultiplierOptions {
            rank_tolerance: None,
            balance_tolerance: 1e-9,
        }
    }
}

impl MultiplierOptions {
    pub(crate) fn validate(&self) -> Result<(), SolveError> {
        if let Some(t) = self.rank_tolerance {
            if !(t.is_finite() && t >= 0.0) {
                return Err(SolveError::InvalidOption {
                    what: "rank_tolerance must be finite and >= 0",
                });
            }
        }
        if !(self.balance_tolerance.is_finite() && self.balance_tolerance >= 0.0) {
            return Err(SolveError::InvalidOption {
                what: "balance_tolerance must be finite and >= 0",
            });
        }
        Ok(())
    }
}

/// The multipliers that balance given torques at one configuration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MultiplierSolution<const N: usize, const K: usize> {
    /// Minimum-norm multipliers `λ₀ = (J_φᵀ)⁺ b`.
    pub lambda: SVector<f64, K>,
    /// Numerical rank `p` of `J_φᵀ`.
    pub rank: usize,
    /// The singular-value tolerance that defined `rank`.
    pub rank_tolerance: f64,
    /// Singular values of `J_φᵀ`, decreasing (entries from `min(n, k)` on are zero).
    pub singular_values: SVector<f64, K>,
    /// Right-hand side `b = τ_a − g − Σ Jᵀw`.
    pub rhs: SVector<f64, N>,
    /// Residual `b − J_φᵀ λ₀` (zero when balanced).
    pub residual: SVector<f64, N>,
    /// `‖b − J_φᵀ λ₀‖`.
    pub residual_norm: f64,
    /// Absolute balance tolerance the residual norm was compared with.
    pub balance_tolerance: f64,
    /// Orthonormal basis of the nullspace of `J_φᵀ` in its first `nullity` columns (the rest
    /// are zero): internal forces, `J_φᵀ N = 0`.
    pub nullspace: SMatrix<f64, K, K>,
    /// Number of valid columns of `nullspace`, `k − p`. Zero when `J_φᵀ` has full column rank.
    pub nullity: usize,
    /// `R::UNILATERAL`: rows whose multiplier must be `≥ 0`.
    pub unilateral: [bool; K],
}

impl<const N: usize, const K: usize> MultiplierSolution<N, K> {
    /// `true` when the residual is within the balance tolerance.
    pub fn is_balanced(&self) -> bool {
        self.residual_norm <= self.balance_tolerance
    }

    /// `λ₀ + N η`, using the first `nullity` entries of `eta` (the others are ignored).
    pub fn lambda_with(&self, eta: &SVector<f64, K>) -> SVector<f64, K> {
        let mut lambda = self.lambda;
        for j in 0..self.nullity {
            lambda += self.nullspace.column(j) * eta[j];
        }
        lambda
    }
}

/// Multipliers balancing `τ_a` at `q` with the default [`MultiplierOptions`].
///
/// Solves `J_φᵀ λ = τ_a − g − Σ Jᵀw` by SVD (see the [module docs](self)).
///
/// # Errors
/// [`SolveError::NonFiniteInput`] / [`SolveError::NonFiniteEvaluation`] for non-finite data,
/// [`SolveError::Unbalanceable`] when no `λ` reproduces `τ_a`.
pub fn multipliers<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    tau_a: &SVector<f64, N>,
    wrenches: &[Wrench; W],
) -> Result<MultiplierSolution<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    multipliers_with_options(robot, q, tau_a, wrenches, &MultiplierOptions::default())
}

/// [`multipliers()`] with an explicit singular-value (rank) tolerance.
///
/// # Errors
/// As [`multipliers()`], plus [`SolveError::InvalidOption`] for a negative or non-finite tolerance.
pub fn multipliers_with_tolerance<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    tau_a: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    rank_tolerance: f64,
) -> Result<MultiplierSolution<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    let options = MultiplierOptions {
        rank_tolerance: Some(rank_tolerance),
        ..MultiplierOptions::default()
    };
    multipliers_with_options(robot, q, tau_a, wrenches, &options)
}

/// [`multipliers()`] with explicit tolerances.
///
/// # Errors
/// As [`multipliers()`], plus [`SolveError::InvalidOption`] for out-of-range options.
pub fn multipliers_with_options<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    tau_a: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    options: &MultiplierOptions,
) -> Result<MultiplierSolution<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    let sol = multipliers_least_squares(robot, q, tau_a, wrenches, options)?;
    if sol.is_balanced() {
        Ok(sol)
    } else {
        Err(SolveError::Unbalanceable {
            residual_norm: sol.residual_norm,
            tolerance: sol.balance_tolerance,
        })
    }
}

/// The least-squares fit `λ₀ = argmin ‖J_φᵀ λ − b‖` (of minimum norm), returned even when the
/// residual is large; check [`MultiplierSolution::is_balanced`] or `residual_norm`.
///
/// # Errors
/// Non-finite data or invalid options only.
pub fn multipliers_least_squares<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    tau_a: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    options: &MultiplierOptions,
) -> Result<MultiplierSolution<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    options.validate()?;
    check_input(q, "q")?;
    check_input(tau_a, "tau_a")?;
    check_wrenches(wrenches)?;
    let g = robot.gravity_torque(q);
    check_eval(&g, "gravity_torque")?;
    let jw = robot.wrench_torque(q, wrenches);
    check_eval(&jw, "wrench_torque")?;
    let jphi = robot.constraint_jacobian(q);
    check_eval(&jphi, "constraint_jacobian")?;
    let rhs = tau_a - g - jw;
    let scale = tau_a.norm() + g.norm() + jw.norm();
    solve_balance(
        &jphi.transpose(),
        &rhs,
        scale * options.balance_tolerance,
        options.rank_tolerance,
        R::UNILATERAL,
    )
}

/// Solves `A λ = b` (`A = J_φᵀ`, `n × k`) by SVD and fills a [`MultiplierSolution`].
pub(crate) fn solve_balance<const N: usize, const K: usize>(
    a: &SMatrix<f64, N, K>,
    rhs: &SVector<f64, N>,
    balance_tolerance: f64,
    rank_tolerance: Option<f64>,
    unilateral: [bool; K],
) -> Result<MultiplierSolution<N, K>, SolveError> {
    let d = svd(a)?;
    let tol = rank_tolerance.unwrap_or_else(|| d.default_tolerance());
    let rank = d.rank(tol);
    let lambda = d.solve(rhs, rank);
    let residual = rhs - a * lambda;
    let mut nullspace = SMatrix::<f64, K, K>::zeros();
    for (col, j) in (rank..K).enumerate() {
        nullspace.set_column(col, &d.v.column(j));
    }
    Ok(MultiplierSolution {
        lambda,
        rank,
        rank_tolerance: tol,
        singular_values: d.singular_values,
        rhs: *rhs,
        residual,
        residual_norm: residual.norm(),
        balance_tolerance,
        nullspace,
        nullity: K - rank,
        unilateral,
    })
}

/// Joint torque of each constraint row separately: `J_φ,ᵢᵀ λᵢ` for `i < k` (they sum to
/// `J_φᵀ λ`).
///
/// # Errors
/// [`SolveError::NonFiniteInput`] / [`SolveError::NonFiniteEvaluation`] for non-finite data.
pub fn reaction_torques<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    lambda: &SVector<f64, K>,
) -> Result<[SVector<f64, N>; K], SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    check_input(q, "q")?;
    check_input(lambda, "lambda")?;
    let jphi = robot.constraint_jacobian(q);
    check_eval(&jphi, "constraint_jacobian")?;
    let mut out = [SVector::<f64, N>::zeros(); K];
    for (i, t) in out.iter_mut().enumerate() {
        *t = jphi.row(i).transpose() * lambda[i];
    }
    Ok(out)
}
