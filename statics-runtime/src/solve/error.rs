//! The error type of every solver.

use core::fmt;

/// Why a solver gave no answer.
///
/// Every variant carries the figures that explain it (a singular value and the tolerance it was
/// compared with, a residual norm, an iteration count), so a failure can be diagnosed without
/// re-running the solver. No solver returns `NaN` silently or panics: each failure maps to one of
/// these variants.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum SolveError {
    /// An argument (`q`, `τ_a`, a wrench, an option) contains `NaN` or `±∞`.
    NonFiniteInput {
        /// Which argument.
        what: &'static str,
    },
    /// A function of the robot returned a non-finite value at a finite configuration.
    NonFiniteEvaluation {
        /// Which function.
        what: &'static str,
    },
    /// A matrix that must be invertible is numerically singular: its smallest relevant singular
    /// value is at or below the tolerance.
    Singular {
        /// Which matrix.
        what: &'static str,
        /// The smallest singular value that had to be non-zero.
        smallest_singular_value: f64,
        /// The tolerance it was compared with.
        tolerance: f64,
    },
    /// A system whose solution must be unique has fewer independent equations than unknowns.
    RankDeficient {
        /// Which system.
        what: &'static str,
        /// Its numerical rank.
        rank: usize,
        /// The rank a unique solution needs (the number of unknowns).
        required: usize,
        /// The singular-value tolerance that defined the rank.
        tolerance: f64,
    },
    /// No multipliers balance the torques: the residual `τ_a − g − Σ Jᵀw − J_φᵀλ` of the best
    /// (least-squares) `λ` exceeds the tolerance. To get that least-squares `λ` from the same
    /// call, use [`multipliers_least_squares`](super::multipliers_least_squares) and branch on
    /// [`MultiplierSolution::fit`](super::MultiplierSolution::fit).
    Unbalanceable {
        /// `‖τ_a − g − Σ Jᵀw − J_φᵀλ‖` at the least-squares `λ`.
        residual_norm: f64,
        /// The (absolute) tolerance it was compared with.
        tolerance: f64,
    },
    /// An iteration used its budget without reaching the tolerance.
    NotConverged {
        /// Iterations (or sweeps, or pivots) taken.
        iterations: usize,
        /// The residual measure when it stopped.
        residual: f64,
    },
    /// The backtracking line search found no step that decreases the residual norm: the iterate
    /// sits at a local minimum of the residual norm that is not a root.
    LineSearchFailed {
        /// Iterations completed.
        iterations: usize,
        /// The residual norm at the last accepted iterate.
        residual: f64,
    },
    /// An iterate left the region the options allow (or a step became non-finite).
    Diverged {
        /// Iterations completed.
        iterations: usize,
        /// `max(‖q‖∞, ‖λ‖∞)` of the offending iterate (`∞` for a non-finite step).
        norm: f64,
        /// The bound it exceeded.
        bound: f64,
    },
    /// The projection onto `φ(q) = 0` stalled away from zero (the constraint cannot be reached
    /// near the starting point).
    Unreachable {
        /// `‖φ(q)‖` where it stalled.
        residual: f64,
        /// Iterations taken.
        iterations: usize,
    },
    /// No internal force keeps every unilateral multiplier non-negative within the box.
    Infeasible {
        /// The largest achievable minimum unilateral multiplier (negative).
        best_margin: f64,
        /// The box bound `‖η‖∞ ≤ bound` that was searched.
        bound: f64,
    },
    /// An option is out of range (a negative tolerance, a zero iteration budget).
    InvalidOption {
        /// Which option.
        what: &'static str,
    },
    /// No contact wrenches inside their friction cones (and within the joints' effort limits)
    /// balance the load: the `cause`, the contact, joint or balance row it concerns (`index`),
    /// and a figure (see [`Infeasibility`]).
    ContactsInfeasible {
        /// Why.
        cause: Infeasibility,
        /// The contact (for [`Infeasibility::Slipping`]), joint ([`Infeasibility::JointLimit`])
        /// or balance row `0..6` = force x, y, z, moment x, y, z about the world origin
        /// ([`Infeasibility::Unsupported`]).
        index: usize,
        /// [`Infeasibility::Slipping`]: the friction the contact would need, as a multiple of
        /// its `μ` (> 1): the least friction, the same for every contact, with which the
        /// linearised cones balance the load (at most √2 times what the exact cones need), as
        /// this contact uses it. Otherwise the least violation of that row (N·m for a joint; N
        /// or N·m for a balance row).
        violation: f64,
    },
    /// A slice argument has the wrong number of entries (e.g. internal-force coordinates `η`
    /// of a length other than the nullity).
    WrongLength {
        /// Which argument.
        what: &'static str,
        /// The number of entries it must have.
        expected: usize,
        /// The number it has.
        found: usize,
    },
}

