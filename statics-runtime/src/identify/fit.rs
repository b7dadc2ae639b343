//! Weighted least squares for the base parameters (see the [module docs](super) for the
//! mathematics), and the pieces the payload fit and the pose selection share.

use super::IdentifyError;
use crate::lsq::{abs, finite, sqrt, Triangle};
use crate::solve::{svd, Svd};
use nalgebra::{SMatrix, SVector};

/// A sample: a static configuration `q` and the joint torque `τ` measured there.
pub type Sample<const N: usize> = (SVector<f64, N>, SVector<f64, N>);

/// Options of [`identify`] and [`identify_with_known`] (and their defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdentifyOptions<const N: usize, const B: usize> {
    /// Weight `wᵢ` of each joint's equations: the residual of joint `i` is multiplied by `wᵢ`
    /// (`wᵢ = 1/σᵢ` with `σᵢ` the standard deviation of joint `i`'s torque noise makes the fit
    /// the maximum-likelihood one and the estimated noise variance ≈ 1). A zero weight leaves
    /// the joint out: its torques are neither fitted nor counted in the statistics. Finite,
    /// `≥ 0`, at least one `> 0`; default all 1.
    pub weights: SVector<f64, N>,
    /// Scale `sⱼ` of each parameter, its unit: the fit works in `uⱼ = πⱼ/sⱼ`, which fixes the
    /// condition number reported, the rank decision and which parameter
    /// [`IdentifyError::NotExcited`] names; the parameters and their standard deviations do
    /// not depend on it (to rounding). Set it near the expected magnitudes when they differ by
    /// orders (a mass in kg next to a first moment in kg·mm). Finite and `> 0`; default all 1.
    pub scales: SVector<f64, B>,
    /// Relative rank tolerance: a singular value `σⱼ ≤ rank_tolerance · σ₀` of the stacked
    /// weighted, scaled regressor counts as zero. `None` (the default) uses
    /// `max(rows, B) · ε` (LAPACK's convention), which only catches parameters that no pose
    /// excites to rounding; a larger value (e.g. `1e-8`) also rejects the barely excited
    /// ones. Finite and `≥ 0`.
    pub rank_tolerance: Option<f64>,
}

impl<const N: usize, const B: usize> Default for IdentifyOptions<N, B> {
    fn default() -> Self {
        IdentifyOptions {
            weights: SVector::repeat(1.0),
            scales: SVector::repeat(1.0),
            rank_tolerance: None,
        }
    }
}

impl<const N: usize, const B: usize> IdentifyOptions<N, B> {
    /// Checks every option's range (and that there is at least one parameter, `B ≥ 1`).
    ///
    /// # Errors
    /// [`IdentifyError::InvalidOption`] naming the first option out of range.
    pub fn validate(&self) -> Result<(), IdentifyError> {
        check_common(&self.weights, &self.scales, self.rank_tolerance)
    }
}

/// The least-squares base parameters of [`identify`] and their statistics.
///
/// "Weighted" figures are of the residuals `wᵢ rᵢ`, "unweighted" of the plain torque
/// residuals `rᵢ = τᵢ − τ_known,ᵢ − (Y_b π̂)ᵢ`, both over the samples and the joints with
/// `wᵢ > 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Identification<const B: usize> {
    /// The estimated parameters `π̂` (the regressor's columns' order).
    pub parameters: SVector<f64, B>,
    /// Standard deviation of each parameter, `√(σ̂² Cⱼⱼ)` (`+∞` with no degrees of freedom).
    pub std_devs: SVector<f64, B>,
    /// Estimated covariance `σ̂² C` of `π̂` (every entry `+∞` with no degrees of freedom).
    pub covariance: SMatrix<f64, B, B>,
    /// `C = (AᵀA)⁻¹` for the stacked weighted regressor `A`: the covariance of `π̂` per unit
    /// noise variance. With weights `1/σᵢ` from a known noise model, it is the covariance
    /// itself, without the estimate `σ̂²`.
    pub cofactor: SMatrix<f64, B, B>,
    /// Estimated variance of the weighted noise, `σ̂² = RSS_w / (equations − B)` (`+∞` when
    /// `equations = B`). With weights `1/σᵢ` it should be near 1; much larger means the noise
    /// is underestimated or the model misses something (friction, flexibility, a payload).
    pub noise_variance: f64,
    /// Degrees of freedom of the residual, `equations − B`.
    pub degrees_of_freedom: usize,
    /// RMS of the weighted residuals, `√(RSS_w / equations)`.
    pub residual_rms: f64,
    /// RMS of the unweighted torque residuals.
    pub unweighted_residual_rms: f64,
    /// Largest unweighted `|rᵢ|`.
    pub max_residual: f64,
    /// The sample of `max_residual` (the first one on ties): a candidate outlier.
    pub worst_sample: usize,
    /// `σ₀ / σ_{B−1}` of the stacked weighted, scaled regressor.
    pub condition_number: f64,
    /// Singular values of the stacked weighted, scaled regressor, decreasing.
    pub singular_values: SVector<f64, B>,
    /// The absolute singular-value tolerance that defined the rank.
    pub rank_tolerance: f64,
    /// Number of samples `K`.
    pub samples: usize,
    /// Number of scalar equations, `K ×` (joints with `wᵢ > 0`).
    pub equations: usize,
}

