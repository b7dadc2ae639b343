//! Counterbalance design: least-squares spring parameters against closed forms, dense
//! least squares and a grid search.

use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector1, Vector2};
use statics_runtime::balance::{
    balance_linear, balance_nonlinear, BalanceError, Convergence, LinearBalanceOptions,
    NonlinearBalanceOptions,
};
use std::cell::Cell;
use std::f64::consts::PI;

const G: f64 = 9.81;
/// Pendulum mass (kg) and distance of its mass from the pivot (m).
const M: f64 = 2.0;
const L: f64 = 0.5;

/// `n` poses evenly spaced on `[lo, hi]` (both ends included).
fn poses(lo: f64, hi: f64, n: usize) -> Vec<Vector1<f64>> {
    (0..n)
        .map(|i| Vector1::new(lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect()
}

/// Gravity torque of the pendulum, `q` from upright: `V = m g l cos q`, `τ = −m g l sin q`.
fn gravity(q: f64) -> f64 {
    -M * G * L * q.sin()
}

/// Torque of a zero-length spring of stiffness `k` from `A = (0, a)` (above the pivot) to
/// `B = b (sin q, cos q)` on the link, from the geometry: `V = ½ k ‖B − A‖²`,
/// `τ = k (B − A) · ∂B/∂q`.
fn zero_length_spring(k: f64, a: f64, b: f64, q: f64) -> f64 {
    let bp = Vector2::new(b * q.sin(), b * q.cos());
    let db = Vector2::new(b * q.cos(), -b * q.sin());
    k * (bp - Vector2::new(0.0, a)).dot(&db)
}

fn rel(x: f64, y: f64) -> f64 {
    (x - y).abs() / y.abs().max(1e-300)
}

// ---------------------------------------------------------------------------------------------
// (a) zero-length spring: perfect balance k = m g l / (a b)

#[test]
fn zero_length_spring_balances_exactly() {
    let (a, b) = (0.4, 0.25);
    let qs = poses(-PI, PI, 50);
    let torque = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        Vector1::new(gravity(q[0]) + zero_length_spring(th[0], a, b, q[0]))
    };
    let r = balance_linear(&qs, torque, &LinearBalanceOptions::default()).unwrap();
    let k = M * G * L / (a * b);
    let err = rel(r.theta[0], k);
    eprintln!(
        "zero-length: k = {} (exact {k}), rel err {err:e}, rms {:e} -> {:e} (ratio {:e}), max {:e} -> {:e}, cond {}",
        r.theta[0], r.rms_before, r.rms_after, r.reduction, r.max_before, r.max_after, r.condition_number
    );
    assert!(err <= 1e-12);
    assert!(r.rms_after <= 1e-12 * r.rms_before);
    assert!(r.reduction <= 1e-12);
    assert_eq!((r.rank, r.minimum_norm), (1, false));
    assert_eq!(r.condition_number, 1.0);
    assert_eq!(r.evaluations, 50 * 5);
    // Before: RMS of m g l sin q over the poses.
    let rms0 = (qs.iter().map(|q| gravity(q[0]).powi(2)).sum::<f64>() / 50.0).sqrt();
    assert!(rel(r.rms_before, rms0) < 1e-14);
}

// ---------------------------------------------------------------------------------------------
// (b) joint spring over a small range: (k, k q0) against a closed form and dense least squares

fn joint_spring(th: &SVector<f64, 2>, q: &Vector1<f64>) -> Vector1<f64> {
    Vector1::new(gravity(q[0]) + th[0] * q[0] - th[1])
}

#[test]
fn joint_spring_matches_closed_form_and_dense_least_squares() {
    let qs = poses(0.3, 0.5, 21);
    let r = balance_linear(&qs, joint_spring, &LinearBalanceOptions::default()).unwrap();

    // Closed form: k q − k q0 fits y = m g l sin q by linear regression on q.
    let n = qs.len() as f64;
    let qbar = qs.iter().map(|q| q[0]).sum::<f64>() / n;
    let y = |q: f64| M * G * L * q.sin();
    let ybar = qs.iter().map(|q| y(q[0])).sum::<f64>() / n;
    let sxy: f64 = qs.iter().map(|q| (q[0] - qbar) * (y(q[0]) - ybar)).sum();
    let sxx: f64 = qs.iter().map(|q| (q[0] - qbar).powi(2)).sum();
    let k = sxy / sxx;
    let kq0 = k * qbar - ybar;

    // Dense least squares through nalgebra's SVD.
    let a = DMatrix::from_fn(qs.len(), 2, |i, j| if j == 0 { qs[i][0] } else { -1.0 });
    let rhs = DVector::from_fn(qs.len(), |i, _| y(qs[i][0]));
    let dense = a.clone().svd(true, true).solve(&rhs, 1e-14).unwrap();

    eprintln!(
        "joint spring: theta = ({}, {}), closed form ({k}, {kq0}), dense ({}, {}), cond {:.3e}, rms {:e} -> {:e} (ratio {:e})",
        r.theta[0], r.theta[1], dense[0], dense[1], r.condition_number, r.rms_before, r.rms_after, r.reduction
    );
    assert_eq!((r.rank, r.minimum_norm), (2, false));
    assert!(rel(r.theta[0], k) < 1e-11 && rel(r.theta[1], kq0) < 1e-11);
    assert!(rel(r.theta[0], dense[0]) < 1e-11 && rel(r.theta[1], dense[1]) < 1e-11);
    // The RMS after is the regression residual.
    let res = (&a * &dense - &rhs).norm() / n.sqrt();
    assert!(rel(r.rms_after, res) < 1e-6);
    // The singular values are those of the stacked matrix.
    let sv = a.singular_values();
    assert!(rel(r.singular_values[0], sv[0]) < 1e-13 && rel(r.singular_values[1], sv[1]) < 1e-12);
    assert!(rel(r.condition_number, sv[0] / sv[1]) < 1e-12);
}

#[test]
fn probe_scales_and_uniform_weights_do_not_change_a_full_rank_solution() {
    let qs = poses(0.3, 0.5, 21);
    let base = balance_linear(&qs, joint_spring, &LinearBalanceOptions::default()).unwrap();
    let options = LinearBalanceOptions {
        weights: Vector1::new(3.0),
        probe_scales: SVector::<f64, 2>::new(10.0, 4.0),
        ..LinearBalanceOptions::default()
    };
    let r = balance_linear(&qs, joint_spring, &options).unwrap();
    assert!(rel(r.theta[0], base.theta[0]) < 1e-12 && rel(r.theta[1], base.theta[1]) < 1e-12);
    assert!(rel(r.rms_after, 3.0 * base.rms_after) < 1e-6);
    assert!(rel(r.reduction, base.reduction) < 1e-6);
}

/// Two independent pendulums (joint 0 with the spring of (a), joint 1 with a joint spring);
/// each parameter acts on one joint only.
fn two_pendulums(th: &SVector<f64, 2>, q: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(
        gravity(q[0]) + zero_length_spring(th[0], 0.4, 0.25, q[0]),
        0.5 * gravity(q[1]) + th[1] * q[1],
    )
}

#[test]
fn a_zero_weight_leaves_a_joint_out() {
    let qs: Vec<Vector2<f64>> = (0..20)
        .map(|i| Vector2::new(-1.0 + 0.1 * i as f64, 0.2 + 0.01 * i as f64))
        .collect();
    let both = balance_linear(&qs, two_pendulums, &LinearBalanceOptions::default()).unwrap();
    assert_eq!(both.rank, 2);
    let only0 = LinearBalanceOptions {
        weights: Vector2::new(1.0, 0.0),
        ..LinearBalanceOptions::default()
    };
    let r = balance_linear(&qs, two_pendulums, &only0).unwrap();
    // θ1 acts on joint 1 only, which is left out: rank 1, θ1 = 0 (minimum norm).
    assert_eq!((r.rank, r.minimum_norm), (1, true));
    assert!(rel(r.theta[0], M * G * L / 0.1) < 1e-12);
    assert_eq!(r.theta[1], 0.0);
    assert!(r.rms_after < 1e-12 * r.rms_before);
    // The statistics count joint 0 only.
    let rms0 = (qs.iter().map(|q| gravity(q[0]).powi(2)).sum::<f64>() / 20.0).sqrt();
    assert!(rel(r.rms_before, rms0) < 1e-14);
    // Weighting joint 1 up changes neither parameter (they are decoupled).
    let heavy = LinearBalanceOptions {
        weights: Vector2::new(1.0, 100.0),
        ..LinearBalanceOptions::default()
    };
    let h = balance_linear(&qs, two_pendulums, &heavy).unwrap();
    assert!(rel(h.theta[0], both.theta[0]) < 1e-12 && rel(h.theta[1], both.theta[1]) < 1e-10);
}

// ---------------------------------------------------------------------------------------------
// (c) rank deficiency: two parameters that only act through their sum

fn summed(th: &SVector<f64, 2>, q: &Vector1<f64>) -> Vector1<f64> {
    Vector1::new(gravity(q[0]) + zero_length_spring(th[0] + th[1], 0.4, 0.25, q[0]))
}

#[test]
fn identical_parameters_give_rank_one_and_the_minimum_norm_solution() {
    let qs = poses(-PI, PI, 50);
    let k = M * G * L / 0.1;
    let r = balance_linear(&qs, summed, &LinearBalanceOptions::default()).unwrap();
    eprintln!(
        "rank deficient: theta = {:?}, sv = {:?}, tol {:e}, cond {:e}",
        r.theta.as_slice(),
        r.singular_values.as_slice(),
        r.rank_tolerance,
        r.condition_number
    );
    assert_eq!((r.rank, r.minimum_norm), (1, true));
    assert!(rel(r.theta[0], k / 2.0) < 1e-12 && rel(r.theta[1], k / 2.0) < 1e-12);
    assert!(r.rms_after < 1e-12 * r.rms_before);
    assert!(r.singular_values[1] <= r.rank_tolerance);
    assert!(r.condition_number > 1e12);
    // The unidentifiable combination is θ0 − θ1.
    let d = r.directions.column(1);
    assert!((d[0] + d[1]).abs() < 1e-12 && (d[0].abs() - 0.5f64.sqrt()).abs() < 1e-12);

    // Minimum norm in the scaled parameters θⱼ/sⱼ: with s = (1, 2), u0 + 2 u1 = k → u = k (1, 2)/5,
    // θ = (k/5, 4k/5).
    let scaled = LinearBalanceOptions {
        probe_scales: SVector::<f64, 2>::new(1.0, 2.0),
        ..LinearBalanceOptions::default()
    };
    let r = balance_linear(&qs, summed, &scaled).unwrap();
    assert_eq!(r.rank, 1);
    assert!(rel(r.theta[0], k / 5.0) < 1e-12 && rel(r.theta[1], 4.0 * k / 5.0) < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// (d) non-affine closures

#[test]
fn a_non_affine_closure_is_rejected() {
    let qs = poses(-PI, PI, 50);
    // θ0 = √k: quadratic.
    let squared = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        Vector1::new(gravity(q[0]) + zero_length_spring(th[0] * th[0], 0.4, 0.25, q[0]))
    };
    let e = balance_linear(&qs, squared, &LinearBalanceOptions::default()).unwrap_err();
    eprintln!("squared: {e:?}");
    let BalanceError::NotAffine { pose, deviation } = e else {
        panic!("{e:?}")
    };
    assert_eq!(pose, 0);
    assert!(deviation > 0.1);

    // (k, q0) instead of (k, k q0): bilinear.
    let bilinear = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
        Vector1::new(gravity(q[0]) + th[0] * (q[0] - th[1]))
    };
    let e = balance_linear(
        &poses(0.3, 0.5, 21),
        bilinear,
        &LinearBalanceOptions::default(),
    )
    .unwrap_err();
    eprintln!("bilinear: {e:?}");
    assert!(matches!(e, BalanceError::NotAffine { pose: 0, .. }));

    // A slight nonlinearity passes a loose tolerance and fails the default one.
    let slight = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let k = th[0] * (1.0 + 1e-6 * th[0]);
        Vector1::new(gravity(q[0]) + zero_length_spring(k, 0.4, 0.25, q[0]))
    };
    let e = balance_linear(&qs, slight, &LinearBalanceOptions::default()).unwrap_err();
    assert!(matches!(e, BalanceError::NotAffine { .. }), "{e:?}");
    let loose = LinearBalanceOptions {
        affinity_tolerance: 1e-2,
        ..LinearBalanceOptions::default()
    };
    let r = balance_linear(&qs, slight, &loose).unwrap();
    eprintln!(
        "slight nonlinearity: affinity deviation {:e}",
        r.affinity_deviation
    );
    assert!(r.affinity_deviation > 1e-8 && r.affinity_deviation <= 1e-2);
}

