//! Failure modes of the solvers on **derived** robots: each gives its own `SolveError` variant
//! with figures that explain it (checked against hand computations), never a panic or `NaN`.

use constrained_statics::nalgebra::{SVector, Vector2, Vector3};
use constrained_statics::solve::{
    check_unilateral, driven_torques, equilibrium, feasible_internal_force, multipliers,
    multipliers_least_squares, project, reaction_torques, EquilibriumOptions, MultiplierOptions,
    ProjectionOptions,
};
use constrained_statics::{ConstrainedStatics, SolveError, Wrench};

/// The lesson's 2R arm with its tip against the wall `x = x0` (a unilateral plane contact).
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0))]
struct Wall2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

/// The same arm with the same wall declared twice: two identical (redundant) rows.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(
    contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0),
    contact(wall_again, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0)
)]
struct TwoWalls2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

/// A free pendulum (no constraint): `τ_a = m g l cos q` has no root when `τ_a > m g l`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
struct FreePendulum {
    l: f64,
    m: f64,
    g: f64,
}

const L1: f64 = 1.0;
const L2: f64 = 0.7;

fn wall_arm(x0: f64) -> Wall2R {
    Wall2R {
        l1: L1,
        l2: L2,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0,
    }
}

fn deg(d: f64) -> f64 {
    d.to_radians()
}

/// The seed's configuration, with the wall through the tip.
fn seed_pose() -> (Wall2R, SVector<f64, 2>) {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let x = L1 * q[0].cos() + L2 * (q[0] + q[1]).cos();
    (wall_arm(x), q)
}

/// Every figure an error carries is finite or the documented `∞`.
fn figures_are_numbers(e: &SolveError) {
    let figures: &[f64] = match e {
        SolveError::Singular {
            smallest_singular_value,
            tolerance,
            ..
        } => &[*smallest_singular_value, *tolerance],
        SolveError::RankDeficient { tolerance, .. } => &[*tolerance],
        SolveError::Unbalanceable {
            residual_norm,
            tolerance,
        } => &[*residual_norm, *tolerance],
        SolveError::NotConverged { residual, .. }
        | SolveError::LineSearchFailed { residual, .. }
        | SolveError::Unreachable { residual, .. } => &[*residual],
        SolveError::Diverged { norm, bound, .. } => &[*norm, *bound],
        SolveError::Infeasible { best_margin, bound } => &[*best_margin, *bound],
        _ => &[],
    };
    assert!(figures.iter().all(|x| !x.is_nan()), "{e:?}");
    assert!(!e.to_string().is_empty());
}

#[test]
fn stretched_arm_against_the_wall_at_its_reach_has_a_singular_constraint_jacobian() {
    // x = l1 + l2 at q = (0, 0): J_φ = (l1 s1 + l2 s12, l2 s12) = 0, so Newton's KKT system is
    // singular.
    let arm = wall_arm(L1 + L2);
    let q0 = SVector::from([0.0, 0.0]);
    assert_eq!(arm.constraints(&q0)[0], 0.0);
    assert_eq!(arm.constraint_jacobian(&q0).amax(), 0.0);
    let w = [Wrench::zero()];
    let g = arm.gravity_torque(&q0);
    let pushed = g + Vector2::new(1.0, 0.0);
    let err = equilibrium(
        &arm,
        &pushed,
        &w,
        &q0,
        &SVector::zeros(),
        &Default::default(),
    )
    .unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::Singular {
            what,
            smallest_singular_value,
            tolerance,
        } => {
            assert!(what.contains("J_phi"), "{what}");
            assert_eq!(smallest_singular_value, 0.0);
            assert!(smallest_singular_value <= tolerance);
        }
        other => panic!("expected Singular, got {other:?}"),
    }
    // The multipliers there: J_φᵀ = 0 has rank 0, so λ is free for τ_a = g (nullity 1) ...
    let sol = multipliers(&arm, &q0, &g, &w).unwrap();
    assert_eq!((sol.rank, sol.nullity), (0, 1));
    assert_eq!(sol.lambda[0], 0.0);
    // ... and the extra 1 N·m cannot be balanced at all: the residual is all of it.
    match multipliers(&arm, &q0, &pushed, &w).unwrap_err() {
        SolveError::Unbalanceable { residual_norm, .. } => {
            assert!((residual_norm - 1.0).abs() < 1e-15)
        }
        other => panic!("expected Unbalanceable, got {other:?}"),
    }
    // The driven-torque system of two passive joints cannot fix λ.
    match driven_torques(&arm, &q0, &w, [false, false], &g).unwrap_err() {
        SolveError::RankDeficient { rank, required, .. } => assert_eq!((rank, required), (0, 1)),
        other => panic!("expected RankDeficient, got {other:?}"),
    }
}

