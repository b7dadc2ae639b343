//! # constrained-statics
//!
//! Closed-form, allocation-free static equilibrium of robots, computed symbolically at compile
//! time. Describe a robot on a struct whose named `f64` fields are its parameters, derive
//! [`ConstrainedStatics`], and call exact functions the macro wrote for it.
//!
//! ```
//! use constrained_statics::{ConstrainedStatics, Wrench};
//! use constrained_statics::nalgebra::{SVector, Vector2, Vector3};
//!
//! /// The planar 2R arm of the lesson, pressing its tip on the wall `x = x0`.
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//!           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! #[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
//! #[statics(constraint(wall = ee.x - x0))]
//! struct Planar2R { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, x0: f64 }
//!
//! let arm = Planar2R { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0, g: 9.81, x0: 0.0 };
//! let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
//! let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0)); // exerted by the robot
//! let tau = arm.actuator_torque(&q, &[push], &SVector::from([50.0]));
//! assert!((tau[0] - (-68.93367494466963)).abs() < 1e-12);
//! assert!((tau[1] - (-36.50319757195747)).abs() < 1e-12);
//! ```
//!
//! ## Conventions
//!
//! | quantity | convention |
//! |---|---|
//! | equilibrium | `τ_a = g(q) + Σ Jᵢᵀ wᵢ + J_φᵀ λ` |
//! | wrench `w = [f; m]` | **exerted by the robot** on its environment, at a frame origin, world axes; use [`Wrench::applied_to_robot`] for loads applied to it |
//! | multiplier `λ` | the generalized reaction along `∇φ`: `J_φᵀ λ` is the torque the actuators supply against the constraint |
//! | frame Jacobian | `6 × n`, rows 0–2 linear velocity of the origin, rows 3–5 angular velocity, world axes |
//! | joint order | declaration order of the non-fixed joints (`JOINT_NAMES`) |
//! | rotations | `rpy = [r, p, y]` means `R = Rz(y)·Ry(p)·Rx(r)` (URDF) |
//! | units | SI: metres, radians, kilograms, newtons, newton-metres |
//!
//! ## Attribute grammar
//!
//! All settings live in `#[statics(...)]` attributes (any number of them, each a comma-separated
//! list of items):
//!
//! | item | meaning |
//! |---|---|
//! | `gravity = [gx, gy, gz]` | gravity acceleration vector (default `[0, 0, -9.81]`) |
//! | `link(NAME, mass = e, com = [x, y, z])` | a rigid body; massless and with the COM at its origin by default |
//! | `joint(NAME, revolute \| prismatic \| fixed, parent = LINK, child = LINK, axis = z, xyz = [..], rpy = [..])` | a joint; its name is its coordinate. `axis` is `x`, `y`, `z`, `-x`, `-y`, `-z` or a constant vector (normalised) |
//! | `frame(NAME, link = LINK, xyz = [..], rpy = [..])` | a frame rigidly attached to a link (tool tip, contact point) |
//! | `wrench(FRAME)` | a wrench site: `actuator_torque` takes one [`Wrench`] per site, in declaration order |
//! | `constraint(NAME = e)` | a holonomic constraint row `φ = e` |
//!
//! Every value is an expression of struct fields and numbers, with `+ - * /`, `sin`, `cos`,
//! `sqrt` and `powi(e, n)`; constraints may also use joint coordinates and the world
//! coordinates of frame origins, `ee.x`, `ee.y`, `ee.z`.
//!
//! ## Build settings
//!
//! The derive does its algebra while your crate compiles. Build it optimised, even in debug
//! builds, by adding to your `Cargo.toml`:
//!
//! ```toml
//! [profile.dev.package.statics-macros]
//! opt-level = 3
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

pub use statics_macros::ConstrainedStatics;
pub use statics_runtime::*;

/// Items the generated code refers to. Not a public API.
#[doc(hidden)]
pub mod __private {
    pub use statics_runtime::math;
    pub use statics_runtime::nalgebra;
    pub use statics_runtime::{ConstrainedStatics, FrameId, Notation, Real, Wrench};
}
