//! The contact force problem: contacts, the load they must balance, joint rows, objective.

use super::point::PointContact;
use super::sole::SoleContact;
use crate::solve::SolveError;
use crate::Wrench;
use nalgebra::{SVector, Vector3};

/// One contact: a point with friction or a rectangular sole.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Contact {
    /// A point contact (3 force components, no moment).
    Point(PointContact),
    /// A rectangular sole (a full wrench within its contact wrench cone).
    Sole(SoleContact),
}

impl Contact {
    /// The reference point of the contact's wrench: a point's position, a sole's centre.
    pub fn reference(&self) -> Vector3<f64> {
        match self {
            Contact::Point(p) => p.position(),
            Contact::Sole(s) => s.center(),
        }
    }

    /// Friction coefficient `μ`.
    pub fn mu(&self) -> f64 {
        match self {
            Contact::Point(p) => p.mu(),
            Contact::Sole(s) => s.mu(),
        }
    }

    /// Outward unit normal of the environment.
    pub fn normal(&self) -> Vector3<f64> {
        match self {
            Contact::Point(p) => p.normal(),
            Contact::Sole(s) => s.normal(),
        }
    }

    /// The tangent axes of the contact's friction pyramid (a sole's `x` and `y` axes).
    pub fn tangents(&self) -> [Vector3<f64>; 2] {
        match self {
            Contact::Point(p) => p.tangents(),
            Contact::Sole(s) => [s.rotation() * Vector3::x(), s.rotation() * Vector3::y()],
        }
    }

    /// Number of pyramid edges (4 for a point, 16 for a sole).
    pub fn edge_count(&self) -> usize {
        match self {
            Contact::Point(_) => 4,
            Contact::Sole(_) => 16,
        }
    }

    /// Edge `k` of the linearised cone: the robot-exerted wrench at the reference point per
    /// newton of pressing force.
    pub fn edge(&self, k: usize) -> SVector<f64, 6> {
        match self {
            Contact::Point(p) => {
                let f = p.pyramid_edges()[k % 4];
                SVector::<f64, 6>::new(f.x, f.y, f.z, 0.0, 0.0, 0.0)
            }
            Contact::Sole(s) => s.edges()[k % 16],
        }
    }

    /// The pressing force `f_n = −n·f` of a wrench, N.
    pub fn pressing_force(&self, wrench: &Wrench) -> f64 {
        -self.normal().dot(&wrench.force)
    }

    /// `‖f_t‖ / (μ f_n)` of the contact's force (its resultant for a sole).
    pub fn friction_usage(&self, wrench: &Wrench) -> f64 {
        match self {
            Contact::Point(p) => p.friction_usage(wrench),
            Contact::Sole(s) => s.friction_usage(wrench),
        }
    }

    /// Slip margin `μ f_n − ‖f_t‖`, N (of the resultant for a sole).
    pub fn slip_margin(&self, wrench: &Wrench) -> f64 {
        match self {
            Contact::Point(p) => p.slip_margin(&wrench.force),
            Contact::Sole(s) => s.slip_margin(wrench),
        }
    }

    /// `true` when the wrench passes the contact's cone test within `tol`: a point contact's
    /// exact cone ([`PointContact::contains`]); for a sole, the necessary conditions of its
    /// exact cone, the resultant inside the friction cone (`tol` in N) and the centre of
    /// pressure inside the sole (`tol` in m). The yaw torque is not tested here: use
    /// [`SoleContact::contains`] for the inscribed-pyramid cone with its yaw bounds.
    pub fn contains(&self, wrench: &Wrench, tol: f64) -> bool {
        match self {
            Contact::Point(p) => p.contains(wrench, tol),
            Contact::Sole(s) => s.slip_margin(wrench) >= -tol && s.cop_margin(wrench) >= -tol,
        }
    }

    /// The wrench moved to the world origin: `[f; m + r × f]`.
    pub fn about_origin(&self, wrench: &Wrench) -> SVector<f64, 6> {
        let m = wrench.moment + self.reference().cross(&wrench.force);
        let f = wrench.force;
        SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }
}

/// The total wrench `[f; m]` the contacts must exert, summed about the world origin, world
/// axes (N, N·m). See the [module conventions](super).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Load {
    wrench: SVector<f64, 6>,
}