#[test]
fn the_same_wall_twice_is_rank_deficient() {
    let (one, q) = seed_pose();
    let arm = TwoWalls2R {
        l1: one.l1,
        l2: one.l2,
        m1: one.m1,
        m2: one.m2,
        g: one.g,
        x0: one.x0,
    };
    assert_eq!(TwoWalls2R::CONSTRAINT_NAMES, ["wall", "wall_again"]);
    let jphi = arm.constraint_jacobian(&q);
    assert_eq!(jphi.row(0), jphi.row(1));
    let w = [Wrench::zero()];
    // All joints passive with τ = τ_a: one independent row of J_φᵀ for two unknowns.
    let tau = arm.actuator_torque(&q, &w, &SVector::from([30.0, 20.0]));
    let err = driven_torques(&arm, &q, &w, [false, false], &tau).unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::RankDeficient {
            rank,
            required,
            tolerance,
            ..
        } => {
            assert_eq!((rank, required), (1, 2));
            assert!(tolerance > 0.0 && tolerance < 1e-12);
        }
        other => panic!("expected RankDeficient, got {other:?}"),
    }
    // Plain Newton's KKT system needs J_φ of full row rank: singular, with σ₁ ≈ 0 below
    // tolerance.
    let plain = EquilibriumOptions {
        fallback: false,
        ..Default::default()
    };
    match equilibrium(&arm, &tau, &w, &q, &SVector::zeros(), &plain).unwrap_err() {
        SolveError::Singular {
            smallest_singular_value,
            tolerance,
            ..
        } => assert!(smallest_singular_value <= tolerance && tolerance < 1e-12),
        other => panic!("expected Singular, got {other:?}"),
    }
    // The default fallback takes the minimum-norm step instead: λ = (25, 25) at once.
    let eq = equilibrium(&arm, &tau, &w, &q, &SVector::zeros(), &Default::default()).unwrap();
    assert!((eq.lambda - SVector::from([25.0, 25.0])).amax() < 1e-10);
    assert_eq!(eq.fallback_steps, 0);
    // The multipliers exist, not uniquely: the minimum-norm split is 25 N each, and the internal
    // force is (1, −1)/√2.
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    assert_eq!((sol.rank, sol.nullity), (1, 1));
    assert!((sol.lambda - SVector::from([25.0, 25.0])).amax() < 1e-10);
    let n = sol.nullspace.column(0);
    assert!((n[0] + n[1]).abs() < 1e-14 && (n[0].abs() - 0.5f64.sqrt()).abs() < 1e-14);
}

