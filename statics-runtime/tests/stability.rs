//! Stability of static equilibria: hand results, finite differences of the Lagrangian, and a
//! dense symmetric eigensolver as the second method.

#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, SMatrix, SVector, Vector1, Vector2, Vector3};
use statics_runtime::solve::{
    equilibrium, multipliers, stability, EquilibriumOptions, SolveError, StabilityOptions,
    StabilityReport, Verdict,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use std::f64::consts::{FRAC_PI_2, PI};
use support::fd::max_derivative_error;
use support::stable::{Bead, Gimbal, Quadratic, SpringMass, SpringPendulum, TipChain};
use support::*;

fn opts() -> StabilityOptions {
    StabilityOptions::default()
}

fn eq_opts() -> EquilibriumOptions {
    EquilibriumOptions::default()
}

/// `x` wrapped into `(−π, π]`.
fn wrap(x: f64) -> f64 {
    let y = (x + PI).rem_euclid(2.0 * PI) - PI;
    if y <= -PI {
        y + 2.0 * PI
    } else {
        y
    }
}

/// The invariants every report must satisfy, whatever the robot.
fn check_report<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    rep: &StabilityReport<N, K>,
) where
    R: ConstrainedStatics<N, K, W>,
{
    let d = rep.tangent_dimension;
    assert!(d <= N);
    for j in 1..d {
        assert!(
            rep.eigenvalues[j] >= rep.eigenvalues[j - 1],
            "{}",
            rep.eigenvalues
        );
    }
    for j in d..N {
        assert_eq!(rep.eigenvalues[j], 0.0);
    }
    match (d, rep.smallest_eigenvalue, rep.mode) {
        (0, None, None) => assert_eq!(rep.verdict, Verdict::Stable),
        (_, Some(mu), Some(mode)) => {
            assert_eq!(mu, rep.eigenvalues[0]);
            assert!((mode.norm() - 1.0).abs() < 1e-14);
            let j = robot.constraint_jacobian(q);
            assert!(
                (j * mode).amax() <= 1e-12 * (1.0 + j.amax()),
                "J mode = {}",
                j * mode
            );
            let expected = if mu > rep.tolerance {
                Verdict::Stable
            } else if mu < -rep.tolerance {
                Verdict::Unstable
            } else {
                Verdict::Critical
            };
            assert_eq!(rep.verdict, expected);
        }
        other => panic!("inconsistent report {other:?}"),
    }
}

/// An orthonormal basis of `ker J` computed independently: the right singular vectors of zero
/// singular values (`σ ≤ 1e-10 σ_max`) of `J` padded with zero rows to at least `n × n`
/// (nalgebra's dynamic SVD, which then returns the full `V`).
fn tangent_basis<const N: usize, const K: usize>(j: &SMatrix<f64, K, N>) -> DMatrix<f64> {
    let rows = K.max(N);
    let jd = DMatrix::from_fn(rows, N, |r, c| if r < K { j[(r, c)] } else { 0.0 });
    let svd = jd.svd(false, true);
    let v_t = svd.v_t.unwrap();
    let big = svd.singular_values.max();
    let cols: Vec<usize> = (0..N)
        .filter(|&i| svd.singular_values[i] <= 1e-10 * big)
        .collect();
    let z = DMatrix::from_fn(N, cols.len(), |r, c| v_t[(cols[c], r)]);
    let jz = DMatrix::from_fn(K, N, |r, c| j[(r, c)]) * &z;
    assert!(
        jz.iter().all(|x| x.abs() < 1e-12 * (1.0 + big)),
        "J Z = {jz}"
    );
    z
}

/// Ascending eigenvalues of a symmetric dense matrix (nalgebra's `SymmetricEigen`).
fn dense_eigenvalues(m: &DMatrix<f64>) -> Vec<f64> {
    let mut v: Vec<f64> = ((m + m.transpose()) * 0.5)
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .copied()
        .collect();
    v.sort_by(f64::total_cmp);
    v
}

/// The Lagrangian `ℒ(q) = V(q) + Σᵢ fᵢ·pᵢ(q) + λᵀφ(q)` (forces only: the moments must be zero).
fn lagrangian<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    w: &[Wrench; W],
    lambda: &SVector<f64, K>,
) -> f64
where
    R: ConstrainedStatics<N, K, W>,
{
    let mut l = robot.potential(q) + lambda.dot(&robot.constraints(q));
    for (i, name) in R::WRENCH_FRAMES.iter().enumerate() {
        assert_eq!(w[i].moment, Vector3::zeros());
        let f = R::frame(name).unwrap();
        l += w[i].force.dot(&robot.frame_position(f, q));
    }
    l
}

/// Second difference of `f` along `t`: `(f(q + ht) + f(q − ht) − 2 f(q)) / h²`, Richardson
/// extrapolated from `h` and `h/2` (error `O(h⁴)`).
fn second_difference<const N: usize>(
    f: &dyn Fn(&SVector<f64, N>) -> f64,
    q: &SVector<f64, N>,
    t: &SVector<f64, N>,
    h: f64,
) -> f64 {
    let d2 = |h: f64| (f(&(q + t * h)) + f(&(q - t * h)) - 2.0 * f(q)) / (h * h);
    (4.0 * d2(h / 2.0) - d2(h)) / 3.0
}

