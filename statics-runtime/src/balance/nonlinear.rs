//! Nonlinear design: Levenberg–Marquardt on the weighted holding torque, with the exact
//! Jacobian the closure returns (see the [module docs](super) for the method).

use super::accumulate::{
    abs, check_poses, check_rank_tolerance, check_weights, finite, norm, spectrum, sqrt, Spectrum,
    Spread, Triangle,
};
use super::BalanceError;
use nalgebra::{SMatrix, SVector};

/// Options of [`balance_nonlinear`] (and their defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NonlinearBalanceOptions<const N: usize, const P: usize> {
    /// Weight `wᵢ` of each joint's torque, as in
    /// [`LinearBalanceOptions::weights`](super::LinearBalanceOptions::weights): the residual
    /// is `wᵢ τᵢ`, a zero weight leaves the joint out. Default all 1.
    pub weights: SVector<f64, N>,
    /// Typical magnitude `sⱼ` of each parameter. The iteration works in `uⱼ = θⱼ/sⱼ`: the
    /// damping, the step test and the minimum-norm steps of a rank-deficient problem are
    /// measured there. Finite and `> 0`; default all 1.
    pub scales: SVector<f64, P>,
    /// Budget of accepted steps (default 100).
    pub max_iterations: usize,
    /// Damping increases allowed per iteration before [`BalanceError::Stalled`] (default 30).
    pub max_rejections: usize,
    /// Initial damping relative to `σ₀²` of the scaled Jacobian at `θ₀` (default `1e-3`).
    pub initial_damping: f64,
    /// Converged when every column `aⱼ` of the scaled weighted Jacobian is nearly orthogonal
    /// to the residual `r`: `max_j |aⱼᵀ r| / (‖aⱼ‖ ‖r‖) ≤ gradient_tolerance` (default `1e-10`).
    pub gradient_tolerance: f64,
    /// Converged when an accepted step decreases `F` by at most this fraction and the model
    /// predicted no more (default `1e-15`: `F` stopped changing at working precision).
    pub decrease_tolerance: f64,
    /// Converged when a step satisfies `‖δu‖ ≤ step_tolerance · (‖u‖ + step_tolerance)`
    /// (default `1e-12`).
    pub step_tolerance: f64,
    /// Singular values of the scaled Jacobian at or below this are dropped from the steps.
    /// `None` (the default) uses `max(rows, P) · ε · σ₀`.
    pub rank_tolerance: Option<f64>,
}

impl<const N: usize, const P: usize> Default for NonlinearBalanceOptions<N, P> {
    fn default() -> Self {
        NonlinearBalanceOptions {
            weights: SVector::repeat(1.0),
            scales: SVector::repeat(1.0),
            max_iterations: 100,
            max_rejections: 30,
            initial_damping: 1e-3,
            gradient_tolerance: 1e-10,
            decrease_tolerance: 1e-15,
            step_tolerance: 1e-12,
            rank_tolerance: None,
        }
    }
}

impl<const N: usize, const P: usize> NonlinearBalanceOptions<N, P> {
    /// Checks every option's range.
    ///
    /// # Errors
    /// [`BalanceError::InvalidOption`] naming the first option out of range.
    pub fn validate(&self) -> Result<(), BalanceError> {
        let non_negative = |x: f64| x.is_finite() && x >= 0.0;
        check_weights(&self.weights)?;
        if !self.scales.iter().all(|s| s.is_finite() && *s > 0.0) {
            return Err(BalanceError::InvalidOption {
                what: "scales must be finite and > 0",
            });
        }
        if self.max_iterations == 0 {
            return Err(BalanceError::InvalidOption {
                what: "max_iterations must be > 0",
            });
        }
        if !(self.initial_damping.is_finite() && self.initial_damping > 0.0) {
            return Err(BalanceError::InvalidOption {
                what: "initial_damping must be finite and > 0",
            });
        }
        if !(non_negative(self.gradient_tolerance)
            && non_negative(self.decrease_tolerance)
            && non_negative(self.step_tolerance))
        {
            return Err(BalanceError::InvalidOption {
                what: "gradient_tolerance, decrease_tolerance and step_tolerance must be finite and >= 0",
            });
        }
        check_rank_tolerance(self.rank_tolerance)
    }
}

