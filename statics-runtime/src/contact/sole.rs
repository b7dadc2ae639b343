//! A rectangular sole: the contact wrench cone of Caron, Pham and Nakamura (RSS 2015).

use super::num::{abs, sqrt};
use super::point::{pyramid_edges, INSCRIBED};
use crate::solve::SolveError;
use crate::Wrench;
use nalgebra::{Rotation3, SMatrix, SVector, Vector2, Vector3};

/// A rectangular sole in flat contact: centre, orientation, half-lengths and friction.
///
/// The sole frame's `z` axis is the environment's outward normal (toward the robot, up for a
/// floor), `x` runs along the half-length `X` and `y` along the half-width `Y`. Wrenches are
/// the robot's, at the sole centre, in world axes (the [module convention](super)).
///
/// ```
/// use statics_runtime::contact::SoleContact;
/// use statics_runtime::Wrench;
/// use nalgebra::{Rotation3, Vector3};
/// let sole = SoleContact::new(Vector3::zeros(), Rotation3::identity(), 0.1, 0.05, 0.7).unwrap();
/// // Standing with 300 N, centre of pressure 4 cm forward (the robot's moment about the
/// // centre is r × f with r = (0.04, 0, 0) and f = (0, 0, −300)).
/// let w = Wrench::exerted_by_robot(Vector3::new(0.0, 0.0, -300.0), Vector3::new(0.0, 12.0, 0.0));
/// let cop = sole.center_of_pressure(&w).unwrap();
/// assert!((cop.x - 0.04).abs() < 1e-12 && cop.y.abs() < 1e-12);
/// assert!(sole.contains(&w, 1e-9));
/// ```
///
/// # Method
///
/// A flat rectangle of half-lengths `X` (along the sole's `x` axis) and `Y` (along `y`) with
/// Coulomb friction at every point transmits exactly the wrenches of four point contacts at its
/// corners (a point of the rectangle is a convex combination of the corners, and so is its
/// force's moment). With square friction pyramids `|f_x|, |f_y| ≤ μ_p f_z` at the corners, the
/// cone has the closed-form halfspace representation `U w ≤ 0` of Caron et al., with `w` the
/// wrench **on the robot** at the sole centre in sole axes:
///
/// ```text
/// |f_x| ≤ μ_p f_z,  |f_y| ≤ μ_p f_z                      (sliding, 4 rows)
/// |τ_x| ≤ Y f_z,    |τ_y| ≤ X f_z                        (centre of pressure inside, 4 rows)
/// τ_min ≤ τ_z ≤ τ_max                                     (yaw, 8 rows)
/// τ_min = −μ_p(X+Y) f_z + |Y f_x − μ_p τ_x| + |X f_y − μ_p τ_y|
/// τ_max = +μ_p(X+Y) f_z − |Y f_x + μ_p τ_x| − |X f_y + μ_p τ_y|
/// ```
///
/// The solvers use the inscribed pyramid `μ_p = μ/√2`, so every wrench they return is inside the
/// exact (circular-cone) sole cone; [`SoleContact::face_matrix_with`] takes any `μ_p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoleContact {
    center: Vector3<f64>,
    rotation: Rotation3<f64>,
    half_length: f64,
    half_width: f64,
    mu: f64,
}

impl SoleContact {
    /// A sole centred at `center` (m, world) with axes `rotation` (sole to world; its third
    /// column is the outward normal), half-lengths `half_length` (`X`, along sole `x`) and
    /// `half_width` (`Y`, along sole `y`), both m, and friction coefficient `mu`.
    ///
    /// # Errors
    /// [`SolveError::NonFiniteInput`] for a non-finite argument; [`SolveError::InvalidOption`]
    /// for a non-positive half-length or a negative `mu`.
    pub fn new(
        center: Vector3<f64>,
        rotation: Rotation3<f64>,
        half_length: f64,
        half_width: f64,
        mu: f64,
    ) -> Result<Self, SolveError> {
        let finite = center
            .iter()
            .chain(rotation.matrix().iter())
            .all(|x| x.is_finite());
        if !finite || ![half_length, half_width, mu].iter().all(|x| x.is_finite()) {
            return Err(SolveError::NonFiniteInput {
                what: "sole contact",
            });
        }
        if half_length <= 0.0 || half_width <= 0.0 {
            return Err(SolveError::InvalidOption {
                what: "sole half-lengths must be positive",
            });
        }
        if mu < 0.0 {
            return Err(SolveError::InvalidOption {
                what: "friction coefficient is negative",
            });
        }
        Ok(SoleContact {
            center,
            rotation,
            half_length,
            half_width,
            mu,
        })
    }

