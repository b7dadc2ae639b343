//! Linear design: parameters in which the holding torque is affine, by one streaming
//! least-squares solve (see the [module docs](super) for the method).

use super::accumulate::{
    abs, check_poses, check_rank_tolerance, check_weights, finite, spectrum, sqrt, Spread, Triangle,
};
use super::BalanceError;
use nalgebra::{SMatrix, SVector};

/// Multiple of the estimated rounding of the probed columns added to the default rank
/// tolerance (a closure's torque carries a few roundings of its largest terms).
const NOISE_FACTOR: f64 = 10.0;

/// Options of [`balance_linear`] (and their defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearBalanceOptions<const N: usize, const P: usize> {
    /// Weight `wᵢ` of each joint's torque: the residual is `wᵢ τᵢ` (so `wᵢ = 1/τᵢ,rated`
    /// balances relative to actuator ratings). A zero weight leaves the joint out: its torque
    /// is neither minimised nor counted in the statistics. Finite, `≥ 0`, at least one `> 0`;
    /// default all 1.
    pub weights: SVector<f64, N>,
    /// Probe scale `sⱼ` of each parameter: the columns are read from `τ(sⱼ eⱼ, q) − τ(0, q)`.
    /// It is also the parameter's unit for the minimum-norm choice and the condition number,
    /// so set it near the parameter's expected magnitude. Finite and non-zero; default all 1.
    pub probe_scales: SVector<f64, P>,
    /// Singular values of the scaled design matrix at or below this are treated as zero.
    /// `None` (the default) uses `max(rows, P) · ε · σ₀` plus 10 × the estimated rounding
    /// noise of the probed columns.
    pub rank_tolerance: Option<f64>,
    /// Relative tolerance of the affinity check at the solution (default `1e-8`).
    pub affinity_tolerance: f64,
}

impl<const N: usize, const P: usize> Default for LinearBalanceOptions<N, P> {
    fn default() -> Self {
        LinearBalanceOptions {
            weights: SVector::repeat(1.0),
            probe_scales: SVector::repeat(1.0),
            rank_tolerance: None,
            affinity_tolerance: 1e-8,
        }
    }
}

impl<const N: usize, const P: usize> LinearBalanceOptions<N, P> {
    /// Checks every option's range.
    ///
    /// # Errors
    /// [`BalanceError::InvalidOption`] naming the first option out of range.
    pub fn validate(&self) -> Result<(), BalanceError> {
        check_weights(&self.weights)?;
        if !self.probe_scales.iter().all(|s| s.is_finite() && *s != 0.0) {
            return Err(BalanceError::InvalidOption {
                what: "probe_scales must be finite and non-zero",
            });
        }
        check_rank_tolerance(self.rank_tolerance)?;
        if !(self.affinity_tolerance.is_finite() && self.affinity_tolerance >= 0.0) {
            return Err(BalanceError::InvalidOption {
                what: "affinity_tolerance must be finite and >= 0",
            });
        }
        Ok(())
    }
}

/// The least-squares parameters of [`balance_linear`] and what they achieve.
///
/// "Torque" in the statistics means the weighted torque `wᵢ τᵢ` of the joints with `wᵢ > 0`
/// (with the default weights, the plain holding torque); the RMS is over all poses and those
/// joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearBalance<const N: usize, const P: usize> {
    /// The parameters `θ*` that minimise `Σ_m ‖W τ(θ, q_m)‖²` (minimum-norm in the scaled
    /// parameters `θⱼ/sⱼ` when the design is rank deficient).
    pub theta: SVector<f64, P>,
    /// RMS torque at `θ = 0`.
    pub rms_before: f64,
    /// Largest `|wᵢ τᵢ|` at `θ = 0`.
    pub max_before: f64,
    /// RMS torque at `θ*` (evaluated, not predicted).
    pub rms_after: f64,
    /// Largest `|wᵢ τᵢ|` at `θ*`.
    pub max_after: f64,
    /// `rms_after / rms_before` (1 when both are 0, `∞` when only `rms_before` is).
    pub reduction: f64,
    /// Numerical rank of the scaled design matrix (`P` when every parameter is identifiable).
    pub rank: usize,
    /// `true` when `rank < P`: the parameters are not unique, and `theta` is the solution of
    /// minimum norm in the scaled parameters; the trailing `P − rank` columns of `directions`
    /// span the combinations that do not change the torque.
    pub minimum_norm: bool,
    /// `σ₀ / σ_{P−1}` of the scaled design matrix (`∞` when it is singular).
    pub condition_number: f64,
    /// Singular values of the scaled design matrix, decreasing.
    pub singular_values: SVector<f64, P>,
    /// Right singular vectors (columns) in the scaled parameters `θⱼ/sⱼ`, paired with
    /// `singular_values`.
    pub directions: SMatrix<f64, P, P>,
    /// The rank tolerance used.
    pub rank_tolerance: f64,
    /// The largest relative deviation of `τ(s, q)` and `τ(θ*, q)` from the affine prediction
    /// over the poses (at most `affinity_tolerance`).
    pub affinity_deviation: f64,
    /// The pose of `max_after`.
    pub worst_pose: usize,
    /// The (unweighted) torque at `θ*` there.
    pub worst_torque: SVector<f64, N>,
    /// Calls of the torque closure: `(2P + 3) · M` for `M` poses, plus `M` when `P > 1`.
    pub evaluations: usize,
}

