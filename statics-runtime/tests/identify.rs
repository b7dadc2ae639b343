//! Identification of mass parameters from static measurements: simulated measurements from
//! known parameters (noise-free and with Gaussian noise) on hand-written planar arm regressors,
//! dense least squares, a spatial arm carrying a payload, and pose selection.
//!
//! Planar arms (joints about z, gravity G along −y, θₖ = q₁ + … + qₖ, link k of length lₖ,
//! centre of mass (cxₖ, cyₖ) in its frame): `V = G Σₖ [aₖ sin θₖ + bₖ cos θₖ]` with the base
//! parameters `aₖ = mₖ cxₖ + (Σ_{j>k} mⱼ) lₖ`, `bₖ = mₖ cyₖ`, so `τᵢ = ∂V/∂qᵢ =
//! G Σ_{k≥i} (aₖ cos θₖ − bₖ sin θₖ)`. The 2R arm has the four base parameters
//! `(m₁cx₁ + m₂l₁, m₁cy₁, m₂cx₂, m₂cy₂)`, the 3R arm six.

#[allow(dead_code)]
#[path = "support/spatial.rs"]
mod spatial;
#[allow(dead_code)]
mod support;

use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector2, Vector3, Vector4};
use spatial::SpatialArm;
use statics_runtime::identify::{
    identify, identify_payload, identify_with_known, payload_regressor, select_poses,
    select_poses_with_options, IdentifyError, IdentifyOptions, PayloadOptions, Sample,
    SelectionOptions,
};
use statics_runtime::{ConstrainedStatics, Wrench};
use std::f64::consts::PI;

const G: f64 = 9.81;

// ---------------------------------------------------------------------------------------------
// An allocator that counts this thread's allocations (the tests run in parallel threads).

struct Counting;

thread_local! {
    static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

unsafe impl std::alloc::GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.with(|c| c.get());
    let out = f();
    (out, ALLOCATIONS.with(|c| c.get()) - before)
}

// ---------------------------------------------------------------------------------------------
// Deterministic noise: SplitMix64 and Box–Muller.

struct Noise {
    state: u64,
    spare: Option<f64>,
}

impl Noise {
    fn new(seed: u64) -> Self {
        Noise {
            state: seed.wrapping_mul(0x2545_F491_4F6C_DD1D) ^ 0x1234_5678,
            spare: None,
        }
    }
    fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in (0, 1).
    fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    /// Uniform in (lo, hi).
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    /// Standard normal (Box–Muller, both values used).
    fn normal(&mut self) -> f64 {
        if let Some(x) = self.spare.take() {
            return x;
        }
        let (u1, u2) = (self.uniform(), self.uniform());
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (2.0 * PI * u2).sin_cos();
        self.spare = Some(r * s);
        r * c
    }
    fn pose<const N: usize>(&mut self) -> SVector<f64, N> {
        SVector::from_fn(|_, _| self.range(-PI, PI))
    }
}

#[test]
fn noise_generator_is_standard_normal() {
    let mut n = Noise::new(7);
    let k = 200_000;
    let xs: Vec<f64> = (0..k).map(|_| n.normal()).collect();
    let mean = xs.iter().sum::<f64>() / k as f64;
    let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / k as f64;
    let within = xs.iter().filter(|x| x.abs() <= 2.0).count() as f64 / k as f64;
    println!("mean {mean:.4}, variance {var:.4}, P(|x| <= 2) {within:.4}");
    assert!(mean.abs() < 0.01 && (var - 1.0).abs() < 0.01 && (within - 0.9545).abs() < 0.003);
}

// ---------------------------------------------------------------------------------------------
// Planar arms.

/// Base regressor of the planar arm with `N` links (`N × 2N`, columns `(aₖ, bₖ)` per link).
fn planar<const N: usize, const B: usize>(q: &SVector<f64, N>) -> SMatrix<f64, N, B> {
    assert_eq!(B, 2 * N);
    let mut th = [0.0; N];
    let mut acc = 0.0;
    for k in 0..N {
        acc += q[k];
        th[k] = acc;
    }
    let mut y = SMatrix::<f64, N, B>::zeros();
    for i in 0..N {
        for (k, t) in th.iter().enumerate().skip(i) {
            let (s, c) = t.sin_cos();
            y[(i, 2 * k)] = G * c;
            y[(i, 2 * k + 1)] = -G * s;
        }
    }
    y
}

fn regressor_2r(q: &Vector2<f64>) -> SMatrix<f64, 2, 4> {
    planar::<2, 4>(q)
}

fn regressor_3r(q: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
    planar::<3, 6>(q)
}

/// Base parameters of a planar arm from link lengths, masses and centres of mass.
fn base_parameters<const N: usize, const B: usize>(
    lengths: [f64; N],
    masses: [f64; N],
    coms: [[f64; 2]; N],
) -> SVector<f64, B> {
    let mut p = SVector::<f64, B>::zeros();
    for k in 0..N {
        let outboard: f64 = masses[k + 1..].iter().sum();
        p[2 * k] = masses[k] * coms[k][0] + outboard * lengths[k];
        p[2 * k + 1] = masses[k] * coms[k][1];
    }
    p
}

/// The 2R arm's parameters: l₁ = 1, m = (2, 1), c₁ = (0.45, 0.02), c₂ = (0.3, −0.01):
/// π = (1.9, 0.04, 0.3, −0.01).
fn truth_2r() -> Vector4<f64> {
    base_parameters([1.0, 0.7], [2.0, 1.0], [[0.45, 0.02], [0.3, -0.01]])
}

/// The 3R arm's parameters: l = (0.8, 0.6, 0.4), m = (3, 2, 1), centres of mass off axis.
fn truth_3r() -> SVector<f64, 6> {
    base_parameters(
        [0.8, 0.6, 0.4],
        [3.0, 2.0, 1.0],
        [[0.35, 0.03], [0.28, -0.02], [0.15, 0.01]],
    )
}

