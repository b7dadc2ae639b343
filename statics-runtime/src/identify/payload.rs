//! Payload identification: the mass and centre of mass of a load carried by one frame, with
//! the robot's own parameters known (see the [module docs](super) for the derivation).

use super::fit::{check_common, fit, Identification, IdentifyOptions, Sample};
use super::IdentifyError;
use crate::lsq::{abs, finite, sqrt};
use crate::{ConstrainedStatics, FrameId};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};

/// Options of [`identify_payload`] (and their defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadOptions<const N: usize> {
    /// Weight `wᵢ` of each joint's equations, as in
    /// [`IdentifyOptions::weights`]. Finite, `≥ 0`, at least one `> 0`; default all 1.
    pub weights: SVector<f64, N>,
    /// Relative rank tolerance of the stacked payload regressor, as in
    /// [`IdentifyOptions::rank_tolerance`] (the unknowns are `(m, m c)` in kg and kg·m).
    pub rank_tolerance: Option<f64>,
    /// The centre of mass is reported only when `|m| > min_mass` (kg; default `1e-9`, so a
    /// fit of a payload that is not there gives no centre of mass). Finite, `≥ 0`.
    pub min_mass: f64,
    /// … and when `|m| > mass_significance · σ_m` (default 3: a mass that is not
    /// significantly non-zero has no meaningful centre). `0` disables the test; it is skipped
    /// when `σ_m` is unknown (no degrees of freedom). Finite, `≥ 0`.
    pub mass_significance: f64,
}

impl<const N: usize> Default for PayloadOptions<N> {
    fn default() -> Self {
        PayloadOptions {
            weights: SVector::repeat(1.0),
            rank_tolerance: None,
            min_mass: 1e-9,
            mass_significance: 3.0,
        }
    }
}

impl<const N: usize> PayloadOptions<N> {
    /// Checks every option's range.
    ///
    /// # Errors
    /// [`IdentifyError::InvalidOption`] naming the first option out of range.
    pub fn validate(&self) -> Result<(), IdentifyError> {
        check_common(
            &self.weights,
            &SVector::<f64, 4>::repeat(1.0),
            self.rank_tolerance,
        )?;
        if !(self.min_mass.is_finite() && self.min_mass >= 0.0) {
            return Err(IdentifyError::InvalidOption {
                what: "min_mass must be finite and >= 0",
            });
        }
        if !(self.mass_significance.is_finite() && self.mass_significance >= 0.0) {
            return Err(IdentifyError::InvalidOption {
                what: "mass_significance must be finite and >= 0",
            });
        }
        Ok(())
    }
}

/// The payload of [`identify_payload`]: a point mass `m` at offset `c` from the frame's origin,
/// in the frame's axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PayloadEstimate {
    /// The mass `m`, kg.
    pub mass: f64,
    /// Standard deviation of `m`.
    pub mass_std_dev: f64,
    /// The first moment `h = m c`, kg·m, in the frame's axes (always defined).
    pub first_moment: Vector3<f64>,
    /// Standard deviations of `h`.
    pub first_moment_std_devs: Vector3<f64>,
    /// The centre of mass `c = h / m`, m, in the frame's axes; `None` when the mass is
    /// negligible (see [`PayloadOptions::min_mass`] and
    /// [`PayloadOptions::mass_significance`]).
    pub com: Option<Vector3<f64>>,
    /// First-order standard deviations of `c` (delta method:
    /// `Var cᵢ ≈ (Var hᵢ − 2 cᵢ Cov(hᵢ, m) + cᵢ² Var m) / m²`, good while `σ_m ≪ |m|`);
    /// `None` with `com`.
    pub com_std_devs: Option<Vector3<f64>>,
    /// RMS of the weighted torque residuals (`fit.residual_rms`).
    pub residual_rms: f64,
    /// Condition number of the stacked weighted payload regressor (`fit.condition_number`).
    pub condition_number: f64,
    /// The fit of `(m, hx, hy, hz)`: covariance, noise variance, unweighted residuals,
    /// singular values.
    pub fit: Identification<4>,
}

/// The payload regressor of `frame` at `q`: the holding torque of a point mass `m` at offset
/// `c` (frame axes) from the frame's origin is `Y_p(q) (m, m c)`, with
/// `Y_p = [−J_linᵀ γ | J_angᵀ [γ]× R]` (`N × 4`; see the [module docs](super)).
///
/// [`identify_payload`] uses it; call it to build other fits — the first three columns alone
/// for a planar robot, whose `hz` is unobservable, with
/// [`identify_with_known`](super::identify_with_known).
pub fn payload_regressor<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    frame: FrameId<R>,
    gravity: &Vector3<f64>,
    q: &SVector<f64, N>,
) -> SMatrix<f64, N, 4>
where
    R: ConstrainedStatics<N, K, W>,
{
    regressor_from(
        &robot.frame_jacobian(frame, q),
        &robot.frame_rotation(frame, q),
        gravity,
    )
}

