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
//! [`multipliers_least_squares`] returns the least-squares fit with its residual. So **one call**
//! of [`multipliers_least_squares`] gives the least-squares `λ₀` and says whether it balances:
//! [`MultiplierSolution::fit`] is [`Fit::Exact`] or [`Fit::LeastSquares`] (with the residual and
//! the tolerance it exceeds), and [`MultiplierSolution::balanced`] turns the second case into the
//! error [`multipliers()`] returns.
//!
//! # Right-sized views of the padded fields
//!
//! Const generics cannot size an array by the rank, so the fields are padded: `singular_values`
//! has `k` entries of which those from `min(n, k)` on are zero, and `nullspace` is `k × k` with
//! only its first `nullity` columns meaningful. The methods give the meaningful parts, without
//! allocating: [`MultiplierSolution::singular_values()`] (a slice of `min(n, k)` entries),
//! [`MultiplierSolution::internal_forces`] (an iterator over the `nullity` basis vectors), and
//! [`MultiplierSolution::lambda_with`] takes exactly `nullity` coordinates `η`. The dual basis,
//! of the admissible motions `ker J_φ`, comes from [`admissible_motions`](super::admissible_motions).
//!
//! # Convention
//!
//! `λ` is the force (or moment) the robot **exerts on** each constraint, in the relation
//! `τ_a = g(q) + Σᵢ Jᵢᵀwᵢ + J_φᵀλ` with the wrenches `wᵢ` exerted by the robot too; for a contact
//! row `λᵢ ≥ 0` means the robot pushes on the surface.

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
    /// Singular values of `J_φᵀ`, decreasing (entries from `min(n, k)` on are zero padding;
    /// [`singular_values()`](Self::singular_values()) gives the `min(n, k)` real ones).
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
    /// are zero): internal forces, `J_φᵀ N = 0`. [`internal_forces`](Self::internal_forces)
    /// iterates over the valid columns only.
    pub nullspace: SMatrix<f64, K, K>,
    /// Number of valid columns of `nullspace`, `k − p`. Zero when `J_φᵀ` has full column rank.
    pub nullity: usize,
    /// `R::UNILATERAL`: rows whose multiplier must be `≥ 0`.
    pub unilateral: [bool; K],
}

/// Whether a [`MultiplierSolution`] balances its torques: what [`MultiplierSolution::fit`]
/// returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fit {
    /// The residual is within the balance tolerance: `λ₀` (and every `λ₀ + N η`) reproduces
    /// `τ_a`, which is statically admissible.
    Exact,
    /// No `λ` reproduces `τ_a`: `λ₀` is the minimum-norm least-squares fit, and its residual
    /// exceeds the tolerance.
    LeastSquares {
        /// `‖τ_a − g − Σ Jᵀw − J_φᵀλ₀‖`.
        residual_norm: f64,
        /// The absolute balance tolerance it exceeds.
        tolerance: f64,
    },
}

impl<const N: usize, const K: usize> MultiplierSolution<N, K> {
    /// `true` when the residual is within the balance tolerance.
    pub fn is_balanced(&self) -> bool {
        self.residual_norm <= self.balance_tolerance
    }

    /// [`Fit::Exact`] when `λ₀` balances the torques, else [`Fit::LeastSquares`] with the
    /// residual norm and the tolerance it exceeds.
    pub fn fit(&self) -> Fit {
        if self.is_balanced() {
            Fit::Exact
        } else {
            Fit::LeastSquares {
                residual_norm: self.residual_norm,
                tolerance: self.balance_tolerance,
            }
        }
    }

    /// `Ok(self)` when balanced, else the [`SolveError::Unbalanceable`] that [`multipliers()`]
    /// returns: `multipliers_least_squares(..)?.balanced()?` is `multipliers(..)?`.
    ///
    /// # Errors
    /// [`SolveError::Unbalanceable`] with the residual norm and the tolerance.
    pub fn balanced(self) -> Result<Self, SolveError> {
        match self.fit() {
            Fit::Exact => Ok(self),
            Fit::LeastSquares {
                residual_norm,
                tolerance,
            } => Err(SolveError::Unbalanceable {
                residual_norm,
                tolerance,
            }),
        }
    }

    /// The `min(n, k)` singular values of `J_φᵀ`, decreasing (the field `singular_values` is
    /// padded with zeros to `k` entries).
    pub fn singular_values(&self) -> &[f64] {
        &self.singular_values.as_slice()[..N.min(K)]
    }

    /// The `nullity` orthonormal internal forces (the valid columns of `nullspace`): multipliers
    /// with `J_φᵀ n = 0`, which change no joint torque. Empty when `J_φᵀ` has full column rank.
    pub fn internal_forces(&self) -> impl ExactSizeIterator<Item = SVector<f64, K>> + '_ {
        (0..self.nullity.min(K)).map(move |j| self.nullspace.column(j).into_owned())
    }

    /// `λ₀ + Σⱼ ηⱼ nⱼ` for the internal-force coordinates `eta`, which must have exactly
    /// `nullity` entries (`&[]` when there is no internal force, giving `λ₀`). Every such `λ`
    /// gives the same joint torques as `λ₀`.
    ///
    /// # Errors
    /// [`SolveError::WrongLength`] when `eta.len() != nullity`;
    /// [`SolveError::NonFiniteInput`] for a non-finite entry.
    pub fn lambda_with(&self, eta: &[f64]) -> Result<SVector<f64, K>, SolveError> {
        if eta.len() != self.nullity {
            return Err(SolveError::WrongLength {
                what: "eta (internal-force coordinates)",
                expected: self.nullity,
                found: eta.len(),
            });
        }
        if !eta.iter().all(|x| x.is_finite()) {
            return Err(SolveError::NonFiniteInput { what: "eta" });
        }
        let mut lambda = self.lambda;
        for (n, &e) in self.internal_forces().zip(eta) {
            lambda += n * e;
        }
        Ok(lambda)
    }

    /// `λ₀ + N η` from a padded `η` (its first `nullity` entries; the rest are ignored), as
    /// [`InternalForce::eta`](super::InternalForce::eta) stores it.
    pub(crate) fn lambda_with_padded(&self, eta: &SVector<f64, K>) -> SVector<f64, K> {
        let mut lambda = self.lambda;
        for (j, n) in self.internal_forces().enumerate() {
            lambda += n * eta[j];
        }
        lambda
    }
}

/// Multipliers balancing `τ_a` at `q` with the default [`MultiplierOptions`].
///
/// Solves `J_φᵀ λ = τ_a − g − Σ Jᵀw` by SVD (see the [module docs](self)); `λ` is the force the
/// robot exerts on each constraint, the wrenches are exerted by the robot.
///
/// For the least-squares `λ` of torques that no `λ` balances, in the same call, use
/// [`multipliers_least_squares`] (it never fails on an unbalanced torque) and branch on
/// [`MultiplierSolution::fit`].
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
    multipliers_least_squares(robot, q, tau_a, wrenches, options)?.balanced()
}

/// The least-squares fit `λ₀ = argmin ‖J_φᵀ λ − b‖` (of minimum norm), returned even when the
/// residual is large: one call gives the least-squares `λ` and says whether it balances, through
/// [`MultiplierSolution::fit`] ([`Fit::Exact`] or [`Fit::LeastSquares`]).
/// [`MultiplierSolution::balanced`] gives the error of [`multipliers()`] instead.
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
