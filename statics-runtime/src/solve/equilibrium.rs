//! Constrained static equilibrium: Newton's method on `(q, λ)`.
//!
//! Given actuator torques `τ_a` and wrenches `w`, find `q` and `λ` with
//!
//! ```text
//! r(q, λ) = τ_a − g(q) − Σ Jᵢ(q)ᵀ wᵢ − J_φ(q)ᵀ λ = 0,      φ(q) = 0.
//! ```
//!
//! Each iteration takes the exact Newton step (Jacobian
//! `[−(∂g/∂q + ∂ΣJᵀw/∂q + Σλᵢ∇²φᵢ), −J_φᵀ; J_φ, 0]`, from the robot's generated functions),
//! solved by the nullspace method of [`kkt_step`]; scales it so `‖δq‖∞ ≤ max_step`; and
//! backtracks (halving, Armijo condition `‖F(x + αδ)‖ ≤ (1 − 10⁻⁴α)‖F(x)‖`) on the residual norm
//! `‖F‖ = (‖r‖² + ‖φ‖²)^{1/2}`. With `K = 0` this is plain gravity balance `τ_a = g(q) + ΣJᵀw`.
//!
//! Newton finds stable and unstable equilibria alike; the report carries the verdict
//! ([`EquilibriumReport::stability`], from [`stability()`] at the converged `(q, λ)`).
//!
//! # Redundant constraints and singular iterates
//!
//! With [`EquilibriumOptions::fallback`] on (the default) two cases that stop plain Newton with
//! [`SolveError::Singular`] are handled:
//!
//! - **Redundant constraints** (`rank J_φ < k`: the same wall declared twice, more contact rows
//!   than joints) make the Newton step non-unique. The minimum-norm step of
//!   [`kkt_step_min_norm`] is taken: `δλ` has no internal-force component, so the internal-force
//!   part of `λ` stays that of `λ₀` (the returned `λ` is the minimum-norm one for `λ₀ = 0` when
//!   the internal forces do not turn with `q`, as for identical rows).
//! - **A singular tangent stiffness** (the reduced Hessian `U₂ᵀHU₂` is singular: the bead on a
//!   wire started with `λ₀ = 0`, where `H = ∇²V + λ∇²φ = 0`) leaves no Newton step. A
//!   Levenberg–Marquardt step ([`damped_kkt_step`]) is taken instead, with damping
//!   `μ = ν · max diag(AᵀA)`; `ν` starts at `10⁻³`, is divided by 10 after a damped step
//!   accepted in full and multiplied by 10 after a shortened one (within `[10⁻¹², 10⁶]`). The
//!   damped step is also tried when the Newton step's line search fails. Newton resumes as soon
//!   as its step exists again, so the convergence near a regular root stays quadratic.
//!
//! The damped step uses the same line search. The report counts the damped steps
//! ([`EquilibriumReport::fallback_steps`]). With `fallback: false` the iteration is plain Newton
//! ([`kkt_step`]) and stops with [`SolveError::Singular`] at the first singular iterate.

use super::error::SolveError;
use super::kkt::{damped_kkt_step, kkt_step, kkt_step_min_norm};
use super::num::{check_eval, check_input, check_wrenches, finite, norm_inf, sqrt};
use super::stability::{stability, StabilityOptions, StabilityReport};
use crate::{ConstrainedStatics, Wrench};
use nalgebra::{SMatrix, SVector};

/// Options of [`equilibrium()`] (and its defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumOptions {
    /// Newton iteration budget (default 50).
    pub max_iterations: usize,
    /// Absolute tolerance on `‖F‖ = (‖r‖² + ‖φ‖²)^{1/2}` (default `1e-10`).
    pub tolerance: f64,
    /// Largest joint step `‖δq‖∞` per iteration, in the units of `q` (default 0.5).
    pub max_step: f64,
    /// Step halvings allowed per line search (default 40).
    pub max_backtracks: usize,
    /// `Diverged` when `max(‖q‖∞, ‖λ‖∞)` exceeds this (default `1e8`).
    pub divergence_bound: f64,
    /// Rank tolerance for `J_φ`; `None` uses `max(n, k) · ε · σ_max`.
    pub rank_tolerance: Option<f64>,
    /// Minimum-norm steps for redundant constraints and Levenberg–Marquardt steps where the
    /// Newton step does not exist or its line search fails (default `true`; see the
    /// [module docs](self#redundant-constraints-and-singular-iterates)). `false` is plain
    /// Newton, which stops with [`SolveError::Singular`] at a singular iterate.
    pub fallback: bool,
}

impl Default for EquilibriumOptions {
    fn default() -> Self {
        EquilibriumOptions {
            max_iterations: 50,
            tolerance: 1e-10,
            max_step: 0.5,
            max_backtracks: 40,
            divergence_bound: 1e8,
            rank_tolerance: None,
            fallback: true,
        }
    }
}

