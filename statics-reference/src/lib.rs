//! Independent numeric reference ("oracle") for constrained-statics.
//!
//! The derive macro generates closed-form gravity torques, frame poses and frame
//! Jacobians. This crate computes the same quantities the slow, obvious way — recursive
//! forward kinematics over the link tree and Jacobian columns from the joint axes — so
//! tests can compare the two. It has its own URDF reader ([`RefRobot::from_urdf`]) and
//! a programmatic builder ([`RefRobot::builder`]).
//!
//! Conventions (all in [`kinematics`]): the root link sits at the world origin;
//! Jacobians are `6 × dof` with the linear velocity of the frame origin in rows 0–2 and
//! the angular velocity in rows 3–5, world axes; [`RefRobot::gravity_torque`] is the
//! holding torque `Σ mᵢ J_com,iᵀ (−g)` `= ∂V/∂q`.
//!
//! Springs ([`RefSpring`]: joint springs, springs between two frames, constant-force
//! springs; contract in [`springs`]) are added with the builder or
//! [`RefRobot::add_spring`] and kept apart from gravity: [`RefRobot::spring_potential`]
//! and [`RefRobot::spring_torque`] are the springs alone, [`RefRobot::total_potential`]
//! and [`RefRobot::total_torque`] gravity plus springs.
//!
//! Floating base ([`floating`]): the root link's pose `X_b` (world ← base, an
//! `Isometry3`) is an input beside `q`; the generalized velocity is `ν = [v_b; ω_b; q̇]`
//! with the base twist in base axes (Pinocchio's free flyer), Jacobians are `6 × (6 + n)`
//! in world axes (`LOCAL_WORLD_ALIGNED`), and [`RefRobot::floating_gravity_torque`] is
//! `∂V/∂ν`, Pinocchio's `computeGeneralizedGravity` with a free-flyer root. At
//! `X_b = identity` the joint columns are the fixed-base functions.
//!
//! ```
//! use statics_reference::RefRobot;
//! let robot = RefRobot::from_urdf(&statics_reference::read_fixture("panda.urdf")).unwrap();
//! let q = vec![0.1; robot.dof()];
//! let tau = robot.gravity_torque(&q);
//! let j = robot.frame_jacobian("panda_hand_tcp", &q).unwrap();
//! assert_eq!((tau.len(), j.nrows(), j.ncols()), (8, 6, 8));
//! ```

mod builder;
pub mod floating;
pub mod kinematics;
pub mod model;
pub mod sampling;
pub mod springs;
mod urdf;

pub use builder::RefRobotBuilder;
pub use kinematics::FD_STEP;
pub use model::{
    pose_xyz_rpy, Drive, JointType, Mimic, RefFrame, RefJoint, RefLink, RefRobot, DEFAULT_GRAVITY,
};
pub use sampling::SplitMix64;
pub use springs::RefSpring;

use std::path::PathBuf;

/// Absolute path of a fixture robot in the workspace's `tests/robots/` directory.
pub fn fixture_path(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("tests")
        .join("robots")
        .join(file)
}

/// The text of a fixture robot (see [`fixture_path`]).
///
/// # Panics
/// If the file cannot be read.
pub fn read_fixture(file: &str) -> String {
    let path = fixture_path(file);
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read fixture {}: {e}", path.display()))
}

/// Parses a fixture robot (see [`fixture_path`]).
///
/// # Panics
/// If the file cannot be read or parsed.
pub fn load_fixture(file: &str) -> RefRobot {
    RefRobot::from_urdf(&read_fixture(file)).unwrap_or_else(|e| panic!("{file}: {e}"))
}
