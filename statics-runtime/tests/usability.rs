//! Issue 17, "Solvers a new user can drive": the least-squares multipliers in one call, views of
//! the padded results, the admissible motions, projection with held joints, the fallback steps
//! of the equilibrium solver, and driven torques for joints that carry no torque. Every figure is
//! checked against a hand result (or a dense second method), and nothing allocates.

#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector1, Vector2, Vector3};
use statics_runtime::solve::{
    admissible_motions, damped_kkt_step, driven_torques, equilibrium, feasible_internal_force,
    kkt_step, kkt_step_min_norm, multipliers, multipliers_least_squares, project, project_holding,
    stability, EquilibriumOptions, Fit, MultiplierOptions, ProjectionOptions, SolveError,
    StabilityOptions,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use std::f64::consts::PI;
use support::stable::Bead;
use support::*;

/// `x` wrapped into `(−π, π]`.
fn wrap(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y <= -PI {
        y + 2.0 * PI
    } else {
        y
    }
}

/// The 2R arm at q = (40°, 30°) with its tip on the wall x = x_tip.
fn wall_arm() -> (Arm2R<1>, SVector<f64, 2>) {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let arm = Arm2R {
        planes: [Plane::wall(arm_tip(&q)[0])],
    };
    (arm, q)
}

/// The same wall declared twice: two identical rows.
fn two_walls() -> (Arm2R<2>, SVector<f64, 2>) {
    let q = SVector::from([deg(40.0), deg(30.0)]);
    let x0 = arm_tip(&q)[0];
    let arm = Arm2R {
        planes: [Plane::wall(x0), Plane::wall(x0)],
    };
    (arm, q)
}

/// Hand formulas of the 2R arm (l = (1, 0.7), m = (2, 1), centres at mid-link): the gravity
/// torque and the wall row `∂x_tip/∂q`.
fn arm_by_hand(q: &SVector<f64, 2>) -> (Vector2<f64>, Vector2<f64>) {
    let [l1, l2] = ARM_L;
    let [m1, m2] = ARM_M;
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let g = Vector2::new(
        G * (m1 * l1 / 2.0 * c1 + m2 * (l1 * c1 + l2 / 2.0 * c12)),
        G * m2 * l2 / 2.0 * c12,
    );
    let j = Vector2::new(-l1 * s1 - l2 * s12, -l2 * s12);
    (g, j)
}

// ---------------------------------------------------------------------------------------------
// 1. The least-squares multipliers and whether they balance, in one call.
// ---------------------------------------------------------------------------------------------

#[test]
fn one_call_gives_the_least_squares_lambda_and_says_whether_it_balances() {
    let (arm, q) = wall_arm();
    let w = [Wrench::force(Vector3::new(0.0, -20.0, 0.0))];
    let (_, j) = arm_by_hand(&q);
    // 2 N·m orthogonal to J_φᵀ = j: no λ produces it.
    let perp = Vector2::new(j[1], -j[0]) / j.norm();
    let balanced = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let tau = balanced + perp * 2.0;
    let opts = MultiplierOptions::default();
    let fit = multipliers_least_squares(&arm, &q, &tau, &w, &opts).unwrap();
    assert!(
        (fit.lambda[0] - 50.0).abs() < 1e-11,
        "λ = {}",
        fit.lambda[0]
    );
    match fit.fit() {
        Fit::LeastSquares {
            residual_norm,
            tolerance,
        } => {
            assert!((residual_norm - 2.0).abs() < 1e-12);
            assert_eq!(tolerance, fit.balance_tolerance);
            assert!(tolerance > 0.0 && tolerance < 1e-6);
        }
        Fit::Exact => panic!("2 N·m off the range of J_φᵀ balanced"),
    }
    assert!(!fit.is_balanced());
    // `balanced()` is the error `multipliers()` gives, figure for figure.
    let strict = multipliers(&arm, &q, &tau, &w).unwrap_err();
    assert_eq!(fit.balanced().unwrap_err(), strict);
    assert!(matches!(strict, SolveError::Unbalanceable { .. }));
    // A balanced torque: Exact, and `balanced()` returns the very solution of `multipliers()`.
    let exact = multipliers_least_squares(&arm, &q, &balanced, &w, &opts).unwrap();
    assert_eq!(exact.fit(), Fit::Exact);
    assert_eq!(
        exact.balanced().unwrap(),
        multipliers(&arm, &q, &balanced, &w).unwrap()
    );
}

// ---------------------------------------------------------------------------------------------
// 2. Views of the padded results.
// ---------------------------------------------------------------------------------------------

#[test]
fn singular_values_and_internal_forces_come_at_their_size() {
    // Corner arm: k = 3 planes (normals (1, 0), (0, 1), (s, s), s = √½) on n = 2 joints, so
    // J_φᵀ = J_tipᵀ Nᵀ has min(n, k) = 2 singular values and one internal force, by hand
    // Nᵀ η = 0: η ∝ (s, s, −1), normalised (½, ½, −s).
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let lambda_true = SVector::from([5.0, 12.0, 3.0]);
    let tau = arm.actuator_torque(&q, &w, &lambda_true);
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    let jt = arm.constraint_jacobian(&q).transpose();
    let reference = DMatrix::from_fn(2, 3, |i, j| jt[(i, j)])
        .svd(false, false)
        .singular_values;
    assert_eq!(sol.singular_values().len(), 2);
    assert_eq!(sol.singular_values.len(), 3);
    for (mine, theirs) in sol.singular_values().iter().zip(reference.iter()) {
        assert!((mine - theirs).abs() < 1e-13, "{mine} vs {theirs}");
    }
    let s = 0.5_f64.sqrt();
    let hand = SVector::from([0.5, 0.5, -s]);
    let forces: Vec<_> = sol.internal_forces().collect();
    assert_eq!((sol.internal_forces().len(), forces.len()), (1, 1));
    assert!((forces[0].dot(&hand).abs() - 1.0).abs() < 1e-13);
    assert!((jt * forces[0]).amax() < 1e-13);
    // λ = λ₀ + η n takes exactly `nullity` coordinates; λ_true is one of them.
    let eta = forces[0].dot(&(lambda_true - sol.lambda));
    let back = sol.lambda_with(&[eta]).unwrap();
    assert!((back - lambda_true).amax() < 1e-12);
    assert_eq!(sol.lambda_with(&[0.0]).unwrap(), sol.lambda);
    for wrong in [&[][..], &[1.0, 2.0][..], &[1.0, 2.0, 3.0][..]] {
        assert_eq!(
            sol.lambda_with(wrong),
            Err(SolveError::WrongLength {
                what: "eta (internal-force coordinates)",
                expected: 1,
                found: wrong.len(),
            })
        );
    }
    let err = sol.lambda_with(&[f64::NAN]).unwrap_err();
    assert_eq!(err, SolveError::NonFiniteInput { what: "eta" });
    assert!(sol
        .lambda_with(&[])
        .unwrap_err()
        .to_string()
        .contains("0 entries, expected 1"));
    // The squeezing internal force: its coordinates at their size, and λ from them.
    let squeeze = feasible_internal_force(&sol, 100.0).unwrap();
    assert_eq!((squeeze.nullity, squeeze.eta().len()), (1, 1));
    assert_eq!(squeeze.eta()[0], squeeze.eta[0]);
    assert_eq!(sol.lambda_with(squeeze.eta()).unwrap(), squeeze.lambda);
}

#[test]
fn full_rank_and_redundant_rows_have_the_right_number_of_internal_forces() {
    // Four-bar: J_φᵀ is 3 × 2 of rank 2, no internal force; the only η is the empty one.
    let fb = FourBar::crank_rocker();
    let q = SVector::from([0.9, 1.1, 2.3]);
    let w = [Wrench::zero()];
    let tau = fb.actuator_torque(&q, &w, &SVector::from([2.0, -3.0]));
    let sol = multipliers(&fb, &q, &tau, &w).unwrap();
    assert_eq!(sol.singular_values().len(), 2);
    assert!(sol.singular_values().iter().all(|&s| s > 0.1));
    assert_eq!(sol.internal_forces().count(), 0);
    assert_eq!(sol.lambda_with(&[]).unwrap(), sol.lambda);
    assert!(matches!(
        sol.lambda_with(&[1.0]),
        Err(SolveError::WrongLength {
            expected: 0,
            found: 1,
            ..
        })
    ));
    // The same wall twice: one internal force, (1, −1)/√2 by hand; σ = (√2 ‖j‖, 0).
    let (arm, q) = two_walls();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([30.0, 20.0]));
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    let (_, j) = arm_by_hand(&q);
    let sv = sol.singular_values();
    assert_eq!(sv.len(), 2);
    assert!((sv[0] - 2f64.sqrt() * j.norm()).abs() < 1e-13 && sv[1] < 1e-15);
    let n: Vec<_> = sol.internal_forces().collect();
    assert_eq!(n.len(), 1);
    assert!((n[0][0] + n[0][1]).abs() < 1e-15);
    assert!((n[0][0].abs() - 0.5f64.sqrt()).abs() < 1e-15);
    // λ₀ = (25, 25); η = 5√2 along (1, −1)/√2 gives back (30, 20).
    let eta = 5.0 * 2f64.sqrt() * n[0][0].signum();
    let l = sol.lambda_with(&[eta]).unwrap();
    assert!((l - SVector::from([30.0, 20.0])).amax() < 1e-10, "{l}");
}