#[test]
fn an_affine_closure_passes_the_check_with_rounding_level_deviation() {
    let r = balance_linear(
        &poses(0.3, 0.5, 21),
        joint_spring,
        &LinearBalanceOptions::default(),
    )
    .unwrap();
    eprintln!("affine: affinity deviation {:e}", r.affinity_deviation);
    assert!(r.affinity_deviation < 1e-14);
}

#[test]
fn evaluations_are_counted() {
    let calls = Cell::new(0usize);
    let torque = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
        calls.set(calls.get() + 1);
        joint_spring(th, q)
    };
    let r = balance_linear(
        &poses(0.3, 0.5, 21),
        torque,
        &LinearBalanceOptions::default(),
    )
    .unwrap();
    assert_eq!(r.evaluations, 21 * 8);
    assert_eq!(calls.get(), r.evaluations);
}

// ---------------------------------------------------------------------------------------------
// (e) nonlinear: anchor height, and a product of two parameters

const K: f64 = 400.0;

#[test]
fn nonlinear_finds_the_anchor_height_from_a_wrong_start() {
    let b = 0.2;
    let residual = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let tau = gravity(q[0]) + zero_length_spring(K, th[0], b, q[0]);
        (
            Vector1::new(tau),
            SMatrix::<f64, 1, 1>::new(K * b * q[0].sin()),
        )
    };
    let a = M * G * L / (K * b);
    for start in [0.01, 1.0, -3.0] {
        let r = balance_nonlinear(
            &poses(-PI, PI, 50),
            &SVector::<f64, 1>::new(start),
            residual,
            &NonlinearBalanceOptions::default(),
        )
        .unwrap();
        eprintln!(
            "anchor from {start}: a = {} (exact {a}), rel err {:e}, {} iterations, {} evaluations, rms {:e} -> {:e}, gradient {:e}, {:?}",
            r.theta[0], rel(r.theta[0], a), r.iterations, r.evaluations, r.initial_rms, r.final_rms, r.gradient_norm, r.convergence
        );
        assert!(rel(r.theta[0], a) < 1e-10);
        assert!(r.final_rms < 1e-12 * r.initial_rms);
        assert_eq!(r.rank, 1);
        // Balanced exactly: the residual reaches its rounding floor and the step test ends it.
        assert_eq!(r.convergence, Convergence::Step);
    }
}

