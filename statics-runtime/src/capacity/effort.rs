//! Each joint's required torque against its effort limit.

use super::common::{abs, check_eval, check_input, check_wrenches, effort_limits, scaled_effort};
use super::CapacityError;
use crate::{ConstrainedStatics, Wrench};
use nalgebra::SVector;

/// Where one joint's torque stands against its effort limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EffortStatus {
    /// `|τᵢ| ≤ eᵢ`.
    Within,
    /// `|τᵢ| > eᵢ`: the actuator cannot supply the torque.
    Over,
    /// The joint has no effort limit (`eᵢ = +∞`).
    Unlimited,
}

/// One joint's torque against its effort limit, in [`EffortReport::joints`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointEffort {
    /// The required torque `τᵢ` (newton-metres or newtons).
    pub torque: f64,
    /// The effort limit `eᵢ` (`+∞` when unlimited).
    pub effort: f64,
    /// `|τᵢ| / eᵢ`: `0` when unlimited; for a passive joint (`eᵢ = 0`), `0` when `τᵢ = 0` and
    /// `+∞` otherwise. Above 1 means over the limit.
    pub ratio: f64,
    /// `eᵢ − |τᵢ|`: negative when over, `+∞` when unlimited.
    pub margin: f64,
    /// Within, over or unlimited.
    pub status: EffortStatus,
}

impl JointEffort {
    /// Classifies one joint (the effort is checked by the caller).
    fn new(torque: f64, effort: f64) -> Self {
        let t = abs(torque);
        if effort == f64::INFINITY {
            return JointEffort {
                torque,
                effort,
                ratio: 0.0,
                margin: f64::INFINITY,
                status: EffortStatus::Unlimited,
            };
        }
        let ratio = if t == 0.0 {
            0.0
        } else if effort == 0.0 {
            f64::INFINITY
        } else {
            t / effort
        };
        JointEffort {
            torque,
            effort,
            ratio,
            margin: effort - t,
            status: if t > effort {
                EffortStatus::Over
            } else {
                EffortStatus::Within
            },
        }
    }
}

/// Each joint's required torque against its effort limit, from [`effort_margin`] or
/// [`effort_margin_from_parts`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EffortReport<const N: usize> {
    /// Every joint, in the order of `q`.
    pub joints: [JointEffort; N],
    /// The limited joint with the largest ratio `|τᵢ| / eᵢ` (the first of equals); `None` when
    /// no joint has an effort limit.
    pub worst: Option<usize>,
    /// Its ratio (`0` when `worst` is `None`).
    pub max_ratio: f64,
    /// The smallest margin `eᵢ − |τᵢ|` (`+∞` when no joint has an effort limit).
    pub min_margin: f64,
    /// Whether any joint is over its limit.
    pub any_over: bool,
}

impl<const N: usize> EffortReport<N> {
    /// Whether every joint is within its limit (or unlimited).
    pub fn is_within(&self) -> bool {
        !self.any_over
    }
}

/// Each joint's torque `τ` against its effort limit `e` (`+∞` for unlimited, `0` for a
/// passive joint).
///
/// # Errors
/// [`CapacityError::NonFiniteInput`] for a non-finite torque; [`CapacityError::InvalidLimit`]
/// for an effort limit that is `NaN` or negative.
pub fn effort_margin_from_parts<const N: usize>(
    torque: &SVector<f64, N>,
    effort: &SVector<f64, N>,
) -> Result<EffortReport<N>, CapacityError> {
    check_input(torque, "torque")?;
    let effort = scaled_effort(effort, 1.0)?;
    let joints: [JointEffort; N] = core::array::from_fn(|i| JointEffort::new(torque[i], effort[i]));
    let mut worst: Option<usize> = None;
    let mut max_ratio = 0.0;
    let mut min_margin = f64::INFINITY;
    for (i, j) in joints.iter().enumerate() {
        if j.status == EffortStatus::Unlimited {
            continue;
        }
        if worst.is_none() || j.ratio > max_ratio {
            worst = Some(i);
            max_ratio = j.ratio;
        }
        if j.margin < min_margin {
            min_margin = j.margin;
        }
    }
    Ok(EffortReport {
        joints,
        worst,
        max_ratio,
        min_margin,
        any_over: joints.iter().any(|j| j.status == EffortStatus::Over),
    })
}

/// Each joint's required torque `τ_a = g(q) + Σ Jᵢᵀwᵢ + J_φᵀλ` (the robot's
/// [`actuator_torque`](ConstrainedStatics::actuator_torque), wrenches exerted by the robot)
/// against its effort limit `R::JOINT_LIMITS[i].effort`.
///
/// # Errors
/// [`CapacityError::NonFiniteInput`] for non-finite `q`, wrenches or `λ`;
/// [`CapacityError::NonFiniteEvaluation`] when the torque is not finite;
/// [`CapacityError::InvalidLimit`] for an effort limit that is `NaN` or negative.
pub fn effort_margin<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    lambda: &SVector<f64, K>,
) -> Result<EffortReport<N>, CapacityError>
where
    R: ConstrainedStatics<N, K, W>,
{
    check_input(q, "q")?;
    check_wrenches(wrenches)?;
    check_input(lambda, "lambda")?;
    let tau = robot.actuator_torque(q, wrenches, lambda);
    check_eval(&tau, "actuator_torque")?;
    effort_margin_from_parts(&tau, &effort_limits(robot))
}