#[test]
fn stability_eigenvalues_come_at_the_tangent_dimension() {
    // The bead at the bottom of its wire: one eigenvalue m g / R; the corner arm: none.
    let bead = Bead { m: 0.3, r: 0.25 };
    let weight = bead.m * G;
    let q = Vector2::new(0.0, -bead.r);
    let lambda = Vector1::new(weight / (2.0 * bead.r));
    let rep = stability(&bead, &q, &[], &lambda, &StabilityOptions::default()).unwrap();
    assert_eq!(rep.eigenvalues().len(), 1);
    assert!((rep.eigenvalues()[0] - weight / bead.r).abs() < 1e-13);
    let (arm, q) = corner_arm();
    let rep = stability(
        &arm,
        &q,
        &[Wrench::zero()],
        &SVector::from([1.0, 1.0, 1.0]),
        &StabilityOptions::default(),
    )
    .unwrap();
    assert_eq!((rep.tangent_dimension, rep.eigenvalues().len()), (0, 0));
}

// ---------------------------------------------------------------------------------------------
// 3. Admissible motions, the dual of the internal forces.
// ---------------------------------------------------------------------------------------------

/// The four-bar's velocity analysis by hand: with absolute angles θ₁ = q₀, θ₂ = q₀ + q₁,
/// θ₃ = θ₂ + q₂ and the loop Σ lᵢ ωᵢ e⊥(θᵢ) = 0, dotting with e(θ₃) and e(θ₂) gives
/// ω₂ = −l₁ω₁ sin(θ₃ − θ₁)/(l₂ sin(θ₃ − θ₂)), ω₃ = −l₁ω₁ sin(θ₂ − θ₁)/(l₃ sin(θ₂ − θ₃)); the
/// joint rates are q̇ = (ω₁, ω₂ − ω₁, ω₃ − ω₂).
fn four_bar_motion_by_hand(fb: &FourBar, q: &SVector<f64, 3>) -> SVector<f64, 3> {
    let [l1, l2, l3] = fb.lengths;
    let (t1, t2) = (q[0], q[0] + q[1]);
    let t3 = t2 + q[2];
    let w1 = 1.0;
    let w2 = -l1 * w1 * (t3 - t1).sin() / (l2 * (t3 - t2).sin());
    let w3 = -l1 * w1 * (t2 - t1).sin() / (l3 * (t2 - t3).sin());
    SVector::from([w1, w2 - w1, w3 - w2]).normalize()
}