/// The probed columns `τ(sⱼ eⱼ, q) − τ(0, q)` at one pose, and the magnitudes
/// `|τ(sⱼ eⱼ, q)| + |τ(0, q)|` that bound their rounding.
type Probes<const N: usize, const P: usize> = (SMatrix<f64, N, P>, SMatrix<f64, N, P>);

fn probe<const N: usize, const P: usize>(
    torque: &impl Fn(&SVector<f64, P>, &SVector<f64, N>) -> SVector<f64, N>,
    q: &SVector<f64, N>,
    t0: &SVector<f64, N>,
    scales: &SVector<f64, P>,
    pose: usize,
) -> Result<Probes<N, P>, BalanceError> {
    let mut cols = SMatrix::<f64, N, P>::zeros();
    let mut mags = SMatrix::<f64, N, P>::zeros();
    for j in 0..P {
        let mut theta = SVector::<f64, P>::zeros();
        theta[j] = scales[j];
        let tj = torque(&theta, q);
        if !finite(&tj) {
            return Err(BalanceError::NonFiniteEvaluation {
                pose,
                what: "torque at a probe theta = s_j e_j",
            });
        }
        for i in 0..N {
            cols[(i, j)] = tj[i] - t0[i];
            mags[(i, j)] = abs(tj[i]) + abs(t0[i]);
        }
    }
    Ok((cols, mags))
}

/// `max_i wᵢ |actualᵢ − predictedᵢ| / max_i wᵢ scaleᵢ` over the active joints, where `scale`
/// holds the magnitudes whose rounding the prediction carries.
fn deviation<const N: usize>(
    actual: &SVector<f64, N>,
    predicted: &SVector<f64, N>,
    scale: &SVector<f64, N>,
    w: &SVector<f64, N>,
) -> f64 {
    let (mut dev, mut size) = (0.0_f64, 0.0_f64);
    for i in 0..N {
        if w[i] > 0.0 {
            dev = dev.max(w[i] * abs(actual[i] - predicted[i]));
            size = size.max(w[i] * scale[i]);
        }
    }
    if dev == 0.0 {
        0.0
    } else if size > 0.0 {
        dev / size
    } else {
        f64::INFINITY
    }
}

fn torque_at_zero<const N: usize, const P: usize>(
    torque: &impl Fn(&SVector<f64, P>, &SVector<f64, N>) -> SVector<f64, N>,
    q: &SVector<f64, N>,
    pose: usize,
) -> Result<SVector<f64, N>, BalanceError> {
    let t0 = torque(&SVector::zeros(), q);
    if finite(&t0) {
        Ok(t0)
    } else {
        Err(BalanceError::NonFiniteEvaluation {
            pose,
            what: "torque at theta = 0",
        })
    }
}