#[test]
fn nonlinear_stops_at_once_on_a_balanced_start() {
    let residual = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        (
            Vector1::new((th[0] - 1.0) * q[0]),
            SMatrix::<f64, 1, 1>::new(q[0]),
        )
    };
    let r = balance_nonlinear(
        &poses(-1.0, 1.0, 5),
        &SVector::<f64, 1>::new(1.0),
        residual,
        &NonlinearBalanceOptions::default(),
    )
    .unwrap();
    assert_eq!(r.convergence, Convergence::ZeroResidual);
    assert_eq!((r.iterations, r.evaluations), (0, 5));
    assert_eq!(
        (r.initial_rms, r.final_rms, r.gradient_norm),
        (0.0, 0.0, 0.0)
    );
}

#[test]
fn nonlinear_with_only_the_product_identifiable_reports_rank_one() {
    let residual = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
        let (a, b, s) = (th[0], th[1], q[0].sin());
        let tau = gravity(q[0]) + zero_length_spring(K, a, b, q[0]);
        (
            Vector1::new(tau),
            SMatrix::<f64, 1, 2>::new(K * b * s, K * a * s),
        )
    };
    let start = SVector::<f64, 2>::new(0.1, 0.3);
    let r = balance_nonlinear(
        &poses(-PI, PI, 50),
        &start,
        residual,
        &NonlinearBalanceOptions::default(),
    )
    .unwrap();
    let ab = M * G * L / K;
    eprintln!(
        "product: (a, b) = ({}, {}), ab rel err {:e}, rank {}, sv {:?}, cond {:e}, {} iterations, {:?}",
        r.theta[0], r.theta[1], rel(r.theta[0] * r.theta[1], ab), r.rank,
        r.singular_values.as_slice(), r.condition_number, r.iterations, r.convergence
    );
    assert!(rel(r.theta[0] * r.theta[1], ab) < 1e-10);
    assert_eq!(r.rank, 1);
    assert!(r.final_rms < 1e-12 * r.initial_rms);
    // The unseen direction is tangent to the hyperbola a b = const: orthogonal to (b, a).
    let d = r.directions.column(1);
    let n = Vector2::new(r.theta[1], r.theta[0]).normalize();
    assert!((d[0] * n[0] + d[1] * n[1]).abs() < 1e-8);
    // The steps stayed near the start (they only move along the gradient of a b).
    assert!((r.theta - start).norm() < 1.0);
}