/// Samples at `poses` with torques `Y π + σ ∘ noise`.
fn samples<const N: usize, const B: usize>(
    poses: &[SVector<f64, N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    truth: &SVector<f64, B>,
    sigma: &SVector<f64, N>,
    noise: &mut Noise,
) -> Vec<Sample<N>> {
    poses
        .iter()
        .map(|q| {
            let eps = SVector::<f64, N>::from_fn(|i, _| sigma[i] * noise.normal());
            (*q, regressor(q) * truth + eps)
        })
        .collect()
}

fn poses<const N: usize>(count: usize, seed: u64) -> Vec<SVector<f64, N>> {
    let mut n = Noise::new(seed);
    (0..count).map(|_| n.pose()).collect()
}

#[test]
fn noise_free_recovery() {
    let truth = truth_2r();
    let ps = poses::<2>(15, 1);
    let s = samples(
        &ps,
        regressor_2r,
        &truth,
        &Vector2::zeros(),
        &mut Noise::new(0),
    );
    let fit = identify(&s, regressor_2r, &IdentifyOptions::default()).unwrap();
    let err = (fit.parameters - truth).amax();
    println!(
        "2R: max error {err:e}, residual rms {:e}, condition number {:.3}, sigma^2 {:e}",
        fit.residual_rms, fit.condition_number, fit.noise_variance
    );
    assert!(err < 1e-12);
    assert!(fit.residual_rms < 1e-13 && fit.max_residual < 1e-13);
    assert_eq!(
        (fit.samples, fit.equations, fit.degrees_of_freedom),
        (15, 30, 26)
    );
    assert!(fit.std_devs.amax() < 1e-13);

    let truth = truth_3r();
    let ps = poses::<3>(20, 2);
    let s = samples(
        &ps,
        regressor_3r,
        &truth,
        &Vector3::zeros(),
        &mut Noise::new(0),
    );
    let fit = identify(&s, regressor_3r, &IdentifyOptions::default()).unwrap();
    let err = (fit.parameters - truth).amax();
    println!(
        "3R: max error {err:e}, condition number {:.3}",
        fit.condition_number
    );
    assert!(err < 1e-12);
    assert_eq!(fit.degrees_of_freedom, 60 - 6);
}

/// The stacked weighted, scaled regressor and right-hand side, dense.
fn dense<const N: usize, const B: usize>(
    samples: &[Sample<N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    known: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    w: &SVector<f64, N>,
) -> (DMatrix<f64>, DVector<f64>) {
    let active: Vec<usize> = (0..N).filter(|&i| w[i] > 0.0).collect();
    let rows = samples.len() * active.len();
    let mut a = DMatrix::<f64>::zeros(rows, B);
    let mut y = DVector::<f64>::zeros(rows);
    let mut r = 0;
    for (q, t) in samples {
        let yq = regressor(q);
        let k = known(q);
        for &i in &active {
            for j in 0..B {
                a[(r, j)] = w[i] * yq[(i, j)];
            }
            y[r] = w[i] * (t[i] - k[i]);
            r += 1;
        }
    }
    (a, y)
}

#[test]
fn matches_dense_weighted_least_squares() {
    let truth = truth_3r();
    let ps = poses::<3>(12, 3);
    let sigma = Vector3::new(0.08, 0.05, 0.02);
    let s = samples(&ps, regressor_3r, &truth, &sigma, &mut Noise::new(3));
    let options = IdentifyOptions {
        weights: sigma.map(|x| 1.0 / x),
        scales: SVector::<f64, 6>::from([2.0, 0.1, 1.0, 0.05, 0.2, 0.01]),
        rank_tolerance: None,
    };
    let fit = identify(&s, regressor_3r, &options).unwrap();

    let (a, y) = dense(&s, regressor_3r, |_| Vector3::zeros(), &options.weights);
    let svd = a.clone().svd(true, true);
    let x = svd.solve(&y, 1e-14).unwrap();
    let r = &y - &a * &x;
    let dof = (a.nrows() - 6) as f64;
    let var = r.norm_squared() / dof;
    let cof = (a.transpose() * &a).try_inverse().unwrap();
    let sv = svd.singular_values.as_slice().to_vec();
    let kappa =
        sv.iter().cloned().fold(0.0, f64::max) / sv.iter().cloned().fold(f64::INFINITY, f64::min);
    let dx = (0..6)
        .map(|j| (fit.parameters[j] - x[j]).abs() / fit.std_devs[j])
        .fold(0.0, f64::max);
    let dc = (0..6)
        .flat_map(|j| (0..6).map(move |l| (j, l)))
        .map(|(j, l)| {
            (fit.cofactor[(j, l)] - cof[(j, l)]).abs() / (cof[(j, j)] * cof[(l, l)]).sqrt()
        })
        .fold(0.0, f64::max);
    println!(
        "parameters vs dense: {dx:e} std devs; cofactor {dc:e}; sigma^2 {} vs {var}; kappa (unscaled) {kappa:.2}, (scaled) {:.2}",
        fit.noise_variance, fit.condition_number
    );
    assert!(dx < 1e-9 && dc < 1e-9);
    assert!((fit.noise_variance - var).abs() < 1e-9 * var);
    assert!((fit.residual_rms - (r.norm_squared() / a.nrows() as f64).sqrt()).abs() < 1e-9);
    for j in 0..6 {
        let sd = (var * cof[(j, j)]).sqrt();
        assert!((fit.std_devs[j] - sd).abs() < 1e-8 * sd);
        assert!((fit.covariance[(j, j)] - sd * sd).abs() < 1e-8 * sd * sd);
    }
    // The unweighted residuals, directly.
    let unweighted: f64 = s
        .iter()
        .map(|(q, t)| (t - regressor_3r(q) * fit.parameters).norm_squared())
        .sum();
    assert!((fit.unweighted_residual_rms - (unweighted / 36.0).sqrt()).abs() < 1e-12);
}

#[test]
fn standard_deviations_are_calibrated() {
    // 20 fixed poses, noise σ = (0.05, 0.02) N·m, weights 1/σ; 200 noise seeds.
    let truth = truth_2r();
    let ps = poses::<2>(20, 11);
    let sigma = Vector2::new(0.05, 0.02);
    let options = IdentifyOptions {
        weights: sigma.map(|x| 1.0 / x),
        ..IdentifyOptions::default()
    };
    let (mut z, mut z_known, mut variances) = (Vec::new(), Vec::new(), Vec::new());
    for seed in 0..200 {
        let s = samples(
            &ps,
            regressor_2r,
            &truth,
            &sigma,
            &mut Noise::new(1000 + seed),
        );
        let fit = identify(&s, regressor_2r, &options).unwrap();
        assert_eq!(fit.degrees_of_freedom, 36);
        variances.push(fit.noise_variance);
        for j in 0..4 {
            let e = fit.parameters[j] - truth[j];
            z.push(e / fit.std_devs[j]);
            // With weights 1/σ the cofactor is the exact covariance.
            z_known.push(e / fit.cofactor[(j, j)].sqrt());
        }
    }
    let stats = |v: &[f64]| {
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0);
        let within = v.iter().filter(|x| x.abs() <= 2.0).count() as f64 / n;
        (mean, var, within)
    };
    let (mean, var, within) = stats(&z);
    let (mean_k, var_k, within_k) = stats(&z_known);
    let mean_sigma2 = variances.iter().sum::<f64>() / variances.len() as f64;
    println!(
        "estimated sigma: within 2 std {within:.4}, mean {mean:.4}, variance {var:.4}; \
         known sigma: within {within_k:.4}, mean {mean_k:.4}, variance {var_k:.4}; \
         mean sigma^2 {mean_sigma2:.4}"
    );
    assert!((0.90..=0.99).contains(&within), "{within}");
    assert!(mean.abs() < 0.15 && (0.8..=1.3).contains(&var));
    assert!((0.90..=0.99).contains(&within_k));
    assert!(mean_k.abs() < 0.15 && (0.8..=1.25).contains(&var_k));
    assert!((mean_sigma2 - 1.0).abs() < 0.08);
}

#[test]
fn not_excited_names_the_unseen_parameter() {
    let truth = truth_2r();
    let ps = poses::<2>(15, 5);
    let case = |map: &dyn Fn(&Vector2<f64>) -> Vector2<f64>| {
        let held: Vec<Vector2<f64>> = ps.iter().map(map).collect();
        let s = samples(
            &held,
            regressor_2r,
            &truth,
            &Vector2::zeros(),
            &mut Noise::new(0),
        );
        identify(&s, regressor_2r, &IdentifyOptions::default()).unwrap_err()
    };
    // Shoulder held at 0 (link 1 horizontal): m₁cy₁ has no lever arm.
    let e = case(&|q| Vector2::new(0.0, q[1]));
    println!("shoulder at 0: {e}");
    assert!(matches!(
        e,
        IdentifyError::NotExcited { rank: 3, unexcited: 1, smallest_singular_value, tolerance }
            if smallest_singular_value <= tolerance
    ));
    // Shoulder held at 1.2 rad: only a₁ cos 1.2 − b₁ sin 1.2 is seen; the unseen direction
    // (sin 1.2, cos 1.2) = (0.93, 0.36) is mostly a₁.
    let e = case(&|q| Vector2::new(1.2, q[1]));
    println!("shoulder at 1.2: {e}");
    assert!(matches!(
        e,
        IdentifyError::NotExcited {
            rank: 3,
            unexcited: 0,
            ..
        }
    ));
    // Link 2 kept horizontal (θ₂ = q₁ + q₂ = 0): m₂cy₂ unseen.
    let e = case(&|q| Vector2::new(q[0], -q[0]));
    println!("link 2 horizontal: {e}");
    assert!(matches!(
        e,
        IdentifyError::NotExcited {
            rank: 3,
            unexcited: 3,
            ..
        }
    ));
    // 3R with the shoulder fixed at 0: m₁cy₁ (index 1).
    let ps3: Vec<Vector3<f64>> = poses::<3>(15, 6)
        .iter()
        .map(|q| Vector3::new(0.0, q[1], q[2]))
        .collect();
    let s = samples(
        &ps3,
        regressor_3r,
        &truth_3r(),
        &Vector3::zeros(),
        &mut Noise::new(0),
    );
    let e = identify(&s, regressor_3r, &IdentifyOptions::default()).unwrap_err();
    println!("3R shoulder at 0: {e}");
    assert!(matches!(
        e,
        IdentifyError::NotExcited {
            rank: 5,
            unexcited: 1,
            ..
        }
    ));
}

#[test]
fn rank_tolerance_rejects_barely_excited_parameters() {
    // The shoulder moves by ±1e-6 rad only: full rank to rounding, but barely.
    let truth = truth_2r();
    let held: Vec<Vector2<f64>> = poses::<2>(15, 5)
        .iter()
        .enumerate()
        .map(|(k, q)| Vector2::new(if k % 2 == 0 { 1e-6 } else { -1e-6 }, q[1]))
        .collect();
    let s = samples(
        &held,
        regressor_2r,
        &truth,
        &Vector2::zeros(),
        &mut Noise::new(0),
    );
    let fit = identify(&s, regressor_2r, &IdentifyOptions::default()).unwrap();
    println!(
        "barely excited: condition number {:e}",
        fit.condition_number
    );
    assert!(fit.condition_number > 1e5);
    let strict = IdentifyOptions {
        rank_tolerance: Some(1e-4),
        ..IdentifyOptions::default()
    };
    let e = identify(&s, regressor_2r, &strict).unwrap_err();
    assert!(matches!(
        e,
        IdentifyError::NotExcited {
            rank: 3,
            unexcited: 1,
            ..
        }
    ));
}

#[test]
fn known_torque_is_subtracted() {
    // A joint spring on the elbow, τ_s = k (q₂ − 0.3), known.
    let truth = truth_2r();
    let ps = poses::<2>(15, 8);
    let spring = |q: &Vector2<f64>| Vector2::new(0.0, 4.0 * (q[1] - 0.3));
    let s: Vec<Sample<2>> = samples(
        &ps,
        regressor_2r,
        &truth,
        &Vector2::zeros(),
        &mut Noise::new(0),
    )
    .into_iter()
    .map(|(q, t)| (q, t + spring(&q)))
    .collect();
    let fit = identify_with_known(&s, regressor_2r, spring, &IdentifyOptions::default()).unwrap();
    assert!((fit.parameters - truth).amax() < 1e-12);
    let biased = identify(&s, regressor_2r, &IdentifyOptions::default()).unwrap();
    println!(
        "with the spring known: residual {:e}; ignored: residual {:.3}, error {:.3}",
        fit.residual_rms,
        biased.residual_rms,
        (biased.parameters - truth).amax()
    );
    assert!(biased.residual_rms > 1.0 && biased.noise_variance > 1.0);
}

#[test]
fn zero_weight_leaves_a_joint_out() {
    let truth = truth_2r();
    let ps = poses::<2>(15, 9);
    let s: Vec<Sample<2>> = samples(
        &ps,
        regressor_2r,
        &truth,
        &Vector2::zeros(),
        &mut Noise::new(0),
    )
    .into_iter()
    .map(|(q, t)| (q, Vector2::new(t[0], t[1] + 5.0))) // a broken elbow sensor
    .collect();
    let options = IdentifyOptions {
        weights: Vector2::new(1.0, 0.0),
        ..IdentifyOptions::default()
    };
    let fit = identify(&s, regressor_2r, &options).unwrap();
    assert!((fit.parameters - truth).amax() < 1e-12);
    assert_eq!((fit.equations, fit.degrees_of_freedom), (15, 11));
    assert!(fit.max_residual < 1e-12);
    let all = identify(&s, regressor_2r, &IdentifyOptions::default()).unwrap();
    assert!(all.max_residual > 1.0);
}

#[test]
fn scales_change_the_condition_number_not_the_estimate() {
    let truth = truth_3r();
    let ps = poses::<3>(10, 10);
    let sigma = Vector3::repeat(0.03);
    let s = samples(&ps, regressor_3r, &truth, &sigma, &mut Noise::new(10));
    let plain = identify(&s, regressor_3r, &IdentifyOptions::default()).unwrap();
    let scaled = IdentifyOptions {
        scales: SVector::<f64, 6>::from([100.0, 0.01, 1.0, 1.0, 1e3, 1e-3]),
        ..IdentifyOptions::default()
    };
    let other = identify(&s, regressor_3r, &scaled).unwrap();
    println!(
        "condition number: unit scales {:.3}, skewed scales {:.3e}",
        plain.condition_number, other.condition_number
    );
    for j in 0..6 {
        assert!((plain.parameters[j] - other.parameters[j]).abs() < 1e-9 * plain.std_devs[j]);
        assert!((plain.std_devs[j] - other.std_devs[j]).abs() < 1e-8 * plain.std_devs[j]);
    }
    assert!(other.condition_number > 1e4 * plain.condition_number);
}

#[test]
fn exactly_determined_fit_has_unknown_variance() {
    let truth = truth_2r();
    let ps = [Vector2::new(0.3, 1.1), Vector2::new(-0.9, -0.4)];
    let s = samples(
        &ps,
        regressor_2r,
        &truth,
        &Vector2::zeros(),
        &mut Noise::new(0),
    );
    let fit = identify(&s, regressor_2r, &IdentifyOptions::default()).unwrap();
    assert!((fit.parameters - truth).amax() < 1e-12);
    assert_eq!(fit.degrees_of_freedom, 0);
    assert_eq!(fit.noise_variance, f64::INFINITY);
    assert!(fit.std_devs.iter().all(|s| *s == f64::INFINITY));
    assert!(fit.covariance.iter().all(|s| *s == f64::INFINITY));
    assert!(fit.cofactor.iter().all(|c| c.is_finite()));
}

#[test]
fn errors() {
    let truth = truth_2r();
    let ps = poses::<2>(6, 12);
    let good = samples(
        &ps,
        regressor_2r,
        &truth,
        &Vector2::zeros(),
        &mut Noise::new(0),
    );
    let opts = IdentifyOptions::<2, 4>::default();
    assert_eq!(
        identify(&[], regressor_2r, &opts).unwrap_err(),
        IdentifyError::NoSamples
    );
    let mut bad = good.clone();
    bad[2].0[1] = f64::NAN;
    assert_eq!(
        identify(&bad, regressor_2r, &opts).unwrap_err(),
        IdentifyError::NonFiniteSample { sample: 2 }
    );
    let mut bad = good.clone();
    bad[1].1[0] = f64::INFINITY;
    assert_eq!(
        identify(&bad, regressor_2r, &opts).unwrap_err(),
        IdentifyError::NonFiniteSample { sample: 1 }
    );
    let nan_at_3 = |q: &Vector2<f64>| {
        let mut y = regressor_2r(q);
        if *q == ps[3] {
            y[(1, 2)] = f64::NAN;
        }
        y
    };
    assert_eq!(
        identify(&good, nan_at_3, &opts).unwrap_err(),
        IdentifyError::NonFiniteEvaluation {
            sample: 3,
            what: "regressor"
        }
    );
    assert_eq!(
        identify_with_known(&good, regressor_2r, |_| Vector2::new(0.0, f64::NAN), &opts)
            .unwrap_err(),
        IdentifyError::NonFiniteEvaluation {
            sample: 0,
            what: "known torque"
        }
    );
    assert_eq!(
        identify(&good[..1], regressor_2r, &opts).unwrap_err(),
        IdentifyError::TooFewEquations {
            equations: 2,
            parameters: 4
        }
    );
    let one_joint = IdentifyOptions {
        weights: Vector2::new(0.0, 1.0),
        ..opts
    };
    assert_eq!(
        identify(&good[..3], regressor_2r, &one_joint).unwrap_err(),
        IdentifyError::TooFewEquations {
            equations: 3,
            parameters: 4
        }
    );
    let invalid = [
        IdentifyOptions {
            weights: Vector2::new(1.0, -1.0),
            ..opts
        },
        IdentifyOptions {
            weights: Vector2::zeros(),
            ..opts
        },
        IdentifyOptions {
            weights: Vector2::new(f64::NAN, 1.0),
            ..opts
        },
        IdentifyOptions {
            scales: Vector4::new(1.0, 0.0, 1.0, 1.0),
            ..opts
        },
        IdentifyOptions {
            scales: Vector4::new(1.0, -2.0, 1.0, 1.0),
            ..opts
        },
        IdentifyOptions {
            rank_tolerance: Some(-1e-3),
            ..opts
        },
        IdentifyOptions {
            rank_tolerance: Some(f64::NAN),
            ..opts
        },
    ];
    for o in &invalid {
        let e = o.validate().unwrap_err();
        assert!(matches!(e, IdentifyError::InvalidOption { .. }));
        assert_eq!(identify(&good, regressor_2r, o).unwrap_err(), e);
        println!("{e}");
    }
    assert!(opts.validate().is_ok());

    // Payload: options and gravity.
    let arm = SpatialArm::new();
    let tool = SpatialArm::frame("tool").unwrap();
    let s4: Vec<Sample<4>> = poses::<4>(5, 1)
        .iter()
        .map(|q| (*q, arm.gravity_torque(q)))
        .collect();
    for o in [
        PayloadOptions {
            min_mass: -1.0,
            ..PayloadOptions::default()
        },
        PayloadOptions {
            mass_significance: f64::INFINITY,
            ..PayloadOptions::default()
        },
        PayloadOptions {
            weights: SVector::zeros(),
            ..PayloadOptions::default()
        },
    ] {
        let e = identify_payload(&arm, tool, &spatial::gravity(), &s4, &o).unwrap_err();
        assert!(matches!(e, IdentifyError::InvalidOption { .. }), "{e}");
    }
    assert_eq!(
        identify_payload(
            &arm,
            tool,
            &Vector3::new(0.0, f64::NAN, 0.0),
            &s4,
            &PayloadOptions::default()
        )
        .unwrap_err(),
        IdentifyError::NonFiniteInput { what: "gravity" }
    );
    // Zero gravity: nothing is excited.
    let e = identify_payload(
        &arm,
        tool,
        &Vector3::zeros(),
        &s4,
        &PayloadOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(e, IdentifyError::NotExcited { rank: 0, .. }),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------------
// Payload.

/// A payload of 1.7 kg at c = (0.05, −0.03, 0.12) m in the tool frame.
const PAYLOAD_MASS: f64 = 1.7;
fn payload_com() -> Vector3<f64> {
    Vector3::new(0.05, -0.03, 0.12)
}

#[test]
fn spatial_arm_is_consistent() {
    // The hand-written arm: gravity torque = ∂V/∂q and linear Jacobian = ∂p/∂q, by central
    // differences.
    let arm = SpatialArm::new().with_payload(PAYLOAD_MASS, payload_com());
    let tool = SpatialArm::frame("tool").unwrap();
    let h = 1e-6;
    for q in poses::<4>(5, 21) {
        let g = arm.gravity_torque(&q);
        let jac = arm.frame_jacobian(tool, &q);
        for j in 0..4 {
            let mut e = SVector::<f64, 4>::zeros();
            e[j] = h;
            let dv = (arm.potential(&(q + e)) - arm.potential(&(q - e))) / (2.0 * h);
            assert!((dv - g[j]).abs() < 1e-7, "{dv} {}", g[j]);
            let dp = (arm.frame_position(tool, &(q + e)) - arm.frame_position(tool, &(q - e)))
                / (2.0 * h);
            assert!((dp - jac.fixed_view::<3, 1>(0, j)).amax() < 1e-8);
        }
    }
}

#[test]
fn payload_torque_is_the_weight_applied_to_the_robot() {
    // The payload's holding torque (the arm with the payload minus the arm without) equals
    // Jᵀw of its weight applied to the robot, and the payload regressor times (m, m c).
    let arm = SpatialArm::new();
    let loaded = arm.with_payload(PAYLOAD_MASS, payload_com());
    let tool = SpatialArm::frame("tool").unwrap();
    let gamma = spatial::gravity();
    let theta = Vector4::new(
        PAYLOAD_MASS,
        PAYLOAD_MASS * payload_com().x,
        PAYLOAD_MASS * payload_com().y,
        PAYLOAD_MASS * payload_com().z,
    );
    for q in poses::<4>(10, 22) {
        let tau = loaded.gravity_torque(&q) - arm.gravity_torque(&q);
        let rc = arm.frame_rotation(tool, &q) * payload_com();
        let weight = gamma * PAYLOAD_MASS;
        let load = Wrench::applied_to_robot(weight, rc.cross(&weight));
        let by_wrench = arm.frame_wrench_torque(tool, &q, &load);
        let by_regressor = payload_regressor(&arm, tool, &gamma, &q) * theta;
        assert!((tau - by_wrench).amax() < 1e-12);
        assert!((tau - by_regressor).amax() < 1e-12);
    }
}

fn payload_samples(poses: &[SVector<f64, 4>], sigma: f64, noise: &mut Noise) -> Vec<Sample<4>> {
    let loaded = SpatialArm::new().with_payload(PAYLOAD_MASS, payload_com());
    poses
        .iter()
        .map(|q| {
            let eps = SVector::<f64, 4>::from_fn(|_, _| sigma * noise.normal());
            (*q, loaded.gravity_torque(q) + eps)
        })
        .collect()
}

#[test]
fn payload_noise_free_recovery() {
    let arm = SpatialArm::new();
    let tool = SpatialArm::frame("tool").unwrap();
    let ps = poses::<4>(12, 23);
    let s = payload_samples(&ps, 0.0, &mut Noise::new(0));
    let p = identify_payload(
        &arm,
        tool,
        &spatial::gravity(),
        &s,
        &PayloadOptions::default(),
    )
    .unwrap();
    let com = p.com.unwrap();
    println!(
        "mass error {:e}, com error {:e}, condition number {:.2}, residual {:e}",
        p.mass - PAYLOAD_MASS,
        (com - payload_com()).amax(),
        p.condition_number,
        p.residual_rms
    );
    assert!((p.mass - PAYLOAD_MASS).abs() < 1e-12);
    assert!((com - payload_com()).amax() < 1e-12);
    assert!((p.first_moment - payload_com() * PAYLOAD_MASS).amax() < 1e-12);
    assert!(p.residual_rms < 1e-12);
    assert_eq!(p.fit.degrees_of_freedom, 48 - 4);
}

#[test]
fn payload_statistics() {
    // 30 fixed poses, noise 0.02 N·m on every joint, 200 seeds: the mass and the centre of mass
    // within two of their reported standard deviations about 95 % of the time.
    let arm = SpatialArm::new();
    let tool = SpatialArm::frame("tool").unwrap();
    let ps = poses::<4>(30, 24);
    let sigma = 0.02;
    let (mut within, mut total) = (0usize, 0usize);
    let mut z = Vec::new();
    let (mut sd_m, mut sd_c) = (0.0, Vector3::zeros());
    for seed in 0..200 {
        let s = payload_samples(&ps, sigma, &mut Noise::new(5000 + seed));
        let p = identify_payload(
            &arm,
            tool,
            &spatial::gravity(),
            &s,
            &PayloadOptions::default(),
        )
        .unwrap();
        let (com, com_sd) = (p.com.unwrap(), p.com_std_devs.unwrap());
        let mut errs = vec![(p.mass - PAYLOAD_MASS) / p.mass_std_dev];
        for i in 0..3 {
            errs.push((com[i] - payload_com()[i]) / com_sd[i]);
        }
        within += errs.iter().filter(|e| e.abs() <= 2.0).count();
        total += errs.len();
        z.extend(errs);
        sd_m += p.mass_std_dev / 200.0;
        sd_c += com_sd / 200.0;
    }
    let fraction = within as f64 / total as f64;
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let var = z.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (z.len() - 1) as f64;
    println!(
        "payload: within 2 std {fraction:.4}, mean {mean:.4}, variance {var:.4}; \
         mean std devs m {sd_m:.4} kg, c {:.4} {:.4} {:.4} m",
        sd_c.x, sd_c.y, sd_c.z
    );
    assert!((0.90..=0.99).contains(&fraction));
    assert!(mean.abs() < 0.15 && (0.8..=1.3).contains(&var));
}

#[test]
fn absent_payload_has_no_centre_of_mass() {
    let arm = SpatialArm::new();
    let tool = SpatialArm::frame("tool").unwrap();
    let ps = poses::<4>(20, 25);
    // Noise-free: m = 0 to rounding, below min_mass.
    let s: Vec<Sample<4>> = ps.iter().map(|q| (*q, arm.gravity_torque(q))).collect();
    let p = identify_payload(
        &arm,
        tool,
        &spatial::gravity(),
        &s,
        &PayloadOptions::default(),
    )
    .unwrap();
    println!("no payload, noise-free: m = {:e}", p.mass);
    assert!(p.mass.abs() < 1e-12 && p.com.is_none() && p.com_std_devs.is_none());
    // Noisy: m within its noise, not significant.
    let mut n = Noise::new(26);
    let s: Vec<Sample<4>> = ps
        .iter()
        .map(|q| {
            (
                *q,
                arm.gravity_torque(q) + SVector::from_fn(|_, _| 0.02 * n.normal()),
            )
        })
        .collect();
    let p = identify_payload(
        &arm,
        tool,
        &spatial::gravity(),
        &s,
        &PayloadOptions::default(),
    )
    .unwrap();
    println!("no payload, noisy: m = {:e} ± {:e}", p.mass, p.mass_std_dev);
    assert!(p.mass.abs() <= 3.0 * p.mass_std_dev && p.com.is_none());
    // Without the significance test the (meaningless) centre is reported.
    let loose = PayloadOptions {
        mass_significance: 0.0,
        min_mass: 0.0,
        ..PayloadOptions::default()
    };
    let p = identify_payload(&arm, tool, &spatial::gravity(), &s, &loose).unwrap();
    assert!(p.com.is_some());
}

#[test]
fn planar_payload_cannot_see_the_axial_offset() {
    use support::Arm2R;
    let arm = Arm2R::<0> { planes: [] };
    let ee = Arm2R::<0>::frame("ee").unwrap();
    let gamma = Vector3::new(0.0, -support::G, 0.0);
    let (m, c) = (0.8, Vector3::new(0.07, 0.02, 0.05));
    let s: Vec<Sample<2>> = poses::<2>(10, 27)
        .iter()
        .map(|q| {
            let rc = arm.frame_rotation(ee, q) * c;
            let load = Wrench::applied_to_robot(gamma * m, rc.cross(&(gamma * m)));
            (
                *q,
                arm.gravity_torque(q) + arm.frame_wrench_torque(ee, q, &load),
            )
        })
        .collect();
    let e = identify_payload(&arm, ee, &gamma, &s, &PayloadOptions::default()).unwrap_err();
    println!("planar payload: {e}");
    assert!(matches!(
        e,
        IdentifyError::NotExcited {
            rank: 3,
            unexcited: 3,
            ..
        }
    ));
    // The first three columns with identify_with_known: (m, m cx, m cy).
    let fit = identify_with_known(
        &s,
        |q| {
            payload_regressor(&arm, ee, &gamma, q)
                .fixed_columns::<3>(0)
                .into_owned()
        },
        |q| arm.gravity_torque(q),
        &IdentifyOptions::default(),
    )
    .unwrap();
    let expected = Vector3::new(m, m * c.x, m * c.y);
    assert!((fit.parameters - expected).amax() < 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Pose selection.

/// Condition number of the stacked regressor of `chosen`, by a dense SVD.
fn dense_kappa<const N: usize, const B: usize>(
    candidates: &[SVector<f64, N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    chosen: &[usize],
) -> f64 {
    let s: Vec<Sample<N>> = chosen
        .iter()
        .map(|&i| (candidates[i], SVector::zeros()))
        .collect();
    let (a, _) = dense(&s, regressor, |_| SVector::zeros(), &SVector::repeat(1.0));
    let sv = a.svd(false, false).singular_values;
    sv.max() / sv.min()
}

/// 80 candidates of the 3R arm: the first 10 bunched around one pose, the rest spread out.
fn candidates_3r() -> Vec<Vector3<f64>> {
    let mut n = Noise::new(31);
    let mut c: Vec<Vector3<f64>> = (0..10)
        .map(|_| Vector3::new(0.3, 0.2, -0.1) + Vector3::from_fn(|_, _| n.range(-0.05, 0.05)))
        .collect();
    c.extend((0..70).map(|_| n.pose::<3>()));
    c
}

#[test]
fn pose_selection_beats_the_naive_choice() {
    let cands = candidates_3r();
    let count = 8;
    let mut out = [0usize; 8];
    let sel = select_poses(&cands, regressor_3r, count, &mut out).unwrap();
    let mut sorted = out.to_vec();
    sorted.sort_unstable();
    sorted.dedup();
    assert_eq!(sorted.len(), count);
    assert!(out.iter().all(|&i| i < cands.len()));

    let kappa = dense_kappa(&cands, regressor_3r, &out);
    let naive = dense_kappa(&cands, regressor_3r, &(0..count).collect::<Vec<_>>());
    // Best of 500 random subsets.
    let mut n = Noise::new(32);
    let mut best_random = f64::INFINITY;
    for _ in 0..500 {
        let mut pick: Vec<usize> = Vec::new();
        while pick.len() < count {
            let i = (n.uniform() * cands.len() as f64) as usize;
            if !pick.contains(&i) {
                pick.push(i);
            }
        }
        best_random = best_random.min(dense_kappa(&cands, regressor_3r, &pick));
    }
    println!(
        "selected {out:?}: kappa {:.4} (greedy {:.4}, naive {:.4e}, best of 500 random {best_random:.4}); \
         {} exchanges in {} sweeps, converged {}, {} regressor calls",
        sel.condition_number,
        sel.greedy_condition_number,
        sel.naive_condition_number,
        sel.exchanges,
        sel.sweeps,
        sel.converged,
        sel.evaluations
    );
    assert!((sel.condition_number - kappa).abs() < 1e-9 * kappa);
    assert!((sel.naive_condition_number - naive).abs() < 1e-6 * naive);
    assert!(sel.condition_number <= sel.greedy_condition_number);
    assert!(sel.condition_number < 0.05 * sel.naive_condition_number);
    assert!(sel.condition_number <= best_random);
    assert!(sel.converged);

    // A local optimum: no single swap lowers the condition number.
    for i in 0..count {
        for c in 0..cands.len() {
            if out.contains(&c) {
                continue;
            }
            let mut swapped = out;
            swapped[i] = c;
            assert!(dense_kappa(&cands, regressor_3r, &swapped) >= kappa * (1.0 - 1e-8));
        }
    }

    // Identification at the selected poses is sharper than at the naive ones.
    let sigma = Vector3::repeat(0.02);
    let chosen: Vec<Vector3<f64>> = out.iter().map(|&i| cands[i]).collect();
    let naive_poses: Vec<Vector3<f64>> = cands[..count].to_vec();
    let truth = truth_3r();
    let fit = |p: &[Vector3<f64>]| {
        let s = samples(p, regressor_3r, &truth, &sigma, &mut Noise::new(33));
        identify(&s, regressor_3r, &IdentifyOptions::default()).unwrap()
    };
    let (good, bad) = (fit(&chosen), fit(&naive_poses));
    // Noise-free standard deviations: √Cⱼⱼ σ.
    let sd = |f: &statics_runtime::identify::Identification<6>| {
        SVector::<f64, 6>::from_fn(|j, _| f.cofactor[(j, j)].sqrt() * 0.02)
    };
    println!(
        "largest std dev at the selected poses {:.3e}, at the naive ones {:.3e}",
        sd(&good).amax(),
        sd(&bad).amax()
    );
    assert!(sd(&good).amax() < 0.1 * sd(&bad).amax());
}

#[test]
fn pose_selection_with_weights_and_all_candidates() {
    let cands = candidates_3r();
    // Weights change the regressor the selection conditions.
    let options = SelectionOptions {
        weights: Vector3::new(1.0, 2.0, 5.0),
        ..SelectionOptions::default()
    };
    let mut out = [0usize; 6];
    let sel = select_poses_with_options(&cands, regressor_3r, 6, &mut out, &options).unwrap();
    let weighted = |q: &Vector3<f64>| {
        let mut y = regressor_3r(q);
        for j in 0..6 {
            y[(1, j)] *= 2.0;
            y[(2, j)] *= 5.0;
        }
        y
    };
    let kappa = dense_kappa(&cands, weighted, &out);
    println!("weighted: kappa {:.4}", sel.condition_number);
    assert!((sel.condition_number - kappa).abs() < 1e-9 * kappa);
    // Without exchange sweeps the greedy choice is returned.
    let greedy_only = SelectionOptions {
        max_sweeps: 0,
        ..options
    };
    let mut out2 = [0usize; 6];
    let g = select_poses_with_options(&cands, regressor_3r, 6, &mut out2, &greedy_only).unwrap();
    assert_eq!(g.condition_number, sel.greedy_condition_number);
    assert!(!g.converged && g.sweeps == 0 && g.exchanges == 0);
    // Selecting every candidate: nothing to exchange.
    let few = &cands[10..14];
    let mut out3 = [9usize; 5];
    let all = select_poses(few, regressor_3r, 4, &mut out3).unwrap();
    let mut got = out3[..4].to_vec();
    got.sort_unstable();
    assert_eq!(got, vec![0, 1, 2, 3]);
    assert_eq!(out3[4], 9, "only out[..count] is written");
    assert!(all.converged && all.sweeps == 0);
    assert_eq!(all.condition_number, all.greedy_condition_number);
}

#[test]
fn pose_selection_errors() {
    let cands = candidates_3r();
    let mut out = [0usize; 8];
    assert_eq!(
        select_poses(&[], regressor_3r, 2, &mut out).unwrap_err(),
        IdentifyError::NoSamples
    );
    assert_eq!(
        select_poses(&cands[..5], regressor_3r, 6, &mut out).unwrap_err(),
        IdentifyError::TooFewCandidates {
            count: 6,
            candidates: 5
        }
    );
    assert_eq!(
        select_poses(&cands, regressor_3r, 8, &mut out[..3]).unwrap_err(),
        IdentifyError::OutputTooShort { count: 8, len: 3 }
    );
    assert_eq!(
        select_poses(&cands, regressor_3r, 0, &mut out).unwrap_err(),
        IdentifyError::TooFewEquations {
            equations: 0,
            parameters: 6
        }
    );
    assert_eq!(
        select_poses(&cands, regressor_3r, 1, &mut out).unwrap_err(),
        IdentifyError::TooFewEquations {
            equations: 3,
            parameters: 6
        }
    );
    let mut bad = cands.clone();
    bad[17][2] = f64::NAN;
    assert_eq!(
        select_poses(&bad, regressor_3r, 4, &mut out).unwrap_err(),
        IdentifyError::NonFiniteSample { sample: 17 }
    );
    let nan_at_20 = |q: &Vector3<f64>| {
        let mut y = regressor_3r(q);
        if *q == cands[20] {
            y[(0, 0)] = f64::INFINITY;
        }
        y
    };
    assert_eq!(
        select_poses(&cands, nan_at_20, 4, &mut out).unwrap_err(),
        IdentifyError::NonFiniteEvaluation {
            sample: 20,
            what: "regressor"
        }
    );
    // Candidates that never move the shoulder cannot excite m₁cy₁.
    let flat: Vec<Vector3<f64>> = cands
        .iter()
        .map(|q| Vector3::new(0.0, q[1], q[2]))
        .collect();
    let e = select_poses(&flat, regressor_3r, 8, &mut out).unwrap_err();
    println!("{e}");
    assert!(matches!(
        e,
        IdentifyError::NotExcited {
            rank: 5,
            unexcited: 1,
            ..
        }
    ));
    let invalid = SelectionOptions {
        scales: SVector::<f64, 6>::repeat(0.0),
        ..SelectionOptions::default()
    };
    assert!(matches!(
        select_poses_with_options(&cands, regressor_3r, 4, &mut out, &invalid).unwrap_err(),
        IdentifyError::InvalidOption { .. }
    ));
}

#[test]
fn nothing_is_allocated() {
    let (_, counted) = allocations(|| vec![1u8; 10]);
    assert!(counted > 0, "the counting allocator counts");
    let truth = truth_3r();
    let ps = poses::<3>(30, 40);
    let s = samples(
        &ps,
        regressor_3r,
        &truth,
        &Vector3::repeat(0.01),
        &mut Noise::new(40),
    );
    let opts = IdentifyOptions::default();
    let (fit, n_fit) = allocations(|| identify(&s, regressor_3r, &opts));
    assert!(fit.is_ok());
    let (err, n_err) = allocations(|| identify(&s[..1], regressor_3r, &opts));
    assert!(err.is_err());
    let cands = candidates_3r();
    let mut out = [0usize; 8];
    let (sel, n_sel) = allocations(|| select_poses(&cands, regressor_3r, 8, &mut out));
    assert!(sel.is_ok());
    let arm = SpatialArm::new();
    let tool = SpatialArm::frame("tool").unwrap();
    let s4 = payload_samples(&poses::<4>(20, 41), 0.01, &mut Noise::new(41));
    let opts4 = PayloadOptions::default();
    let (p, n_pay) = allocations(|| identify_payload(&arm, tool, &spatial::gravity(), &s4, &opts4));
    assert!(p.is_ok());
    println!("allocations: identify {n_fit}, error {n_err}, select {n_sel}, payload {n_pay}");
    assert_eq!((n_fit, n_err, n_sel, n_pay), (0, 0, 0, 0));
}