/// Why no contact wrenches balance a load (in [`SolveError::ContactsInfeasible`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Infeasibility {
    /// Pushes alone could balance the load, but a contact would need more friction: it slips.
    Slipping,
    /// The contacts could balance the load, but not without a joint beyond its effort limit.
    JointLimit,
    /// No pushes at all balance the load, whatever the friction: the load's line of action
    /// misses the support (a centre of mass outside the support region, a centre of pressure
    /// beyond a sole's edge, a pull needed).
    Unsupported,
}

impl fmt::Display for Infeasibility {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Infeasibility::Slipping => "contact slips",
            Infeasibility::JointLimit => "joint at its effort limit",
            Infeasibility::Unsupported => "load outside the support",
        })
    }
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            SolveError::NonFiniteInput { what } => write!(f, "non-finite input: {what}"),
            SolveError::NonFiniteEvaluation { what } => {
                write!(f, "the robot's {what} returned a non-finite value")
            }
            SolveError::Singular {
                what,
                smallest_singular_value,
                tolerance,
            } => write!(
                f,
                "{what} is singular: smallest singular value {smallest_singular_value:e} <= tolerance {tolerance:e}"
            ),
            SolveError::RankDeficient {
                what,
                rank,
                required,
                tolerance,
            } => write!(
                f,
                "{what} is rank deficient: rank {rank} < {required} (singular-value tolerance {tolerance:e}); the solution is not unique"
            ),
            SolveError::Unbalanceable {
                residual_norm,
                tolerance,
            } => write!(
                f,
                "no multipliers balance the torques: residual {residual_norm:e} > tolerance {tolerance:e}"
            ),
            SolveError::NotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "not converged after {iterations} iterations (residual {residual:e})"
            ),
            SolveError::LineSearchFailed {
                iterations,
                residual,
            } => write!(
                f,
                "line search found no decrease after {iterations} iterations (residual {residual:e}): local minimum of the residual norm"
            ),
            SolveError::Diverged {
                iterations,
                norm,
                bound,
            } => write!(
                f,
                "diverged after {iterations} iterations: iterate norm {norm:e} exceeds {bound:e}"
            ),
            SolveError::Unreachable {
                residual,
                iterations,
            } => write!(
                f,
                "constraints unreachable: projection stalled at |phi| = {residual:e} after {iterations} iterations"
            ),
            SolveError::Infeasible { best_margin, bound } => write!(
                f,
                "no internal force with |eta| <= {bound:e} keeps the unilateral multipliers >= 0 (best margin {best_margin:e})"
            ),
            SolveError::InvalidOption { what } => write!(f, "invalid option: {what}"),
            SolveError::ContactsInfeasible {
                cause,
                index,
                violation,
            } => write!(
                f,
                "no contact wrenches balance the load: {cause} (index {index}, figure {violation:e})"
            ),
            SolveError::WrongLength {
                what,
                expected,
                found,
            } => write!(f, "{what} has {found} entries, expected {expected}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for SolveError {}