/// The Hessian of `f` by central differences (Richardson extrapolated), independent of the
/// robot's hand-written second derivatives.
fn fd_hessian<const N: usize>(
    f: &dyn Fn(&SVector<f64, N>) -> f64,
    q: &SVector<f64, N>,
    h: f64,
) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(N, N);
    for a in 0..N {
        for b in 0..N {
            let est = |h: f64| {
                let mut ea = SVector::<f64, N>::zeros();
                let mut eb = SVector::<f64, N>::zeros();
                ea[a] = h;
                eb[b] = h;
                (f(&(q + ea + eb)) - f(&(q + ea - eb)) - f(&(q - ea + eb)) + f(&(q - ea - eb)))
                    / (4.0 * h * h)
            };
            out[(a, b)] = (4.0 * est(h / 2.0) - est(h)) / 3.0;
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// 1. Inverted pendulum with a torsion spring.
// ---------------------------------------------------------------------------------------------

/// `V = m g l cos q + ½ k q²`, so `g(q) = −m g l sin q + k q` vanishes at `q = 0` and the
/// stiffness there is `V'' = k − m g l`: stable iff `k > m g l`. No constraint, so `d = 1` and
/// the eigenvalue is `V''` itself.
#[test]
fn inverted_pendulum_with_torsion_spring() {
    let (m, l) = (1.3, 0.8);
    let mgl = m * G * l;
    let q = Vector1::new(0.0);
    for (k, verdict) in [
        (1.5 * mgl, Verdict::Stable),
        (0.5 * mgl, Verdict::Unstable),
        (mgl, Verdict::Critical),
    ] {
        let p = SpringPendulum::<0> { m, l, k, walls: [] };
        let rep = stability(&p, &q, &[], &SVector::zeros(), &opts()).unwrap();
        check_report(&p, &q, &rep);
        let mu = rep.smallest_eigenvalue.unwrap();
        eprintln!("k = {k}: μ = {mu:e}, hand {:e}", k - mgl);
        assert_eq!(rep.verdict, verdict);
        assert_eq!(rep.tangent_dimension, 1);
        assert!(
            (mu - (k - mgl)).abs() <= 4.0 * f64::EPSILON * mgl,
            "{mu} vs {}",
            k - mgl
        );
        assert_eq!(rep.mode.unwrap(), Vector1::new(1.0));
        assert_eq!((rep.asymmetry, rep.released), (0.0, None));
        // The same verdict from the equilibrium solver, which starts on the root.
        let eq = equilibrium(
            &p,
            &Vector1::zeros(),
            &[],
            &q,
            &SVector::zeros(),
            &eq_opts(),
        )
        .unwrap();
        assert_eq!(eq.iterations, 0);
        assert_eq!(eq.stability.unwrap(), rep);
    }
    // Just above critical: the default tolerance is relative to ‖H‖ = |k − mgl| itself, so the
    // verdict is Stable; an absolute tolerance above the margin makes it Critical.
    let p = SpringPendulum::<0> {
        m,
        l,
        k: mgl * (1.0 + 1e-8),
        walls: [],
    };
    let rep = stability(&p, &q, &[], &SVector::zeros(), &opts()).unwrap();
    assert_eq!(rep.verdict, Verdict::Stable);
    assert!((rep.tolerance - 1e-9 * 1e-8 * mgl).abs() < 1e-3 * rep.tolerance);
    let loose = StabilityOptions {
        critical_tolerance: Some(1e-6),
        ..opts()
    };
    let rep = stability(&p, &q, &[], &SVector::zeros(), &loose).unwrap();
    assert_eq!((rep.verdict, rep.tolerance), (Verdict::Critical, 1e-6));
}

/// With `k < m g l` the upright pendulum falls to the tilted equilibria `k q = m g l sin q`,
/// where `V'' = k − m g l cos q = m g l (sin q / q − cos q) > 0` (since `tan q > q` on
/// `(0, π/2)` and `cos q < 0` beyond): stable.
#[test]
fn pendulum_falls_to_a_stable_tilted_equilibrium() {
    let (m, l) = (1.0, 1.0);
    let mgl = m * G * l;
    let p = SpringPendulum::<0> {
        m,
        l,
        k: 0.5 * mgl,
        walls: [],
    };
    assert!(max_derivative_error(&p, &Vector1::new(0.7), &[], &SVector::zeros()) < 1e-8);
    for start in [1.5, -1.5] {
        let eq = equilibrium(
            &p,
            &Vector1::zeros(),
            &[],
            &Vector1::new(start),
            &SVector::zeros(),
            &eq_opts(),
        )
        .unwrap();
        let qs = eq.q[0];
        assert!((0.5 * qs - qs.sin()).abs() < 1e-10, "q* = {qs}");
        assert!(qs.abs() > 1.8 && qs.abs() < 1.9);
        let rep = eq.stability.unwrap();
        let hand = 0.5 * mgl - mgl * qs.cos();
        eprintln!("q* = {qs}: μ = {:e}, hand {hand:e}", rep.eigenvalues[0]);
        assert_eq!(rep.verdict, Verdict::Stable);
        assert!((rep.eigenvalues[0] - hand).abs() < 1e-12 * mgl);
    }
}

// ---------------------------------------------------------------------------------------------
// 2. Bead on a wire.
// ---------------------------------------------------------------------------------------------

/// `V = m g y`, `φ = x² + y² − R²`. The balance `g + J_φᵀλ = 0` with `g = (0, m g)` and
/// `J_φ = (2x, 2y)` gives `λ = m g / (2R)` at the bottom `(0, −R)` and `λ = −m g / (2R)` at the
/// top `(0, R)`. `∇²V = 0` and `∇²φ = 2I`, so `H = 2λ I`; the tangent is `x`, and the reduced
/// Hessian is `2λ = ±m g / R` (the curvature `d²V/ds² = m g / R` of `V = −m g R cos θ` along
/// the arc `s = Rθ` at the bottom).
#[test]
fn bead_on_a_wire_bottom_stable_top_unstable() {
    let bead = Bead { m: 0.3, r: 0.25 };
    let (w, r) = (bead.m * G, bead.r);
    for (y, sign, verdict) in [(-r, 1.0, Verdict::Stable), (r, -1.0, Verdict::Unstable)] {
        let q = Vector2::new(0.0, y);
        assert!(max_derivative_error(&bead, &q, &[], &Vector1::new(1.7)) < 1e-8);
        let lambda = sign * w / (2.0 * r);
        let sol = multipliers(&bead, &q, &Vector2::zeros(), &[]).unwrap();
        assert!(
            (sol.lambda[0] - lambda).abs() < 1e-14 * w / r,
            "λ = {}",
            sol.lambda[0]
        );
        let rep = stability(&bead, &q, &[], &Vector1::new(lambda), &opts()).unwrap();
        check_report(&bead, &q, &rep);
        let mu = rep.smallest_eigenvalue.unwrap();
        eprintln!("y = {y}: λ = {lambda}, μ = {mu:e}, hand {:e}", sign * w / r);
        assert_eq!((rep.verdict, rep.tangent_dimension), (verdict, 1));
        assert!((mu - sign * w / r).abs() < 4.0 * f64::EPSILON * w / r);
        assert!((rep.mode.unwrap() - Vector2::new(1.0, 0.0)).norm() < 1e-15);
        // Newton from a nearby start lands on the same root with the same verdict (λ₀ ≠ 0:
        // with λ = 0 the Hessian 2λI is zero and the first KKT step singular).
        let start = Vector2::new(0.04, 1.1 * y);
        let eq = equilibrium(
            &bead,
            &Vector2::zeros(),
            &[],
            &start,
            &Vector1::new(0.5 * lambda),
            &eq_opts(),
        )
        .unwrap();
        assert!((eq.q - q).amax() < 1e-10, "q = {}", eq.q);
        assert!((eq.lambda[0] - lambda).abs() < 1e-9);
        let s = eq.stability.unwrap();
        assert_eq!(s.verdict, verdict);
        assert!((s.eigenvalues[0] - sign * w / r).abs() < 1e-8);
    }
}

// ---------------------------------------------------------------------------------------------
// 3. The 2R arm with its tip on a horizontal rail.
// ---------------------------------------------------------------------------------------------

/// 2R arm, link lengths `l1 = 0.6`, `l2 = 1.0`, uniform-bar masses `m1 = 2`, `m2 = 1.5` with
/// their centres at mid-link, gravity `g` along −y, absolute angles `θ1 = q1`, `θ12 = q1 + q2`,
/// the tip held on the frictionless rail `y = h = 0.2` by `φ = l1 sin θ1 + l2 sin θ12 − h`.
///
/// `V = g [m1 (l1/2) sin θ1 + m2 (l1 sin θ1 + (l2/2) sin θ12)]`. On the rail
/// `l2 sin θ12 = h − l1 sin θ1`, so along the one-dimensional tangent space
///
/// ```text
/// V = g l1 (m1 + m2)/2 · sin θ1 + g m2 h / 2:
/// ```
///
/// link 2's height term cancels against the rail, and the equilibria under gravity alone
/// (`τ_a = 0`) are `cos θ1 = 0`: `θ1 = −π/2` (link 1 hanging, the minimum: stable) and
/// `θ1 = +π/2` (link 1 upright, the maximum: unstable), each with the two elbow branches
/// `sin θ12 = (h − l1 sin θ1)/l2` (`−0.4` up, `0.8` down; feasible since `l2 > l1 + |h|`).
///
/// Multiplier: there `J_φ = (l1 cos θ1 + l2 cos θ12, l2 cos θ12) = l2 cos θ12 (1, 1)` and
/// `∂V/∂q = g m2 (l2/2) cos θ12 (1, 1)`, so `λ = −m2 g / 2` (the tip carries half of link 2).
///
/// Eigenvalue: the rail gives `dθ12/dθ1 = −l1 cos θ1 / (l2 cos θ12) = 0` there, so the tangent
/// is `dq/dθ1 = (1, −1)` (link 2 translates), of length `√2`. At a critical point of `V(θ1)` the
/// reduced Hessian (per unit length in `q`) is `V''(θ1) / 2 = −g l1 (m1 + m2) sin θ1 / 4`:
/// `μ = ∓ (m1 + m2) g l1 / 4` at `θ1 = ±π/2`, mode `±(1, −1)/√2`. (Directly:
/// `zᵀ(∇²V + λ∇²φ)z` with `z = (1, −1)/√2` is `−g l1 sin θ1 (m1/2 + m2)/2 + m2 g l1 sin θ1/4`.)
#[test]
fn arm_tip_on_a_horizontal_rail() {
    let (l1, l2, m1, m2, h) = (0.6, 1.0, 2.0, 1.5, 0.2);
    let arm = TipChain {
        lengths: [l1, l2],
        masses: [m1, m2],
        line: Plane {
            normal: [0.0, 1.0],
            offset: h,
        },
    };
    let w = [Wrench::zero()];
    let tau = Vector2::zeros();
    let mut seen = 0;
    for (theta1, verdict) in [
        (FRAC_PI_2, Verdict::Unstable),
        (-FRAC_PI_2, Verdict::Stable),
    ] {
        let s12: f64 = (h - l1 * theta1.sin()) / l2;
        for theta12 in [s12.asin(), PI - s12.asin()] {
            let q_star = Vector2::new(theta1, theta12 - theta1);
            assert!(arm.constraints(&q_star)[0].abs() < 1e-15);
            let lambda = -m2 * G / 2.0;
            let mu = -theta1.sin() * (m1 + m2) * G * l1 / 4.0;
            assert!(max_derivative_error(&arm, &q_star, &w, &Vector1::new(lambda)) < 1e-8);
            for dq in [Vector2::new(0.07, -0.09), Vector2::new(-0.1, 0.05)] {
                let eq = equilibrium(
                    &arm,
                    &tau,
                    &w,
                    &(q_star + dq),
                    &Vector1::zeros(),
                    &eq_opts(),
                )
                .unwrap();
                let err = Vector2::new(wrap(eq.q[0] - q_star[0]), wrap(eq.q[1] - q_star[1]));
                assert!(err.amax() < 1e-10, "q = {} vs {q_star}", eq.q);
                assert!((eq.lambda[0] - lambda).abs() < 1e-9, "λ = {}", eq.lambda[0]);
                let rep = eq.stability.unwrap();
                check_report(&arm, &eq.q, &rep);
                let got = rep.smallest_eigenvalue.unwrap();
                eprintln!(
                    "θ1 = {theta1:+.4}, θ12 = {theta12:+.4}: μ = {got:.15}, hand {mu:.15}, \
                     error {:e}",
                    got - mu
                );
                assert_eq!((rep.verdict, rep.tangent_dimension), (verdict, 1));
                assert!((got - mu).abs() < 1e-10, "μ = {got} vs {mu}");
                let mode = rep.mode.unwrap();
                assert!((mode.dot(&Vector2::new(1.0, -1.0)).abs() - 2f64.sqrt()).abs() < 1e-9);
                seen += 1;
            }
        }
    }
    assert_eq!(seen, 8);
}

// ---------------------------------------------------------------------------------------------
// 4. A second method: finite differences of the Lagrangian.
// ---------------------------------------------------------------------------------------------

/// At random `(q, λ, f)`: the reduced Hessian's spectrum against the finite-difference Hessian
/// of `ℒ(q) = V + f·p + λᵀφ` projected on an independently computed tangent basis (nalgebra),
/// the mode's Rayleigh quotient by a second difference of `ℒ` along the mode, and the minimum
/// (maximum) of the Rayleigh quotient over many random tangent directions against the smallest
/// (largest) eigenvalue.
///
/// The second difference of `ℒ(·, λ)` along a straight line `q + s t` is `tᵀ ∇²ℒ t = tᵀ H t`
/// for any `t`, whether or not the line stays on `φ = 0`: with `λ` fixed there is no curve
/// correction to make (that correction is the `λᵀ∇²φ` term, which `ℒ` already contains).
fn compare_with_finite_differences<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    w: &[Wrench; W],
    lambda: &SVector<f64, K>,
    rng: &mut Rng,
) -> (f64, f64)
where
    R: ConstrainedStatics<N, K, W>,
{
    let rep = stability(robot, q, w, lambda, &opts()).unwrap();
    check_report(robot, q, &rep);
    let f = |x: &SVector<f64, N>| lagrangian(robot, x, w, lambda);
    let h = 1e-3;
    let hfd = fd_hessian(&f, q, h);
    let z = tangent_basis(&robot.constraint_jacobian(q));
    let d = z.ncols();
    assert_eq!(d, rep.tangent_dimension);
    let scale = 1.0 + hfd.norm();
    let fd_tol = 1e-7 * scale;
    let reference = dense_eigenvalues(&(z.transpose() * &hfd * &z));
    let mut worst = 0.0_f64;
    for (j, r) in reference.iter().enumerate() {
        worst = worst.max((rep.eigenvalues[j] - r).abs() / scale);
    }
    assert!(worst < 1e-7, "{} vs {reference:?}", rep.eigenvalues);
    if d == 0 {
        return (worst, 0.0);
    }
    let (mu_min, mu_max) = (rep.eigenvalues[0], rep.eigenvalues[d - 1]);
    let mode = rep.mode.unwrap();
    let along_mode = second_difference(&f, q, &mode, h);
    assert!(
        (along_mode - mu_min).abs() < fd_tol,
        "{along_mode} vs {mu_min}"
    );
    // Random tangent directions t = Z y.
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for _ in 0..3000 {
        let y = DMatrix::from_fn(d, 1, |_, _| rng.next());
        let td = &z * &y;
        let t = SVector::<f64, N>::from_fn(|i, _| td[i]) / td.norm();
        let r = second_difference(&f, q, &t, h);
        lo = lo.min(r);
        hi = hi.max(r);
    }
    assert!(
        lo >= mu_min - fd_tol,
        "Rayleigh minimum {lo} < μ_min {mu_min}"
    );
    assert!(
        hi <= mu_max + fd_tol,
        "Rayleigh maximum {hi} > μ_max {mu_max}"
    );
    let gap = (lo - mu_min) / (mu_max - mu_min).abs().max(scale * 1e-12);
    if d > 1 {
        assert!(
            gap < 0.02,
            "Rayleigh minimum {lo} far above μ_min {mu_min} (gap {gap})"
        );
    }
    (worst, gap)
}

#[test]
fn reduced_hessian_matches_finite_differences_of_the_lagrangian() {
    let mut rng = Rng(0x5eed_0042);
    let chain4 = TipChain {
        lengths: [0.5, 0.4, 0.3, 0.25],
        masses: [1.2, 1.0, 0.8, 0.5],
        line: Plane {
            normal: [0.6, 0.8],
            offset: 0.3,
        },
    };
    let four_bar = FourBar::crank_rocker();
    let arm = Arm2R {
        planes: [Plane {
            normal: [0.8, -0.6],
            offset: 0.4,
        }],
    };
    let (mut worst, mut worst_gap) = (0.0_f64, 0.0_f64);
    for _ in 0..15 {
        let force = |rng: &mut Rng| {
            [Wrench::force(Vector3::new(
                10.0 * rng.next(),
                10.0 * rng.next(),
                0.0,
            ))]
        };
        let q4 = SVector::<f64, 4>::from_fn(|_, _| PI * rng.next());
        let w = force(&mut rng);
        let l = Vector1::new(20.0 * rng.next());
        assert!(max_derivative_error(&chain4, &q4, &w, &l) < 1e-7);
        let (e, g) = compare_with_finite_differences(&chain4, &q4, &w, &l, &mut rng);
        (worst, worst_gap) = (worst.max(e), worst_gap.max(g));

        let q3 = SVector::<f64, 3>::from_fn(|_, _| PI * rng.next());
        let w = force(&mut rng);
        let l = Vector2::new(20.0 * rng.next(), 20.0 * rng.next());
        let (e, _) = compare_with_finite_differences(&four_bar, &q3, &w, &l, &mut rng);
        worst = worst.max(e);

        let q2 = SVector::<f64, 2>::from_fn(|_, _| PI * rng.next());
        let w = force(&mut rng);
        let l = Vector1::new(20.0 * rng.next());
        let (e, _) = compare_with_finite_differences(&arm, &q2, &w, &l, &mut rng);
        worst = worst.max(e);

        // No constraint: the whole space is tangent (d = n = 2).
        let free = Arm2R::<0> { planes: [] };
        let w = force(&mut rng);
        let (e, g) = compare_with_finite_differences(&free, &q2, &w, &SVector::zeros(), &mut rng);
        (worst, worst_gap) = (worst.max(e), worst_gap.max(g));
    }
    eprintln!(
        "largest |μ − μ_fd| / (1 + ‖H_fd‖_F) = {worst:e}; \
         largest Rayleigh gap (min − μ_min)/(μ_max − μ_min) = {worst_gap:e}"
    );
}

// ---------------------------------------------------------------------------------------------
// The eigensolver against a dense symmetric eigensolver, on exact matrices.
// ---------------------------------------------------------------------------------------------

fn random_symmetric<const N: usize>(rng: &mut Rng, scale: f64) -> SMatrix<f64, N, N> {
    let a = SMatrix::<f64, N, N>::from_fn(|_, _| rng.next());
    (a + a.transpose()) * (0.5 * scale)
}

fn random_orthogonal<const N: usize>(rng: &mut Rng) -> SMatrix<f64, N, N> {
    let q = DMatrix::from_fn(N, N, |_, _| rng.next()).qr().q();
    SMatrix::from_fn(|r, c| q[(r, c)])
}

/// Largest error of the reported eigenvalues against `SymmetricEigen` of `Z₂ᵀ A_s Z₂` (`Z₂`
/// from [`tangent_basis`]), relative to `‖A‖_F`; also checks the mode's eigen-residual.
fn against_dense<const N: usize, const K: usize>(robot: &Quadratic<N, K>) -> f64 {
    let q = SVector::<f64, N>::zeros();
    let rep = stability(robot, &q, &[], &SVector::zeros(), &opts()).unwrap();
    check_report(robot, &q, &rep);
    let hs = (robot.a + robot.s + (robot.a + robot.s).transpose()) * 0.5;
    let hd = DMatrix::from_fn(N, N, |r, c| hs[(r, c)]);
    let z = tangent_basis(&robot.c);
    assert_eq!(z.ncols(), rep.tangent_dimension);
    let reference = dense_eigenvalues(&(z.transpose() * &hd * &z));
    let scale = (robot.a + robot.s).norm().max(f64::MIN_POSITIVE);
    let mut worst = 0.0_f64;
    for (j, r) in reference.iter().enumerate() {
        worst = worst.max((rep.eigenvalues[j] - r).abs() / scale);
    }
    if let (Some(mu), Some(mode)) = (rep.smallest_eigenvalue, rep.mode) {
        // Projected residual: Zᵀ(H_s m − μ m) = 0.
        let res = hs * mode - mode * mu;
        let resd = DMatrix::from_fn(N, 1, |r, _| res[r]);
        let proj = z.transpose() * resd;
        worst = worst.max(proj.amax() / scale);
    }
    worst
}

#[test]
fn eigenvalues_match_a_dense_symmetric_eigensolver() {
    let mut rng = Rng(99);
    let mut worst = 0.0_f64;
    for _ in 0..40 {
        let a = random_symmetric::<5>(&mut rng, 10.0);
        let s = SMatrix::zeros();
        worst = worst.max(against_dense(&Quadratic::<5, 0> {
            a,
            s,
            c: SMatrix::zeros(),
            e: SVector::zeros(),
        }));
        for_each_k(&mut rng, a, &mut worst);
    }
    eprintln!("largest eigenvalue or residual error / ‖H‖_F = {worst:e}");
    assert!(worst < 1e-13, "{worst:e}");
}

fn for_each_k(rng: &mut Rng, a: SMatrix<f64, 5, 5>, worst: &mut f64) {
    let s = SMatrix::zeros();
    let c1 = SMatrix::<f64, 1, 5>::from_fn(|_, _| rng.next());
    *worst = worst.max(against_dense(&Quadratic {
        a,
        s,
        c: c1,
        e: SVector::zeros(),
    }));
    let c3 = SMatrix::<f64, 3, 5>::from_fn(|_, _| rng.next());
    *worst = worst.max(against_dense(&Quadratic {
        a,
        s,
        c: c3,
        e: SVector::zeros(),
    }));
    let c4 = SMatrix::<f64, 4, 5>::from_fn(|_, _| rng.next());
    *worst = worst.max(against_dense(&Quadratic {
        a,
        s,
        c: c4,
        e: SVector::zeros(),
    }));
    // Rank-deficient: the third row is a combination of the first two (rank 2, d = 3).
    let mut c = SMatrix::<f64, 3, 5>::from_fn(|_, _| rng.next());
    let combo = c.row(0) * 0.7 - c.row(1) * 1.3;
    c.set_row(2, &combo);
    let rank_deficient = Quadratic {
        a,
        s,
        c,
        e: SVector::zeros(),
    };
    let rep = stability(
        &rank_deficient,
        &SVector::zeros(),
        &[],
        &SVector::zeros(),
        &opts(),
    )
    .unwrap();
    assert_eq!(rep.tangent_dimension, 3);
    *worst = worst.max(against_dense(&rank_deficient));
    // More rows than coordinates, full rank: rigid.
    let c6 = SMatrix::<f64, 6, 5>::from_fn(|_, _| rng.next());
    let rigid = Quadratic {
        a,
        s,
        c: c6,
        e: SVector::zeros(),
    };
    let rep = stability(&rigid, &SVector::zeros(), &[], &SVector::zeros(), &opts()).unwrap();
    assert_eq!(
        (
            rep.tangent_dimension,
            rep.verdict,
            rep.smallest_eigenvalue,
            rep.mode
        ),
        (0, Verdict::Stable, None, None)
    );
    assert_eq!(rep.eigenvalues, SVector::<f64, 5>::zeros());
}

/// Clusters and exact repeats: `A = Q diag(…) Qᵀ` with known eigenvalues, no constraint.
#[test]
fn repeated_and_clustered_eigenvalues() {
    let mut rng = Rng(5);
    for spectrum in [
        [-2.0, -2.0, 1.0, 1.0, 1.0, 3.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [1.0, 1.0 + 1e-12, 1.0 + 2e-12, 5.0, 5.0, 5.0],
        [-7.0, -7.0, -7.0, -7.0, -7.0, -7.0],
        [-1e-10, 1.0, 2.0, 3.0, 4.0, 5.0],
    ] {
        let qm = random_orthogonal::<6>(&mut rng);
        let a = qm * SMatrix::<f64, 6, 6>::from_diagonal(&SVector::from(spectrum)) * qm.transpose();
        let a = (a + a.transpose()) * 0.5;
        let robot = Quadratic::<6, 0> {
            a,
            s: SMatrix::zeros(),
            c: SMatrix::zeros(),
            e: SVector::zeros(),
        };
        let q = SVector::zeros();
        let rep = stability(&robot, &q, &[], &SVector::zeros(), &opts()).unwrap();
        check_report(&robot, &q, &rep);
        let norm = a.norm().max(1.0);
        for j in 0..6 {
            assert!(
                (rep.eigenvalues[j] - spectrum[j]).abs() < 1e-13 * norm,
                "{} vs {spectrum:?}",
                rep.eigenvalues
            );
        }
        let mode = rep.mode.unwrap();
        assert!((a * mode - mode * spectrum[0]).amax() < 1e-13 * norm);
        let expected = if spectrum[0] > 1e-9 * a.norm() {
            Verdict::Stable
        } else if spectrum[0] < -1e-9 * a.norm() {
            Verdict::Unstable
        } else {
            Verdict::Critical
        };
        assert_eq!(rep.verdict, expected, "{spectrum:?}");
    }
}

/// The method scales `H` by its largest entry: `1e±150` changes nothing but the units.
#[test]
fn extreme_scales_neither_overflow_nor_underflow() {
    let mut rng = Rng(17);
    let a = random_symmetric::<4>(&mut rng, 1.0);
    let c = SMatrix::<f64, 1, 4>::from_fn(|_, _| rng.next());
    let base = Quadratic {
        a,
        s: SMatrix::zeros(),
        c,
        e: SVector::zeros(),
    };
    let q = SVector::zeros();
    let r0 = stability(&base, &q, &[], &SVector::zeros(), &opts()).unwrap();
    for scale in [1e150, 1e-150, 1e300, 1e-300] {
        let scaled = Quadratic {
            a: a * scale,
            ..base
        };
        let r = stability(&scaled, &q, &[], &SVector::zeros(), &opts()).unwrap();
        assert_eq!(
            (r.verdict, r.tangent_dimension),
            (r0.verdict, r0.tangent_dimension)
        );
        for j in 0..3 {
            let rel = (r.eigenvalues[j] / scale - r0.eigenvalues[j]).abs() / a.norm();
            assert!(rel < 1e-13, "scale {scale:e}: {rel:e}");
        }
        assert!(r.tolerance.is_finite() && r.tolerance > 0.0);
    }
}

// ---------------------------------------------------------------------------------------------
// Non-symmetric Hessians: constant world moments.
// ---------------------------------------------------------------------------------------------

/// A skew part changes neither the eigenvalues nor the verdict, and is reported as the
/// asymmetry `‖H − Hᵀ‖_F / 2 = ‖S‖_F` for `H = A + S`, `S` skew.
#[test]
fn skew_part_is_reported_and_ignored() {
    let mut rng = Rng(3);
    let a = random_symmetric::<4>(&mut rng, 3.0);
    let b = SMatrix::<f64, 4, 4>::from_fn(|_, _| rng.next());
    let skew = (b - b.transpose()) * 2.0;
    let c = SMatrix::<f64, 2, 4>::from_fn(|_, _| rng.next());
    let q = SVector::zeros();
    let sym = Quadratic {
        a,
        s: SMatrix::zeros(),
        c,
        e: SVector::zeros(),
    };
    let asym = Quadratic {
        a,
        s: skew,
        c,
        e: SVector::zeros(),
    };
    let r0 = stability(&sym, &q, &[], &SVector::zeros(), &opts()).unwrap();
    let r1 = stability(&asym, &q, &[], &SVector::zeros(), &opts()).unwrap();
    assert_eq!(r0.asymmetry, 0.0);
    assert!((r1.asymmetry - skew.norm()).abs() < 1e-14 * skew.norm());
    assert_eq!(r0.verdict, r1.verdict);
    for j in 0..2 {
        assert!((r0.eigenvalues[j] - r1.eigenvalues[j]).abs() < 1e-13 * (a + skew).norm());
    }
    // The default tolerance follows the size of the terms of H (here the potential's `a` and
    // the wrench stiffness `skew`), at least ‖H‖_F.
    let terms = (a.norm() + skew.norm()).max((a + skew).norm());
    assert!((r1.tolerance - 1e-9 * terms).abs() < 1e-12 * r1.tolerance);
    assert!(against_dense(&asym) < 1e-13);
}

/// The gimbal under a constant world moment `m` at its end frame, with torsion springs
/// `k = (3, 3)`: `H = [[k₀, 0], [a, k₁]]` with `a = −m_x cos q₀ − m_y sin q₀`, whose symmetric
/// part has the eigenvalues `3 ± |a|/2`, and asymmetry `|a|/√2`. Equilibria are solved for the
/// torques that hold `q*`.
#[test]
fn gimbal_under_a_constant_moment() {
    let gimbal = Gimbal { k: [3.0, 3.0] };
    let q_star = Vector2::new(0.3, -0.2);
    for (mx, verdict) in [(4.0, Verdict::Stable), (8.0, Verdict::Unstable)] {
        let w = [Wrench::applied_to_robot(
            Vector3::zeros(),
            Vector3::new(mx, -1.0, 0.5),
        )];
        assert!(max_derivative_error(&gimbal, &q_star, &w, &SVector::zeros()) < 1e-8);
        let m = w[0].moment;
        let a = -m.x * q_star[0].cos() - m.y * q_star[0].sin();
        let tau = gimbal.actuator_torque(&q_star, &w, &SVector::zeros());
        let eq = equilibrium(
            &gimbal,
            &tau,
            &w,
            &(q_star + Vector2::new(0.05, 0.04)),
            &SVector::zeros(),
            &eq_opts(),
        )
        .unwrap();
        assert!((eq.q - q_star).amax() < 1e-10);
        let rep = eq.stability.unwrap();
        check_report(&gimbal, &eq.q, &rep);
        eprintln!(
            "m_x = {mx}: μ = {} (hand {}, {}), asymmetry {} (hand {})",
            rep.eigenvalues,
            3.0 - a.abs() / 2.0,
            3.0 + a.abs() / 2.0,
            rep.asymmetry,
            a.abs() / 2f64.sqrt()
        );
        assert_eq!(rep.verdict, verdict);
        assert!((rep.eigenvalues[0] - (3.0 - a.abs() / 2.0)).abs() < 1e-9);
        assert!((rep.eigenvalues[1] - (3.0 + a.abs() / 2.0)).abs() < 1e-9);
        assert!((rep.asymmetry - a.abs() / 2f64.sqrt()).abs() < 1e-12);
        // The symmetric part's eigenvector of the smallest eigenvalue: (1, −sign a)/√2.
        let mode = rep.mode.unwrap();
        assert!((mode.dot(&Vector2::new(1.0, -a.signum())).abs() - 2f64.sqrt()).abs() < 1e-9);
    }
}

// ---------------------------------------------------------------------------------------------
// 5. Unilateral contacts on the boundary.
// ---------------------------------------------------------------------------------------------

/// The upright spring pendulum touching a wall at its tip with zero load (`τ_a = 0`, `q = 0`,
/// so `λ = 0`). Held, the one row leaves no motion (`d = 0`, rigid: Stable). Released, the
/// tangent space is all of `q` and the verdict is that of the free pendulum, `k − m g l`; with
/// one boundary row it is the true verdict (`T_r = C ∪ −C`): with `k < m g l` the pendulum
/// falls away from the wall.
#[test]
fn pendulum_touching_a_wall_with_zero_load() {
    let (m, l) = (1.0, 0.9);
    let mgl = m * G * l;
    let q = Vector1::new(0.0);
    for (k, released) in [(0.6 * mgl, Verdict::Unstable), (1.4 * mgl, Verdict::Stable)] {
        let p = SpringPendulum {
            m,
            l,
            k,
            walls: [0.0],
        };
        assert!(max_derivative_error(&p, &Vector1::new(0.4), &[], &Vector1::new(2.0)) < 1e-8);
        let sol = multipliers(&p, &q, &Vector1::zeros(), &[]).unwrap();
        assert_eq!(sol.lambda[0], 0.0);
        let rep = stability(&p, &q, &[], &sol.lambda, &opts()).unwrap();
        check_report(&p, &q, &rep);
        assert_eq!(
            (rep.verdict, rep.tangent_dimension, rep.smallest_eigenvalue),
            (Verdict::Stable, 0, None)
        );
        assert_eq!(rep.boundary_contacts, [true]);
        let (v, mu) = rep.released.unwrap();
        eprintln!("k = {k}: released {v:?}, μ = {mu:?}, hand {}", k - mgl);
        assert_eq!(v, released);
        assert!((mu.unwrap() - (k - mgl)).abs() < 4.0 * f64::EPSILON * mgl);
        // A loaded wall is not on the boundary: pushing on it with 1 N leaves nothing released.
        let pushed = stability(&p, &q, &[], &Vector1::new(1.0), &opts()).unwrap();
        assert_eq!((pushed.boundary_contacts, pushed.released), ([false], None));
        // A pulling wall is held too (that is check_unilateral's business).
        let pulled = stability(&p, &q, &[], &Vector1::new(-1.0), &opts()).unwrap();
        assert_eq!((pulled.boundary_contacts, pulled.released), ([false], None));
    }
}

/// The spring-held mass on a table `y ≥ 0` beside a wall `x ≤ 0`, at the corner `(0, 0)`,
/// `τ_a = 0`: `λ_table = m g − ky y0`, `λ_wall = kx x0`.
#[test]
fn mass_in_a_corner_with_unloaded_contacts() {
    let m = 2.0;
    let q = Vector2::zeros();
    let weight = m * G;
    struct Case {
        kx: f64,
        ky: f64,
        y0: f64,
        flags: [bool; 2],
        released: (Verdict, f64),
    }
    let cases = [
        // Table loaded by the weight, wall unloaded; a horizontal anti-spring (kx < 0): it
        // slides away from the wall. Released d = 1 (x), μ = kx.
        Case {
            kx: -5.0,
            ky: 0.0,
            y0: 0.0,
            flags: [false, true],
            released: (Verdict::Unstable, -5.0),
        },
        Case {
            kx: 5.0,
            ky: 0.0,
            y0: 0.0,
            flags: [false, true],
            released: (Verdict::Stable, 5.0),
        },
        // A vertical spring carries the weight exactly (ky y0 = m g): both rows unloaded,
        // released d = 2, μ = min(kx, ky).
        Case {
            kx: 3.0,
            ky: 2.0,
            y0: weight / 2.0,
            flags: [true, true],
            released: (Verdict::Stable, 2.0),
        },
        // Two boundary rows and a negative curvature: released Unstable (here it truly lifts
        // off, along +y; with two rows the module only claims sufficiency).
        Case {
            kx: 3.0,
            ky: -2.0,
            y0: -weight / 2.0,
            flags: [true, true],
            released: (Verdict::Unstable, -2.0),
        },
    ];
    for case in cases {
        let robot = SpringMass {
            m,
            kx: case.kx,
            ky: case.ky,
            x0: 0.0,
            y0: case.y0,
            wall: 0.0,
        };
        assert!(
            max_derivative_error(
                &robot,
                &Vector2::new(0.1, 0.2),
                &[],
                &Vector2::new(1.0, 2.0)
            ) < 1e-6 // V ≈ 100 J: the central difference's rounding is ε V / h ≈ 2e-8
        );
        let sol = multipliers(&robot, &q, &Vector2::zeros(), &[]).unwrap();
        let lambda = Vector2::new(weight - case.ky * case.y0, 0.0);
        assert!((sol.lambda - lambda).amax() < 1e-13, "λ = {}", sol.lambda);
        let rep = stability(&robot, &q, &[], &sol.lambda, &opts()).unwrap();
        check_report(&robot, &q, &rep);
        assert_eq!((rep.verdict, rep.tangent_dimension), (Verdict::Stable, 0));
        assert_eq!(rep.boundary_contacts, case.flags);
        let (v, mu) = rep.released.unwrap();
        assert_eq!(v, case.released.0);
        assert!((mu.unwrap() - case.released.1).abs() < 1e-14, "μ = {mu:?}");
        // The same from Newton, from a start off the corner.
        let eq = equilibrium(
            &robot,
            &Vector2::zeros(),
            &[],
            &Vector2::new(-0.02, 0.03),
            &Vector2::zeros(),
            &eq_opts(),
        )
        .unwrap();
        assert!(eq.q.amax() < 1e-12 && (eq.lambda - lambda).amax() < 1e-10);
        let s = eq.stability.unwrap();
        assert_eq!(
            (s.boundary_contacts, s.released.map(|r| r.0)),
            (case.flags, Some(case.released.0))
        );
    }
    // A tolerance below the multiplier's size: a 1 mN wall load counts as loaded by default and
    // as on the boundary with boundary_tolerance = 1e-2.
    let robot = SpringMass {
        m,
        kx: 5.0,
        ky: 0.0,
        x0: 1e-3 / 5.0,
        y0: 0.0,
        wall: 0.0,
    };
    let sol = multipliers(&robot, &q, &Vector2::zeros(), &[]).unwrap();
    assert!((sol.lambda[1] - 1e-3).abs() < 1e-15);
    let rep = stability(&robot, &q, &[], &sol.lambda, &opts()).unwrap();
    assert_eq!(rep.boundary_contacts, [false, false]);
    let wide = StabilityOptions {
        boundary_tolerance: 1e-2,
        ..opts()
    };
    let rep = stability(&robot, &q, &[], &sol.lambda, &wide).unwrap();
    assert_eq!(rep.boundary_contacts, [false, true]);
}

// ---------------------------------------------------------------------------------------------
// Options.
// ---------------------------------------------------------------------------------------------

/// A constraint row scaled by `1e-10` counts at the default rank tolerance and is dropped at
/// `rank_tolerance = 1e-8`, enlarging the tangent space.
#[test]
fn rank_tolerance_decides_the_tangent_space() {
    let a = SMatrix::<f64, 3, 3>::from_diagonal(&SVector::from([2.0, -1.0, 4.0]));
    let c = SMatrix::<f64, 1, 3>::new(0.0, 1e-10, 0.0);
    let robot = Quadratic {
        a,
        s: SMatrix::zeros(),
        c,
        e: SVector::zeros(),
    };
    let q = SVector::zeros();
    let rep = stability(&robot, &q, &[], &SVector::zeros(), &opts()).unwrap();
    assert_eq!((rep.tangent_dimension, rep.verdict), (2, Verdict::Stable));
    assert!((rep.eigenvalues.xy() - Vector2::new(2.0, 4.0)).amax() < 1e-14);
    let coarse = StabilityOptions {
        rank_tolerance: Some(1e-8),
        ..opts()
    };
    let rep = stability(&robot, &q, &[], &SVector::zeros(), &coarse).unwrap();
    assert_eq!((rep.tangent_dimension, rep.verdict), (3, Verdict::Unstable));
    assert!((rep.eigenvalues - SVector::from([-1.0, 2.0, 4.0])).amax() < 1e-14);
    assert!((rep.mode.unwrap() - SVector::from([0.0, 1.0, 0.0])).amax() < 1e-14);
}

// ---------------------------------------------------------------------------------------------
// 6. Errors.
// ---------------------------------------------------------------------------------------------

#[test]
fn non_finite_inputs_and_invalid_options_are_errors() {
    let arm = Arm2R {
        planes: [Plane::wall(1.0)],
    };
    let q = Vector2::new(0.3, 0.4);
    let l = Vector1::new(2.0);
    let w = [Wrench::zero()];
    let what = |r: Result<StabilityReport<2, 1>, SolveError>| match r {
        Err(SolveError::NonFiniteInput { what }) => what,
        other => panic!("expected NonFiniteInput, got {other:?}"),
    };
    assert_eq!(
        what(stability(
            &arm,
            &Vector2::new(f64::NAN, 0.0),
            &w,
            &l,
            &opts()
        )),
        "q"
    );
    assert_eq!(
        what(stability(
            &arm,
            &Vector2::new(0.0, f64::INFINITY),
            &w,
            &l,
            &opts()
        )),
        "q"
    );
    assert_eq!(
        what(stability(&arm, &q, &w, &Vector1::new(f64::NAN), &opts())),
        "lambda"
    );
    let bad_w = [Wrench::force(Vector3::new(0.0, f64::NEG_INFINITY, 0.0))];
    assert_eq!(what(stability(&arm, &q, &bad_w, &l, &opts())), "wrenches");

    let invalid = [
        StabilityOptions {
            critical_tolerance: Some(-1.0),
            ..opts()
        },
        StabilityOptions {
            critical_tolerance: Some(f64::NAN),
            ..opts()
        },
        StabilityOptions {
            rank_tolerance: Some(-1e-3),
            ..opts()
        },
        StabilityOptions {
            rank_tolerance: Some(f64::INFINITY),
            ..opts()
        },
        StabilityOptions {
            boundary_tolerance: -1e-9,
            ..opts()
        },
        StabilityOptions {
            boundary_tolerance: f64::NAN,
            ..opts()
        },
    ];
    for o in invalid {
        match stability(&arm, &q, &w, &l, &o) {
            Err(SolveError::InvalidOption { what }) => assert!(what.contains("tolerance")),
            other => panic!("{o:?}: expected InvalidOption, got {other:?}"),
        }
    }
    // Zero tolerances are valid.
    let zero = StabilityOptions {
        critical_tolerance: Some(0.0),
        rank_tolerance: Some(0.0),
        boundary_tolerance: 0.0,
    };
    assert!(stability(&arm, &q, &w, &l, &zero).is_ok());

    // A robot whose stiffness is not finite.
    let p = SpringPendulum::<0> {
        m: 1.0,
        l: 1.0,
        k: f64::NAN,
        walls: [],
    };
    assert!(matches!(
        stability(&p, &Vector1::new(0.0), &[], &SVector::zeros(), &opts()),
        Err(SolveError::NonFiniteEvaluation { .. })
    ));
}

// ---------------------------------------------------------------------------------------------
// No heap: a counting global allocator (per thread, so other test threads do not interfere).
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
    for _ in 0..50 {
        tick();
    }
    ALLOCATIONS.with(std::cell::Cell::get) - before
}

#[test]
fn stability_allocates_nothing() {
    use std::hint::black_box;
    let chain4 = TipChain {
        lengths: [0.5, 0.4, 0.3, 0.25],
        masses: [1.2, 1.0, 0.8, 0.5],
        line: Plane {
            normal: [0.6, 0.8],
            offset: 0.3,
        },
    };
    let q4 = SVector::from([0.3, -0.2, 0.9, 0.4]);
    let w = [Wrench::force(Vector3::new(1.0, -2.0, 0.0))];
    let corner = SpringMass {
        m: 2.0,
        kx: 3.0,
        ky: 2.0,
        y0: G,
        x0: 0.0,
        wall: 0.0,
    };
    let rail = TipChain {
        lengths: [0.6, 1.0],
        masses: [2.0, 1.5],
        line: Plane {
            normal: [0.0, 1.0],
            offset: 0.2,
        },
    };
    let q_rail = Vector2::new(-1.5, 2.4);
    // Warm-up outside the count is not needed: the first tick is counted too.
    let n = allocations(|| {
        let r = stability(
            black_box(&chain4),
            black_box(&q4),
            &w,
            &Vector1::new(3.0),
            &opts(),
        );
        black_box(r.unwrap());
        let r = stability(&corner, &Vector2::zeros(), &[], &Vector2::zeros(), &opts());
        black_box(r.unwrap().released.unwrap());
        let r = equilibrium(
            &rail,
            &Vector2::zeros(),
            &[Wrench::zero()],
            black_box(&q_rail),
            &Vector1::zeros(),
            &eq_opts(),
        );
        black_box(r.unwrap().stability.unwrap());
    });
    assert_eq!(n, 0);
    // The counter works.
    assert!(allocations(|| drop(black_box(vec![1u8; 8]))) > 0);
}
