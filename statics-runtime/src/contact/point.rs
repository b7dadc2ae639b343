//! A point contact with Coulomb friction.

use super::num::abs;
use crate::solve::SolveError;
use crate::Wrench;
use nalgebra::Vector3;

/// `1/√2`: the inscribed square pyramid of a cone of friction coefficient `μ` has faces
/// `|f_tᵢ| ≤ (μ/√2) f_n`, so its edges lie on the cone.
pub(crate) const INSCRIBED: f64 = core::f64::consts::FRAC_1_SQRT_2;

/// A point contact with Coulomb friction: position, the environment's outward unit normal and
/// the friction coefficient `μ`.
///
/// The robot's force `f` at the contact (the [module convention](super)) must push:
/// the pressing force `f_n = −n·f ≥ 0` and the tangential part `‖f_t‖ ≤ μ f_n`.
///
/// ```
/// use statics_runtime::contact::PointContact;
/// use statics_runtime::Wrench;
/// use nalgebra::Vector3;
/// let floor = PointContact::new(Vector3::zeros(), Vector3::z(), 0.5).unwrap();
/// // The robot presses down with 10 N and pushes 3 N sideways: inside the cone (3 ≤ 0.5·10).
/// let w = Wrench::force(Vector3::new(3.0, 0.0, -10.0));
/// assert!((floor.friction_usage(&w) - 0.6).abs() < 1e-12);
/// assert!(floor.contains(&w, 1e-12));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointContact {
    position: Vector3<f64>,
    normal: Vector3<f64>,
    tangent: [Vector3<f64>; 2],
    mu: f64,
}

impl PointContact {
    /// A point contact at `position` (m, world) on a surface whose outward normal (pointing out
    /// of the environment, toward the robot) is `normal` (normalised here), with friction
    /// coefficient `mu ≥ 0`.
    ///
    /// # Errors
    /// [`SolveError::NonFiniteInput`] for a non-finite argument, [`SolveError::InvalidOption`]
    /// for a normal shorter than `1e-9` or a negative `mu`.
    pub fn new(position: Vector3<f64>, normal: Vector3<f64>, mu: f64) -> Result<Self, SolveError> {
        if !position.iter().chain(normal.iter()).all(|x| x.is_finite()) || !mu.is_finite() {
            return Err(SolveError::NonFiniteInput {
                what: "point contact",
            });
        }
        let length = normal.norm();
        if length < 1e-9 {
            return Err(SolveError::InvalidOption {
                what: "contact normal has zero length",
            });
        }
        if mu < 0.0 {
            return Err(SolveError::InvalidOption {
                what: "friction coefficient is negative",
            });
        }
        let normal = normal / length;
        Ok(PointContact {
            position,
            normal,
            tangent: tangent_basis(&normal),
            mu,
        })
    }

    /// Position, m, world axes.
    pub fn position(&self) -> Vector3<f64> {
        self.position
    }

    /// Outward unit normal of the environment (toward the robot).
    pub fn normal(&self) -> Vector3<f64> {
        self.normal
    }

    /// Friction coefficient `μ`.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// Two unit tangents `t₁, t₂` with `(t₁, t₂, n)` right-handed: the axes of the inscribed
    /// friction pyramid.
    pub fn tangents(&self) -> [Vector3<f64>; 2] {
        self.tangent
    }

    /// The same contact with friction coefficient `mu`.
    ///
    /// # Errors
    /// As [`PointContact::new`].
    pub fn with_mu(&self, mu: f64) -> Result<Self, SolveError> {
        PointContact::new(self.position, self.normal, mu)
    }

    /// The pressing force `f_n = −n·f` (N) of the robot's force `f`; positive when it pushes.
    pub fn pressing_force(&self, force: &Vector3<f64>) -> f64 {
        -self.normal.dot(force)
    }

    /// The tangential part of the robot's force, `f − (f·n) n`.
    pub fn tangential_force(&self, force: &Vector3<f64>) -> Vector3<f64> {
        force - self.normal * self.normal.dot(force)
    }

    /// `‖f_t‖ / (μ f_n)`: the share of the friction cone a wrench uses (≤ 1 inside, `∞` for a
    /// pull or for `μ = 0` with a tangential force). The wrench's moment is ignored (a point
    /// contact transmits none; see [`PointContact::contains`]).
    pub fn friction_usage(&self, wrench: &Wrench) -> f64 {
        let fn_ = self.pressing_force(&wrench.force);
        let ft = self.tangential_force(&wrench.force).norm();
        if ft == 0.0 && fn_ >= 0.0 {
            0.0
        } else if fn_ <= 0.0 || self.mu == 0.0 {
            f64::INFINITY
        } else {
            ft / (self.mu * fn_)
        }
    }

    /// Slip margin `μ f_n − ‖f_t‖` (N): how much more tangential force the contact could take.
    pub fn slip_margin(&self, force: &Vector3<f64>) -> f64 {
        self.mu * self.pressing_force(force) - self.tangential_force(force).norm()
    }

    /// `true` when the wrench (at the contact point) is a push inside the friction cone with
    /// no moment, each condition within `tol` (N, N·m).
    pub fn contains(&self, wrench: &Wrench, tol: f64) -> bool {
        self.slip_margin(&wrench.force) >= -tol
            && self.pressing_force(&wrench.force) >= -tol
            && wrench.moment.norm() <= tol
    }

    /// The four edges of the inscribed pyramid as forces **the robot exerts** per newton of
    /// pressing force: `−(n + (μ/√2)(±t₁ ± t₂))`. Every non-negative combination is inside
    /// the cone.
    pub fn pyramid_edges(&self) -> [Vector3<f64>; 4] {
        pyramid_edges(&self.normal, &self.tangent, self.mu)
    }
}

/// The robot-exerted edges of the inscribed pyramid of axes `(t₁, t₂, n)`.
pub(crate) fn pyramid_edges(
    normal: &Vector3<f64>,
    tangent: &[Vector3<f64>; 2],
    mu: f64,
) -> [Vector3<f64>; 4] {
    let k = mu * INSCRIBED;
    let [t1, t2] = tangent;
    [
        -(normal + (t1 + t2) * k),
        -(normal + (t1 - t2) * k),
        -(normal + (-t1 + t2) * k),
        -(normal + (-t1 - t2) * k),
    ]
}

/// `(t₁, t₂)` orthonormal to the unit `n`, `(t₁, t₂, n)` right-handed; `t₁` is built from the
/// world axis least aligned with `n` so the construction is well conditioned.
pub(crate) fn tangent_basis(n: &Vector3<f64>) -> [Vector3<f64>; 2] {
    let a = n.map(abs);
    let axis = if a.x <= a.y && a.x <= a.z {
        Vector3::x()
    } else if a.y <= a.z {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let t1 = (axis - n * n.dot(&axis)).normalize();
    let t2 = n.cross(&t1);
    [t1, t2]
}