#[test]
fn nonlinear_agrees_with_linear_on_an_affine_problem() {
    let qs = poses(0.3, 0.5, 21);
    let lin = balance_linear(&qs, joint_spring, &LinearBalanceOptions::default()).unwrap();
    let residual = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
        (joint_spring(th, q), SMatrix::<f64, 1, 2>::new(q[0], -1.0))
    };
    let r = balance_nonlinear(
        &qs,
        &SVector::<f64, 2>::new(5.0, -5.0),
        residual,
        &NonlinearBalanceOptions::default(),
    )
    .unwrap();
    eprintln!(
        "affine via LM: theta {:?} vs {:?}, {} iterations, {:?}, cosine {:e}",
        r.theta.as_slice(),
        lin.theta.as_slice(),
        r.iterations,
        r.convergence,
        r.gradient_cosine
    );
    assert!(rel(r.theta[0], lin.theta[0]) < 1e-9 && rel(r.theta[1], lin.theta[1]) < 1e-9);
    assert!(rel(r.final_rms, lin.rms_after) < 1e-9);
}

// ---------------------------------------------------------------------------------------------
// (f) nonlinear against a grid search: a spring of rest length L0 whose anchor height is unknown

const B: f64 = 0.6;
const L0: f64 = 0.3;
const KF: f64 = 150.0;