impl Load {
    /// The weight of a body of `mass` (kg) with centre of mass `com` (m, world) under
    /// `gravity` (m/s², e.g. `(0, 0, −9.81)`): `[m g⃗; com × m g⃗]`. Standing still, the robot
    /// passes exactly its weight to the contacts.
    ///
    /// ```
    /// use statics_runtime::contact::Load;
    /// use nalgebra::Vector3;
    /// let load = Load::gravity(10.0, Vector3::new(0.1, 0.0, 0.8), Vector3::new(0.0, 0.0, -9.81))
    ///     .unwrap();
    /// let w = load.wrench();
    /// assert!((w[2] + 98.1).abs() < 1e-12); // the robot pushes down with its weight
    /// assert!((w[4] - 9.81).abs() < 1e-12); // about +y: weight 0.1 m ahead of the origin
    /// ```
    ///
    /// # Errors
    /// [`SolveError::NonFiniteInput`] for a non-finite argument.
    pub fn gravity(
        mass: f64,
        com: Vector3<f64>,
        gravity: Vector3<f64>,
    ) -> Result<Self, SolveError> {
        let weight = gravity * mass;
        let m = com.cross(&weight);
        Load::about_origin(SVector::<f64, 6>::new(
            weight.x, weight.y, weight.z, m.x, m.y, m.z,
        ))
    }

    /// A load given as the total contact wrench about the world origin (for a floating base:
    /// `−g_base`, the base part of the gravity torque, negated).
    ///
    /// # Errors
    /// [`SolveError::NonFiniteInput`] for a non-finite entry.
    pub fn about_origin(wrench: SVector<f64, 6>) -> Result<Self, SolveError> {
        if wrench.iter().all(|x| x.is_finite()) {
            Ok(Load { wrench })
        } else {
            Err(SolveError::NonFiniteInput { what: "load" })
        }
    }

    /// `[f; m]` about the world origin.
    pub fn wrench(&self) -> SVector<f64, 6> {
        self.wrench
    }

    /// `max(1, ‖w‖)`: the scale residuals are measured against.
    pub fn scale(&self) -> f64 {
        self.wrench.norm().max(1.0)
    }
}

/// The joint torques `τ = τ₀ + Σᵢ J_q,iᵀ wᵢ` and their effort limits `|τⱼ| ≤ limitⱼ`.
///
/// `columns[i · n + j]` is column `j` of contact `i`'s frame Jacobian (6 rows: linear then
/// angular velocity of the contact's reference point, world axes), for `n = tau0.len()` joints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointRows<'a> {
    /// `τ₀`, the joint torques without contact wrenches (the joint part of `g(q)`), N·m.
    pub tau0: &'a [f64],
    /// Effort limits (N·m, ≥ 0; `f64::INFINITY` for none).
    pub limit: &'a [f64],
    /// Jacobian columns, contact-major.
    pub columns: &'a [[f64; 6]],
}

impl JointRows<'_> {
    /// Number of joints.
    pub fn len(&self) -> usize {
        self.tau0.len()
    }

    /// `true` without joints.
    pub fn is_empty(&self) -> bool {
        self.tau0.is_empty()
    }

    /// The torque of joint `j` for the contact wrenches.
    pub fn torque(&self, j: usize, wrenches: &[Wrench]) -> f64 {
        let n = self.len();
        let mut t = self.tau0[j];
        for (i, w) in wrenches.iter().enumerate() {
            let col = &self.columns[i * n + j];
            let v = w.to_vector();
            t += (0..6).map(|r| col[r] * v[r]).sum::<f64>();
        }
        t
    }

    pub(crate) fn check(&self, contacts: usize) -> Result<(), SolveError> {
        let n = self.len();
        if self.limit.len() != n {
            return Err(SolveError::WrongLength {
                what: "joint limits",
                expected: n,
                found: self.limit.len(),
            });
        }
        if self.columns.len() != n * contacts {
            return Err(SolveError::WrongLength {
                what: "joint Jacobian columns",
                expected: n * contacts,
                found: self.columns.len(),
            });
        }
        let finite = self.tau0.iter().all(|x| x.is_finite())
            && self.columns.iter().flatten().all(|x| x.is_finite());
        if !finite || self.limit.iter().any(|x| x.is_nan()) {
            return Err(SolveError::NonFiniteInput { what: "joint rows" });
        }
        if self.limit.iter().any(|&x| x < 0.0) {
            return Err(SolveError::InvalidOption {
                what: "joint effort limit is negative",
            });
        }
        Ok(())
    }
}