/// The parameters `θ` that minimise the weighted holding torque `Σ_m ‖W τ(θ, q_m)‖²` over the
/// poses, for a torque **affine** in `θ` (see the [module docs](super) for the method and the
/// conventions).
///
/// `torque(θ, q)` is the total holding torque `g(q; θ) = ∂V/∂q` of the robot built with design
/// parameters `θ`. It is called `2P + 3` times per pose (`2P + 4` when `P > 1`); the routine
/// allocates nothing.
///
/// # Errors
/// [`BalanceError::NoPoses`], [`BalanceError::NonFinitePose`] for bad poses;
/// [`BalanceError::InvalidOption`] for out-of-range options;
/// [`BalanceError::NonFiniteEvaluation`] when the closure returns a non-finite torque;
/// [`BalanceError::NoSensitivity`] when no parameter changes the torque (rank 0);
/// [`BalanceError::NotAffine`] when the torque at the solution contradicts the affine model.
pub fn balance_linear<const N: usize, const P: usize>(
    poses: &[SVector<f64, N>],
    torque: impl Fn(&SVector<f64, P>, &SVector<f64, N>) -> SVector<f64, N>,
    options: &LinearBalanceOptions<N, P>,
) -> Result<LinearBalance<N, P>, BalanceError> {
    options.validate()?;
    check_poses(poses)?;
    let w = &options.weights;
    let scales = &options.probe_scales;

    // Pass 1: the stacked rows w_i (τ(s e_j) − τ(0))_i u ≈ −w_i τ(0)_i, into R and z.
    let mut tri = Triangle::<P>::new();
    let mut before = Spread::<N>::new();
    let mut noise_sq = 0.0;
    let mut affinity_deviation = 0.0_f64;
    for (m, q) in poses.iter().enumerate() {
        let t0 = torque_at_zero(&torque, q, m)?;
        before.add(m, &t0, w);
        let (cols, mags) = probe(&torque, q, &t0, scales, m)?;
        if P > 1 {
            // Interactions between parameters (θ₀θ₁ terms) vanish at 0 and at every probe:
            // compare τ(s) with τ(0) + Σⱼ (τ(sⱼeⱼ) − τ(0)).
            let all = torque(scales, q);
            if !finite(&all) {
                return Err(BalanceError::NonFiniteEvaluation {
                    pose: m,
                    what: "torque at theta = s (all probes at once)",
                });
            }
            let mut predicted = t0;
            let mut scale = t0.map(abs) + all.map(abs);
            for j in 0..P {
                predicted += cols.column(j);
                scale += mags.column(j);
            }
            let relative = deviation(&all, &predicted, &scale, w);
            if relative > options.affinity_tolerance {
                return Err(BalanceError::NotAffine {
                    pose: m,
                    deviation: relative,
                });
            }
            affinity_deviation = affinity_deviation.max(relative);
        }
        for i in 0..N {
            if w[i] > 0.0 {
                tri.add_row(cols.row(i).transpose() * w[i], -w[i] * t0[i]);
                for j in 0..P {
                    let e = f64::EPSILON * w[i] * mags[(i, j)];
                    noise_sq += e * e;
                }
            }
        }
    }
    let spec = spectrum(&tri, options.rank_tolerance, NOISE_FACTOR * sqrt(noise_sq))?;
    spec.require_rank()?;
    let u = spec.svd.solve(&tri.z, spec.rank);
    let theta = u.component_mul(scales);

    // Pass 2: the torque at θ* against the affine prediction τ(0) + Σ uⱼ (τ(sⱼeⱼ) − τ(0)).
    let mut after = Spread::<N>::new();
    for (m, q) in poses.iter().enumerate() {
        let t0 = torque_at_zero(&torque, q, m)?;
        let (cols, mags) = probe(&torque, q, &t0, scales, m)?;
        let actual = torque(&theta, q);
        if !finite(&actual) {
            return Err(BalanceError::NonFiniteEvaluation {
                pose: m,
                what: "torque at the solution",
            });
        }
        after.add(m, &actual, w);
        let mut scale = t0.map(abs) + actual.map(abs);
        for j in 0..P {
            scale += mags.column(j) * abs(u[j]);
        }
        let relative = deviation(&actual, &(t0 + cols * u), &scale, w);
        if relative > options.affinity_tolerance {
            return Err(BalanceError::NotAffine {
                pose: m,
                deviation: relative,
            });
        }
        affinity_deviation = affinity_deviation.max(relative);
    }

    let (rms_before, rms_after) = (before.rms(), after.rms());
    let reduction = if rms_before > 0.0 {
        rms_after / rms_before
    } else if rms_after == 0.0 {
        1.0
    } else {
        f64::INFINITY
    };
    Ok(LinearBalance {
        theta,
        rms_before,
        max_before: before.max(),
        rms_after,
        max_after: after.max(),
        reduction,
        rank: spec.rank,
        minimum_norm: spec.rank < P,
        condition_number: spec.condition_number,
        singular_values: spec.svd.singular_values,
        directions: spec.svd.v,
        rank_tolerance: spec.tolerance,
        affinity_deviation,
        worst_pose: after.worst_pose,
        worst_torque: after.worst_torque,
        evaluations: poses.len() * (2 * P + 3 + usize::from(P > 1)),
    })
}
