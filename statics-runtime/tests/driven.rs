//! Driven-joint torques of a partly actuated four-bar.

#[allow(dead_code)]
mod support;

use nalgebra::{SVector, Vector3};
use statics_runtime::solve::{driven_torques, project, ProjectionOptions, SolveError};
use statics_runtime::{ConstrainedStatics, Wrench};
use support::*;

fn closed_four_bar() -> (FourBar, SVector<f64, 3>) {
    let fb = FourBar::crank_rocker();
    let q = project(
        &fb,
        &SVector::from([1.0, 0.8, 2.0]),
        &ProjectionOptions::default(),
    )
    .unwrap()
    .q;
    (fb, q)
}

#[test]
fn crank_torque_holds_the_four_bar_with_free_passive_joints() {
    let (fb, q) = closed_four_bar();
    let w = [Wrench::applied_to_robot(
        Vector3::new(0.0, -30.0, 0.0),
        Vector3::zeros(),
    )];
    let sol = driven_torques(&fb, &q, &w, [true, false, false], &SVector::zeros()).unwrap();
    assert_eq!((sol.rank, sol.unknowns), (3, 3));
    assert_eq!((sol.torques[1], sol.torques[2]), (0.0, 0.0));
    let tau = fb.actuator_torque(&q, &w, &sol.lambda);
    assert!(
        (tau - sol.torques).amax() < 1e-11,
        "{tau} vs {}",
        sol.torques
    );
    assert!(sol.residual_norm < 1e-11);
}

#[test]
fn given_passive_torques_are_respected() {
    let (fb, q) = closed_four_bar();
    let w = [Wrench::zero()];
    let passive = SVector::from([123.0, 0.0, -2.5]);
    let sol = driven_torques(&fb, &q, &w, [true, false, false], &passive).unwrap();
    assert_eq!(sol.torques[2], -2.5);
    let tau = fb.actuator_torque(&q, &w, &sol.lambda);
    assert!((tau - sol.torques).amax() < 1e-11);
    // Driving the rocker instead gives the same λ-balanced state a different torque split.
    let other = driven_torques(&fb, &q, &w, [false, false, true], &sol.torques).unwrap();
    assert!((other.torques - sol.torques).amax() < 1e-10);
    assert!((other.lambda - sol.lambda).amax() < 1e-10);
}

#[test]
fn too_many_driven_joints_are_not_unique() {
    let (fb, q) = closed_four_bar();
    let w = [Wrench::zero()];
    let err = driven_torques(&fb, &q, &w, [true, true, true], &SVector::zeros()).unwrap_err();
    assert_eq!(
        err,
        SolveError::RankDeficient {
            what: "driven-torque system [E_D, -J_phi^T]",
            rank: 3,
            required: 5,
            tolerance: match err {
                SolveError::RankDeficient { tolerance, .. } => tolerance,
                _ => unreachable!(),
            },
        }
    );
}

#[test]
fn arm_with_one_contact_and_no_motor_cannot_hold_itself() {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let arm = Arm2R {
        planes: [Plane::wall(arm_tip(&q)[0])],
    };
    let w = [Wrench::zero()];
    match driven_torques(&arm, &q, &w, [false, false], &SVector::zeros()) {
        Err(SolveError::Unbalanceable { residual_norm, .. }) => assert!(residual_norm > 1.0),
        other => panic!("expected Unbalanceable, got {other:?}"),
    }
    // Driving the elbow makes it determined: the wall holds the shoulder.
    let sol = driven_torques(&arm, &q, &w, [false, true], &SVector::zeros()).unwrap();
    assert!((arm.actuator_torque(&q, &w, &sol.lambda) - sol.torques).amax() < 1e-11);
}
