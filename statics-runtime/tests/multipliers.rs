//! Multipliers, internal-force nullspaces and reaction torques.

#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, SMatrix, SVector, Vector3};
use statics_runtime::solve::{
    multipliers, multipliers_least_squares, multipliers_with_tolerance, reaction_torques,
    MultiplierOptions, SolveError,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use support::*;

fn reference_arm() -> (Arm2R<1>, SVector<f64, 2>, [Wrench; 1]) {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let arm = Arm2R {
        planes: [Plane::wall(arm_tip(&q)[0])],
    };
    let w = [Wrench::force(Vector3::new(0.0, -20.0, 0.0))];
    (arm, q, w)
}

#[test]
fn reference_2r_arm_against_wall_recovers_lambda_50() {
    let (arm, q, w) = reference_arm();
    let tau = SVector::from([-68.93367494466963, -36.50319757195747]);
    let forward = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    assert!((forward - tau).amax() < 1e-12, "forward {forward}");
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    assert!(
        (sol.lambda[0] - 50.0).abs() < 1e-12,
        "λ = {}",
        sol.lambda[0]
    );
    assert_eq!((sol.rank, sol.nullity), (1, 0));
    assert!(sol.residual_norm < 1e-12 && sol.is_balanced());
    let expected_tol = 2.0 * f64::EPSILON * sol.singular_values[0];
    assert!((sol.rank_tolerance - expected_tol).abs() < 1e-30);
}

#[test]
fn rail_pendulum_multiplier_in_closed_form() {
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 0.5,
    };
    let q = SVector::from([(0.5_f64).acos()]);
    let tau = SVector::from([3.0]);
    let sol = multipliers(&p, &q, &tau, &[]).unwrap();
    let expect = (3.0 - G * q[0].cos()) / (-q[0].sin());
    assert!((sol.lambda[0] - expect).abs() < 1e-13);
}

#[test]
fn corner_contact_has_one_internal_force_matching_nalgebra() {
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let lambda_true = SVector::from([5.0, 12.0, 3.0]);
    let tau = arm.actuator_torque(&q, &w, &lambda_true);
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    assert_eq!((sol.rank, sol.nullity), (2, 1));
    let jt = arm.constraint_jacobian(&q).transpose();
    let n0 = sol.nullspace.column(0).into_owned();
    assert!((n0.norm() - 1.0).abs() < 1e-14);
    assert!((jt * n0).amax() < 1e-13, "J_φᵀ N = {}", jt * n0);
    assert_eq!(sol.nullspace.column(1).amax(), 0.0);
    // Against nalgebra: pad J_φᵀ to 3×3 with a zero row (its SVD is thin).
    let padded = DMatrix::from_fn(3, 3, |i, j| if i < 2 { jt[(i, j)] } else { 0.0 });
    let reference = padded.clone().svd(true, true);
    assert!((reference.clone().recompose().unwrap() - &padded).amax() < 1e-12);
    let k = (0..3)
        .min_by(|&a, &b| {
            reference.singular_values[a]
                .partial_cmp(&reference.singular_values[b])
                .unwrap()
        })
        .unwrap();
    let v_t = reference.v_t.as_ref().unwrap();
    let n_ref = SVector::<f64, 3>::from_fn(|i, _| v_t[(k, i)]);
    assert!((n0.dot(&n_ref).abs() - 1.0).abs() < 1e-12);
    // λ₀ is the minimum-norm solution, and λ₀ + Nη balances for every η.
    assert!(sol.lambda.dot(&n0).abs() < 1e-12);
    assert!((sol.lambda - lambda_true).dot(&n0).abs() > 1e-3);
    for eta in [-7.0, 0.5, 40.0] {
        let l = sol.lambda_with(&[eta]).unwrap();
        assert!((arm.actuator_torque(&q, &w, &l) - tau).amax() < 1e-12);
    }
    let back = sol
        .lambda_with(&[(lambda_true - sol.lambda).dot(&n0)])
        .unwrap();
    assert!((back - lambda_true).amax() < 1e-12);
}

#[test]
fn two_loop_rows_on_three_joints_have_no_nullspace() {
    let fb = FourBar::crank_rocker();
    let q = SVector::from([0.9, 1.1, 2.3]);
    let w = [Wrench::zero()];
    let tau = fb.actuator_torque(&q, &w, &SVector::from([2.0, -3.0]));
    let sol = multipliers(&fb, &q, &tau, &w).unwrap();
    assert_eq!((sol.rank, sol.nullity), (2, 0));
    assert_eq!(sol.nullspace, SMatrix::<f64, 2, 2>::zeros());
    assert!((sol.lambda - SVector::from([2.0, -3.0])).amax() < 1e-12);
}

#[test]
fn reaction_torques_sum_to_the_constraint_torque() {
    let (arm, q) = corner_arm();
    let lambda = SVector::from([1.0, -2.0, 4.0]);
    let parts = reaction_torques(&arm, &q, &lambda).unwrap();
    let total: SVector<f64, 2> = parts.iter().sum();
    let jt = arm.constraint_jacobian(&q).transpose();
    assert!((total - jt * lambda).amax() < 1e-14);
    assert!((parts[1] - jt.column(1) * -2.0).amax() < 1e-15);
}

#[test]
fn unbalanceable_torque_is_an_error_and_least_squares_shows_the_residual() {
    let (arm, q, w) = reference_arm();
    // Add a torque orthogonal to the range of J_φᵀ: no λ can produce it.
    let jt = arm.constraint_jacobian(&q).transpose();
    let perp = SVector::from([-jt[1], jt[0]]).normalize();
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0])) + perp * 2.0;
    match multipliers(&arm, &q, &tau, &w) {
        Err(SolveError::Unbalanceable {
            residual_norm,
            tolerance,
        }) => {
            assert!((residual_norm - 2.0).abs() < 1e-12);
            assert!(tolerance < 1e-6);
        }
        other => panic!("expected Unbalanceable, got {other:?}"),
    }
    let fit = multipliers_least_squares(&arm, &q, &tau, &w, &MultiplierOptions::default()).unwrap();
    assert!(!fit.is_balanced());
    assert!((fit.lambda[0] - 50.0).abs() < 1e-12);
    assert!((fit.residual - perp * 2.0).amax() < 1e-12);
}

#[test]
fn explicit_rank_tolerance_changes_the_rank() {
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([1.0, 1.0, 1.0]));
    let g = arm.gravity_torque(&q);
    // With a tolerance above σ_max every direction is "null": λ = 0, and the torque must be
    // pure gravity to balance.
    let sol = multipliers_with_tolerance(&arm, &q, &g, &w, 1e3).unwrap();
    assert_eq!((sol.rank, sol.nullity), (0, 3));
    assert_eq!(sol.lambda, SVector::<f64, 3>::zeros());
    assert!(matches!(
        multipliers_with_tolerance(&arm, &q, &tau, &w, 1e3),
        Err(SolveError::Unbalanceable { .. })
    ));
    assert!(matches!(
        multipliers_with_tolerance(&arm, &q, &tau, &w, -1.0),
        Err(SolveError::InvalidOption { .. })
    ));
}