/// `[−J_linᵀ γ | J_angᵀ [γ]× R]`.
fn regressor_from<const N: usize>(
    jacobian: &SMatrix<f64, 6, N>,
    rotation: &Matrix3<f64>,
    gravity: &Vector3<f64>,
) -> SMatrix<f64, N, 4> {
    let j_lin = jacobian.fixed_rows::<3>(0);
    let j_ang = jacobian.fixed_rows::<3>(3);
    let mass_col = -(j_lin.transpose() * gravity);
    let moment_cols = j_ang.transpose() * (gravity.cross_matrix() * rotation);
    let mut y = SMatrix::<f64, N, 4>::zeros();
    y.set_column(0, &mass_col);
    y.fixed_columns_mut::<3>(1).copy_from(&moment_cols);
    y
}

/// The mass and centre of mass of a payload carried at `frame`, from static samples
/// `(q, τ_measured)` with the robot's own parameters known (see the [module docs](super)).
///
/// The payload is a point mass `m` at `p = o(q) + R(q) c`, with `c` in the frame's axes, and
/// the model is `τ = g(q) + Y_p(q) (m, m c)`, fitted to `τ_measured − robot.gravity_torque(q)`
/// (`g` includes the robot's springs). `gravity` (m/s², world axes) must be the one the
/// robot was built with. It evaluates `gravity_torque`, `frame_jacobian` and
/// `frame_rotation` twice per sample; nothing is allocated.
///
/// With the unknowns ordered `(m, hx, hy, hz)`, [`IdentifyError::NotExcited`] names the one
/// the poses do not see: a planar robot never sees `hz` along the joint axes (index 3), and a
/// frame that only rotates about gravity sees no horizontal offset.
///
/// # Errors
/// As [`identify`](super::identify) (with `B = 4`), [`IdentifyError::NonFiniteInput`] for a
/// non-finite `gravity`, and [`IdentifyError::NonFiniteEvaluation`] when the robot's gravity
/// torque, the frame's Jacobian or its rotation is not finite.
pub fn identify_payload<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    frame: FrameId<R>,
    gravity: &Vector3<f64>,
    samples: &[Sample<N>],
    options: &PayloadOptions<N>,
) -> Result<PayloadEstimate, IdentifyError>
where
    R: ConstrainedStatics<N, K, W>,
{
    options.validate()?;
    if !finite(gravity) {
        return Err(IdentifyError::NonFiniteInput { what: "gravity" });
    }
    let fit_options = IdentifyOptions {
        weights: options.weights,
        scales: SVector::repeat(1.0),
        rank_tolerance: options.rank_tolerance,
    };
    let eval = |k: usize, q: &SVector<f64, N>| {
        let bad = |what| IdentifyError::NonFiniteEvaluation { sample: k, what };
        let own = robot.gravity_torque(q);
        if !finite(&own) {
            return Err(bad("robot's gravity torque"));
        }
        let jacobian = robot.frame_jacobian(frame, q);
        if !finite(&jacobian) {
            return Err(bad("frame jacobian"));
        }
        let rotation = robot.frame_rotation(frame, q);
        if !finite(&rotation) {
            return Err(bad("frame rotation"));
        }
        Ok((regressor_from(&jacobian, &rotation, gravity), own))
    };
    let fit = fit(samples, eval, &fit_options)?;

    let mass = fit.parameters[0];
    let first_moment = fit.parameters.fixed_rows::<3>(1).into_owned();
    let mass_std_dev = fit.std_devs[0];
    let first_moment_std_devs = fit.std_devs.fixed_rows::<3>(1).into_owned();
    let significant = !(options.mass_significance > 0.0 && mass_std_dev.is_finite())
        || abs(mass) > options.mass_significance * mass_std_dev;
    let (com, com_std_devs) = if abs(mass) > options.min_mass && significant {
        let c = first_moment / mass;
        let std = if fit.degrees_of_freedom == 0 {
            Vector3::repeat(f64::INFINITY)
        } else {
            let cov = &fit.covariance;
            Vector3::from_fn(|i, _| {
                let var =
                    cov[(i + 1, i + 1)] - 2.0 * c[i] * cov[(i + 1, 0)] + c[i] * c[i] * cov[(0, 0)];
                sqrt(var.max(0.0)) / abs(mass)
            })
        };
        (Some(c), Some(std))
    } else {
        (None, None)
    };
    Ok(PayloadEstimate {
        mass,
        mass_std_dev,
        first_moment,
        first_moment_std_devs,
        com,
        com_std_devs,
        residual_rms: fit.residual_rms,
        condition_number: fit.condition_number,
        fit,
    })
}