#[test]
fn torques_outside_the_range_of_the_constraint_are_unbalanceable() {
    let (arm, q) = seed_pose();
    let w = [Wrench::force(Vector3::new(0.0, -20.0, 0.0))];
    let jphi = arm.constraint_jacobian(&q);
    // δ ⊥ J_φᵀ by hand: (J₂, −J₁)/|J|, 2 N·m of it.
    let j = Vector2::new(jphi[(0, 0)], jphi[(0, 1)]);
    let delta = Vector2::new(j[1], -j[0]) / j.norm() * 2.0;
    let balanced = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let tau = balanced + delta;
    let err = multipliers(&arm, &q, &tau, &w).unwrap_err();
    figures_are_numbers(&err);
    let g = arm.gravity_torque(&q);
    let jw = arm.wrench_torque(&q, &w);
    match err {
        SolveError::Unbalanceable {
            residual_norm,
            tolerance,
        } => {
            assert!((residual_norm - 2.0).abs() < 1e-12, "{residual_norm}");
            let expected = 1e-9 * (tau.norm() + g.norm() + jw.norm());
            assert!((tolerance - expected).abs() <= 1e-15 * expected);
        }
        other => panic!("expected Unbalanceable, got {other:?}"),
    }
    // The least-squares fit is still there: λ = 50 N, residual δ.
    let fit = multipliers_least_squares(&arm, &q, &tau, &w, &MultiplierOptions::default()).unwrap();
    assert!(!fit.is_balanced());
    assert!((fit.lambda[0] - 50.0).abs() < 1e-10);
    assert!((fit.residual - delta).amax() < 1e-12);
}

#[test]
fn newton_from_a_bad_guess_runs_out_of_iterations() {
    let (arm, q) = seed_pose();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let bad = SVector::from([deg(10.0), deg(100.0)]);
    let few = EquilibriumOptions {
        max_iterations: 2,
        ..Default::default()
    };
    let err = equilibrium(&arm, &tau, &w, &bad, &SVector::zeros(), &few).unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::NotConverged {
            iterations,
            residual,
        } => {
            assert_eq!(iterations, 2);
            assert!(
                residual.is_finite() && residual > few.tolerance,
                "{residual}"
            );
        }
        other => panic!("expected NotConverged, got {other:?}"),
    }
    // The budget was the problem: with the default 50 iterations the same start converges, to the
    // configuration the torques were computed at.
    let ok = equilibrium(&arm, &tau, &w, &bad, &SVector::zeros(), &Default::default()).unwrap();
    assert!(ok.residual_norm <= 1e-10 && ok.iterations > 2);
    assert!((ok.q - q).amax() < 1e-10 && (ok.lambda[0] - 50.0).abs() < 1e-9);
}

#[test]
fn newton_with_a_flat_tangent_stiffness_is_singular() {
    // At q = (0°, 90°) the forearm is vertical: J_φ = (−l2, −l2), tangent u = (1, −1)/√2, and
    // with λ₀ = 0 the stiffness is the gravity stiffness −m2 g (l2/2) [1 1; 1 1] alone, so
    // uᵀ H u = 0 exactly: the Newton step is undefined.
    let (arm, q) = seed_pose();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let start = SVector::from([0.0, deg(90.0)]);
    let h = arm.gravity_stiffness(&start);
    let u = Vector2::new(1.0, -1.0) / 2f64.sqrt();
    assert!((u.transpose() * h * u)[0].abs() < 1e-15);
    let plain = EquilibriumOptions {
        fallback: false,
        ..Default::default()
    };
    let err = equilibrium(&arm, &tau, &w, &start, &SVector::zeros(), &plain).unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::Singular {
            what,
            smallest_singular_value,
            tolerance,
        } => {
            assert!(what.contains("reduced stiffness"), "{what}");
            assert!(smallest_singular_value <= tolerance);
        }
        other => panic!("expected Singular, got {other:?}"),
    }
    // With the default Levenberg–Marquardt fallback the first step is damped, and Newton then
    // lands on the configuration the torques were computed at.
    let eq = equilibrium(
        &arm,
        &tau,
        &w,
        &start,
        &SVector::zeros(),
        &Default::default(),
    )
    .unwrap();
    assert!(eq.fallback_steps >= 1);
    assert!((eq.q - q).amax() < 1e-10 && (eq.lambda[0] - 50.0).abs() < 1e-8);
}

