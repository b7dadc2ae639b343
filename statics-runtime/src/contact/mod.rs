//! Friction contacts, force distribution and the static-equilibrium centre-of-mass region:
//! legged robots standing on the ground and hands holding objects.
//!
//! | question | item |
//! |---|---|
//! | is a force inside a point contact's friction cone? | [`PointContact`] |
//! | the contact wrench cone of a rectangular sole (Caron et al., RSS 2015), its centre of pressure and yaw bounds | [`SoleContact`], [`SoleContact::face_matrix`] |
//! | the grasp matrix and the squeezing forces of a grasp | [`Grasp`] |
//! | which contact wrenches balance a load, within the cones and the joints' effort limits (no heap, `no_std`, linearised pyramids) | [`distribute`] |
//! | the same with exact second-order cones (feature `socp`, Clarabel) | `socp::distribute` |
//! | where may the centre of mass be? (Bretl & Lall, T-RO 2008) | [`com_region`] |
//!
//! # Conventions
//!
//! **Every contact wrench here is the wrench the robot exerts on its environment** (the crate's
//! convention of `τ_a = g + Σ Jᵢᵀ wᵢ + J_φᵀ λ`), at the contact's reference point (a point
//! contact's position, a sole's centre), in world axes. A foot standing on the floor exerts a
//! force pointing *down*; a fingertip pressing an object exerts a force pointing *into* it.
//!
//! Contact papers (Caron et al., Bretl & Lall, the grasping literature) work with the opposite
//! sign: the force `f_c = −f` **on the robot from the environment**, with `n·f_c ≥ 0`. Both
//! describe the same contact; this module never uses `f_c` in its interface, only in
//! [`SoleContact::face_matrix`] (documented there) and the [`SoleContact::reaction_in_sole_axes`]
//! that feeds it.
//!
//! A contact's `normal` is the environment surface's **outward** unit normal (pointing out of
//! the floor or object, toward the robot; up for a floor). The robot's force `f` is admissible
//! when it pushes and does not slip (Coulomb friction, coefficient `μ`):
//!
//! ```text
//! f_n = −n·f ≥ 0,     ‖f − (f·n) n‖ ≤ μ f_n.
//! ```
//!
//! The balance the contacts must achieve is a [`Load`]: the total wrench the contacts exert,
//! summed about the world origin. For a robot of mass `m` and centre of mass `c` under gravity
//! `g⃗` (e.g. `(0, 0, −9.81)`), standing still, that total is its weight,
//! `[m g⃗; c × m g⃗]` ([`Load::gravity`]); the ground's reaction on the robot is the opposite,
//! `[−m g⃗; −c × m g⃗]`. For a floating-base robot whose base twist is in world axes at the
//! world origin, the base rows `Σ J_base,iᵀ wᵢ = −g_base` are exactly this sum
//! ([`Load::about_origin`] takes `−g_base`).
//!
//! Joint torques follow the crate's relation `τ = τ₀ + Σᵢ J_q,iᵀ wᵢ` with `τ₀` the joint part of
//! `g(q)` and `J_q,i` the joint columns of contact `i`'s frame Jacobian ([`JointRows`]).
//!
//! The linearised solvers use the **inscribed** square pyramid `|f·tₖ| ≤ (μ/√2) f_n`, whose
//! edges lie on the cone: every answer they give satisfies the exact cone, and their optimum
//! can only be worse than the exact (second-order cone) one.

mod grasp;
mod load;
mod num;
mod point;
mod pyramid;
mod region;
mod simplex;
#[cfg(feature = "socp")]
pub mod socp;
mod sole;

pub use grasp::Grasp;
pub use load::{Contact, ContactProblem, JointRows, Load, Objective};
pub use point::PointContact;
pub use pyramid::{distribute, Distribution, Workspace};
pub use region::{com_region, com_region_cells, ComRegion, RegionOptions, MAX_VERTICES};
pub use sole::SoleContact;