    /// Centre, m, world axes.
    pub fn center(&self) -> Vector3<f64> {
        self.center
    }

    /// Sole-to-world rotation.
    pub fn rotation(&self) -> Rotation3<f64> {
        self.rotation
    }

    /// Outward unit normal of the environment (the sole's `z` axis in world axes).
    pub fn normal(&self) -> Vector3<f64> {
        self.rotation * Vector3::z()
    }

    /// Half-lengths `(X, Y)`, m.
    pub fn half_lengths(&self) -> (f64, f64) {
        (self.half_length, self.half_width)
    }

    /// Friction coefficient `μ`.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The same sole with friction coefficient `mu`.
    ///
    /// # Errors
    /// As [`SoleContact::new`].
    pub fn with_mu(&self, mu: f64) -> Result<Self, SolveError> {
        SoleContact::new(
            self.center,
            self.rotation,
            self.half_length,
            self.half_width,
            mu,
        )
    }

    /// The corners `center + R (±X, ±Y, 0)`, world, in the order `(+,+), (+,−), (−,+), (−,−)`.
    pub fn corners(&self) -> [Vector3<f64>; 4] {
        let (x, y) = (self.half_length, self.half_width);
        [(x, y), (x, -y), (-x, y), (-x, -y)]
            .map(|(a, b)| self.center + self.rotation * Vector3::new(a, b, 0.0))
    }

