//! Floating base: the robot's root link moves freely, its pose `X_b` an input beside `q`.
//!
//! Conventions (Pinocchio's free flyer, `JointModelFreeFlyer` at the root):
//!
//! - `X_b = (R_b, p_b)`, an [`Isometry3`]: the root link's frame in world coordinates
//!   (world ← base). `q` are the coordinates of the same robot with its root fixed
//!   ([`RefRobot::coordinate_names`] order); every link's world pose is `X_b · X_i(q)` with
//!   `X_i(q)` its pose in the fixed-base robot ([`RefRobot::link_poses`]).
//! - The generalized velocity is `ν = [v_b; ω_b; q̇]` (`6 + n`): `v_b`, `ω_b` the base twist
//!   in **base axes** at the base origin, `ṗ_b = R_b v_b`, `Ṙ_b = R_b [ω_b]×`.
//! - Jacobians are `6 × (6 + n)` (rows 0–2 the linear velocity of the frame origin, rows 3–5
//!   the angular velocity, **world axes**; Pinocchio's `LOCAL_WORLD_ALIGNED`), columns in `ν`
//!   order. A point `p` of the robot moves with `ṗ = R_b v_b + (R_b ω_b) × (p − p_b) +
//!   J_q q̇`, so its base columns are `[R_b, −[p − p_b]× R_b]` (linear) and `[0, R_b]`
//!   (angular); the joint columns are [`RefRobot::point_jacobian`] at the moved poses.
//! - [`RefRobot::floating_gravity_torque`] is `g = Σ mᵢ J_com,iᵀ (−g⃗) = ∂V/∂ν` (`6 + n`):
//!   rows 0–2 `−M R_bᵀ g⃗` (the force the supports must supply, base axes), rows 3–5
//!   `−Σ mᵢ cᵢ × (R_bᵀ g⃗)` with `cᵢ` the centres of mass in base coordinates (the moment
//!   about the base origin, base axes), then the joint rows — Pinocchio's
//!   `computeGeneralizedGravity` with a free-flyer root. "`∂V/∂ν`" means the derivative
//!   along `X_b · exp(ε)`, `ε = (ε_v, ε_ω)` in base axes, and along `q`.
//! - [`RefRobot::floating_potential`] is `V = −Σ mᵢ g⃗ · (p_b + R_b cᵢ)`, gravity only (as
//!   [`RefRobot::potential`]); [`RefRobot::floating_total_potential`] and
//!   [`RefRobot::floating_total_torque`] add the springs, which are internal (distances
//!   between frames of the robot, joint values): their base rows are zero, their joint
//!   rows [`RefRobot::spring_torque`].
//! - The centre of mass is in world coordinates; its Jacobian `3 × (6 + n)` has world axes
//!   (Pinocchio's `jacobianCenterOfMass`).
//!
//! At `X_b = identity` the joint columns are the fixed-base functions.

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Vector3};

use crate::model::RefRobot;

/// `[v]×`, the matrix of `w ↦ v × w`.
fn skew(v: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -v.z, v.y, v.z, 0.0, -v.x, -v.y, v.x, 0.0)
}

impl RefRobot {
    /// World pose of every link with the root at `base`, in [`RefRobot::links`] order:
    /// `base · X_i(q)`.
    ///
    /// # Panics
    /// If `q.len() != self.dof()`.
    pub fn floating_link_poses(&self, base: &Isometry3<f64>, q: &[f64]) -> Vec<Isometry3<f64>> {
        self.link_poses(q).iter().map(|pose| base * pose).collect()
    }

    /// World pose of a link or extra frame with the root at `base`.
    ///
    /// # Errors
    /// If no link or frame has that name.
    pub fn floating_frame_pose(
        &self,
        name: &str,
        base: &Isometry3<f64>,
        q: &[f64],
    ) -> Result<Isometry3<f64>, String> {
        let (link, offset) = self.resolve_frame(name)?;
        Ok(self.floating_link_poses(base, q)[link] * offset)
    }