#[test]
fn newton_without_a_root_stops_at_the_residual_minimum() {
    // τ_a = 20 N·m > m g l = 11.772 N·m: |τ_a − m g l cos q| is smallest (8.228 N·m) at q = 0.
    let p = FreePendulum {
        l: 0.8,
        m: 1.5,
        g: 9.81,
    };
    let tau = SVector::from([20.0]);
    let err = equilibrium(
        &p,
        &tau,
        &[],
        &SVector::from([0.7]),
        &SVector::zeros(),
        &Default::default(),
    )
    .unwrap_err();
    figures_are_numbers(&err);
    let floor = 20.0 - 1.5 * 9.81 * 0.8;
    // Newton creeps to q ≈ 0, where no step decreases ‖F‖ by the Armijo fraction.
    match err {
        SolveError::LineSearchFailed { residual, .. } => {
            assert!(
                residual >= floor - 1e-12 && residual < floor + 1e-6,
                "{residual}"
            );
        }
        other => panic!("expected LineSearchFailed, got {other:?}"),
    }
}

#[test]
fn newton_leaving_the_allowed_region_diverges() {
    let (arm, q) = seed_pose();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    // Starting at q = 0 the solution (q₁ = 40°, λ = 50 N) lies outside |q|, |λ| ≤ 1.
    let tight = EquilibriumOptions {
        divergence_bound: 1.0,
        ..Default::default()
    };
    let err = equilibrium(
        &arm,
        &tau,
        &w,
        &SVector::from([0.1, 0.1]),
        &SVector::zeros(),
        &tight,
    )
    .unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::Diverged { norm, bound, .. } => assert!(norm > bound && bound == 1.0),
        other => panic!("expected Diverged, got {other:?}"),
    }
}