/// Torque and `∂τ/∂a` of the pendulum with a spring of rest length `L0` from `(0, a)` to
/// `B (sin q, cos q)`: `V = ½ k (d − L0)²`, `d² = a² + b² − 2ab cos q`,
/// `τ = k a b sin q (1 − L0/d)`.
fn rest_length(a: f64, q: f64) -> (f64, f64) {
    let (s, c) = q.sin_cos();
    let d = (a * a + B * B - 2.0 * a * B * c).sqrt();
    let tau = gravity(q) + KF * a * B * s * (1.0 - L0 / d);
    let dd = (a - B * c) / d;
    let dtau = KF * B * s * (1.0 - L0 / d) + KF * a * B * s * L0 * dd / (d * d);
    (tau, dtau)
}

fn objective(qs: &[Vector1<f64>], a: f64) -> f64 {
    0.5 * qs
        .iter()
        .map(|q| rest_length(a, q[0]).0.powi(2))
        .sum::<f64>()
}

/// Minimum of `objective` on a grid over `[lo, hi]`, refined around the best node until the
/// spacing is `1e-9`. (Near the minimum `F` changes by less than its rounding over
/// `|Δa| ≈ √(2 ε F / F'')`, so a grid cannot locate it more finely than that.)
fn grid_minimum(qs: &[Vector1<f64>], lo: f64, hi: f64) -> f64 {
    let (mut lo, mut hi) = (lo, hi);
    let n = 1000;
    let mut best = (lo, f64::INFINITY);
    while (hi - lo) / n as f64 > 1e-9 {
        let h = (hi - lo) / n as f64;
        for i in 0..=n {
            let a = lo + h * i as f64;
            let f = objective(qs, a);
            if f < best.1 {
                best = (a, f);
            }
        }
        (lo, hi) = (best.0 - 5.0 * h, best.0 + 5.0 * h);
    }
    best.0
}

