//! Options, the bound labels and the small helpers shared by the capacity functions.

use super::CapacityError;
use crate::{ConstrainedStatics, Wrench};
use nalgebra::{SMatrix, SVector, Vector3};

/// Which side of an effort limit: `τᵢ = +eᵢ` or `τᵢ = −eᵢ`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// `τᵢ = +eᵢ`.
    Upper,
    /// `τᵢ = −eᵢ`.
    Lower,
}

impl Side {
    /// `+1` for [`Side::Upper`], `−1` for [`Side::Lower`].
    pub fn sign(self) -> f64 {
        match self {
            Side::Upper => 1.0,
            Side::Lower => -1.0,
        }
    }
}

/// One side of one joint's effort limit: the constraint `τ_joint = ±e_joint` that bounds a
/// capacity or carries an edge of a polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Limit {
    /// The joint, in the order of `q`.
    pub joint: usize,
    /// Which side of its limit.
    pub side: Side,
}

/// Options of the capacity and polytope functions (and their defaults).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CapacityOptions {
    /// The fraction of each joint's effort limit that may be used: the limits are
    /// `effort_scale · eᵢ` (`0.8` keeps a 20 % reserve). Finite and `> 0`; default `1`.
    pub effort_scale: f64,
    /// Rounding guard of the torques a load direction produces: a joint's torque per unit load
    /// `tᵢ = Jᵢᵀ d` is taken as exactly zero when `|tᵢ| ≤ sensitivity_tolerance · sᵢ`, with
    /// `sᵢ = ‖J_lin,i‖ ‖d_f‖ + ‖J_ang,i‖ ‖d_m‖ ≥ |tᵢ|` (the direction is within that angle of
    /// orthogonal to the joint's Jacobian column, so `tᵢ` is rounding, not physics). Pairs and
    /// triples of constraint normals of a slice are independent when their normalised cross
    /// product or determinant exceeds it. In `[0, 1)`; default `1e-12`.
    pub sensitivity_tolerance: f64,
    /// Relative slack of the polytope functions: a point satisfies limit `i` when
    /// `|τᵢ| ≤ eᵢ + feasibility_tolerance · (eᵢ + |τ₀ᵢ| + ‖nᵢ‖ ‖s‖)`, and vertices closer than
    /// `feasibility_tolerance` × the size of the slice are merged. Finite, `≥ 0`; default
    /// `1e-10`.
    pub feasibility_tolerance: f64,
}

impl Default for CapacityOptions {
    fn default() -> Self {
        CapacityOptions {
            effort_scale: 1.0,
            sensitivity_tolerance: 1e-12,
            feasibility_tolerance: 1e-10,
        }
    }
}

impl CapacityOptions {
    /// Checks every option's range.
    ///
    /// # Errors
    /// [`CapacityError::InvalidOption`] naming the first option out of range.
    pub fn validate(&self) -> Result<(), CapacityError> {
        if !(self.effort_scale.is_finite() && self.effort_scale > 0.0) {
            return Err(CapacityError::InvalidOption {
                what: "effort_scale must be finite and > 0",
            });
        }
        if !(self.sensitivity_tolerance >= 0.0 && self.sensitivity_tolerance < 1.0) {
            return Err(CapacityError::InvalidOption {
                what: "sensitivity_tolerance must lie in [0, 1)",
            });
        }
        if !(self.feasibility_tolerance.is_finite() && self.feasibility_tolerance >= 0.0) {
            return Err(CapacityError::InvalidOption {
                what: "feasibility_tolerance must be finite and >= 0",
            });
        }
        Ok(())
    }
}

/// The effort limits `eᵢ = R::JOINT_LIMITS[i].effort` of a robot, as a vector (`+∞` for a
/// joint without an effort limit, see [`JointLimits`](crate::JointLimits)).
pub fn effort_limits<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
) -> SVector<f64, N>
where
    R: ConstrainedStatics<N, K, W>,
{
    let _ = robot;
    SVector::<f64, N>::from_fn(|i, _| R::JOINT_LIMITS[i].effort)
}

/// `|x|`.
#[inline]
pub(crate) fn abs(x: f64) -> f64 {
    if x < 0.0 {
        -x
    } else {
        x
    }
}

/// `√x` (libm under `no_std`).
#[inline]
pub(crate) fn sqrt(x: f64) -> f64 {
    crate::math::sqrt(x)
}

/// `Err(NonFiniteInput)` unless every entry is finite.
pub(crate) fn check_input<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    what: &'static str,
) -> Result<(), CapacityError> {
    if m.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(CapacityError::NonFiniteInput { what })
    }
}

/// `Err(NonFiniteEvaluation)` unless every entry is finite.
pub(crate) fn check_eval<const R: usize, const C: usize>(
    m: &SMatrix<f64, R, C>,
    what: &'static str,
) -> Result<(), CapacityError> {
    if m.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(CapacityError::NonFiniteEvaluation { what })
    }
}

/// `Err(NonFiniteInput)` unless every wrench is finite.
pub(crate) fn check_wrenches<const W: usize>(wrenches: &[Wrench; W]) -> Result<(), CapacityError> {
    if wrenches.iter().all(|w| w.is_finite()) {
        Ok(())
    } else {
        Err(CapacityError::NonFiniteInput { what: "wrenches" })
    }
}

