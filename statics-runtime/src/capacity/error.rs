//! The error type of the effort and capacity functions.

use core::fmt;

/// Why an effort or capacity computation gave no answer.
///
/// Like [`SolveError`](crate::SolveError), every variant carries the figures that explain it,
/// and no function of [`capacity`](super) returns `NaN` or panics.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum CapacityError {
    /// An argument (`q`, a torque, a Jacobian, a direction, gravity, a wrench) contains `NaN`
    /// or `±∞`.
    NonFiniteInput {
        /// Which argument.
        what: &'static str,
    },
    /// A function of the robot returned a non-finite value at a finite configuration.
    NonFiniteEvaluation {
        /// Which function.
        what: &'static str,
    },
    /// An effort limit is `NaN` or negative (`+∞`, unlimited, and `0`, a passive joint, are
    /// valid).
    InvalidLimit {
        /// The joint.
        joint: usize,
        /// Its effort limit.
        effort: f64,
    },
    /// An option is out of range.
    InvalidOption {
        /// Which option, and the range it must lie in.
        what: &'static str,
    },
    /// A direction is zero, or the axes of a slice are linearly dependent (the squared sine of
    /// an angle between them, or the normalised Gram determinant, is below `1e-12`).
    DegenerateDirection {
        /// Which argument.
        what: &'static str,
    },
    /// No load in the set asked about can be held: even at zero load (`s = 0`, the robot
    /// holding only its own weight) a joint needs more than its effort limit, and loading it
    /// does not bring every joint within its limit. The figures are those of the joint most
    /// over its limit at zero load (largest `|τ₀ᵢ| / eᵢ`).
    Infeasible {
        /// The joint.
        joint: usize,
        /// Its torque at zero load, `τ₀ᵢ` (for the robot-level functions, `gᵢ(q)`).
        torque: f64,
        /// Its (scaled) effort limit.
        effort: f64,
    },
    /// The slice of the wrench polytope is non-empty and unbounded: along `wrench` (a direction
    /// in the slice, exerted by the robot) no limited joint feels any torque, because the frame
    /// Jacobian has a nullspace there or the joints that would feel it are unlimited.
    Unbounded {
        /// A wrench direction `[f; m]` in the slice along which the set extends without bound
        /// (unit length in the slice coordinates).
        wrench: [f64; 6],
    },
    /// The const-generic vertex capacity `M` of a polygon or polytope is below the bound on the
    /// number of vertices the slice can have.
    VertexCapacity {
        /// The capacity `M`.
        capacity: usize,
        /// The bound: `2 L` for a 2-D slice, `4 L − 4` for a 3-D slice, with `L` the number of
        /// limited joints that feel the slice.
        required: usize,
    },
}

impl fmt::Display for CapacityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            CapacityError::NonFiniteInput { what } => write!(f, "non-finite input: {what}"),
            CapacityError::NonFiniteEvaluation { what } => {
                write!(f, "the robot's {what} returned a non-finite value")
            }
            CapacityError::InvalidLimit { joint, effort } => write!(
                f,
                "joint {joint} has an invalid effort limit {effort} (must be >= 0 or +inf)"
            ),
            CapacityError::InvalidOption { what } => write!(f, "invalid option: {what}"),
            CapacityError::DegenerateDirection { what } => {
                write!(f, "degenerate direction: {what}")
            }
            CapacityError::Infeasible {
                joint,
                torque,
                effort,
            } => write!(
                f,
                "infeasible: joint {joint} needs {torque:e} at zero load, beyond its effort limit {effort:e}, and no load in the set brings every joint within its limit"
            ),
            CapacityError::Unbounded { wrench } => write!(
                f,
                "the slice is unbounded along the wrench {wrench:?}: no limited joint feels it"
            ),
            CapacityError::VertexCapacity { capacity, required } => write!(
                f,
                "vertex capacity {capacity} is below the bound {required} on the number of vertices"
            ),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for CapacityError {}