#[test]
fn projection_onto_a_wall_out_of_reach_is_unreachable() {
    // x0 = 2 > l1 + l2 = 1.7: the closest the tip gets is 0.3 m short, arm stretched.
    let arm = wall_arm(2.0);
    let err = project(
        &arm,
        &SVector::from([0.3, 0.4]),
        &ProjectionOptions::default(),
    )
    .unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::Unreachable {
            residual,
            iterations,
        } => {
            assert!(
                (residual - (2.0 - L1 - L2)).abs() < 1e-6,
                "stalled at {residual}"
            );
            assert!(iterations > 0 && iterations < 100);
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    // A reachable wall from the same start projects fine.
    let near = wall_arm(1.5);
    let ok = project(
        &near,
        &SVector::from([0.3, 0.4]),
        &ProjectionOptions::default(),
    )
    .unwrap();
    assert!(near.constraints(&ok.q)[0].abs() <= 1e-12);
}

#[test]
fn a_contact_that_must_pull_is_infeasible() {
    let (arm, q) = seed_pose();
    let w = [Wrench::zero()];
    // Torques that need the tip to pull the wall with 10 N: no internal force (nullity 0).
    let tau = arm.actuator_torque(&q, &w, &SVector::from([-10.0]));
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    assert_eq!(sol.nullity, 0);
    assert!((sol.lambda[0] + 10.0).abs() < 1e-10);
    assert_eq!(check_unilateral(&sol), [true]);
    let err = feasible_internal_force(&sol, 100.0).unwrap_err();
    figures_are_numbers(&err);
    match err {
        SolveError::Infeasible { best_margin, bound } => {
            assert!((best_margin + 10.0).abs() < 1e-10, "{best_margin}");
            assert_eq!(bound, 100.0);
        }
        other => panic!("expected Infeasible, got {other:?}"),
    }
}

#[test]
fn non_finite_inputs_are_rejected_by_name() {
    let (arm, q) = seed_pose();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let nan_q = SVector::from([f64::NAN, q[1]]);
    let inf_tau = SVector::from([tau[0], f64::INFINITY]);
    let what = |e: SolveError| match e {
        SolveError::NonFiniteInput { what } => what,
        other => panic!("expected NonFiniteInput, got {other:?}"),
    };
    assert_eq!(what(multipliers(&arm, &nan_q, &tau, &w).unwrap_err()), "q");
    assert_eq!(
        what(multipliers(&arm, &q, &inf_tau, &w).unwrap_err()),
        "tau_a"
    );
    let bad_w = [Wrench::force(Vector3::new(f64::NAN, 0.0, 0.0))];
    assert_eq!(
        what(multipliers(&arm, &q, &tau, &bad_w).unwrap_err()),
        "wrenches"
    );
    let opts = EquilibriumOptions::default();
    let l0 = SVector::zeros();
    assert_eq!(
        what(equilibrium(&arm, &tau, &w, &nan_q, &l0, &opts).unwrap_err()),
        "q0"
    );
    assert_eq!(
        what(equilibrium(&arm, &inf_tau, &w, &q, &l0, &opts).unwrap_err()),
        "tau_a"
    );
    assert_eq!(
        what(equilibrium(&arm, &tau, &w, &q, &SVector::from([f64::NAN]), &opts).unwrap_err()),
        "lambda0"
    );
    assert_eq!(
        what(project(&arm, &nan_q, &ProjectionOptions::default()).unwrap_err()),
        "q0"
    );
    assert_eq!(
        what(driven_torques(&arm, &nan_q, &w, [true, false], &SVector::zeros()).unwrap_err()),
        "q"
    );
    assert_eq!(
        what(driven_torques(&arm, &q, &w, [true, false], &inf_tau).unwrap_err()),
        "passive_torques"
    );
    assert_eq!(
        what(reaction_torques(&arm, &q, &SVector::from([f64::NAN])).unwrap_err()),
        "lambda"
    );
    // A driven joint's entry of the passive torques is ignored, even when it is not finite.
    let ignored = SVector::from([f64::NAN, 0.0]);
    assert!(driven_torques(&arm, &q, &w, [true, false], &ignored).is_ok());
}

#[test]
fn non_finite_parameters_give_non_finite_evaluations() {
    // A robot whose parameter is NaN evaluates to NaN at a finite q: reported, not returned.
    let arm = Wall2R {
        m1: f64::NAN,
        ..wall_arm(1.0)
    };
    let q = SVector::from([0.3, 0.4]);
    let w = [Wrench::zero()];
    let tau = SVector::from([1.0, 1.0]);
    match multipliers(&arm, &q, &tau, &w).unwrap_err() {
        SolveError::NonFiniteEvaluation { what } => assert_eq!(what, "gravity_torque"),
        other => panic!("expected NonFiniteEvaluation, got {other:?}"),
    }
    assert!(matches!(
        equilibrium(&arm, &tau, &w, &q, &SVector::zeros(), &Default::default()),
        Err(SolveError::NonFiniteEvaluation { .. })
    ));
    let far = Wall2R {
        x0: f64::INFINITY,
        ..wall_arm(1.0)
    };
    assert!(matches!(
        project(&far, &q, &ProjectionOptions::default()),
        Err(SolveError::NonFiniteEvaluation {
            what: "constraints"
        })
    ));
}

#[test]
fn out_of_range_options_are_invalid() {
    let (arm, q) = seed_pose();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let invalid = |r: Result<(), SolveError>| matches!(r, Err(SolveError::InvalidOption { .. }));
    let zero_budget = EquilibriumOptions {
        max_iterations: 0,
        ..Default::default()
    };
    assert!(invalid(
        equilibrium(&arm, &tau, &w, &q, &SVector::zeros(), &zero_budget).map(|_| ())
    ));
    let negative = MultiplierOptions {
        balance_tolerance: -1.0,
        ..Default::default()
    };
    assert!(invalid(
        multipliers_least_squares(&arm, &q, &tau, &w, &negative).map(|_| ())
    ));
    let no_step = ProjectionOptions {
        max_step: 0.0,
        ..Default::default()
    };
    assert!(invalid(project(&arm, &q, &no_step).map(|_| ())));
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    assert!(invalid(feasible_internal_force(&sol, 0.0).map(|_| ())));
    assert!(invalid(feasible_internal_force(&sol, f64::NAN).map(|_| ())));
}