#[test]
fn admissible_motions_of_a_mechanism_a_wall_a_wire_and_a_structure() {
    let opts = MultiplierOptions::default();
    // Four-bar, closed: one motion, the hand velocity analysis.
    let fb = FourBar::crank_rocker();
    let q = project(
        &fb,
        &SVector::from([1.0, 0.8, 2.0]),
        &ProjectionOptions::default(),
    )
    .unwrap()
    .q;
    let m = admissible_motions(&fb, &q, &opts).unwrap();
    assert_eq!((m.count, m.rank, m.iter().len()), (1, 2, 1));
    let z = m.iter().next().unwrap();
    let hand = four_bar_motion_by_hand(&fb, &q);
    assert!((z.dot(&hand).abs() - 1.0).abs() < 1e-12, "{z} vs {hand}");
    assert!((fb.constraint_jacobian(&q) * z).amax() < 1e-14);
    assert_eq!(m.basis.column(1).amax() + m.basis.column(2).amax(), 0.0);
    // 2R arm on the wall: one motion, (j₂, −j₁)/‖j‖ by hand (the tip slides along the wall).
    let (arm, q) = wall_arm();
    let m = admissible_motions(&arm, &q, &opts).unwrap();
    let (_, j) = arm_by_hand(&q);
    let hand = Vector2::new(j[1], -j[0]) / j.norm();
    assert_eq!(m.count, 1);
    assert!((m.iter().next().unwrap().dot(&hand).abs() - 1.0).abs() < 1e-14);
    // The bead on its wire at 30°: the tangent (−y, x)/R.
    let bead = Bead { m: 0.3, r: 0.25 };
    let (s, c) = deg(30.0).sin_cos();
    let q = Vector2::new(bead.r * c, bead.r * s);
    let m = admissible_motions(&bead, &q, &opts).unwrap();
    let hand = Vector2::new(-s, c);
    assert_eq!((m.count, m.rank), (1, 1));
    assert!((m.iter().next().unwrap().dot(&hand).abs() - 1.0).abs() < 1e-15);
    // Projecting a velocity: the part along the wire.
    let v = Vector2::new(0.3, -0.7);
    assert!((m.admissible_part(&v) - hand * hand.dot(&v)).amax() < 1e-15);
    // Corner arm: a structure, no motion, and dually one internal force (count + rank = n,
    // nullity + rank = k with the same rank).
    let (arm, q) = corner_arm();
    let m = admissible_motions(&arm, &q, &opts).unwrap();
    let w = [Wrench::zero()];
    let sol = multipliers(&arm, &q, &arm.gravity_torque(&q), &w).unwrap();
    assert_eq!((m.count, m.rank, m.iter().count()), (0, 2, 0));
    assert_eq!((sol.rank, sol.nullity), (m.rank, 1));
    assert_eq!(m.admissible_part(&v), Vector2::zeros());
    // No constraint: every motion is admissible, the basis is orthonormal and complete.
    let free = Arm2R::<0> { planes: [] };
    let m = admissible_motions(&free, &q, &opts).unwrap();
    assert_eq!((m.count, m.rank), (2, 0));
    assert!((m.basis * m.basis.transpose() - SMatrix::<f64, 2, 2>::identity()).amax() < 1e-15);
    assert_eq!(m.admissible_part(&v), v);
}

