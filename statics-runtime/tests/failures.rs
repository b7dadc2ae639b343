//! Every failure mode maps to its own `SolveError` variant, with the figures that explain it.

#[allow(dead_code)]
mod support;

use nalgebra::{SVector, Vector3};
use statics_runtime::solve::{
    driven_torques, equilibrium, multipliers, project, reaction_torques, EquilibriumOptions,
    ProjectionOptions, SolveError,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use support::*;

fn opts() -> EquilibriumOptions {
    EquilibriumOptions::default()
}

#[test]
fn stretched_arm_against_its_reach_has_a_singular_constraint_jacobian() {
    // x = l1 + l2 at q = (0, 0): J_φ = (−l1 s1 − l2 s12, −l2 s12) = 0.
    let arm = Arm2R {
        planes: [Plane::wall(1.7)],
    };
    let q0 = SVector::from([0.0, 0.0]);
    assert_eq!(arm.constraint_jacobian(&q0).amax(), 0.0);
    let w = [Wrench::zero()];
    let tau = arm.gravity_torque(&q0);
    let pushed = tau + SVector::from([1.0, 0.0]);
    let err = equilibrium(&arm, &pushed, &w, &q0, &SVector::zeros(), &opts()).unwrap_err();
    match err {
        SolveError::Singular {
            smallest_singular_value,
            tolerance,
            ..
        } => assert!(smallest_singular_value <= tolerance && smallest_singular_value == 0.0),
        other => panic!("expected Singular, got {other:?}"),
    }
    assert!(err.to_string().contains("singular"));
    // The multipliers of that pose: J_φᵀ = 0 has rank 0, so λ is free (nullity 1) for a
    // balanced torque, and any extra torque is unbalanceable.
    let sol = multipliers(&arm, &q0, &tau, &w).unwrap();
    assert_eq!((sol.rank, sol.nullity), (0, 1));
    assert!(matches!(
        multipliers(&arm, &q0, &pushed, &w),
        Err(SolveError::Unbalanceable { .. })
    ));
}

#[test]
fn stacked_duplicate_constraints_are_rank_deficient() {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let x0 = arm_tip(&q)[0];
    let arm = Arm2R {
        planes: [Plane::wall(x0), Plane::wall(x0)],
    };
    let w = [Wrench::zero()];
    match driven_torques(&arm, &q, &w, [false, false], &SVector::zeros()) {
        Err(SolveError::RankDeficient { rank, required, .. }) => {
            assert_eq!((rank, required), (1, 2));
        }
        other => panic!("expected RankDeficient, got {other:?}"),
    }
    // Plain Newton cannot pick λ either: the KKT system is singular.
    let tau = arm.actuator_torque(&q, &w, &SVector::from([10.0, 10.0]));
    let plain = EquilibriumOptions {
        fallback: false,
        ..opts()
    };
    assert!(matches!(
        equilibrium(&arm, &tau, &w, &q, &SVector::zeros(), &plain),
        Err(SolveError::Singular { .. })
    ));
    // With the fallback (the default) the minimum-norm step picks the minimum-norm λ.
    let eq = equilibrium(&arm, &tau, &w, &q, &SVector::zeros(), &opts()).unwrap();
    assert_eq!((eq.iterations, eq.fallback_steps), (1, 0));
    assert!((eq.lambda - SVector::from([10.0, 10.0])).amax() < 1e-10);
    // Multipliers still exist, with one internal force λ = (t, −t).
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    assert_eq!((sol.rank, sol.nullity), (1, 1));
    assert!((sol.lambda - SVector::from([10.0, 10.0])).amax() < 1e-10);
}

#[test]
fn unbalanceable_torque() {
    let arm = Arm2R {
        planes: [Plane::wall(1.2)],
    };
    let q = SVector::from([0.5, 0.5]);
    let err = multipliers(&arm, &q, &SVector::from([0.0, 0.0]), &[Wrench::zero()]).unwrap_err();
    assert!(
        matches!(err, SolveError::Unbalanceable { residual_norm, tolerance }
        if residual_norm > 1.0 && tolerance < 1e-6)
    );
}

#[test]
fn newton_from_a_bad_guess_runs_out_of_iterations() {
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 0.5,
    };
    let few = EquilibriumOptions {
        max_iterations: 3,
        max_step: 0.1,
        ..opts()
    };
    let err = equilibrium(
        &p,
        &SVector::from([3.0]),
        &[],
        &SVector::from([2.6]),
        &SVector::zeros(),
        &few,
    )
    .unwrap_err();
    match err {
        SolveError::NotConverged {
            iterations,
            residual,
        } => assert!(iterations == 3 && residual > 1e-3),
        other => panic!("expected NotConverged, got {other:?}"),
    }
}