/// Which test ended a [`balance_nonlinear`] iteration.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convergence {
    /// Every weighted torque is exactly zero.
    ZeroResidual,
    /// The residual is orthogonal to the Jacobian to within `gradient_tolerance` (or has no
    /// component the identifiable parameters can reduce).
    Gradient,
    /// An accepted step changed `F` by at most `decrease_tolerance` (relative).
    RelativeDecrease,
    /// The step fell below `step_tolerance` (relative to the parameters).
    Step,
}

/// A converged nonlinear design.
///
/// As in [`LinearBalance`](super::LinearBalance), "torque" in the statistics is the weighted
/// torque `wᵢ τᵢ` of the joints with `wᵢ > 0`, and `F(θ) = ½ Σ_m ‖W τ(θ, q_m)‖²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NonlinearBalance<const N: usize, const P: usize> {
    /// The parameters found.
    pub theta: SVector<f64, P>,
    /// Accepted steps.
    pub iterations: usize,
    /// Calls of the residual closure (the number of poses × the points evaluated).
    pub evaluations: usize,
    /// RMS torque at `θ₀`.
    pub initial_rms: f64,
    /// Largest `|wᵢ τᵢ|` at `θ₀`.
    pub initial_max: f64,
    /// RMS torque at `theta`.
    pub final_rms: f64,
    /// Largest `|wᵢ τᵢ|` at `theta`.
    pub final_max: f64,
    /// `∂F/∂θ` at `theta`.
    pub gradient: SVector<f64, P>,
    /// `‖∂F/∂θ‖₂` at `theta`.
    pub gradient_norm: f64,
    /// `max_j |aⱼᵀ r| / (‖aⱼ‖ ‖r‖)` at `theta` (the scale-free gradient measure).
    pub gradient_cosine: f64,
    /// Numerical rank of the scaled weighted Jacobian at `theta`. Below `P`, some parameter
    /// combinations (the trailing columns of `directions`) do not change the torque to first
    /// order: `theta` is one of many equally good designs, and the steps (which have no
    /// component along those combinations) did not drift along them from `theta0`.
    pub rank: usize,
    /// `σ₀ / σ_{P−1}` of the scaled weighted Jacobian at `theta` (`∞` when it is singular).
    pub condition_number: f64,
    /// Singular values of the scaled weighted Jacobian at `theta`, decreasing.
    pub singular_values: SVector<f64, P>,
    /// Right singular vectors (columns) in the scaled parameters `θⱼ/sⱼ`, paired with
    /// `singular_values`.
    pub directions: SMatrix<f64, P, P>,
    /// The rank tolerance used at `theta`.
    pub rank_tolerance: f64,
    /// The Levenberg–Marquardt damping `μ` when it stopped.
    pub damping: f64,
    /// The test that ended the iteration.
    pub convergence: Convergence,
    /// The pose of `final_max`.
    pub worst_pose: usize,
    /// The (unweighted) torque at `theta` there.
    pub worst_torque: SVector<f64, N>,
}

/// Everything the iteration needs from one evaluation over all poses.
#[derive(Clone, Copy, Debug)]
struct Point<const N: usize, const P: usize> {
    theta: SVector<f64, P>,
    /// QR of the scaled weighted Jacobian `A` with right-hand side `−r`.
    tri: Triangle<P>,
    spread: Spread<N>,
    /// `Aᵀ r = ∂F/∂u`.
    grad_u: SVector<f64, P>,
    /// `‖aⱼ‖²`.
    col_sq: SVector<f64, P>,
}

impl<const N: usize, const P: usize> Point<N, P> {
    /// `F = ½ ‖r‖²`.
    fn objective(&self) -> f64 {
        0.5 * self.spread.sum_sq
    }

    fn cosine(&self) -> f64 {
        let rn = sqrt(self.spread.sum_sq);
        let mut worst = 0.0_f64;
        if rn > 0.0 {
            for j in 0..P {
                if self.col_sq[j] > 0.0 {
                    worst = worst.max(abs(self.grad_u[j]) / (sqrt(self.col_sq[j]) * rn));
                }
            }
        }
        worst
    }
}

