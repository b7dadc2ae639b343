//! Several quantities at one configuration, computed together.

use nalgebra::{SMatrix, SVector, Scalar};

/// Everything a control loop typically needs at one `q`, from one pass of generated code that
/// shares trigonometry and common subexpressions between the quantities (see
/// `ConstrainedStatics::evaluate`).
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation<T: Scalar, const N: usize, const K: usize, const W: usize> {
    /// `V(q)`.
    pub potential: T,
    /// `g(q) = ∂V/∂q`.
    pub gravity_torque: SVector<T, N>,
    /// `φ(q)`.
    pub constraints: SVector<T, K>,
    /// `J_φ(q)`.
    pub constraint_jacobian: SMatrix<T, K, N>,
    /// The frame Jacobian of each declared wrench site, in `WRENCH_FRAMES` order.
    pub site_jacobians: [SMatrix<T, 6, N>; W],
    /// `τ_a = g + Σ Jᵢᵀ wᵢ + J_φᵀ λ` for the given wrenches and multipliers.
    pub actuator_torque: SVector<T, N>,
}

/// How much arithmetic one generated function performs, counted on the emitted code (after
/// common-subexpression elimination), so regressions of the generator show up in review.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct OperationCount {
    /// Additions and subtractions.
    pub adds: u32,
    /// Multiplications.
    pub muls: u32,
    /// Divisions.
    pub divs: u32,
    /// Negations.
    pub negs: u32,
    /// Square roots.
    pub sqrts: u32,
    /// Integer powers.
    pub powi: u32,
    /// `sin_cos` calls (one per angle whose sine and cosine are both needed).
    pub sin_cos: u32,
    /// Lone `sin` or `cos` calls.
    pub trig: u32,
}

impl OperationCount {
    /// The counts from `[adds, muls, divs, negs, sqrts, powi, sin_cos, trig]`: the fields in
    /// declaration order (the generated `OPERATION_COUNTS` use it to stay one line each).
    pub const fn from_array(c: [u32; 8]) -> OperationCount {
        let [adds, muls, divs, negs, sqrts, powi, sin_cos, trig] = c;
        OperationCount {
            adds,
            muls,
            divs,
            negs,
            sqrts,
            powi,
            sin_cos,
            trig,
        }
    }

    /// Adds, multiplies, divisions, negations, powers and square roots; trigonometry excluded.
    pub const fn arithmetic(&self) -> u32 {
        self.adds + self.muls + self.divs + self.negs + self.powi + self.sqrts
    }
}