#[test]
fn admissible_motions_follow_the_rank_tolerance_and_reject_bad_input() {
    let (arm, q) = wall_arm();
    let above = MultiplierOptions {
        rank_tolerance: Some(1e3),
        ..MultiplierOptions::default()
    };
    let m = admissible_motions(&arm, &q, &above).unwrap();
    assert_eq!((m.count, m.rank, m.rank_tolerance), (2, 0, 1e3));
    let negative = MultiplierOptions {
        rank_tolerance: Some(-1.0),
        ..MultiplierOptions::default()
    };
    assert!(matches!(
        admissible_motions(&arm, &q, &negative),
        Err(SolveError::InvalidOption { .. })
    ));
    assert_eq!(
        admissible_motions(
            &arm,
            &Vector2::new(f64::NAN, 0.0),
            &MultiplierOptions::default()
        ),
        Err(SolveError::NonFiniteInput { what: "q" })
    );
    // The stretched arm at its reach: J_φ = 0, so both joints may move to first order.
    let stretched = Arm2R {
        planes: [Plane::wall(1.7)],
    };
    let m =
        admissible_motions(&stretched, &Vector2::zeros(), &MultiplierOptions::default()).unwrap();
    assert_eq!((m.count, m.rank), (2, 0));
}

// ---------------------------------------------------------------------------------------------
// 4. Projection with held joints.
// ---------------------------------------------------------------------------------------------

/// The closures of the four-bar at crank angle `t1`, by hand: the coupler end `B` is at `l₂`
/// from the crank end `A = l₁ e(t1)` and at `l₃` from the ground pivot `(d, 0)`, a circle–circle
/// intersection. Returns both assembly modes as joint vectors.
fn four_bar_closures_by_hand(fb: &FourBar, t1: f64) -> [SVector<f64, 3>; 2] {
    let [l1, l2, l3] = fb.lengths;
    let a = Vector2::new(l1 * t1.cos(), l1 * t1.sin());
    let g = Vector2::new(fb.ground, 0.0);
    let d = (g - a).norm();
    let along = (l2 * l2 - l3 * l3 + d * d) / (2.0 * d);
    let h = (l2 * l2 - along * along).sqrt();
    let u = (g - a) / d;
    let perp = Vector2::new(-u[1], u[0]);
    [1.0, -1.0].map(|sign| {
        let b = a + u * along + perp * (sign * h);
        let t2 = (b - a)[1].atan2((b - a)[0]);
        let t3 = (g - b)[1].atan2((g - b)[0]);
        SVector::from([t1, wrap(t2 - t1), wrap(t3 - t2)])
    })
}

#[test]
fn four_bar_with_its_crank_held_closes_at_the_crank_angle() {
    let fb = FourBar::crank_rocker();
    let rough = SVector::from([0.7, 1.2, 1.5]);
    let opts = ProjectionOptions::default();
    let held = project_holding(&fb, &rough, [true, false, false], &opts).unwrap();
    // The crank did not move, to the bit.
    assert_eq!(held.q[0].to_bits(), rough[0].to_bits());
    assert!(fb.constraints(&held.q).amax() < 1e-12);
    assert_eq!(held.rank, 2);
    // Against the hand closure: the assembly mode of the start (coupler end above the ground).
    let modes = four_bar_closures_by_hand(&fb, rough[0]);
    let gap = |m: &SVector<f64, 3>| {
        (0..3)
            .map(|i| wrap(held.q[i] - m[i]).abs())
            .fold(0.0, f64::max)
    };
    let (best, other) = (
        gap(&modes[0]).min(gap(&modes[1])),
        gap(&modes[0]).max(gap(&modes[1])),
    );
    assert!(best < 1e-12, "{} vs {modes:?}", held.q);
    assert!(other > 0.5);
    // Without holding, the crank moves too (the minimum-norm projection spreads the motion).
    let free = project(&fb, &rough, &opts).unwrap();
    assert!((free.q[0] - rough[0]).abs() > 1e-3);
    assert_eq!(
        project_holding(&fb, &rough, [false; 3], &opts).unwrap(),
        free
    );
}

#[test]
fn arm_with_its_shoulder_held_reaches_the_wall_with_the_elbow() {
    // Shoulder held at q₁: l₁ c₁ + l₂ cos(q₁ + q₂) = x₀ gives q₂ = ±acos((x₀ − l₁ c₁)/l₂) − q₁.
    let arm = Arm2R {
        planes: [Plane::wall(1.2)],
    };
    let q0 = SVector::from([0.3, 0.4]);
    let rep = project_holding(&arm, &q0, [true, false], &ProjectionOptions::default()).unwrap();
    assert_eq!(rep.q[0].to_bits(), q0[0].to_bits());
    let [l1, l2] = ARM_L;
    let c12 = (1.2 - l1 * q0[0].cos()) / l2;
    let q2 = c12.acos() - q0[0];
    assert!((rep.q[1] - q2).abs() < 1e-12, "{} vs {q2}", rep.q[1]);
    assert_eq!(rep.rank, 1);
}

