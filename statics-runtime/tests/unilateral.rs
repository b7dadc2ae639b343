//! Unilateral contacts: violation flags and the max-margin internal force (LP).

#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use statics_runtime::solve::{
    check_unilateral, feasible_internal_force, multipliers, svd, MultiplierSolution, SolveError,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use support::*;

/// Brute-force optimum of `max t s.t. λ₀ᵢ + (Nη)ᵢ ≥ t (rows i), |ηⱼ| ≤ B`, by enumerating every
/// vertex (every choice of m + 1 active constraints) of the polyhedron in (η, t).
fn brute_force_margin<const K: usize>(
    l0: &SVector<f64, K>,
    n: &SMatrix<f64, K, K>,
    m: usize,
    rows: &[bool; K],
    bound: f64,
) -> f64 {
    // Constraints a·x ≤ b with x = (η, t).
    let mut cons: Vec<(DVector<f64>, f64)> = Vec::new();
    for i in (0..K).filter(|&i| rows[i]) {
        let mut a = DVector::zeros(m + 1);
        for j in 0..m {
            a[j] = -n[(i, j)];
        }
        a[m] = 1.0;
        cons.push((a, l0[i]));
    }
    for j in 0..m {
        for s in [1.0, -1.0] {
            let mut a = DVector::zeros(m + 1);
            a[j] = s;
            cons.push((a, bound));
        }
    }
    let c = cons.len();
    let mut best = f64::NEG_INFINITY;
    for mask in 0u32..(1 << c) {
        if mask.count_ones() as usize != m + 1 {
            continue;
        }
        let active: Vec<usize> = (0..c).filter(|&i| mask & (1 << i) != 0).collect();
        let a = DMatrix::from_fn(m + 1, m + 1, |r, k| cons[active[r]].0[k]);
        let b = DVector::from_fn(m + 1, |r, _| cons[active[r]].1);
        let Some(x) = a.lu().solve(&b) else { continue };
        if cons.iter().all(|(a, b)| a.dot(&x) <= b + 1e-9) {
            best = best.max(x[m]);
        }
    }
    best
}

#[test]
fn violated_rows_are_flagged() {
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([-5.0, 1.0, 1.0]));
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    let flags = check_unilateral(&sol);
    for (i, &flag) in flags.iter().enumerate() {
        assert_eq!(flag, sol.lambda[i] < 0.0);
    }
    assert!(flags.iter().any(|&f| f));
}

#[test]
fn corner_internal_force_restores_pushing_contacts() {
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([5.0, 12.0, 3.0]));
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    let bound = 100.0;
    let f = feasible_internal_force(&sol, bound).unwrap();
    assert!(f.margin >= 0.0);
    assert!(check_unilateral(&MultiplierSolution {
        lambda: f.lambda,
        ..sol
    })
    .iter()
    .all(|&v| !v));
    // Still balanced, and optimal.
    assert!((arm.actuator_torque(&q, &w, &f.lambda) - tau).amax() < 1e-11);
    let reference = brute_force_margin(&sol.lambda, &sol.nullspace, 1, &sol.unilateral, bound);
    assert!(
        (f.margin - reference).abs() < 1e-9,
        "{} vs {reference}",
        f.margin
    );
}

#[test]
fn corner_pull_that_no_internal_force_can_fix_is_infeasible() {
    let (arm, q) = corner_arm();
    let w = [Wrench::zero()];
    let tau = arm.actuator_torque(&q, &w, &SVector::from([-5.0, 1.0, 1.0]));
    let sol = multipliers(&arm, &q, &tau, &w).unwrap();
    match feasible_internal_force(&sol, 100.0) {
        Err(SolveError::Infeasible { best_margin, bound }) => {
            // Internal force ∝ (1, 1, −√2)/2: rows 1 and 3 meet at −5 + η/2 = 1 − η/√2.
            let eta = 6.0 / (0.5 + 0.5_f64.sqrt());
            assert!(
                (best_margin - (-5.0 + eta / 2.0)).abs() < 1e-9,
                "{best_margin}"
            );
            assert_eq!(bound, 100.0);
        }
        other => panic!("expected Infeasible, got {other:?}"),
    }
}

#[test]
fn lp_matches_vertex_enumeration_on_random_problems() {
    let mut rng = Rng(42);
    for trial in 0..60 {
        let m = 1 + trial % 4;
        let a = SMatrix::<f64, 4, 4>::from_fn(|_, _| rng.next());
        let v = svd(&a).unwrap().v;
        let mut n = SMatrix::<f64, 4, 4>::zeros();
        for j in 0..m {
            n.set_column(j, &v.column(j));
        }
        let l0 = SVector::<f64, 4>::from_fn(|_, _| 5.0 * rng.next());
        let rows = [true, trial % 3 != 0, true, trial % 5 != 0];
        let bound = 0.5 + 3.0 * rng.next().abs();
        let sol = MultiplierSolution::<2, 4> {
            lambda: l0,
            rank: 4 - m,
            rank_tolerance: 0.0,
            singular_values: SVector::zeros(),
            rhs: SVector::zeros(),
            residual: SVector::zeros(),
            residual_norm: 0.0,
            balance_tolerance: 0.0,
            nullspace: n,
            nullity: m,
            unilateral: rows,
        };
        let reference = brute_force_margin(&l0, &n, m, &rows, bound);
        match feasible_internal_force(&sol, bound) {
            Ok(f) => {
                assert!(
                    (f.margin - reference).abs() < 1e-9,
                    "trial {trial}: {} vs {reference}",
                    f.margin
                );
                assert!(f.eta.iter().all(|e| e.abs() <= bound + 1e-12));
            }
            Err(SolveError::Infeasible { best_margin, .. }) => {
                assert!(reference < 0.0);
                assert!((best_margin - reference).abs() < 1e-9, "trial {trial}");
            }
            Err(e) => panic!("trial {trial}: {e}"),
        }
    }
}

#[test]
fn nullity_zero_and_invalid_bound() {
    let fb = FourBar::crank_rocker();
    let q = SVector::from([0.9, 1.1, 2.3]);
    let w = [Wrench::zero()];
    let tau = fb.actuator_torque(&q, &w, &SVector::from([2.0, -3.0]));
    let sol = multipliers(&fb, &q, &tau, &w).unwrap();
    // No unilateral rows: always feasible, margin +∞, η = 0.
    let f = feasible_internal_force(&sol, 1.0).unwrap();
    assert_eq!(f.margin, f64::INFINITY);
    assert_eq!(f.eta, SVector::<f64, 2>::zeros());
    assert!(matches!(
        feasible_internal_force(&sol, 0.0),
        Err(SolveError::InvalidOption { .. })
    ));
    assert!(matches!(
        feasible_internal_force(&sol, f64::NAN),
        Err(SolveError::InvalidOption { .. })
    ));
}
