//! Allocation-free solvers for the questions of constrained statics.
//!
//! All solvers are generic over a robot `R: ConstrainedStatics<N, K, W>`, work on fixed-size
//! nalgebra matrices only (no heap, `no_std`-compatible), and return
//! `Result<_, `[`SolveError`]`>`: a failure carries the figures that explain it, and no solver
//! returns `NaN` or panics.
//!
//! | question | function |
//! |---|---|
//! | which `λ` balance `τ_a` at `q`? (`J_φᵀλ = τ_a − g − ΣJᵀw`) | [`multipliers()`] (an error when none does) |
//! | the least-squares `λ`, and does it balance? (one call) | [`multipliers_least_squares`], then [`MultiplierSolution::fit`] |
//! | which internal forces are free? | [`MultiplierSolution::internal_forces`], [`MultiplierSolution::lambda_with`] |
//! | which motions do the constraints allow? (`ker J_φ`, the dual) | [`admissible_motions`] |
//! | torque of each constraint row | [`reaction_torques`] |
//! | do unilateral contacts pull? | [`check_unilateral`] |
//! | which internal force keeps them pushing? | [`feasible_internal_force`] |
//! | where does the robot settle under `τ_a`? | [`equilibrium()`] |
//! | is that equilibrium stable? (reduced Hessian `Zᵀ H Z` of `ℒ = Π + λᵀφ` on `ker J_φ`) | [`stability()`] (also in [`EquilibriumReport::stability`]) |
//! | nearest admissible configuration | [`project()`]; with joints held fixed, [`project_holding`] |
//! | torques of the driven joints of a mechanism; torques of the others when some joints carry no torque | [`driven_torques`] |
//! | one Newton / minimum-norm / Levenberg–Marquardt step of the KKT system | [`kkt_step`], [`kkt_step_min_norm`], [`damped_kkt_step`] |
//! | SVD of any const-size matrix | [`svd()`] |
//!
//! Each submodule documents its method (the mathematics, tolerances and failure modes); the
//! items are re-exported here.
//!
//! # Conventions
//!
//! The equilibrium relation throughout is `τ_a = g(q) + Σᵢ Jᵢᵀwᵢ + J_φᵀλ`: `τ_a` the actuator
//! torques, `g = ∂V/∂q` (weight and springs), each wrench `wᵢ = [f; m]` **exerted by the robot**
//! on its environment in world axes (a load applied *to* the robot is
//! [`Wrench::applied_to_robot`](crate::Wrench::applied_to_robot)), and `λ` the force the robot
//! exerts on each constraint (for a contact, `λᵢ ≥ 0` pushes).
//!
//! Results are fixed-size, so quantities whose length depends on a rank are padded; each
//! padded field has a method of the same name or an iterator that gives the meaningful part
//! without allocating ([`MultiplierSolution::singular_values()`],
//! [`MultiplierSolution::internal_forces`], [`InternalForce::eta()`],
//! [`AdmissibleMotions::iter`], [`StabilityReport::eigenvalues()`]).

pub mod admissible;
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

pub use admissible::{admissible_motions, AdmissibleMotions};
pub use driven::{driven_torques, driven_torques_with_options, DrivenSolution};
pub use equilibrium::{equilibrium, EquilibriumOptions, EquilibriumReport};
pub use error::{Infeasibility, SolveError};
pub use kkt::{damped_kkt_step, kkt_step, kkt_step_min_norm};
pub use multipliers::{
    multipliers, multipliers_least_squares, multipliers_with_options, multipliers_with_tolerance,
    reaction_torques, Fit, MultiplierOptions, MultiplierSolution,
};
pub use project::{project, project_holding, ProjectionOptions, ProjectionReport};
pub use stability::{stability, StabilityOptions, StabilityReport, Verdict};
pub use svd::{svd, Svd};
pub use unilateral::{
    check_unilateral, feasible_internal_force, unilateral_violations, InternalForce,
};