fn evaluate<const N: usize, const P: usize>(
    poses: &[SVector<f64, N>],
    theta: &SVector<f64, P>,
    residual: &impl Fn(&SVector<f64, P>, &SVector<f64, N>) -> (SVector<f64, N>, SMatrix<f64, N, P>),
    options: &NonlinearBalanceOptions<N, P>,
) -> Result<Point<N, P>, BalanceError> {
    let (w, s) = (&options.weights, &options.scales);
    let mut p = Point {
        theta: *theta,
        tri: Triangle::new(),
        spread: Spread::new(),
        grad_u: SVector::zeros(),
        col_sq: SVector::zeros(),
    };
    for (m, q) in poses.iter().enumerate() {
        let (tau, jac) = residual(theta, q);
        if !finite(&tau) {
            return Err(BalanceError::NonFiniteEvaluation {
                pose: m,
                what: "torque",
            });
        }
        if !finite(&jac) {
            return Err(BalanceError::NonFiniteEvaluation {
                pose: m,
                what: "jacobian",
            });
        }
        p.spread.add(m, &tau, w);
        for i in 0..N {
            if w[i] > 0.0 {
                let a: SVector<f64, P> = jac.row(i).transpose().component_mul(s) * w[i];
                let r = w[i] * tau[i];
                p.grad_u += a * r;
                p.col_sq += a.component_mul(&a);
                p.tri.add_row(a, -r);
            }
        }
    }
    Ok(p)
}

/// The Levenberg–Marquardt step `δ = Σ_{i<rank} vᵢ σᵢ cᵢ / (σᵢ² + μ)` (`c = Uᵀ z`) and the
/// decrease of `F` it predicts, `Σ_{i<rank} cᵢ² σᵢ² (σᵢ² + 2μ) / (2 (σᵢ² + μ)²)`.
fn lm_step<const P: usize>(
    spec: &Spectrum<P>,
    c: &SVector<f64, P>,
    mu: f64,
) -> (SVector<f64, P>, f64) {
    let mut delta = SVector::<f64, P>::zeros();
    let mut predicted = 0.0;
    for i in 0..spec.rank {
        let sigma = spec.svd.singular_values[i];
        let d = sigma * sigma + mu;
        delta += spec.svd.v.column(i) * (sigma * c[i] / d);
        predicted += c[i] * c[i] * sigma * sigma * (sigma * sigma + 2.0 * mu) / (2.0 * d * d);
    }
    (delta, predicted)
}

