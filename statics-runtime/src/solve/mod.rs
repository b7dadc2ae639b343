//! Allocation-free solvers for the questions of constrained statics.
//!
//! All solvers are generic over a robot `R: ConstrainedStatics<N, K, W>`, work on fixed-size
//! nalgebra matrices only (no heap, `no_std`-compatible), and return
//! `Result<_, `[`SolveError`]`>`: a failure carries the figures that explain it, and no solver
//! returns `NaN` or panics.
//!
//! | question | function |
//! |---|---|
//! | which `λ` balance `τ_a` at `q`? (`J_φᵀλ = τ_a − g − ΣJᵀw`) | [`multipliers()`], [`multipliers_least_squares`] |
//! | torque of each constraint row | [`reaction_torques`] |
//! | do unilateral contacts pull? | [`check_unilateral`] |
//! | which internal force keeps them pushing? | [`feasible_internal_force`] |
//! | where does the robot settle under `τ_a`? | [`equilibrium()`] |
//! | is that equilibrium stable? (reduced Hessian `Zᵀ H Z` of `ℒ = Π + λᵀφ` on `ker J_φ`) | [`stability()`] (also in [`EquilibriumReport::stability`]) |
//! | nearest admissible configuration | [`project()`] |
//! | torques of the driven joints of a mechanism | [`driven_torques`] |
//! | SVD of any const-size matrix | [`svd()`] |
//!
//! Each submodule documents its method (the mathematics, tolerances and failure modes); the
//! items are re-exported here.
//!
//! The equilibrium relation throughout is `τ_a = g(q) + Σᵢ Jᵢᵀwᵢ + J_φᵀλ` (wrenches exerted by
//! the robot).

pub mod driven;
pub mod equilibrium;
pub mod error;
pub mod kkt;
mod lp;
pub mod multipliers;
mod num;
pub mod project;
pub mod stability;
pub mod svd;
pub mod unilateral;

pub use driven::{driven_torques, driven_torques_with_options, DrivenSolution};
pub use equilibrium::{equilibrium, EquilibriumOptions, EquilibriumReport};
pub use error::SolveError;
pub use kkt::kkt_step;
pub use multipliers::{
    multipliers, multipliers_least_squares, multipliers_with_options, multipliers_with_tolerance,
    reaction_torques, MultiplierOptions, MultiplierSolution,
};
pub use project::{project, ProjectionOptions, ProjectionReport};
pub use stability::{stability, StabilityOptions, StabilityReport, Verdict};
pub use svd::{svd, Svd};
pub use unilateral::{
    check_unilateral, feasible_internal_force, unilateral_violations, InternalForce,
};