    /// Jacobian (`6 × (6 + n)`, linear rows first, world axes, columns `[v_b; ω_b; q̇]`)
    /// of the world point `point` rigidly attached to link `link`, given the world poses
    /// of all links with the root at `base` ([`Self::floating_link_poses`]).
    pub fn floating_point_jacobian(
        &self,
        link: usize,
        point: &Vector3<f64>,
        base: &Isometry3<f64>,
        poses: &[Isometry3<f64>],
    ) -> DMatrix<f64> {
        let n = self.dof();
        let mut jacobian = DMatrix::zeros(6, 6 + n);
        let rotation = base.rotation.to_rotation_matrix().into_inner();
        let lever = point - base.translation.vector;
        jacobian.fixed_view_mut::<3, 3>(0, 0).copy_from(&rotation);
        jacobian
            .fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-skew(&lever) * rotation));
        jacobian.fixed_view_mut::<3, 3>(3, 3).copy_from(&rotation);
        jacobian
            .view_mut((0, 6), (6, n))
            .copy_from(&self.point_jacobian(link, point, poses));
        jacobian
    }

    /// Jacobian of a link or extra frame with the root at `base`: `6 × (6 + n)`, rows 0–2
    /// the linear velocity of the frame origin, rows 3–5 the angular velocity, world axes,
    /// columns `[v_b; ω_b; q̇]` (base twist in base axes; see the [module docs](self)).
    ///
    /// # Errors
    /// If no link or frame has that name.
    pub fn floating_frame_jacobian(
        &self,
        name: &str,
        base: &Isometry3<f64>,
        q: &[f64],
    ) -> Result<DMatrix<f64>, String> {
        let (link, offset) = self.resolve_frame(name)?;
        let poses = self.floating_link_poses(base, q);
        let origin = (poses[link] * offset).translation.vector;
        Ok(self.floating_point_jacobian(link, &origin, base, &poses))
    }

    /// World position of every link's centre of mass with the root at `base`, link order.
    pub fn floating_com_positions(&self, base: &Isometry3<f64>, q: &[f64]) -> Vec<Vector3<f64>> {
        self.floating_link_poses(base, q)
            .iter()
            .zip(&self.links)
            .map(|(pose, link)| pose.transform_point(&link.com.into()).coords)
            .collect()
    }

    /// Total mass `M = Σ mᵢ` (kg).
    pub fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.mass).sum()
    }

    /// Centre of mass of the whole robot in world coordinates, root at `base`:
    /// `Σ mᵢ pᵢ / M`.
    ///
    /// # Panics
    /// If the robot has no mass.
    pub fn floating_center_of_mass(&self, base: &Isometry3<f64>, q: &[f64]) -> Vector3<f64> {
        let mass = self.total_mass();
        assert!(mass > 0.0, "the robot has no mass");
        self.floating_com_positions(base, q)
            .iter()
            .zip(&self.links)
            .fold(Vector3::zeros(), |sum, (p, link)| sum + p * link.mass)
            / mass
    }

    /// Jacobian of [`Self::floating_center_of_mass`]: `3 × (6 + n)`, world axes, columns
    /// `[v_b; ω_b; q̇]`; `Σ mᵢ J_com,i / M` with `J_com,i` the linear rows of
    /// [`Self::floating_point_jacobian`] at link `i`'s centre of mass.
    ///
    /// # Panics
    /// If the robot has no mass.
    pub fn floating_center_of_mass_jacobian(
        &self,
        base: &Isometry3<f64>,
        q: &[f64],
    ) -> DMatrix<f64> {
        let mass = self.total_mass();
        assert!(mass > 0.0, "the robot has no mass");
        let poses = self.floating_link_poses(base, q);
        let mut jacobian = DMatrix::zeros(3, 6 + self.dof());
        for (i, link) in self.links.iter().enumerate() {
            if link.mass == 0.0 {
                continue;
            }
            let com = poses[i].transform_point(&link.com.into()).coords;
            let j = self.floating_point_jacobian(i, &com, base, &poses);
            jacobian += j.rows(0, 3) * (link.mass / mass);
        }
        jacobian
    }

    /// Gravitational potential energy with the root at `base`:
    /// `V = −Σ mᵢ g⃗ · (p_b + R_b cᵢ)` (J), gravity only (springs:
    /// [`Self::floating_total_potential`]).
    pub fn floating_potential(&self, base: &Isometry3<f64>, q: &[f64]) -> f64 {
        self.floating_com_positions(base, q)
            .iter()
            .zip(&self.links)
            .map(|(p, link)| -link.mass * self.gravity.dot(p))
            .sum()
    }

    /// Generalized gravity `g = Σ mᵢ J_com,iᵀ (−g⃗)` (`6 + n`), the gradient of
    /// [`Self::floating_potential`] along `ν = [v_b; ω_b; q̇]`: rows 0–2 `−M R_bᵀ g⃗`, rows
    /// 3–5 `−Σ mᵢ cᵢ × (R_bᵀ g⃗)` (base axes), then the joint rows. Computed from the
    /// Jacobians, independently of the potential. Gravity only (springs:
    /// [`Self::floating_total_torque`]).
    pub fn floating_gravity_torque(&self, base: &Isometry3<f64>, q: &[f64]) -> DVector<f64> {
        let poses = self.floating_link_poses(base, q);
        let mut g = DVector::zeros(6 + self.dof());
        for (i, link) in self.links.iter().enumerate() {
            if link.mass == 0.0 {
                continue;
            }
            let com = poses[i].transform_point(&link.com.into()).coords;
            let jacobian = self.floating_point_jacobian(i, &com, base, &poses);
            g += jacobian.rows(0, 3).transpose() * (-self.gravity * link.mass);
        }
        g
    }

    /// Gravity plus springs: [`Self::floating_potential`] `+` [`Self::spring_potential`]
    /// (springs are internal: they do not depend on the base).
    pub fn floating_total_potential(&self, base: &Isometry3<f64>, q: &[f64]) -> f64 {
        self.floating_potential(base, q) + self.spring_potential(q)
    }

    /// Gravity plus springs: [`Self::floating_gravity_torque`] with
    /// [`Self::spring_torque`] added to the joint rows (the base rows of internal springs
    /// are zero); the gradient of [`Self::floating_total_potential`].
    pub fn floating_total_torque(&self, base: &Isometry3<f64>, q: &[f64]) -> DVector<f64> {
        let mut g = self.floating_gravity_torque(base, q);
        let springs = self.spring_torque(q);
        let mut joints = g.rows_mut(6, self.dof());
        joints += &springs;
        g
    }
}