/// `F'(a) = Σ τ ∂τ/∂a`.
fn slope(qs: &[Vector1<f64>], a: f64) -> f64 {
    qs.iter()
        .map(|q| {
            let (t, d) = rest_length(a, q[0]);
            t * d
        })
        .sum()
}

#[test]
fn nonlinear_matches_a_grid_search_minimum() {
    let qs = poses(-2.0, 2.0, 40);
    // The hand-written ∂τ/∂a against central differences.
    for a in [0.1, 0.2131, 0.5, 1.3] {
        for q in &qs {
            let h = 1e-6;
            let fd = (rest_length(a + h, q[0]).0 - rest_length(a - h, q[0]).0) / (2.0 * h);
            assert!((fd - rest_length(a, q[0]).1).abs() < 1e-6 * (1.0 + fd.abs()));
        }
    }
    let residual = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let (tau, dtau) = rest_length(th[0], q[0]);
        (Vector1::new(tau), SMatrix::<f64, 1, 1>::new(dtau))
    };
    let a_grid = grid_minimum(&qs, 0.02, 2.0);
    assert!(a_grid > 0.03 && a_grid < 1.99, "interior minimum");
    // The stationary point, by bisection of F' on a bracket around the grid minimum.
    let (mut lo, mut hi) = (a_grid - 1e-3, a_grid + 1e-3);
    assert!(slope(&qs, lo) < 0.0 && slope(&qs, hi) > 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if slope(&qs, mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a_root = 0.5 * (lo + hi);
    let r = balance_nonlinear(
        &qs,
        &SVector::<f64, 1>::new(1.5),
        residual,
        &NonlinearBalanceOptions::default(),
    )
    .unwrap();
    let a = r.theta[0];
    eprintln!(
        "grid: a = {a_grid}, F' root {a_root}, LM a = {a} (vs grid {:e}, vs root {:e}), F {:e} vs grid {:e}, rms {:e} -> {:e}, {} iterations, {} evaluations, cosine {:e}, {:?}",
        a - a_grid, a - a_root, objective(&qs, a), objective(&qs, a_grid),
        r.initial_rms, r.final_rms, r.iterations, r.evaluations, r.gradient_cosine, r.convergence
    );
    assert!((a - a_grid).abs() < 1e-7);
    assert!(objective(&qs, a) <= objective(&qs, a_grid) * (1.0 + 1e-14));
    assert!(rel(a, a_root) < 1e-9);
    // A non-trivial optimum: the spring cannot balance the pendulum exactly.
    assert!(r.final_rms > 1e-2 * r.initial_rms && r.final_rms < 0.1 * r.initial_rms);
}

// ---------------------------------------------------------------------------------------------
// (g) errors

#[test]
fn errors_of_the_linear_design() {
    let opts = LinearBalanceOptions::<1, 2>::default();
    assert_eq!(
        balance_linear(&[], joint_spring, &opts).unwrap_err(),
        BalanceError::NoPoses
    );
    let mut qs = poses(0.3, 0.5, 5);
    qs[2][0] = f64::NAN;
    assert_eq!(
        balance_linear(&qs, joint_spring, &opts).unwrap_err(),
        BalanceError::NonFinitePose { pose: 2 }
    );
    let qs = poses(0.3, 0.5, 5);
    let bad_at_3 = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
        let t = joint_spring(th, q);
        if (q[0] - qs[3][0]).abs() < 1e-12 {
            t * f64::NAN
        } else {
            t
        }
    };
    assert!(matches!(
        balance_linear(&qs, bad_at_3, &opts).unwrap_err(),
        BalanceError::NonFiniteEvaluation { pose: 3, .. }
    ));
    // Non-finite only at a probe.
    let bad_probe = |th: &SVector<f64, 2>, q: &Vector1<f64>| {
        if th[1] != 0.0 {
            Vector1::new(f64::INFINITY)
        } else {
            joint_spring(th, q)
        }
    };
    assert!(matches!(
        balance_linear(&qs, bad_probe, &opts).unwrap_err(),
        BalanceError::NonFiniteEvaluation { pose: 0, what } if what.contains("probe")
    ));
    // No sensitivity: the parameters do nothing.
    let inert = |_: &SVector<f64, 2>, q: &Vector1<f64>| Vector1::new(gravity(q[0]));
    assert!(matches!(
        balance_linear(&qs, inert, &opts).unwrap_err(),
        BalanceError::NoSensitivity { largest_singular_value, .. } if largest_singular_value == 0.0
    ));
    // Invalid options.
    let invalid = [
        LinearBalanceOptions {
            weights: Vector1::new(-1.0),
            ..opts
        },
        LinearBalanceOptions {
            weights: Vector1::new(0.0),
            ..opts
        },
        LinearBalanceOptions {
            weights: Vector1::new(f64::NAN),
            ..opts
        },
        LinearBalanceOptions {
            probe_scales: SVector::<f64, 2>::new(1.0, 0.0),
            ..opts
        },
        LinearBalanceOptions {
            probe_scales: SVector::<f64, 2>::new(f64::INFINITY, 1.0),
            ..opts
        },
        LinearBalanceOptions {
            rank_tolerance: Some(-1.0),
            ..opts
        },
        LinearBalanceOptions {
            affinity_tolerance: f64::NAN,
            ..opts
        },
    ];
    for o in invalid {
        let e = balance_linear(&qs, joint_spring, &o).unwrap_err();
        assert!(
            matches!(e, BalanceError::InvalidOption { .. }),
            "{o:?}: {e:?}"
        );
        assert_eq!(o.validate().unwrap_err(), e);
    }
    assert!(opts.validate().is_ok());
}