    /// The 16 generators of the inscribed-pyramid sole cone: the robot-exerted wrenches at the
    /// centre (world axes) of the pyramid edges at each corner, per newton of pressing force,
    /// corner-major. Every non-negative combination is inside the exact cone.
    pub fn edges(&self) -> [SVector<f64, 6>; 16] {
        let axes = [self.rotation * Vector3::x(), self.rotation * Vector3::y()];
        let forces = pyramid_edges(&self.normal(), &axes, self.mu);
        let corners = self.corners();
        core::array::from_fn(|k| {
            let f = forces[k % 4];
            let m = (corners[k / 4] - self.center).cross(&f);
            SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z)
        })
    }

    /// The face matrix `U` (16 × 6) of Caron et al. for the inscribed pyramid `μ_p = μ/√2`:
    /// `U w ≤ 0` for the wrench `w` on the robot at the centre, in sole axes. See
    /// [`SoleContact::reaction_in_sole_axes`].
    pub fn face_matrix(&self) -> SMatrix<f64, 16, 6> {
        self.face_matrix_with(self.mu * INSCRIBED)
    }

    /// The face matrix `U` (16 × 6) for corner pyramids `|f_x|, |f_y| ≤ mu_p f_z` (the
    /// [`SoleContact`] docs give its rows).
    pub fn face_matrix_with(&self, mu_p: f64) -> SMatrix<f64, 16, 6> {
        let (x, y, m) = (self.half_length, self.half_width, mu_p);
        let mut u = SMatrix::<f64, 16, 6>::zeros();
        let rows: [[f64; 6]; 8] = [
            [-1.0, 0.0, -m, 0.0, 0.0, 0.0],
            [1.0, 0.0, -m, 0.0, 0.0, 0.0],
            [0.0, -1.0, -m, 0.0, 0.0, 0.0],
            [0.0, 1.0, -m, 0.0, 0.0, 0.0],
            [0.0, 0.0, -y, -1.0, 0.0, 0.0],
            [0.0, 0.0, -y, 1.0, 0.0, 0.0],
            [0.0, 0.0, -x, 0.0, -1.0, 0.0],
            [0.0, 0.0, -x, 0.0, 1.0, 0.0],
        ];
        for (r, row) in rows.iter().enumerate() {
            u.set_row(r, &SMatrix::<f64, 1, 6>::from_row_slice(row));
        }
        let mut r = 8;
        for s1 in [-1.0, 1.0] {
            for s2 in [-1.0, 1.0] {
                // τ_z ≥ τ_min and τ_z ≤ τ_max, one row per sign pattern of the two |·|.
                let low = [s1 * y, s2 * x, -m * (x + y), -s1 * m, -s2 * m, -1.0];
                let high = [s1 * y, s2 * x, -m * (x + y), s1 * m, s2 * m, 1.0];
                u.set_row(r, &SMatrix::<f64, 1, 6>::from_row_slice(&low));
                u.set_row(r + 1, &SMatrix::<f64, 1, 6>::from_row_slice(&high));
                r += 2;
            }
        }
        u
    }

    /// The wrench **on the robot** (`−w`) at the centre in sole axes, `[f; τ]`: the vector the
    /// face matrix acts on.
    pub fn reaction_in_sole_axes(&self, wrench: &Wrench) -> SVector<f64, 6> {
        let f = self.rotation.inverse() * (-wrench.force);
        let m = self.rotation.inverse() * (-wrench.moment);
        SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }

    /// `true` when `U (−w) ≤ tol (1 + ‖w‖)` for the inscribed-pyramid face matrix (the yaw
    /// bounds included).
    pub fn contains(&self, wrench: &Wrench, tol: f64) -> bool {
        let v = self.reaction_in_sole_axes(wrench);
        let worst = (self.face_matrix() * v).max();
        worst <= tol * (1.0 + v.norm())
    }

    /// Centre of pressure in sole coordinates `(x, y)` (m), or `None` without pressing force.
    pub fn center_of_pressure(&self, wrench: &Wrench) -> Option<Vector2<f64>> {
        let v = self.reaction_in_sole_axes(wrench);
        if v[2] <= 0.0 {
            return None;
        }
        Some(Vector2::new(-v[4] / v[2], v[3] / v[2]))
    }

    /// Distance (m) of the centre of pressure to the nearest sole edge: positive inside,
    /// `−∞` without pressing force.
    pub fn cop_margin(&self, wrench: &Wrench) -> f64 {
        match self.center_of_pressure(wrench) {
            Some(p) => (self.half_length - abs(p.x)).min(self.half_width - abs(p.y)),
            None => f64::NEG_INFINITY,
        }
    }

    /// Yaw-torque bounds `(τ_min, τ_max)` (N·m, sole axes, on the robot) that the inscribed
    /// pyramid allows for the wrench's force and tilting moments.
    pub fn yaw_bounds(&self, wrench: &Wrench) -> (f64, f64) {
        let v = self.reaction_in_sole_axes(wrench);
        let (x, y, m) = (self.half_length, self.half_width, self.mu * INSCRIBED);
        let low = -m * (x + y) * v[2] + abs(y * v[0] - m * v[3]) + abs(x * v[1] - m * v[4]);
        let high = m * (x + y) * v[2] - abs(y * v[0] + m * v[3]) - abs(x * v[1] + m * v[4]);
        (low, high)
    }

    /// Slip margin of the resultant, `μ f_n − ‖f_t‖` (N), with the exact cone.
    pub fn slip_margin(&self, wrench: &Wrench) -> f64 {
        let v = self.reaction_in_sole_axes(wrench);
        self.mu * v[2] - sqrt(v[0] * v[0] + v[1] * v[1])
    }

    /// `‖f_t‖ / (μ f_n)` of the resultant (≤ 1 inside, `∞` for a pull or `μ = 0` with a
    /// tangential force).
    pub fn friction_usage(&self, wrench: &Wrench) -> f64 {
        let v = self.reaction_in_sole_axes(wrench);
        let ft = sqrt(v[0] * v[0] + v[1] * v[1]);
        if ft == 0.0 && v[2] >= 0.0 {
            0.0
        } else if v[2] <= 0.0 || self.mu == 0.0 {
            f64::INFINITY
        } else {
            ft / (self.mu * v[2])
        }
    }
}
