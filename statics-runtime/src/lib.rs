//! Runtime of [constrained-statics]: the [`ConstrainedStatics`] trait that every derived robot
//! implements, the [`FrameId`] and [`Wrench`] types, and allocation-free solvers built on
//! [nalgebra] for the questions of constrained statics.
//!
//! # Conventions
//!
//! Coordinates `q ∈ Rⁿ` are the joint coordinates in the robot's `JOINT_NAMES` order (radians for
//! revolute joints, metres for prismatic ones). The potential `V(q)` is the links' weight and the
//! springs, the gravity torque is `g(q) = ∂V/∂q`, holonomic constraints are `φ(q) = 0` with
//! Jacobian `J_φ = ∂φ/∂q` and multipliers `λ`. The actuator torques that hold the robot in
//! equilibrium are
//!
//! ```text
//! τ_a = g(q) + Σᵢ Jᵢ(q)ᵀ wᵢ + J_φ(q)ᵀ λ
//! ```
//!
//! where each wrench `wᵢ = [f; m]` is the wrench **exerted by the robot on its environment** at a
//! frame origin, in world axes. For a load applied *to* the robot, build it with
//! [`Wrench::applied_to_robot`], which flips the sign for you.
//!
//! Frame Jacobians are `6 × n`: rows 0–2 the linear velocity of the frame origin, rows 3–5 the
//! angular velocity, both in world axes.
//!
//! Friction contacts ([`contact`]) keep this convention: a contact wrench is the one the robot
//! exerts, and a contact's normal is the environment's outward normal.
//!
//! This crate is `no_std` when its default `std` feature is off (enable `libm` then). The
//! `socp` feature (with `std`) adds exact friction cones on the Clarabel solver
//! (`contact::socp`).
//!
//! [constrained-statics]: https://docs.rs/constrained-statics
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

pub use nalgebra;

pub mod balance;
pub mod capacity;
pub mod contact;
mod evaluation;
pub mod floating;
mod frame;
pub mod identify;
pub mod lanes;
mod limits;
mod lsq;
pub mod map;
pub mod math;
mod notation;
pub mod recursive;
pub mod regressor;
mod robot;
pub mod solve;
mod wrench;

pub use evaluation::{Evaluation, OperationCount};
pub use floating::FloatingBase;
pub use frame::FrameId;
pub use lanes::{F32x8, F64x4};
pub use limits::JointLimits;
pub use math::Real;
pub use notation::Notation;
pub use robot::ConstrainedStatics;
pub use solve::SolveError;
pub use wrench::Wrench;