/// Checks the effort limits (`≥ 0` or `+∞`, not `NaN`) and scales them.
pub(crate) fn scaled_effort<const N: usize>(
    effort: &SVector<f64, N>,
    scale: f64,
) -> Result<SVector<f64, N>, CapacityError> {
    let mut out = SVector::<f64, N>::zeros();
    for i in 0..N {
        let e = effort[i];
        if e.is_nan() || e < 0.0 {
            return Err(CapacityError::InvalidLimit {
                joint: i,
                effort: e,
            });
        }
        out[i] = e * scale;
    }
    Ok(out)
}

/// `‖v‖₂` of three entries.
#[inline]
pub(crate) fn norm3(x: f64, y: f64, z: f64) -> f64 {
    sqrt(x * x + y * y + z * z)
}

/// The joint torques per unit of a wrench direction, `t = Jᵀ d`, with the entries at
/// rounding level (`|tᵢ| ≤ tol · (‖J_lin,i‖ ‖d_f‖ + ‖J_ang,i‖ ‖d_m‖)`) set to exactly zero.
pub(crate) fn torque_map<const N: usize>(
    jacobian: &SMatrix<f64, 6, N>,
    direction: &SVector<f64, 6>,
    tol: f64,
) -> SVector<f64, N> {
    let df = norm3(direction[0], direction[1], direction[2]);
    let dm = norm3(direction[3], direction[4], direction[5]);
    SVector::<f64, N>::from_fn(|i, _| {
        let c = jacobian.column(i);
        let t: f64 = (0..6).map(|k| c[k] * direction[k]).sum();
        let scale = norm3(c[0], c[1], c[2]) * df + norm3(c[3], c[4], c[5]) * dm;
        if abs(t) <= tol * scale {
            0.0
        } else {
            t
        }
    })
}

/// The joint most over its limit at zero load (largest `|τ₀ᵢ| / eᵢ` among `|τ₀ᵢ| > eᵢ`), as
/// the [`CapacityError::Infeasible`] it explains; `fallback` when none is over.
pub(crate) fn infeasible<const N: usize>(
    base: &SVector<f64, N>,
    effort: &SVector<f64, N>,
    fallback: usize,
) -> CapacityError {
    let mut worst: Option<(usize, f64)> = None;
    for i in 0..N {
        let (t, e) = (abs(base[i]), effort[i]);
        if t > e {
            // `e = 0` gives an infinite ratio, which still orders correctly.
            let ratio = t / e;
            if worst.is_none_or(|(_, r)| ratio > r) {
                worst = Some((i, ratio));
            }
        }
    }
    let joint = worst.map_or(fallback, |(i, _)| i);
    CapacityError::Infeasible {
        joint,
        torque: base.get(joint).copied().unwrap_or(0.0),
        effort: effort.get(joint).copied().unwrap_or(0.0),
    }
}

/// Whether every joint is within its limit at zero load.
pub(crate) fn holds_unloaded<const N: usize>(
    base: &SVector<f64, N>,
    effort: &SVector<f64, N>,
) -> bool {
    (0..N).all(|i| abs(base[i]) <= effort[i])
}

/// `w = Σₖ sₖ aₖ` as the six components of a wrench.
pub(crate) fn combine<const D: usize>(axes: &[SVector<f64, 6>; D], s: &[f64; D]) -> [f64; 6] {
    let mut w = [0.0; 6];
    for (a, sk) in axes.iter().zip(s) {
        for (wi, ai) in w.iter_mut().zip(a.iter()) {
            *wi += sk * ai;
        }
    }
    w
}

/// Checks that the axes of a slice are finite and linearly independent (normalised Gram
/// determinant above `1e-12`).
pub(crate) fn check_axes<const D: usize>(axes: &[SVector<f64, 6>; D]) -> Result<(), CapacityError> {
    for a in axes {
        check_input(a, "axes")?;
    }
    let mut gram = [[0.0_f64; 3]; 3];
    let mut norms = [0.0_f64; 3];
    for i in 0..D.min(3) {
        norms[i] = axes[i].norm_squared();
        if norms[i] == 0.0 {
            return Err(CapacityError::DegenerateDirection {
                what: "an axis of the slice is zero",
            });
        }
    }
    for i in 0..D.min(3) {
        for j in 0..D.min(3) {
            gram[i][j] = axes[i].dot(&axes[j]) / sqrt(norms[i] * norms[j]);
        }
    }
    let det = match D {
        2 => gram[0][0] * gram[1][1] - gram[0][1] * gram[1][0],
        3 => Vector3::new(gram[0][0], gram[0][1], gram[0][2]).dot(
            &Vector3::new(gram[1][0], gram[1][1], gram[1][2])
                .cross(&Vector3::new(gram[2][0], gram[2][1], gram[2][2])),
        ),
        _ => 1.0,
    };
    if det > 1e-12 {
        Ok(())
    } else {
        Err(CapacityError::DegenerateDirection {
            what: "the axes of the slice are linearly dependent",
        })
    }
}