#[test]
fn newton_without_a_root_stops_with_a_reason() {
    // The rail at x0 = 1.5 is out of reach of a 1 m pendulum: no root exists.
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 1.5,
    };
    let err = equilibrium(
        &p,
        &SVector::from([3.0]),
        &[],
        &SVector::from([0.4]),
        &SVector::zeros(),
        &opts(),
    )
    .unwrap_err();
    // ‖F‖ has no zero: Newton creeps towards a local minimum and reports the residual.
    assert!(
        matches!(err, SolveError::NotConverged { iterations: 50, residual } if residual > 1.0),
        "{err:?}"
    );
}

#[test]
fn newton_leaving_the_allowed_region_diverges() {
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 0.5,
    };
    let tight = EquilibriumOptions {
        divergence_bound: 0.9,
        ..opts()
    };
    let err = equilibrium(
        &p,
        &SVector::from([3.0]),
        &[],
        &SVector::from([0.8]),
        &SVector::zeros(),
        &tight,
    )
    .unwrap_err();
    assert!(
        matches!(err, SolveError::Diverged { norm, bound, .. } if norm > bound && bound == 0.9),
        "{err:?}"
    );
}

#[test]
fn wall_out_of_reach_is_unreachable() {
    let arm = Arm2R {
        planes: [Plane::wall(2.0)],
    };
    let err = project(
        &arm,
        &SVector::from([0.3, 0.4]),
        &ProjectionOptions::default(),
    )
    .unwrap_err();
    match err {
        SolveError::Unreachable { residual, .. } => {
            assert!((residual - 0.3).abs() < 1e-6, "stalled at {residual}")
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

#[test]
fn non_finite_inputs_are_rejected_by_name() {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let arm = Arm2R {
        planes: [Plane::wall(arm_tip(&q)[0])],
    };
    let w = [Wrench::zero()];
    let nan_q = SVector::from([f64::NAN, 0.0]);
    let tau = SVector::from([1.0, 2.0]);
    let what = |e: SolveError| match e {
        SolveError::NonFiniteInput { what } => what,
        other => panic!("expected NonFiniteInput, got {other:?}"),
    };
    assert_eq!(what(multipliers(&arm, &nan_q, &tau, &w).unwrap_err()), "q");
    assert_eq!(
        what(multipliers(&arm, &q, &SVector::from([f64::INFINITY, 0.0]), &w).unwrap_err()),
        "tau_a"
    );
    let bad_w = [Wrench::force(Vector3::new(0.0, f64::NAN, 0.0))];
    assert_eq!(
        what(multipliers(&arm, &q, &tau, &bad_w).unwrap_err()),
        "wrenches"
    );
    assert_eq!(
        what(equilibrium(&arm, &tau, &w, &nan_q, &SVector::zeros(), &opts()).unwrap_err()),
        "q0"
    );
    assert_eq!(
        what(equilibrium(&arm, &tau, &w, &q, &SVector::from([f64::NAN]), &opts()).unwrap_err()),
        "lambda0"
    );
    assert_eq!(
        what(project(&arm, &nan_q, &ProjectionOptions::default()).unwrap_err()),
        "q0"
    );
    assert_eq!(
        what(driven_torques(&arm, &nan_q, &w, [true, false], &tau).unwrap_err()),
        "q"
    );
    assert_eq!(
        what(reaction_torques(&arm, &q, &SVector::from([f64::NAN])).unwrap_err()),
        "lambda"
    );
    // A non-finite passive torque on a *driven* joint is ignored; on a passive one it is not.
    let t = SVector::from([f64::NAN, 0.0]);
    assert!(driven_torques(&arm, &q, &w, [true, false], &t).is_ok());
    assert_eq!(
        what(driven_torques(&arm, &q, &w, [false, true], &t).unwrap_err()),
        "passive_torques"
    );
}

#[test]
fn non_finite_robot_evaluations_are_reported() {
    // A robot whose parameters are NaN evaluates to NaN at a finite configuration.
    let p = RailPendulum {
        m: f64::NAN,
        l: 1.0,
        x0: 0.5,
    };
    let q = SVector::from([1.0]);
    assert!(matches!(
        multipliers(&p, &q, &SVector::from([1.0]), &[]),
        Err(SolveError::NonFiniteEvaluation {
            what: "gravity_torque"
        })
    ));
    assert!(matches!(
        equilibrium(
            &p,
            &SVector::from([1.0]),
            &[],
            &q,
            &SVector::zeros(),
            &opts()
        ),
        Err(SolveError::NonFiniteEvaluation { .. })
    ));
}

#[test]
fn invalid_options_are_rejected() {
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 0.5,
    };
    let q = SVector::from([1.0]);
    let bad = EquilibriumOptions {
        max_iterations: 0,
        ..opts()
    };
    assert!(matches!(
        equilibrium(&p, &SVector::from([1.0]), &[], &q, &SVector::zeros(), &bad),
        Err(SolveError::InvalidOption { .. })
    ));
    let bad = ProjectionOptions {
        tolerance: -1.0,
        ..ProjectionOptions::default()
    };
    assert!(matches!(
        project(&p, &q, &bad),
        Err(SolveError::InvalidOption { .. })
    ));
}
