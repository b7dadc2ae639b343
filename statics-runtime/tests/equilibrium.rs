//! Newton's method for the constrained equilibrium, and its KKT step.

#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector3};
use statics_runtime::solve::{
    equilibrium, kkt_step, project, EquilibriumOptions, ProjectionOptions,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use support::*;

#[test]
fn rail_pendulum_both_roots_from_two_guesses() {
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 0.5,
    };
    let tau = SVector::from([3.0]);
    let opts = EquilibriumOptions::default();
    let root = (0.5_f64).acos();
    for (guess, expected) in [(0.8, root), (-0.8, -root)] {
        let rep = equilibrium(
            &p,
            &tau,
            &[],
            &SVector::from([guess]),
            &SVector::zeros(),
            &opts,
        )
        .unwrap();
        assert!((rep.q[0] - expected).abs() < 1e-12, "q = {}", rep.q[0]);
        let lambda = (3.0 - G * expected.cos()) / (-expected.sin());
        assert!(
            (rep.lambda[0] - lambda).abs() < 1e-10,
            "λ = {}",
            rep.lambda[0]
        );
        assert!(rep.residual_norm <= opts.tolerance);
        assert!(rep.iterations > 0 && rep.iterations < 15);
    }
}

#[test]
fn unconstrained_arm_balances_gravity_and_load() {
    let arm = Arm2R::<0> { planes: [] };
    let q_star = SVector::from([0.3, -0.5]);
    let w = [Wrench::applied_to_robot(
        Vector3::new(0.0, -15.0, 0.0),
        Vector3::zeros(),
    )];
    let tau = arm.actuator_torque(&q_star, &w, &SVector::zeros());
    let rep = equilibrium(
        &arm,
        &tau,
        &w,
        &SVector::from([0.4, -0.6]),
        &SVector::zeros(),
        &EquilibriumOptions::default(),
    )
    .unwrap();
    assert!((rep.q - q_star).amax() < 1e-10, "q = {}", rep.q);
    assert!((arm.actuator_torque(&rep.q, &w, &SVector::zeros()) - tau).amax() < 1e-10);
}

#[test]
fn arm_against_wall_recovers_the_reference_pose() {
    let q_star = SVector::from([deg(40.0), deg(30.0)]);
    let arm = Arm2R {
        planes: [Plane::wall(arm_tip(&q_star)[0])],
    };
    let w = [Wrench::force(Vector3::new(0.0, -20.0, 0.0))];
    let tau = SVector::from([-68.93367494466963, -36.50319757195747]);
    let q0 = SVector::from([deg(43.0), deg(26.0)]);
    let rep = equilibrium(
        &arm,
        &tau,
        &w,
        &q0,
        &SVector::zeros(),
        &EquilibriumOptions::default(),
    )
    .unwrap();
    assert!((rep.q - q_star).amax() < 1e-10, "q = {}", rep.q);
    assert!((rep.lambda[0] - 50.0).abs() < 1e-8, "λ = {}", rep.lambda[0]);
}

#[test]
fn four_bar_equilibrium_from_a_perturbed_guess() {
    let fb = FourBar::crank_rocker();
    let start = SVector::from([1.0, 0.8, 2.0]);
    let q_star = project(&fb, &start, &ProjectionOptions::default())
        .unwrap()
        .q;
    let lambda_star = SVector::from([4.0, -6.0]);
    let w = [Wrench::force(Vector3::new(2.0, -5.0, 0.0))];
    let tau = fb.actuator_torque(&q_star, &w, &lambda_star);
    let q0 = q_star + SVector::from([0.03, -0.02, 0.04]);
    let rep = equilibrium(
        &fb,
        &tau,
        &w,
        &q0,
        &SVector::zeros(),
        &EquilibriumOptions::default(),
    )
    .unwrap();
    assert!(
        (rep.q - q_star).amax() < 1e-9,
        "q = {} vs {}",
        rep.q,
        q_star
    );
    assert!((rep.lambda - lambda_star).amax() < 1e-8);
    assert!(rep.constraint_residual.amax() < 1e-10);
}

#[test]
fn kkt_step_matches_a_dense_solve() {
    let mut rng = Rng(7);
    for _ in 0..20 {
        let h = SMatrix::<f64, 4, 4>::from_fn(|_, _| rng.next());
        let j = SMatrix::<f64, 2, 4>::from_fn(|_, _| rng.next());
        let r = SVector::<f64, 4>::from_fn(|_, _| rng.next());
        let phi = SVector::<f64, 2>::from_fn(|_, _| rng.next());
        let (dq, dl) = kkt_step(&h, &j, &r, &phi, None).unwrap();
        let kkt = DMatrix::from_fn(6, 6, |a, b| match (a < 4, b < 4) {
            (true, true) => h[(a, b)],
            (true, false) => j[(b - 4, a)],
            (false, true) => j[(a - 4, b)],
            (false, false) => 0.0,
        });
        let rhs = DVector::from_fn(6, |a, _| if a < 4 { r[a] } else { -phi[a - 4] });
        let x = kkt.lu().solve(&rhs).unwrap();
        for a in 0..4 {
            assert!((dq[a] - x[a]).abs() < 1e-9 * (1.0 + x.amax()));
        }
        for a in 0..2 {
            assert!((dl[a] - x[4 + a]).abs() < 1e-9 * (1.0 + x.amax()));
        }
    }
}