#[test]
fn holding_too_much_is_unreachable_unless_already_admissible() {
    let fb = FourBar::crank_rocker();
    let opts = ProjectionOptions::default();
    let rough = SVector::from([0.7, 1.2, 1.5]);
    // Everything held: no step at all.
    let err = project_holding(&fb, &rough, [true; 3], &opts).unwrap_err();
    match err {
        SolveError::Unreachable {
            residual,
            iterations,
        } => {
            assert_eq!(iterations, 0);
            assert!((residual - fb.constraints(&rough).norm()).abs() < 1e-15);
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    // Only the crank free: one joint cannot close two loop rows from here.
    assert!(matches!(
        project_holding(&fb, &rough, [false, true, true], &opts),
        Err(SolveError::Unreachable { .. })
    ));
    // An admissible start is returned as it is, whatever is held.
    let closed = project(&fb, &rough, &opts).unwrap().q;
    let rep = project_holding(&fb, &closed, [true; 3], &opts).unwrap();
    assert_eq!((rep.q, rep.iterations, rep.rank), (closed, 0, 0));
}

// ---------------------------------------------------------------------------------------------
// 5. Equilibrium from a singular start, and with redundant constraints.
// ---------------------------------------------------------------------------------------------

#[test]
fn bead_started_with_zero_multiplier_takes_a_damped_step_then_newton() {
    // V = m g y, φ = x² + y² − R²: with λ₀ = 0 the Hessian H = ∇²V + λ₀∇²φ = 0, so the reduced
    // stiffness is zero and the Newton step does not exist. By hand the equilibria are the
    // bottom (0, −R) with λ = m g/(2R) and the top (0, R) with λ = −m g/(2R).
    let bead = Bead { m: 0.3, r: 0.25 };
    let (weight, r) = (bead.m * G, bead.r);
    let plain = EquilibriumOptions {
        fallback: false,
        ..EquilibriumOptions::default()
    };
    for (y, sign) in [(-r, 1.0), (r, -1.0)] {
        let start = Vector2::new(0.04, 1.1 * y);
        let err = equilibrium(
            &bead,
            &Vector2::zeros(),
            &[],
            &start,
            &Vector1::zeros(),
            &plain,
        )
        .unwrap_err();
        match err {
            SolveError::Singular {
                what,
                smallest_singular_value,
                tolerance,
            } => {
                assert!(what.contains("reduced stiffness"), "{what}");
                assert_eq!((smallest_singular_value, tolerance), (0.0, 0.0));
            }
            other => panic!("expected Singular, got {other:?}"),
        }
        let eq = equilibrium(
            &bead,
            &Vector2::zeros(),
            &[],
            &start,
            &Vector1::zeros(),
            &EquilibriumOptions::default(),
        )
        .unwrap();
        eprintln!(
            "y = {y}: {} iterations, {} damped, q = {}, λ = {}",
            eq.iterations, eq.fallback_steps, eq.q, eq.lambda[0]
        );
        assert!((eq.q - Vector2::new(0.0, y)).amax() < 1e-12, "q = {}", eq.q);
        assert!((eq.lambda[0] - sign * weight / (2.0 * r)).abs() < 1e-10);
        assert!(eq.residual_norm <= 1e-10);
        assert!(eq.fallback_steps >= 1 && eq.fallback_steps < eq.iterations);
        assert!(eq.iterations < 15);
        // The verdict of the converged point: stable at the bottom, unstable at the top.
        let mu = eq.stability.unwrap().eigenvalues()[0];
        assert!((mu - sign * weight / r).abs() < 1e-8);
    }
}

#[test]
fn arm_with_a_flat_tangent_stiffness_takes_a_damped_step() {
    // At q = (0°, 90°) with λ₀ = 0 the forearm is vertical: J_φ = (−l2, −l2), tangent
    // (1, −1)/√2, and the gravity stiffness −m₂ g (l₂/2) [1 1; 1 1] vanishes on it. The torques
    // are those of (40°, 30°) pressing the wall with 50 N.
    let (arm, q) = wall_arm();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([50.0]));
    let start = SVector::from([0.0, deg(90.0)]);
    let plain = EquilibriumOptions {
        fallback: false,
        ..EquilibriumOptions::default()
    };
    assert!(matches!(
        equilibrium(&arm, &tau, &w, &start, &SVector::zeros(), &plain),
        Err(SolveError::Singular { .. })
    ));
    let eq = equilibrium(
        &arm,
        &tau,
        &w,
        &start,
        &SVector::zeros(),
        &EquilibriumOptions::default(),
    )
    .unwrap();
    eprintln!(
        "{} iterations, {} damped, q = {}, λ = {}",
        eq.iterations, eq.fallback_steps, eq.q, eq.lambda[0]
    );
    assert!(eq.fallback_steps >= 1);
    assert!(eq.residual_norm <= 1e-10);
    // It lands on the pose the torques were computed at, pressing with 50 N ...
    assert!((eq.q - q).amax() < 1e-10, "q = {}", eq.q);
    assert!((eq.lambda[0] - 50.0).abs() < 1e-8);
    // ... an equilibrium on the wall by the hand formulas.
    let (g, j) = arm_by_hand(&eq.q);
    assert!((tau - g - j * eq.lambda[0]).amax() < 1e-9);
    assert!((arm_tip(&eq.q)[0] - arm_tip(&q)[0]).abs() < 1e-12);
}

#[test]
fn the_same_wall_twice_converges_to_the_minimum_norm_multipliers() {
    // τ from λ = (30, 20): the rows are identical, so only λ₁ + λ₂ = 50 is determined and the
    // minimum-norm multipliers are (25, 25). The internal force (1, −1) is constant, so a λ₀
    // with an internal-force part (3, −3) keeps it: (28, 22).
    let (arm, q) = two_walls();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([30.0, 20.0]));
    let start = q + SVector::from([0.05, -0.04]);
    let opts = EquilibriumOptions::default();
    for (lambda0, expected) in [([0.0, 0.0], [25.0, 25.0]), ([3.0, -3.0], [28.0, 22.0])] {
        let eq = equilibrium(&arm, &tau, &w, &start, &SVector::from(lambda0), &opts).unwrap();
        assert!((eq.q - q).amax() < 1e-10, "q = {}", eq.q);
        assert!(
            (eq.lambda - SVector::from(expected)).amax() < 1e-8,
            "λ = {}",
            eq.lambda
        );
        assert_eq!(eq.fallback_steps, 0);
        assert!(eq.iterations < 10);
    }
    // Plain Newton refuses: J_φ has rank 1 < 2.
    let plain = EquilibriumOptions {
        fallback: false,
        ..opts
    };
    match equilibrium(&arm, &tau, &w, &start, &SVector::zeros(), &plain).unwrap_err() {
        SolveError::Singular {
            what,
            smallest_singular_value,
            tolerance,
        } => {
            assert_eq!(what, "constraint Jacobian J_phi");
            assert!(smallest_singular_value <= tolerance);
        }
        other => panic!("expected Singular, got {other:?}"),
    }
}