/// Finds parameters `θ` that minimise `F(θ) = ½ Σ_m ‖W τ(θ, q_m)‖²` from `theta0` by
/// Levenberg–Marquardt (see the [module docs](super)).
///
/// `residual(θ, q)` returns the holding torque `τ(θ, q)` **and its exact Jacobian**
/// `∂τ/∂θ` (`N × P`), e.g. from the generated code evaluated with forward-mode dual numbers.
/// The routine allocates nothing.
///
/// # Errors
/// [`BalanceError::NoPoses`], [`BalanceError::NonFinitePose`] for bad poses;
/// [`BalanceError::NonFiniteInput`] for a non-finite `theta0`;
/// [`BalanceError::InvalidOption`] for out-of-range options;
/// [`BalanceError::NonFiniteEvaluation`] when the torque or Jacobian is non-finite at `theta0`
/// (at a trial point, a non-finite evaluation only rejects the step);
/// [`BalanceError::NoSensitivity`] when the Jacobian has rank 0 at `theta0`;
/// [`BalanceError::Stalled`] when no damped step decreases `F`;
/// [`BalanceError::NotConverged`] when the iteration budget runs out.
pub fn balance_nonlinear<const N: usize, const P: usize>(
    poses: &[SVector<f64, N>],
    theta0: &SVector<f64, P>,
    residual: impl Fn(&SVector<f64, P>, &SVector<f64, N>) -> (SVector<f64, N>, SMatrix<f64, N, P>),
    options: &NonlinearBalanceOptions<N, P>,
) -> Result<NonlinearBalance<N, P>, BalanceError> {
    options.validate()?;
    check_poses(poses)?;
    if !finite(theta0) {
        return Err(BalanceError::NonFiniteInput { what: "theta0" });
    }
    let s = &options.scales;
    let mut current = evaluate(poses, theta0, &residual, options)?;
    let mut evaluations = poses.len();
    let (initial_rms, initial_max) = (current.spread.rms(), current.spread.max());
    let mut spec = spectrum(&current.tri, options.rank_tolerance, 0.0)?;
    spec.require_rank()?;
    let sigma0 = spec.svd.max_singular_value();
    let mut mu = options.initial_damping * sigma0 * sigma0;
    let mut nu = 2.0;
    let mut iterations = 0;

    let finish =
        |p: &Point<N, P>, spec: &Spectrum<P>, convergence, iterations, evaluations, damping| {
            let gradient = p.grad_u.component_div(s);
            NonlinearBalance {
                theta: p.theta,
                iterations,
                evaluations,
                initial_rms,
                initial_max,
                final_rms: p.spread.rms(),
                final_max: p.spread.max(),
                gradient,
                gradient_norm: norm(&gradient),
                gradient_cosine: p.cosine(),
                rank: spec.rank,
                condition_number: spec.condition_number,
                singular_values: spec.svd.singular_values,
                directions: spec.svd.v,
                rank_tolerance: spec.tolerance,
                damping,
                convergence,
                worst_pose: p.spread.worst_pose,
                worst_torque: p.spread.worst_torque,
            }
        };
    let figures = |p: &Point<N, P>| (p.spread.rms(), norm(&p.grad_u.component_div(s)));

    loop {
        if current.spread.sum_sq == 0.0 {
            let c = Convergence::ZeroResidual;
            return Ok(finish(&current, &spec, c, iterations, evaluations, mu));
        }
        if current.cosine() <= options.gradient_tolerance {
            let c = Convergence::Gradient;
            return Ok(finish(&current, &spec, c, iterations, evaluations, mu));
        }
        if iterations >= options.max_iterations {
            let (rms, gradient_norm) = figures(&current);
            return Err(BalanceError::NotConverged {
                iterations,
                rms,
                gradient_norm,
            });
        }
        let u = current.theta.component_div(s);
        let sigma0 = spec.svd.max_singular_value();
        mu = mu.max((f64::EPSILON * sigma0) * (f64::EPSILON * sigma0));
        let c = spec.svd.u.transpose() * current.tri.z;
        let mut accepted = None;
        for trial in 0..=options.max_rejections {
            let (delta, predicted) = lm_step(&spec, &c, mu);
            let step = norm(&delta);
            if trial == 0 {
                if predicted <= 0.0 {
                    // No component of the residual that the identifiable parameters reduce.
                    let c = Convergence::Gradient;
                    return Ok(finish(&current, &spec, c, iterations, evaluations, mu));
                }
                if step <= options.step_tolerance * (norm(&u) + options.step_tolerance) {
                    let c = Convergence::Step;
                    return Ok(finish(&current, &spec, c, iterations, evaluations, mu));
                }
            }
            if step == 0.0 || predicted <= 0.0 {
                // The damping has grown until the step underflows.
                break;
            }
            let theta = current.theta + delta.component_mul(s);
            let trial_point = if finite(&theta) {
                evaluations += poses.len();
                evaluate(poses, &theta, &residual, options).ok()
            } else {
                None
            };
            if let Some(p) = trial_point {
                let decrease = current.objective() - p.objective();
                let rho = decrease / predicted;
                if rho > 0.0 {
                    let t = 2.0 * rho - 1.0;
                    mu *= (1.0 / 3.0_f64).max(1.0 - t * t * t);
                    nu = 2.0;
                    accepted = Some((p, decrease, predicted, delta));
                    break;
                }
            }
            mu *= nu;
            nu *= 2.0;
            if !mu.is_finite() {
                break;
            }
        }
        let Some((p, decrease, predicted, delta)) = accepted else {
            let (rms, gradient_norm) = figures(&current);
            return Err(BalanceError::Stalled {
                iterations,
                rms,
                gradient_norm,
            });
        };
        let f_old = current.objective();
        iterations += 1;
        current = p;
        spec = spectrum(&current.tri, options.rank_tolerance, 0.0)?;
        let tol = options.decrease_tolerance * f_old;
        if decrease <= tol && predicted <= tol {
            let c = Convergence::RelativeDecrease;
            return Ok(finish(&current, &spec, c, iterations, evaluations, mu));
        }
        let u = current.theta.component_div(s);
        if norm(&delta) <= options.step_tolerance * (norm(&u) + options.step_tolerance) {
            let c = Convergence::Step;
            return Ok(finish(&current, &spec, c, iterations, evaluations, mu));
        }
    }
}