#[test]
fn errors_of_the_nonlinear_design() {
    let residual = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let (tau, dtau) = rest_length(th[0], q[0]);
        (Vector1::new(tau), SMatrix::<f64, 1, 1>::new(dtau))
    };
    let opts = NonlinearBalanceOptions::<1, 1>::default();
    let qs = poses(-2.0, 2.0, 40);
    let start = SVector::<f64, 1>::new(2.5);
    assert_eq!(
        balance_nonlinear(&[], &start, residual, &opts).unwrap_err(),
        BalanceError::NoPoses
    );
    assert_eq!(
        balance_nonlinear(&qs, &SVector::<f64, 1>::new(f64::NAN), residual, &opts).unwrap_err(),
        BalanceError::NonFiniteInput { what: "theta0" }
    );
    // Non-finite Jacobian at the start.
    let bad_jac = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let (t, _) = residual(th, q);
        (t, SMatrix::<f64, 1, 1>::new(f64::NAN))
    };
    assert_eq!(
        balance_nonlinear(&qs, &start, bad_jac, &opts).unwrap_err(),
        BalanceError::NonFiniteEvaluation {
            pose: 0,
            what: "jacobian"
        }
    );
    // Non-finite torque at the start (a = B puts the anchor on the link point at q = 0).
    let at_zero = poses(-1.0, 1.0, 3);
    assert!(matches!(
        balance_nonlinear(&at_zero, &SVector::<f64, 1>::new(B), residual, &opts).unwrap_err(),
        BalanceError::NonFiniteEvaluation {
            pose: 1,
            what: "torque"
        }
    ));
    // The budget runs out.
    let short = NonlinearBalanceOptions {
        max_iterations: 1,
        ..opts
    };
    let e = balance_nonlinear(&qs, &start, residual, &short).unwrap_err();
    eprintln!("budget: {e:?}");
    assert!(matches!(
        e,
        BalanceError::NotConverged { iterations: 1, .. }
    ));
    // A wrong Jacobian (its sign flipped) stalls.
    let wrong = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let (t, j) = residual(th, q);
        (t, -j)
    };
    let e = balance_nonlinear(&qs, &start, wrong, &opts).unwrap_err();
    eprintln!("wrong jacobian: {e:?}");
    assert!(matches!(e, BalanceError::Stalled { iterations: 0, .. }));
    // No sensitivity at the start.
    let inert = |_: &SVector<f64, 1>, q: &Vector1<f64>| {
        (Vector1::new(gravity(q[0])), SMatrix::<f64, 1, 1>::zeros())
    };
    assert!(matches!(
        balance_nonlinear(&qs, &start, inert, &opts).unwrap_err(),
        BalanceError::NoSensitivity { .. }
    ));
    // Invalid options.
    let invalid = [
        NonlinearBalanceOptions {
            max_iterations: 0,
            ..opts
        },
        NonlinearBalanceOptions {
            scales: SVector::<f64, 1>::new(0.0),
            ..opts
        },
        NonlinearBalanceOptions {
            scales: SVector::<f64, 1>::new(-1.0),
            ..opts
        },
        NonlinearBalanceOptions {
            weights: Vector1::new(0.0),
            ..opts
        },
        NonlinearBalanceOptions {
            initial_damping: 0.0,
            ..opts
        },
        NonlinearBalanceOptions {
            gradient_tolerance: -1.0,
            ..opts
        },
        NonlinearBalanceOptions {
            step_tolerance: f64::INFINITY,
            ..opts
        },
        NonlinearBalanceOptions {
            rank_tolerance: Some(f64::NAN),
            ..opts
        },
    ];
    for o in invalid {
        let e = balance_nonlinear(&qs, &start, residual, &o).unwrap_err();
        assert!(
            matches!(e, BalanceError::InvalidOption { .. }),
            "{o:?}: {e:?}"
        );
    }
}