#[test]
fn three_contacts_on_two_joints_converge_to_the_minimum_norm_multipliers() {
    // k = 3 > n = 2: the corner fixes q alone, and λ is λ_true less its internal-force part
    // along n = (½, ½, −√½) (the normals do not turn, so neither does n).
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let lambda_true = SVector::from([5.0, 12.0, 3.0]);
    let tau = arm.actuator_torque(&q, &w, &lambda_true);
    let n = SVector::from([0.5, 0.5, -(0.5_f64.sqrt())]);
    let hand = lambda_true - n * n.dot(&lambda_true);
    let start = q + SVector::from([0.03, -0.02]);
    let eq = equilibrium(
        &arm,
        &tau,
        &w,
        &start,
        &SVector::zeros(),
        &EquilibriumOptions::default(),
    )
    .unwrap();
    assert!((eq.q - q).amax() < 1e-10, "q = {}", eq.q);
    assert!(
        (eq.lambda - hand).amax() < 1e-8,
        "λ = {} vs {hand}",
        eq.lambda
    );
    assert_eq!(eq.fallback_steps, 0);
    assert_eq!(eq.stability.unwrap().tangent_dimension, 0);
}

/// The dense KKT matrix `[H, J_φᵀ; J_φ, 0]` and right-hand side `[r; −φ]`.
fn dense_kkt<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    j: &SMatrix<f64, K, N>,
    r: &SVector<f64, N>,
    phi: &SVector<f64, K>,
) -> (DMatrix<f64>, DVector<f64>) {
    let m = DMatrix::from_fn(N + K, N + K, |a, b| match (a < N, b < N) {
        (true, true) => h[(a, b)],
        (true, false) => j[(b - N, a)],
        (false, true) => j[(a - N, b)],
        (false, false) => 0.0,
    });
    let rhs = DVector::from_fn(N + K, |a, _| if a < N { r[a] } else { -phi[a - N] });
    (m, rhs)
}

fn close(x: &[f64], y: &[f64], tol: f64) {
    let scale = 1.0 + y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (a, b) in x.iter().zip(y) {
        assert!((a - b).abs() < tol * scale, "{x:?} vs {y:?}");
    }
}