impl EquilibriumOptions {
    fn validate(&self) -> Result<(), SolveError> {
        let ok = |x: f64| x.is_finite() && x > 0.0;
        if self.max_iterations == 0 {
            return Err(SolveError::InvalidOption {
                what: "max_iterations must be > 0",
            });
        }
        if !(self.tolerance.is_finite() && self.tolerance >= 0.0) {
            return Err(SolveError::InvalidOption {
                what: "tolerance must be finite and >= 0",
            });
        }
        if !(ok(self.max_step) && ok(self.divergence_bound)) {
            return Err(SolveError::InvalidOption {
                what: "max_step and divergence_bound must be positive and finite",
            });
        }
        if matches!(self.rank_tolerance, Some(t) if !(t.is_finite() && t >= 0.0)) {
            return Err(SolveError::InvalidOption {
                what: "rank_tolerance must be finite and >= 0",
            });
        }
        Ok(())
    }
}

/// A converged equilibrium.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquilibriumReport<const N: usize, const K: usize> {
    /// Equilibrium configuration.
    pub q: SVector<f64, N>,
    /// Constraint multipliers.
    pub lambda: SVector<f64, K>,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Final `‖F‖ = (‖r‖² + ‖φ‖²)^{1/2}`.
    pub residual_norm: f64,
    /// Final torque residual `r = τ_a − g − ΣJᵀw − J_φᵀλ`.
    pub torque_residual: SVector<f64, N>,
    /// Final constraint values `φ(q)`.
    pub constraint_residual: SVector<f64, K>,
    /// Levenberg–Marquardt steps taken among the `iterations` (0 when every step was a Newton
    /// step; see [`EquilibriumOptions::fallback`]).
    pub fallback_steps: usize,
    /// The stability of this equilibrium: [`stability()`] at the converged `(q, λ)` with the
    /// given wrenches and [`StabilityOptions::default()`] (its own default rank tolerance, not
    /// [`EquilibriumOptions::rank_tolerance`]; call [`stability()`] for other options). Every
    /// row is held in `verdict`; unilateral rows with `|λᵢ| ≤ 1e-9` are flagged and released
    /// in `released`. An `Err` here (a non-finite stiffness) does not fail the equilibrium.
    pub stability: Result<StabilityReport<N, K>, SolveError>,
}

/// Residuals `(r, φ, ‖F‖)` at `(q, λ)`; `None` if any is non-finite.
type Residual<const N: usize, const K: usize> = (SVector<f64, N>, SVector<f64, K>, f64);

fn residual<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    tau_a: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    q: &SVector<f64, N>,
    lambda: &SVector<f64, K>,
) -> Option<Residual<N, K>>
where
    R: ConstrainedStatics<N, K, W>,
{
    let r = tau_a - robot.actuator_torque(q, wrenches, lambda);
    let phi = robot.constraints(q);
    if finite(&r) && finite(&phi) {
        let norm = sqrt(r.norm_squared() + phi.norm_squared());
        Some((r, phi, norm))
    } else {
        None
    }
}

