//! The pieces both designs share: the streaming Givens QR of the stacked least-squares problem
//! (from the crate's `lsq` module), the torque statistics, the spectrum of the triangle and the
//! option checks.

use super::BalanceError;
use crate::solve::{svd, Svd};
use nalgebra::SVector;

pub(super) use crate::lsq::{abs, finite, sqrt, Triangle};

/// `‖v‖₂`.
#[inline]
pub(super) fn norm<const R: usize>(v: &SVector<f64, R>) -> f64 {
    sqrt(v.norm_squared())
}

/// Weighted torque statistics over the poses.
#[derive(Clone, Copy, Debug)]
pub(super) struct Spread<const N: usize> {
    /// `Σ (wᵢ τᵢ)²` over poses and active joints.
    pub sum_sq: f64,
    /// Number of terms in `sum_sq`.
    pub entries: usize,
    /// `max |wᵢ τᵢ|`.
    pub max_abs: f64,
    /// The pose of `max_abs` (the first one on ties).
    pub worst_pose: usize,
    /// The (unweighted) torque there.
    pub worst_torque: SVector<f64, N>,
}

impl<const N: usize> Spread<N> {
    pub fn new() -> Self {
        Spread {
            sum_sq: 0.0,
            entries: 0,
            max_abs: -1.0,
            worst_pose: 0,
            worst_torque: SVector::zeros(),
        }
    }

    pub fn add(&mut self, pose: usize, tau: &SVector<f64, N>, weights: &SVector<f64, N>) {
        let mut worst = 0.0_f64;
        for i in 0..N {
            if weights[i] > 0.0 {
                let r = weights[i] * tau[i];
                self.sum_sq += r * r;
                self.entries += 1;
                worst = worst.max(abs(r));
            }
        }
        if worst > self.max_abs {
            self.max_abs = worst;
            self.worst_pose = pose;
            self.worst_torque = *tau;
        }
    }

    /// `√(Σ (wᵢ τᵢ)² / entries)`.
    pub fn rms(&self) -> f64 {
        if self.entries == 0 {
            0.0
        } else {
            sqrt(self.sum_sq / self.entries as f64)
        }
    }

    /// `max |wᵢ τᵢ|` (0 before any pose).
    pub fn max(&self) -> f64 {
        self.max_abs.max(0.0)
    }
}

/// The SVD of `R` with its numerical rank.
#[derive(Clone, Copy, Debug)]
pub(super) struct Spectrum<const P: usize> {
    pub svd: Svd<P, P>,
    pub rank: usize,
    pub tolerance: f64,
    /// `σ₀ / σ_{P−1}` (`∞` when the smallest is zero).
    pub condition_number: f64,
}

/// SVD of the triangle; the rank tolerance is `rank_tolerance`, or by default
/// `max(rows, P) · ε · σ₀ + noise`. The rank may be 0 (see [`Spectrum::require_rank`]).
pub(super) fn spectrum<const P: usize>(
    tri: &Triangle<P>,
    rank_tolerance: Option<f64>,
    noise: f64,
) -> Result<Spectrum<P>, BalanceError> {
    let svd = svd(&tri.r)?;
    let sigma0 = svd.max_singular_value();
    let tolerance =
        rank_tolerance.unwrap_or((tri.rows.max(P) as f64) * f64::EPSILON * sigma0 + noise);
    let rank = svd.rank(tolerance);
    let condition_number = match P.checked_sub(1) {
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

impl<const P: usize> Spectrum<P> {
    /// `Err(NoSensitivity)` when the rank is 0.
    pub fn require_rank(&self) -> Result<(), BalanceError> {
        if self.rank == 0 {
            Err(BalanceError::NoSensitivity {
                largest_singular_value: self.svd.max_singular_value(),
                tolerance: self.tolerance,
            })
        } else {
            Ok(())
        }
    }
}

/// Checks the weights (finite, `≥ 0`, at least one `> 0`).
pub(super) fn check_weights<const N: usize>(weights: &SVector<f64, N>) -> Result<(), BalanceError> {
    if !weights.iter().all(|w| w.is_finite() && *w >= 0.0) {
        return Err(BalanceError::InvalidOption {
            what: "weights must be finite and >= 0",
        });
    }
    if !weights.iter().any(|w| *w > 0.0) {
        return Err(BalanceError::InvalidOption {
            what: "at least one weight must be > 0",
        });
    }
    Ok(())
}

/// Checks an optional rank tolerance (finite, `≥ 0`).
pub(super) fn check_rank_tolerance(t: Option<f64>) -> Result<(), BalanceError> {
    match t {
        Some(t) if !(t.is_finite() && t >= 0.0) => Err(BalanceError::InvalidOption {
            what: "rank_tolerance must be finite and >= 0",
        }),
        _ => Ok(()),
    }
}

/// Checks that there are poses and that they are finite.
pub(super) fn check_poses<const N: usize>(poses: &[SVector<f64, N>]) -> Result<(), BalanceError> {
    if poses.is_empty() {
        return Err(BalanceError::NoPoses);
    }
    match poses.iter().position(|q| !finite(q)) {
        Some(pose) => Err(BalanceError::NonFinitePose { pose }),
        None => Ok(()),
    }
}
