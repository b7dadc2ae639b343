//! The error type of the identification routines.

use crate::solve::SolveError;
use core::fmt;

/// Why an identification (or a pose selection) gave no answer.
///
/// Like [`SolveError`], every variant carries the figures that explain it, and the routines
/// never return `NaN` or panic.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum IdentifyError {
    /// The list of samples (or of candidate poses) is empty.
    NoSamples,
    /// A sample's configuration or measured torque (or a candidate pose) contains `NaN` or `±∞`.
    NonFiniteSample {
        /// Index of the sample (or candidate).
        sample: usize,
    },
    /// An argument other than the samples (the gravity vector) contains `NaN` or `±∞`.
    NonFiniteInput {
        /// Which argument.
        what: &'static str,
    },
    /// A closure (the regressor, the known torque) or a function of the robot returned a
    /// non-finite value at a finite configuration.
    NonFiniteEvaluation {
        /// Index of the sample (or candidate).
        sample: usize,
        /// Which evaluation (`"regressor"`, `"known torque"`, `"frame jacobian"`, …).
        what: &'static str,
    },
    /// An option is out of range (a negative weight, a zero scale, a negative tolerance).
    InvalidOption {
        /// Which option, and the range it must lie in.
        what: &'static str,
    },
    /// Fewer scalar equations (samples × joints with a positive weight) than parameters: the
    /// parameters cannot be determined whatever the poses.
    TooFewEquations {
        /// Number of equations.
        equations: usize,
        /// Number of parameters `B`.
        parameters: usize,
    },
    /// The poses do not excite every parameter: the stacked (weighted, scaled) regressor has
    /// numerical rank below `B`, so some combination of the parameters does not change any
    /// measured torque.
    NotExcited {
        /// Numerical rank of the stacked regressor.
        rank: usize,
        /// The parameter with the largest component (in the scaled parameters) in the weakest
        /// right-singular vector: the one the poses fail to see (an index into the
        /// regressor's columns — for a derived robot, into `BASE_PARAMETERS`).
        unexcited: usize,
        /// The smallest singular value of the stacked regressor.
        smallest_singular_value: f64,
        /// The (absolute) singular-value tolerance that defined the rank.
        tolerance: f64,
    },
    /// [`select_poses`](super::select_poses) was asked for more poses than there are
    /// candidates.
    TooFewCandidates {
        /// Poses asked for.
        count: usize,
        /// Candidates given.
        candidates: usize,
    },
    /// The output slice of [`select_poses`](super::select_poses) is shorter than `count`.
    OutputTooShort {
        /// Poses asked for.
        count: usize,
        /// Length of the output slice.
        len: usize,
    },
    /// The singular value decomposition failed (see [`SolveError`]; not observed in practice,
    /// or an overflow of the weighted regressor to `±∞`).
    Decomposition(SolveError),
}

impl From<SolveError> for IdentifyError {
    fn from(e: SolveError) -> Self {
        IdentifyError::Decomposition(e)
    }
}

impl fmt::Display for IdentifyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            IdentifyError::NoSamples => write!(f, "no samples"),
            IdentifyError::NonFiniteSample { sample } => write!(f, "sample {sample} is not finite"),
            IdentifyError::NonFiniteInput { what } => write!(f, "non-finite input: {what}"),
            IdentifyError::NonFiniteEvaluation { sample, what } => {
                write!(f, "the {what} is not finite at sample {sample}")
            }
            IdentifyError::InvalidOption { what } => write!(f, "invalid option: {what}"),
            IdentifyError::TooFewEquations {
                equations,
                parameters,
            } => write!(
                f,
                "too few equations: {equations} scalar equations for {parameters} parameters"
            ),
            IdentifyError::NotExcited {
                rank,
                unexcited,
                smallest_singular_value,
                tolerance,
            } => write!(
                f,
                "the poses do not excite every parameter: rank {rank}, parameter {unexcited} unexcited (smallest singular value {smallest_singular_value:e} <= tolerance {tolerance:e})"
            ),
            IdentifyError::TooFewCandidates { count, candidates } => write!(
                f,
                "{count} poses asked for but only {candidates} candidates given"
            ),
            IdentifyError::OutputTooShort { count, len } => write!(
                f,
                "the output slice holds {len} indices but {count} poses were asked for"
            ),
            IdentifyError::Decomposition(e) => write!(f, "singular value decomposition: {e}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for IdentifyError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            IdentifyError::Decomposition(e) => Some(e),
            _ => None,
        }
    }
}