/// What the force distribution minimises among the balancing wrenches.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Objective {
    /// `Σᵢ wᵢ f_n,i`: the weighted total pressing force (linear; both solvers).
    MinNormalForce,
    /// The largest uniform slip margin `t` (N): every contact's force satisfies
    /// `‖f_t‖ ≤ μ f_n − t` (a sole: its resultant), with every pressing force at most
    /// `normal_force_limit` (N), which bounds the squeeze when internal forces exist. Both
    /// solvers; the pyramid one uses `|f·tₖ| ≤ (μ/√2) f_n − t/√2`, which implies the cone's.
    MaxMargin {
        /// Cap on each contact's pressing force, N (`f64::INFINITY` when the margin is bounded
        /// anyway, i.e. without internal forces).
        normal_force_limit: f64,
    },
    /// `Σᵢ wᵢ ‖fᵢ‖²` over the point forces (a sole: its four corner forces). `socp` only.
    MinForceSquared,
    /// `Σⱼ wⱼ τⱼ²` over the joint rows. `socp` only.
    MinTorqueSquared,
}

/// A force distribution problem: contacts, the load, optional joint rows and weights.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactProblem<'a> {
    /// The contacts.
    pub contacts: &'a [Contact],
    /// The total wrench they must exert.
    pub load: Load,
    /// Joint torque rows with effort limits, if any.
    pub joints: Option<JointRows<'a>>,
    /// One weight per contact for the objectives (`None`: all 1).
    pub contact_weights: Option<&'a [f64]>,
    /// One weight per joint for [`Objective::MinTorqueSquared`] (`None`: all 1).
    pub joint_weights: Option<&'a [f64]>,
}

impl<'a> ContactProblem<'a> {
    /// Contacts and load, no joint rows, unit weights.
    pub fn new(contacts: &'a [Contact], load: Load) -> Self {
        ContactProblem {
            contacts,
            load,
            joints: None,
            contact_weights: None,
            joint_weights: None,
        }
    }

    /// The same problem with joint rows.
    pub fn with_joints(self, joints: JointRows<'a>) -> Self {
        ContactProblem {
            joints: Some(joints),
            ..self
        }
    }

    /// Weight of contact `i`.
    pub fn contact_weight(&self, i: usize) -> f64 {
        self.contact_weights.map_or(1.0, |w| w[i])
    }

    /// Weight of joint `j`.
    pub fn joint_weight(&self, j: usize) -> f64 {
        self.joint_weights.map_or(1.0, |w| w[j])
    }

    /// Checks lengths and values of the optional parts.
    pub(crate) fn check(&self, out: usize) -> Result<(), SolveError> {
        let k = self.contacts.len();
        if out != k {
            return Err(SolveError::WrongLength {
                what: "output wrenches",
                expected: k,
                found: out,
            });
        }
        if let Some(j) = &self.joints {
            j.check(k)?;
        }
        if let Some(w) = self.contact_weights {
            if w.len() != k {
                return Err(SolveError::WrongLength {
                    what: "contact weights",
                    expected: k,
                    found: w.len(),
                });
            }
        }
        let nj = self.joints.map_or(0, |j| j.len());
        if let Some(w) = self.joint_weights {
            if w.len() != nj {
                return Err(SolveError::WrongLength {
                    what: "joint weights",
                    expected: nj,
                    found: w.len(),
                });
            }
        }
        let weights = self.contact_weights.into_iter().chain(self.joint_weights);
        for w in weights.flatten() {
            if !w.is_finite() || *w < 0.0 {
                return Err(SolveError::InvalidOption {
                    what: "weights must be finite and non-negative",
                });
            }
        }
        Ok(())
    }

    /// `‖Σᵢ wᵢ (about the origin) − load‖`.
    pub fn balance_residual(&self, wrenches: &[Wrench]) -> f64 {
        let mut total = -self.load.wrench();
        for (c, w) in self.contacts.iter().zip(wrenches) {
            total += c.about_origin(w);
        }
        total.norm()
    }
}
