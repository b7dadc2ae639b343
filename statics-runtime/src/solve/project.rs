//! Projection of a configuration onto the constraint manifold `φ(q) = 0`.
//!
//! Gauss–Newton with minimum-norm steps, `q ← q − α J_φ⁺ φ(q)`, where `J_φ⁺` comes from the SVD
//! of `J_φᵀ` with rank tolerance `max(n, k) · ε · σ̂` (`σ̂` the largest `σ_max(J_φ)` seen along the
//! way, so a Jacobian that fades to zero loses rank instead of producing huge steps). The step is
//! scaled to `‖δq‖∞ ≤ max_step`, and `α` halves until the Armijo condition on `½‖φ‖²`,
//! `‖φ(q + αδq)‖² ≤ ‖φ‖² − 2·10⁻⁴ α ‖P φ‖²` (`P` the projector onto the range of `J_φ`), holds.
//!
//! The iteration reports [`SolveError::Unreachable`] when it stalls with `‖φ‖` above the
//! tolerance: no descent direction (`P φ ≈ 0`: a local minimum of `‖φ‖`, e.g. an arm stretched
//! towards a wall it cannot reach), no acceptable step, or a relative decrease of `‖φ‖` below
//! `min_decrease` in one iteration.
//!
//! # Held joints
//!
//! [`project_holding`] keeps chosen coordinates **exactly** at their start values (a crank set
//! to a given angle, a joint whose encoder reading is trusted): the columns of `J_φ` of the held
//! joints are zeroed, so the minimum-norm step moves only the free joints, `J_F δq_F = −φ`, and
//! the held entries of every iterate are copied from `q0` bit for bit. The rank reported is that
//! of `J_F`, the constraints the free joints can act on; when they cannot close the
//! constraints (too many joints held) the iteration stalls with [`SolveError::Unreachable`].

use super::error::SolveError;
use super::num::{check_eval, check_input, finite, norm_inf, sqrt};
use super::svd::svd;
use crate::ConstrainedStatics;
use nalgebra::SVector;

/// Options of [`project()`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProjectionOptions {
    /// Iteration budget (default 100).
    pub max_iterations: usize,
    /// Converged when `‖φ(q)‖ ≤ tolerance` (default `1e-12`).
    pub tolerance: f64,
    /// Largest step `‖δq‖∞` (default 0.5).
    pub max_step: f64,
    /// Step halvings allowed per line search (default 40).
    pub max_backtracks: usize,
    /// Stalled when one iteration reduces `‖φ‖` by less than this fraction (default `1e-9`).
    pub min_decrease: f64,
}

impl Default for ProjectionOptions {
    fn default() -> Self {
        ProjectionOptions {
            max_iterations: 100,
            tolerance: 1e-12,
            max_step: 0.5,
            max_backtracks: 40,
            min_decrease: 1e-9,
        }
    }
}

/// A configuration on the constraint manifold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProjectionReport<const N: usize> {
    /// The projected configuration.
    pub q: SVector<f64, N>,
    /// Iterations taken.
    pub iterations: usize,
    /// Final `‖φ(q)‖`.
    pub residual_norm: f64,
    /// Numerical rank of `J_φ` at the last step taken (the number of independent constraints),
    /// restricted to the free joints for [`project_holding`].
    pub rank: usize,
}

/// Moves `q0` onto `φ(q) = 0` by minimum-norm Gauss–Newton steps (see the [module docs](self)).
///
/// Every joint may move; [`project_holding`] keeps chosen joints fixed.
///
/// # Errors
/// [`SolveError::Unreachable`] when the iteration stalls away from `φ = 0`;
/// [`SolveError::NotConverged`] when the budget runs out while still progressing;
/// [`SolveError::NonFiniteInput`] / [`SolveError::NonFiniteEvaluation`] for non-finite data;
/// [`SolveError::InvalidOption`] for out-of-range options.
pub fn project<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q0: &SVector<f64, N>,
    options: &ProjectionOptions,
) -> Result<ProjectionReport<N>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    project_holding(robot, q0, [false; N], options)
}