#[test]
fn minimum_norm_step_is_the_pseudo_inverse_solution_of_the_kkt_system() {
    let mut rng = Rng(17);
    for trial in 0..20 {
        let a = SMatrix::<f64, 4, 4>::from_fn(|_, _| rng.next());
        let h = a + a.transpose() + SMatrix::<f64, 4, 4>::identity() * 3.0;
        // Third row = first + second: rank 2 of 3.
        let mut j = SMatrix::<f64, 3, 4>::from_fn(|_, _| rng.next());
        let sum = j.row(0) + j.row(1);
        j.set_row(2, &sum);
        let r = SVector::<f64, 4>::from_fn(|_, _| rng.next());
        // A consistent φ, in the range of J_φ.
        let phi = j * SVector::<f64, 4>::from_fn(|_, _| rng.next());
        let (dq, dl) = kkt_step_min_norm(&h, &j, &r, &phi, None).unwrap();
        let (m, rhs) = dense_kkt(&h, &j, &r, &phi);
        let x = m.pseudo_inverse(1e-10).unwrap() * rhs;
        close(dq.as_slice(), &x.as_slice()[..4], 1e-9);
        close(dl.as_slice(), &x.as_slice()[4..], 1e-9);
        assert!(
            matches!(
                kkt_step(&h, &j, &r, &phi, None),
                Err(SolveError::Singular { .. })
            ),
            "trial {trial}"
        );
        // With full row rank it is the plain Newton step.
        let j2 = j.fixed_rows::<2>(0).into_owned();
        let phi2 = phi.fixed_rows::<2>(0).into_owned();
        let plain = kkt_step(&h, &j2, &r, &phi2, None).unwrap();
        let min_norm = kkt_step_min_norm(&h, &j2, &r, &phi2, None).unwrap();
        close(min_norm.0.as_slice(), plain.0.as_slice(), 1e-13);
        close(min_norm.1.as_slice(), plain.1.as_slice(), 1e-13);
    }
    // More rows than joints (k = 3 > n = 2, rank 2): δq from the rows, δλ of minimum norm.
    let h = SMatrix::<f64, 2, 2>::new(2.0, 0.5, 0.5, 1.0);
    let j = SMatrix::<f64, 3, 2>::new(1.0, 0.0, 0.0, 1.0, 1.0, 1.0);
    let r = SVector::from([0.3, -0.4]);
    let phi = j * SVector::from([0.1, 0.2]);
    let (dq, dl) = kkt_step_min_norm(&h, &j, &r, &phi, None).unwrap();
    let (m, rhs) = dense_kkt(&h, &j, &r, &phi);
    let x = m.pseudo_inverse(1e-10).unwrap() * rhs;
    close(dq.as_slice(), &[-0.1, -0.2], 1e-14);
    close(dl.as_slice(), &x.as_slice()[2..], 1e-12);
}

#[test]
fn damped_step_solves_the_levenberg_marquardt_system() {
    let mut rng = Rng(3);
    for trial in 0..20 {
        let h = SMatrix::<f64, 4, 4>::from_fn(|_, _| rng.next());
        let mut j = SMatrix::<f64, 3, 4>::from_fn(|_, _| rng.next());
        if trial % 2 == 0 {
            // A redundant pair of identical rows.
            let row = j.row(0).into_owned();
            j.set_row(1, &row);
        }
        let r = SVector::<f64, 4>::from_fn(|_, _| rng.next());
        let phi = SVector::<f64, 3>::from_fn(|_, _| rng.next());
        let mu = 10f64.powi(-(trial % 5));
        let (dq, dl) = damped_kkt_step(&h, &j, &r, &phi, mu).unwrap();
        // Dense: A = [−H, −J_φᵀ; J_φ, 0], (AᵀA + μI) δ = −Aᵀ[r; φ].
        let a = DMatrix::from_fn(7, 7, |p, c| match (p < 4, c < 4) {
            (true, true) => -h[(p, c)],
            (true, false) => -j[(c - 4, p)],
            (false, true) => j[(p - 4, c)],
            (false, false) => 0.0,
        });
        let f = DVector::from_fn(7, |p, _| if p < 4 { r[p] } else { phi[p - 4] });
        let normal = a.transpose() * &a + DMatrix::identity(7, 7) * mu;
        let x = normal.cholesky().unwrap().solve(&(-(a.transpose() * &f)));
        close(dq.as_slice(), &x.as_slice()[..4], 1e-9);
        close(dl.as_slice(), &x.as_slice()[4..], 1e-9);
        // A descent direction of ‖F‖²: (AᵀF)ᵀ δ < 0.
        assert!((a.transpose() * &f).dot(&x) < 0.0);
    }
    // As μ → 0 on a regular system it is the Newton step.
    let h = SMatrix::<f64, 2, 2>::new(3.0, 1.0, 1.0, 2.0);
    let j = SMatrix::<f64, 1, 2>::new(1.0, -1.0);
    let (r, phi) = (SVector::from([0.5, 0.25]), SVector::from([0.1]));
    let newton = kkt_step(&h, &j, &r, &phi, None).unwrap();
    let damped = damped_kkt_step(&h, &j, &r, &phi, 1e-12).unwrap();
    close(damped.0.as_slice(), newton.0.as_slice(), 1e-10);
    close(damped.1.as_slice(), newton.1.as_slice(), 1e-10);
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            damped_kkt_step(&h, &j, &r, &phi, bad),
            Err(SolveError::InvalidOption { .. })
        ));
    }
}

// ---------------------------------------------------------------------------------------------
// 6. Driven torques when some joints carry no torque.
// ---------------------------------------------------------------------------------------------