/// Weighted least-squares base parameters from static samples `(q, τ_measured)`, with the
/// model `τ = Y_b(q) π` (see the [module docs](super) for the mathematics).
///
/// `regressor(q)` is the base regressor `Y_b(q)` (`N × B`), e.g. a derived robot's
/// `base_regressor`. It is called twice per sample (the residuals are evaluated, not
/// predicted); nothing is allocated.
///
/// # Errors
/// [`IdentifyError::InvalidOption`]; [`IdentifyError::NoSamples`];
/// [`IdentifyError::NonFiniteSample`]; [`IdentifyError::TooFewEquations`] when
/// `K · n_active < B`; [`IdentifyError::NonFiniteEvaluation`] when the regressor is not
/// finite; [`IdentifyError::NotExcited`] when the poses leave a parameter unexcited (rank
/// below `B`), naming it.
pub fn identify<const N: usize, const B: usize>(
    samples: &[Sample<N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    options: &IdentifyOptions<N, B>,
) -> Result<Identification<B>, IdentifyError> {
    fit(
        samples,
        |k, q| Ok((evaluate_regressor(&regressor, k, q)?, SVector::zeros())),
        options,
    )
}

/// [`identify`] with a known part of the torque: the model is
/// `τ = τ_known(q) + Y_b(q) π`, fitted to `τ_measured − known(q)`.
///
/// Use it for what the regressor leaves out and is known: the springs of a derived robot
/// (`|q| robot.spring_torque(q)`, since its regressor is of the weight alone), a tool whose
/// mass is known, a wrench applied at a known place, a calibrated torque-sensor offset. The
/// known torque follows the library's convention (the holding torque the actuators supply).
///
/// # Errors
/// As [`identify`], and [`IdentifyError::NonFiniteEvaluation`] when `known` is not finite.
pub fn identify_with_known<const N: usize, const B: usize>(
    samples: &[Sample<N>],
    regressor: impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    known: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    options: &IdentifyOptions<N, B>,
) -> Result<Identification<B>, IdentifyError> {
    fit(
        samples,
        |k, q| {
            let y = evaluate_regressor(&regressor, k, q)?;
            let t = known(q);
            if finite(&t) {
                Ok((y, t))
            } else {
                Err(IdentifyError::NonFiniteEvaluation {
                    sample: k,
                    what: "known torque",
                })
            }
        },
        options,
    )
}

fn evaluate_regressor<const N: usize, const B: usize>(
    regressor: &impl Fn(&SVector<f64, N>) -> SMatrix<f64, N, B>,
    sample: usize,
    q: &SVector<f64, N>,
) -> Result<SMatrix<f64, N, B>, IdentifyError> {
    let y = regressor(q);
    if finite(&y) {
        Ok(y)
    } else {
        Err(IdentifyError::NonFiniteEvaluation {
            sample,
            what: "regressor",
        })
    }
}

/// The common fit: `eval(k, q)` returns the regressor and the known torque at sample `k`.
pub(super) fn fit<const N: usize, const B: usize>(
    samples: &[Sample<N>],
    eval: impl Fn(
        usize,
        &SVector<f64, N>,
    ) -> Result<(SMatrix<f64, N, B>, SVector<f64, N>), IdentifyError>,
    options: &IdentifyOptions<N, B>,
) -> Result<Identification<B>, IdentifyError> {
    options.validate()?;
    if samples.is_empty() {
        return Err(IdentifyError::NoSamples);
    }
    if let Some(sample) = samples.iter().position(|(q, t)| !(finite(q) && finite(t))) {
        return Err(IdentifyError::NonFiniteSample { sample });
    }
    let (w, s) = (&options.weights, &options.scales);
    let equations = check_equations::<N, B>(samples.len(), w)?;

    // Pass 1: the rows wᵢ Y_b,ᵢ(q) S u ≈ wᵢ (τ − τ_known)ᵢ, into R and z.
    let mut tri = Triangle::<B>::new();
    for (k, (q, tau)) in samples.iter().enumerate() {
        let (y, known) = eval(k, q)?;
        add_rows(&mut tri, &y, &(tau - known), w, s);
    }
    let spec = spectrum(&tri, options.rank_tolerance)?;
    spec.require_full_rank()?;
    let parameters = spec.svd.solve(&tri.z, B).component_mul(s);

    // Pass 2: the residuals at π̂, evaluated.
    let (mut rss_w, mut rss) = (0.0, 0.0);
    let (mut max_residual, mut worst_sample) = (-1.0_f64, 0);
    for (k, (q, tau)) in samples.iter().enumerate() {
        let (y, known) = eval(k, q)?;
        let r = tau - known - y * parameters;
        for i in 0..N {
            if w[i] > 0.0 {
                rss_w += (w[i] * r[i]) * (w[i] * r[i]);
                rss += r[i] * r[i];
                if abs(r[i]) > max_residual {
                    max_residual = abs(r[i]);
                    worst_sample = k;
                }
            }
        }
    }

    let degrees_of_freedom = equations - B;
    let cofactor = spec.cofactor(s);
    let (noise_variance, std_devs, covariance) = if degrees_of_freedom == 0 {
        (
            f64::INFINITY,
            SVector::repeat(f64::INFINITY),
            SMatrix::repeat(f64::INFINITY),
        )
    } else {
        let var = rss_w / degrees_of_freedom as f64;
        let std = SVector::<f64, B>::from_fn(|j, _| sqrt(var * cofactor[(j, j)].max(0.0)));
        (var, std, cofactor * var)
    };
    Ok(Identification {
        parameters,
        std_devs,
        covariance,
        cofactor,
        noise_variance,
        degrees_of_freedom,
        residual_rms: sqrt(rss_w / equations as f64),
        unweighted_residual_rms: sqrt(rss / equations as f64),
        max_residual: max_residual.max(0.0),
        worst_sample,
        condition_number: spec.condition_number,
        singular_values: spec.svd.singular_values,
        rank_tolerance: spec.tolerance,
        samples: samples.len(),
        equations,
    })
}

/// Checks weights (finite, `≥ 0`, one `> 0`), scales (finite, `> 0`), the relative rank
/// tolerance (finite, `≥ 0`) and `B ≥ 1`.
pub(super) fn check_common<const N: usize, const B: usize>(
    weights: &SVector<f64, N>,
    scales: &SVector<f64, B>,
    rank_tolerance: Option<f64>,
) -> Result<(), IdentifyError> {
    if B == 0 {
        return Err(IdentifyError::InvalidOption {
            what: "there must be at least one parameter (B >= 1)",
        });
    }
    if !weights.iter().all(|w| w.is_finite() && *w >= 0.0) {
        return Err(IdentifyError::InvalidOption {
            what: "weights must be finite and >= 0",
        });
    }
    if !weights.iter().any(|w| *w > 0.0) {
        return Err(IdentifyError::InvalidOption {
            what: "at least one weight must be > 0",
        });
    }
    if !scales.iter().all(|s| s.is_finite() && *s > 0.0) {
        return Err(IdentifyError::InvalidOption {
            what: "scales must be finite and > 0",
        });
    }
    match rank_tolerance {
        Some(t) if !(t.is_finite() && t >= 0.0) => Err(IdentifyError::InvalidOption {
            what: "rank_tolerance must be finite and >= 0",
        }),
        _ => Ok(()),
    }
}

/// The number of equations of `poses` poses, `Err(TooFewEquations)` when below `B`.
pub(super) fn check_equations<const N: usize, const B: usize>(
    poses: usize,
    weights: &SVector<f64, N>,
) -> Result<usize, IdentifyError> {
    let active = weights.iter().filter(|w| **w > 0.0).count();
    let equations = poses.saturating_mul(active);
    if equations < B {
        Err(IdentifyError::TooFewEquations {
            equations,
            parameters: B,
        })
    } else {
        Ok(equations)
    }
}

/// Adds one pose's rows `wᵢ Y_b,ᵢ S u ≈ wᵢ yᵢ` (joints with `wᵢ > 0`).
pub(super) fn add_rows<const N: usize, const B: usize>(
    tri: &mut Triangle<B>,
    y: &SMatrix<f64, N, B>,
    rhs: &SVector<f64, N>,
    weights: &SVector<f64, N>,
    scales: &SVector<f64, B>,
) {
    for i in 0..N {
        let wi = weights[i];
        if wi > 0.0 {
            let a = SVector::<f64, B>::from_fn(|j, _| wi * y[(i, j)] * scales[j]);
            tri.add_row(a, wi * rhs[i]);
        }
    }
}

/// The SVD of the triangle `R` (the singular values and right-singular vectors of the stacked
/// regressor), its rank and condition number.
#[derive(Clone, Copy, Debug)]
pub(super) struct Spectrum<const B: usize> {
    pub svd: Svd<B, B>,
    pub rank: usize,
    /// The absolute tolerance, `relative · σ₀`.
    pub tolerance: f64,
    /// `σ₀ / σ_{B−1}` (`∞` when the smallest is zero).
    pub condition_number: f64,
}

/// SVD of the triangle; a singular value `≤ relative · σ₀` is zero, `relative` defaulting to
/// `max(rows, B) · ε`.
pub(super) fn spectrum<const B: usize>(
    tri: &Triangle<B>,
    relative: Option<f64>,
) -> Result<Spectrum<B>, IdentifyError> {
    let svd = svd(&tri.r)?;
    let sigma0 = svd.max_singular_value();
    let relative = relative.unwrap_or((tri.rows.max(B) as f64) * f64::EPSILON);
    let tolerance = relative * sigma0;
    let rank = svd.rank(tolerance);
    let condition_number = match B.checked_sub(1) {
        Some(last) if svd.singular_values[last] > 0.0 => sigma0 / svd.singular_values[last],
        _ => f64::INFINITY,
    };
    Ok(Spectrum {
        svd,
        rank,
        tolerance,
        condition_number,
    })
}

impl<const B: usize> Spectrum<B> {
    /// `Err(NotExcited)` when the rank is below `B`.
    pub fn require_full_rank(&self) -> Result<(), IdentifyError> {
        if self.rank >= B {
            return Ok(());
        }
        let last = B - 1;
        let mut unexcited = 0;
        for j in 1..B {
            if abs(self.svd.v[(j, last)]) > abs(self.svd.v[(unexcited, last)]) {
                unexcited = j;
            }
        }
        Err(IdentifyError::NotExcited {
            rank: self.rank,
            unexcited,
            smallest_singular_value: self.svd.singular_values[last],
            tolerance: self.tolerance,
        })
    }

    /// `S (AᵀA)⁻¹ S = S V Σ⁻² Vᵀ S` at full rank.
    pub fn cofactor(&self, scales: &SVector<f64, B>) -> SMatrix<f64, B, B> {
        let (v, sigma) = (&self.svd.v, &self.svd.singular_values);
        SMatrix::<f64, B, B>::from_fn(|j, l| {
            let mut c = 0.0;
            for k in 0..B {
                c += (v[(j, k)] / sigma[k]) * (v[(l, k)] / sigma[k]);
            }
            c * scales[j] * scales[l]
        })
    }
}