/// [`project()`] with the joints `held[i] = true` held exactly at `q0[i]`: only the free joints
/// move (see the [module docs](self#held-joints)).
///
/// A four-bar with its crank held is closed by its coupler and rocker alone, at the crank angle
/// given; with every joint held the projection succeeds only if `q0` is already admissible.
///
/// # Errors
/// As [`project()`]; [`SolveError::Unreachable`] also when the free joints cannot reduce `‖φ‖`
/// (the held joints leave no descent direction).
pub fn project_holding<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q0: &SVector<f64, N>,
    held: [bool; N],
    options: &ProjectionOptions,
) -> Result<ProjectionReport<N>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    if options.max_iterations == 0
        || !(options.tolerance.is_finite() && options.tolerance >= 0.0)
        || !(options.max_step.is_finite() && options.max_step > 0.0)
        || !(options.min_decrease.is_finite() && options.min_decrease >= 0.0)
    {
        return Err(SolveError::InvalidOption {
            what: "projection options out of range",
        });
    }
    check_input(q0, "q0")?;
    // J_φ with the held columns zeroed: the Jacobian with respect to the free joints.
    let free_jacobian = |q: &SVector<f64, N>| -> Result<_, SolveError> {
        let mut jphi = robot.constraint_jacobian(q);
        check_eval(&jphi, "constraint_jacobian")?;
        for (i, &h) in held.iter().enumerate() {
            if h {
                jphi.column_mut(i).fill(0.0);
            }
        }
        Ok(jphi)
    };
    let mut q = *q0;
    let mut phi = robot.constraints(&q);
    check_eval(&phi, "constraints")?;
    let mut norm = phi.norm();
    let mut scale = 0.0_f64;
    let mut rank = 0;
    let stalled = |norm, it| SolveError::Unreachable {
        residual: norm,
        iterations: it,
    };
    for it in 0..options.max_iterations {
        if norm <= options.tolerance {
            // The rank reported is that of J_φ at the returned configuration.
            let jphi = free_jacobian(&q)?;
            let a = svd(&jphi.transpose())?;
            let scale = scale.max(a.max_singular_value());
            let rank = a.rank((N.max(K) as f64) * f64::EPSILON * scale);
            return Ok(ProjectionReport {
                q,
                iterations: it,
                residual_norm: norm,
                rank,
            });
        }
        let jphi = free_jacobian(&q)?;
        let a = svd(&jphi.transpose())?;
        scale = scale.max(a.max_singular_value());
        let tol = (N.max(K) as f64) * f64::EPSILON * scale;
        rank = a.rank(tol);
        // ‖Pφ‖² = Σ_{j<rank} (vⱼᵀφ)²: the decrease of ½‖φ‖² the linear model predicts.
        let predicted: f64 = (0..rank)
            .map(|j| {
                let c = a.v.column(j).dot(&phi);
                c * c
            })
            .sum();
        if rank == 0 || sqrt(predicted) <= 1e-14 * norm {
            return Err(stalled(norm, it));
        }
        let mut dq = -a.solve_transposed(&phi, rank);
        for (i, &h) in held.iter().enumerate() {
            if h {
                dq[i] = 0.0;
            }
        }
        let big = norm_inf(&dq);
        if big > options.max_step {
            dq *= options.max_step / big;
        }
        let mut alpha = 1.0;
        let mut accepted = None;
        for _ in 0..=options.max_backtracks {
            let mut qt = q + dq * alpha;
            for (i, &h) in held.iter().enumerate() {
                if h {
                    qt[i] = q0[i];
                }
            }
            let pt = robot.constraints(&qt);
            if finite(&pt)
                && pt.norm_squared() <= norm * norm - 2e-4 * alpha * predicted.min(norm * norm)
            {
                accepted = Some((qt, pt));
                break;
            }
            alpha *= 0.5;
        }
        let Some((qt, pt)) = accepted else {
            return Err(stalled(norm, it));
        };
        let new_norm = pt.norm();
        let decrease = (norm - new_norm) / norm;
        q = qt;
        phi = pt;
        norm = new_norm;
        if norm > options.tolerance && decrease < options.min_decrease {
            return Err(stalled(norm, it + 1));
        }
    }
    if norm <= options.tolerance {
        Ok(ProjectionReport {
            q,
            iterations: options.max_iterations,
            residual_norm: norm,
            rank,
        })
    } else {
        Err(SolveError::NotConverged {
            iterations: options.max_iterations,
            residual: norm,
        })
    }
}
