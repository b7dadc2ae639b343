//! The error type of the counterbalance design routines.

use crate::solve::SolveError;
use core::fmt;

/// Why a counterbalance design gave no answer.
///
/// Like [`SolveError`], every variant carries the figures that explain it, and the design
/// routines never return `NaN` or panic.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum BalanceError {
    /// The list of poses is empty: there is no torque to minimise.
    NoPoses,
    /// A pose contains `NaN` or `±∞`.
    NonFinitePose {
        /// Index of the pose.
        pose: usize,
    },
    /// An argument other than the poses (the starting parameters) contains `NaN` or `±∞`.
    NonFiniteInput {
        /// Which argument.
        what: &'static str,
    },
    /// The torque closure returned a non-finite value (or Jacobian entry) at a finite pose.
    NonFiniteEvaluation {
        /// Index of the pose.
        pose: usize,
        /// Which evaluation (`"torque at theta = 0"`, `"jacobian"`, …).
        what: &'static str,
    },
    /// An option is out of range (a negative weight, a zero probe scale, a zero budget).
    InvalidOption {
        /// Which option, and the range it must lie in.
        what: &'static str,
    },
    /// No parameter changes any weighted torque: the design matrix (or the Jacobian at the
    /// starting point) has numerical rank 0.
    NoSensitivity {
        /// Its largest singular value.
        largest_singular_value: f64,
        /// The rank tolerance it was compared with.
        tolerance: f64,
    },
    /// The torque closure of [`balance_linear`](super::balance_linear) is not affine in the
    /// parameters: at the least-squares solution it differs from the affine prediction built
    /// from the probes by more than `affinity_tolerance` × the magnitudes involved.
    NotAffine {
        /// Index of the first pose where the mismatch exceeds the tolerance.
        pose: usize,
        /// The mismatch there, relative to the magnitudes that entered the prediction
        /// (dimensionless; compare with `affinity_tolerance`).
        deviation: f64,
    },
    /// The iteration budget of [`balance_nonlinear`](super::balance_nonlinear) ran out before a
    /// convergence test passed.
    NotConverged {
        /// Iterations (accepted steps) taken.
        iterations: usize,
        /// Weighted RMS torque at the last iterate.
        rms: f64,
        /// `‖∂F/∂θ‖` at the last iterate (`F` half the weighted sum of squares).
        gradient_norm: f64,
    },
    /// No damped step decreased the objective within `max_rejections` damping increases while
    /// no convergence test held: the Jacobian the closure returns is probably not the
    /// derivative of its torque (or the objective is at its rounding floor away from a
    /// stationary point).
    Stalled {
        /// Iterations (accepted steps) taken.
        iterations: usize,
        /// Weighted RMS torque at the last iterate.
        rms: f64,
        /// `‖∂F/∂θ‖` at the last iterate.
        gradient_norm: f64,
    },
    /// The singular value decomposition failed (see [`SolveError`]; not observed in practice).
    Decomposition(SolveError),
}

impl From<SolveError> for BalanceError {
    fn from(e: SolveError) -> Self {
        BalanceError::Decomposition(e)
    }
}

impl fmt::Display for BalanceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            BalanceError::NoPoses => write!(f, "no poses to balance over"),
            BalanceError::NonFinitePose { pose } => write!(f, "pose {pose} is not finite"),
            BalanceError::NonFiniteInput { what } => write!(f, "non-finite input: {what}"),
            BalanceError::NonFiniteEvaluation { pose, what } => {
                write!(f, "the {what} is not finite at pose {pose}")
            }
            BalanceError::InvalidOption { what } => write!(f, "invalid option: {what}"),
            BalanceError::NoSensitivity {
                largest_singular_value,
                tolerance,
            } => write!(
                f,
                "no parameter changes the weighted torques: largest singular value {largest_singular_value:e} <= tolerance {tolerance:e}"
            ),
            BalanceError::NotAffine { pose, deviation } => write!(
                f,
                "the torque is not affine in the parameters: at pose {pose} it deviates from the affine prediction by {deviation:e} (relative)"
            ),
            BalanceError::NotConverged {
                iterations,
                rms,
                gradient_norm,
            } => write!(
                f,
                "not converged after {iterations} iterations (RMS torque {rms:e}, gradient norm {gradient_norm:e})"
            ),
            BalanceError::Stalled {
                iterations,
                rms,
                gradient_norm,
            } => write!(
                f,
                "no damped step decreases the torque after {iterations} iterations (RMS torque {rms:e}, gradient norm {gradient_norm:e}): is the Jacobian exact?"
            ),
            BalanceError::Decomposition(e) => write!(f, "singular value decomposition: {e}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for BalanceError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            BalanceError::Decomposition(e) => Some(e),
            _ => None,
        }
    }
}