#[test]
fn nonlinear_trial_points_that_evaluate_to_nan_are_rejected_not_fatal() {
    // The torque is NaN for 0.1 < a < 0.121, where the first (lightly damped) step from
    // a = −3 lands (the minimum is a = 0.122625): those trials are rejected, the damping grows
    // until a step stops short of the band, and the next step jumps over it.
    let b = 0.2;
    let residual = |th: &SVector<f64, 1>, q: &Vector1<f64>| {
        let tau = gravity(q[0]) + zero_length_spring(K, th[0], b, q[0]);
        let tau = if th[0] > 0.1 && th[0] < 0.121 {
            f64::NAN
        } else {
            tau
        };
        (
            Vector1::new(tau),
            SMatrix::<f64, 1, 1>::new(K * b * q[0].sin()),
        )
    };
    let qs = poses(-PI, PI, 50);
    let r = balance_nonlinear(
        &qs,
        &SVector::<f64, 1>::new(-3.0),
        residual,
        &NonlinearBalanceOptions::default(),
    )
    .unwrap();
    eprintln!(
        "NaN band: a = {}, {} iterations, {} evaluations",
        r.theta[0], r.iterations, r.evaluations
    );
    assert!(rel(r.theta[0], M * G * L / (K * b)) < 1e-10);
    // More evaluations than points accepted: some trials were rejected.
    assert!(r.evaluations > qs.len() * (r.iterations + 1));
}

#[test]
fn errors_display_and_chain() {
    let e = BalanceError::NotAffine {
        pose: 3,
        deviation: 0.25,
    };
    assert!(e.to_string().contains("pose 3"));
    let inner = statics_runtime::SolveError::NotConverged {
        iterations: 80,
        residual: 1.0,
    };
    let e: BalanceError = inner.into();
    assert!(std::error::Error::source(&e).is_some());
    for e in [
        BalanceError::NoPoses,
        BalanceError::NonFinitePose { pose: 1 },
        BalanceError::NonFiniteInput { what: "theta0" },
        BalanceError::NonFiniteEvaluation {
            pose: 1,
            what: "torque",
        },
        BalanceError::InvalidOption { what: "x" },
        BalanceError::NoSensitivity {
            largest_singular_value: 0.0,
            tolerance: 0.0,
        },
        BalanceError::NotConverged {
            iterations: 1,
            rms: 1.0,
            gradient_norm: 1.0,
        },
        BalanceError::Stalled {
            iterations: 1,
            rms: 1.0,
            gradient_norm: 1.0,
        },
    ] {
        assert!(!e.to_string().is_empty());
    }
}