#[test]
fn free_shoulder_against_a_wall_is_held_by_the_wall_and_the_elbow() {
    // Shoulder torque-free: 0 = g₁ + j₁ λ, so λ = −g₁/j₁, and the elbow gives τ₂ = g₂ + j₂ λ.
    let (arm, q) = wall_arm();
    let w = [Wrench::zero()];
    let sol = driven_torques(&arm, &q, &w, [false, true], &SVector::zeros()).unwrap();
    let (g, j) = arm_by_hand(&q);
    let lambda = -g[0] / j[0];
    assert!(
        (sol.lambda[0] - lambda).abs() < 1e-12,
        "{} vs {lambda}",
        sol.lambda[0]
    );
    assert_eq!(sol.torques[0], 0.0);
    assert!((sol.torques[1] - (g[1] + j[1] * lambda)).abs() < 1e-12);
    assert!(lambda > 0.0, "the wall pushes back: {lambda}");
    // Without a contact nothing holds a free shoulder: the residual is all of g₁.
    let free = Arm2R::<0> { planes: [] };
    match driven_torques(&free, &q, &w, [false, true], &SVector::zeros()).unwrap_err() {
        SolveError::Unbalanceable { residual_norm, .. } => {
            assert!((residual_norm - g[0].abs()).abs() < 1e-12)
        }
        other => panic!("expected Unbalanceable, got {other:?}"),
    }
    // A known passive torque (a spring at the shoulder giving 3 N·m) shifts λ by 3/j₁.
    let sprung = driven_torques(&arm, &q, &w, [false, true], &SVector::from([3.0, 0.0])).unwrap();
    assert!((sprung.lambda[0] - (3.0 - g[0]) / j[0]).abs() < 1e-12);
    assert_eq!(sprung.torques[0], 3.0);
}

// ---------------------------------------------------------------------------------------------
// No heap: a counting global allocator (per thread).
// ---------------------------------------------------------------------------------------------

struct Counting;

thread_local! {
    static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

fn bump() {
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

// SAFETY: every call is forwarded unchanged to `System`; the counter touches no allocator.
unsafe impl std::alloc::GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        bump();
        // SAFETY: the caller's layout and contract.
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
        bump();
        // SAFETY: as for `alloc`.
        unsafe { std::alloc::System.alloc_zeroed(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        // SAFETY: `ptr` came from `System` with this layout.
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: std::alloc::Layout, size: usize) -> *mut u8 {
        bump();
        // SAFETY: as for `dealloc`; `size` is the caller's.
        unsafe { std::alloc::System.realloc(ptr, layout, size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations(mut tick: impl FnMut()) -> usize {
    let before = ALLOCATIONS.with(std::cell::Cell::get);
    for _ in 0..20 {
        tick();
    }
    ALLOCATIONS.with(std::cell::Cell::get) - before
}

#[test]
fn the_new_entry_points_allocate_nothing() {
    use std::hint::black_box;
    let (corner, qc) = corner_arm();
    let w = [Wrench::zero()];
    let tau_c = corner.actuator_torque(&qc, &w, &SVector::from([5.0, 12.0, 3.0]));
    let fb = FourBar::crank_rocker();
    let rough = SVector::from([0.7, 1.2, 1.5]);
    let bead = Bead { m: 0.3, r: 0.25 };
    let (walls, qw) = two_walls();
    let tau_w = walls.actuator_torque(&qw, &w, &SVector::from([30.0, 20.0]));
    let (arm, qa) = wall_arm();
    let h = SMatrix::<f64, 2, 2>::new(3.0, 1.0, 1.0, 2.0);
    let j = SMatrix::<f64, 2, 2>::new(1.0, -1.0, 1.0, -1.0);
    let n = allocations(|| {
        let opts = MultiplierOptions::default();
        let sol = multipliers_least_squares(black_box(&corner), &qc, &tau_c, &w, &opts).unwrap();
        black_box(sol.fit());
        black_box(sol.singular_values().iter().sum::<f64>());
        black_box(sol.internal_forces().fold(0.0, |s, n| s + n.sum()));
        black_box(sol.lambda_with(&[1.5]).unwrap());
        black_box(sol.lambda_with(&[]).unwrap_err());
        black_box(sol.balanced().unwrap());
        let m = admissible_motions(black_box(&fb), &rough, &opts).unwrap();
        black_box(m.iter().fold(0.0, |s, z| s + z.sum()));
        let p = project_holding(
            black_box(&fb),
            &rough,
            [true, false, false],
            &ProjectionOptions::default(),
        );
        black_box(p.unwrap());
        let eq = equilibrium(
            black_box(&bead),
            &Vector2::zeros(),
            &[],
            &Vector2::new(0.04, -0.275),
            &Vector1::zeros(),
            &EquilibriumOptions::default(),
        );
        black_box(eq.unwrap().stability.unwrap().eigenvalues().len());
        let eq = equilibrium(
            black_box(&walls),
            &tau_w,
            &w,
            &(qw + SVector::from([0.05, -0.04])),
            &SVector::zeros(),
            &EquilibriumOptions::default(),
        );
        black_box(eq.unwrap());
        let r = SVector::from([0.5, 0.25]);
        let phi = SVector::from([0.1, 0.1]);
        black_box(kkt_step_min_norm(&h, black_box(&j), &r, &phi, None).unwrap());
        black_box(damped_kkt_step(&h, black_box(&j), &r, &phi, 1e-3).unwrap());
        let d = driven_torques(black_box(&arm), &qa, &w, [false, true], &SVector::zeros());
        black_box(d.unwrap());
    });
    assert_eq!(n, 0);
    assert!(allocations(|| drop(black_box(vec![1u8; 8]))) > 0);
}