/// Solves `τ_a = g(q) + Σ Jᵀw + J_φᵀλ`, `φ(q) = 0` for `(q, λ)` from `(q0, lambda0)` by damped
/// Newton (see the [module docs](self)).
///
/// Convention: `τ_a` are the actuator torques held constant, the wrenches are exerted **by** the
/// robot (fixed in world axes), and `λ` is the force the robot exerts on each constraint.
/// Redundant constraints and singular iterates are handled by the fallback steps (see the
/// [module docs](self#redundant-constraints-and-singular-iterates)).
///
/// # Errors
/// [`SolveError::NonFiniteInput`] for non-finite arguments;
/// [`SolveError::NonFiniteEvaluation`] when the robot's functions are non-finite at `q0`;
/// [`SolveError::Singular`] when the KKT system is singular at an iterate: with
/// `fallback: false` at once, with the fallback only when the Newton step does not exist there
/// and the damped step finds no decrease either (the error is that of [`kkt_step`] there: a
/// rank-deficient `J_φ` is reported first);
/// [`SolveError::LineSearchFailed`] at a local minimum of `‖F‖` that is not a root;
/// [`SolveError::Diverged`] when an iterate leaves `divergence_bound`;
/// [`SolveError::NotConverged`] when the iteration budget runs out;
/// [`SolveError::InvalidOption`] for out-of-range options.
pub fn equilibrium<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    tau_a: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    q0: &SVector<f64, N>,
    lambda0: &SVector<f64, K>,
    options: &EquilibriumOptions,
) -> Result<EquilibriumReport<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    options.validate()?;
    check_input(tau_a, "tau_a")?;
    check_wrenches(wrenches)?;
    check_input(q0, "q0")?;
    check_input(lambda0, "lambda0")?;
    let (mut q, mut lambda) = (*q0, *lambda0);
    let Some((mut r, mut phi, mut norm)) = residual(robot, tau_a, wrenches, &q, &lambda) else {
        return Err(SolveError::NonFiniteEvaluation {
            what: "actuator_torque or constraints",
        });
    };
    let report = |q, lambda, iterations, norm, r, phi, fallback_steps| EquilibriumReport {
        q,
        lambda,
        iterations,
        residual_norm: norm,
        torque_residual: r,
        constraint_residual: phi,
        fallback_steps,
        stability: stability(robot, &q, wrenches, &lambda, &StabilityOptions::default()),
    };
    // ν of the damping μ = ν · max diag(AᵀA) (module docs).
    let mut nu = 1e-3_f64;
    let mut fallback_steps = 0;
    for it in 0..options.max_iterations {
        if norm <= options.tolerance {
            return Ok(report(q, lambda, it, norm, r, phi, fallback_steps));
        }
        let h = robot.gravity_stiffness(&q)
            + robot.wrench_stiffness(&q, wrenches)
            + robot.constraint_curvature(&q, &lambda);
        check_eval(&h, "stiffness (gravity, wrench or constraint curvature)")?;
        let jphi = robot.constraint_jacobian(&q);
        check_eval(&jphi, "constraint_jacobian")?;
        let diverged = || SolveError::Diverged {
            iterations: it,
            norm: f64::INFINITY,
            bound: options.divergence_bound,
        };
        // Scales the step to ‖δq‖∞ ≤ max_step and backtracks on ‖F‖ (module docs).
        let search = |mut dq: SVector<f64, N>, mut dl: SVector<f64, K>| {
            let big = norm_inf(&dq);
            if big > options.max_step {
                let s = options.max_step / big;
                dq *= s;
                dl *= s;
            }
            let mut alpha = 1.0;
            for _ in 0..=options.max_backtracks {
                let (qt, lt) = (q + dq * alpha, lambda + dl * alpha);
                if let Some(res) = residual(robot, tau_a, wrenches, &qt, &lt) {
                    if res.2 <= (1.0 - 1e-4 * alpha) * norm {
                        return Some((qt, lt, res, alpha));
                    }
                }
                alpha *= 0.5;
            }
            None
        };
        let newton = if options.fallback {
            match kkt_step_min_norm(&h, &jphi, &r, &phi, options.rank_tolerance) {
                Ok(step) => Some(step),
                Err(SolveError::Singular { .. }) => None,
                Err(e) => return Err(e),
            }
        } else {
            Some(kkt_step(&h, &jphi, &r, &phi, options.rank_tolerance)?)
        };
        let mut accepted = None;
        if let Some((dq, dl)) = newton {
            if !(finite(&dq) && finite(&dl)) {
                return Err(diverged());
            }
            accepted = search(dq, dl);
        }
        if accepted.is_none() && options.fallback {
            let mu = nu * damping_scale(&h, &jphi).max(f64::MIN_POSITIVE);
            if let Ok((dq, dl)) = damped_kkt_step(&h, &jphi, &r, &phi, mu) {
                if !(finite(&dq) && finite(&dl)) {
                    return Err(diverged());
                }
                accepted = search(dq, dl);
                if let Some((.., alpha)) = accepted {
                    fallback_steps += 1;
                    nu = if alpha == 1.0 {
                        (nu * 0.1).max(1e-12)
                    } else {
                        (nu * 10.0).min(1e6)
                    };
                }
            }
        }
        let Some((qt, lt, res, _)) = accepted else {
            if options.fallback && newton.is_none() {
                // Explain with the plain Newton step's reason (it is singular here).
                kkt_step(&h, &jphi, &r, &phi, options.rank_tolerance)?;
            }
            return Err(SolveError::LineSearchFailed {
                iterations: it,
                residual: norm,
            });
        };
        let size = norm_inf(&qt).max(norm_inf(&lt));
        if size > options.divergence_bound {
            return Err(SolveError::Diverged {
                iterations: it + 1,
                norm: size,
                bound: options.divergence_bound,
            });
        }
        (q, lambda) = (qt, lt);
        (r, phi, norm) = res;
    }
    if norm <= options.tolerance {
        Ok(report(
            q,
            lambda,
            options.max_iterations,
            norm,
            r,
            phi,
            fallback_steps,
        ))
    } else {
        Err(SolveError::NotConverged {
            iterations: options.max_iterations,
            residual: norm,
        })
    }
}

/// `max diag(AᵀA)` of the KKT matrix `A = [−H, −J_φᵀ; J_φ, 0]`: the largest squared column
/// norm, `‖Hⱼ‖² + ‖J_φ,ⱼ‖²` for a joint column, `‖J_φ row i‖²` for a multiplier column.
fn damping_scale<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    jphi: &SMatrix<f64, K, N>,
) -> f64 {
    let joints = (0..N).map(|j| h.column(j).norm_squared() + jphi.column(j).norm_squared());
    let rows = (0..K).map(|i| jphi.row(i).norm_squared());
    joints.chain(rows).fold(0.0, f64::max)
}
