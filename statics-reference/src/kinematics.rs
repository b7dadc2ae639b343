//! The numeric functions of the oracle: forward kinematics by recursion over the
//! tree, potential energy, gravity torque and frame Jacobians from the joint axes.
//!
//! Conventions:
//! - The root link is at the world origin with identity orientation.
//! - Jacobians are `6 × dof`: rows 0–2 are the linear velocity of the frame origin,
//!   rows 3–5 the angular velocity, both in world axes.
//! - [`RefRobot::gravity_torque`] is the joint torque that *holds* the robot against
//!   gravity, `τ = Σ mᵢ J_com,iᵀ (−g)`, which equals `∂V/∂q` for
//!   `V = −Σ mᵢ g·p_com,i` ([`RefRobot::potential`]).
//! - Both are gravity only; springs are in [`crate::springs`]
//!   ([`RefRobot::total_potential`], [`RefRobot::total_torque`] add them).

use nalgebra::{DMatrix, DVector, Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::model::{JointType, RefRobot};

/// Step used by the central differences in [`RefRobot::gravity_stiffness_fd`].
pub const FD_STEP: f64 = 1e-6;

impl RefRobot {
    /// Transform from the parent link frame to the child link frame of joint `joint`
    /// at joint value `value`: `origin * motion(value)`.
    pub fn joint_transform(&self, joint: usize, value: f64) -> Isometry3<f64> {
        let j = &self.joints[joint];
        let motion = match j.joint_type {
            JointType::Revolute | JointType::Continuous => Isometry3::from_parts(
                Translation3::identity(),
                UnitQuaternion::from_axis_angle(&Unit::new_unchecked(j.axis), value),
            ),
            JointType::Prismatic => Isometry3::from_parts(
                Translation3::from(j.axis * value),
                UnitQuaternion::identity(),
            ),
            JointType::Fixed => Isometry3::identity(),
        };
        j.origin * motion
    }

    /// World pose of every link at `q`, in [`RefRobot::links`] order (use
    /// [`RefRobot::link_index`] to index by name).
    ///
    /// # Panics
    /// If `q.len() != self.dof()`.
    pub fn link_poses(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        let values = self.joint_values(q);
        let mut poses = vec![Isometry3::identity(); self.links.len()];
        self.place_subtree(self.root, Isometry3::identity(), &values, &mut poses);
        poses
    }

    /// Recursive step of [`Self::link_poses`]: `link` is at `pose`; place its children.
    fn place_subtree(
        &self,
        link: usize,
        pose: Isometry3<f64>,
        values: &[f64],
        poses: &mut [Isometry3<f64>],
    ) {
        poses[link] = pose;
        for &j in &self.child_joints[link] {
            let child = self.joint_links[j].1;
            let child_pose = pose * self.joint_transform(j, values[j]);
            self.place_subtree(child, child_pose, values, poses);
        }
    }

    /// World pose of one link by name.
    pub fn link_pose(&self, name: &str, q: &[f64]) -> Option<Isometry3<f64>> {
        let index = self.link_index(name)?;
        Some(self.link_poses(q)[index])
    }

    /// The link a named frame is attached to and its pose in that link. The name may be
    /// a link (offset identity) or an extra frame.
    pub fn resolve_frame(&self, name: &str) -> Result<(usize, Isometry3<f64>), String> {
        if let Some(link) = self.link_index(name) {
            return Ok((link, Isometry3::identity()));
        }
        let frame = self
            .frames
            .iter()
            .find(|f| f.name == name)
            .ok_or_else(|| format!("no link or frame named `{name}`"))?;
        let link = self
            .link_index(&frame.parent)
            .expect("validated parent link");
        Ok((link, frame.origin))
    }

    /// World pose of a link or extra frame at `q`.
    ///
    /// # Errors
    /// If no link or frame has that name.
    pub fn frame_pose(&self, name: &str, q: &[f64]) -> Result<Isometry3<f64>, String> {
        let (link, offset) = self.resolve_frame(name)?;
        Ok(self.link_poses(q)[link] * offset)
    }

    /// World position of every link's centre of mass, in link order.
    pub fn com_positions(&self, q: &[f64]) -> Vec<Vector3<f64>> {
        self.link_poses(q)
            .iter()
            .zip(&self.links)
            .map(|(pose, link)| pose.transform_point(&link.com.into()).coords)
            .collect()
    }

    /// Gravitational potential energy `V(q) = −Σ mᵢ g·p_com,i` (J).
    ///
    /// Gravity only: springs are in [`Self::spring_potential`], the sum in
    /// [`Self::total_potential`].
    pub fn potential(&self, q: &[f64]) -> f64 {
        self.com_positions(q)
            .iter()
            .zip(&self.links)
            .map(|(p, link)| -link.mass * self.gravity.dot(p))
            .sum()
    }

    /// Jacobian (`6 × dof`, linear rows first, world axes) of the world point `point`
    /// rigidly attached to link `link`, given the world poses of all links.
    ///
    /// Each moving joint `j` between the link and the root, with world axis `z` and
    /// joint-frame origin `o` (the origin of its child link), adds
    /// `scale · [z × (point − o); z]` (rotational) or `scale · [z; 0]` (prismatic) to the
    /// column of the coordinate that drives it (`scale` is 1 for a coordinate joint and
    /// the mimic multiplier(s) for a mimic joint).
    pub fn point_jacobian(
        &self,
        link: usize,
        point: &Vector3<f64>,
        poses: &[Isometry3<f64>],
    ) -> DMatrix<f64> {
        let mut jacobian = DMatrix::zeros(6, self.dof());
        let mut current = link;
        while let Some(j) = self.parent_joint[current] {
            let child = self.joint_links[j].1;
            if let Some(drive) = self.drives[j] {
                let joint = &self.joints[j];
                let z = poses[child].rotation * joint.axis;
                let o = poses[child].translation.vector;
                let (linear, angular) = if joint.joint_type.is_rotational() {
                    (z.cross(&(point - o)), z)
                } else {
                    (z, Vector3::zeros())
                };
                let c = drive.coordinate;
                for r in 0..3 {
                    jacobian[(r, c)] += drive.scale * linear[r];
                    jacobian[(r + 3, c)] += drive.scale * angular[r];
                }
            }
            current = self.joint_links[j].0;
        }
        jacobian
    }

    /// Jacobian of a link or extra frame at `q`: `6 × dof`, rows 0–2 the linear velocity
    /// of the frame origin, rows 3–5 the angular velocity, world axes.
    ///
    /// # Errors
    /// If no link or frame has that name.
    pub fn frame_jacobian(&self, name: &str, q: &[f64]) -> Result<DMatrix<f64>, String> {
        let (link, offset) = self.resolve_frame(name)?;
        let poses = self.link_poses(q);
        let origin = (poses[link] * offset).translation.vector;
        Ok(self.point_jacobian(link, &origin, &poses))
    }

    /// Joint torque holding the robot against gravity:
    /// `τ(q) = Σ mᵢ J_com,iᵀ (−g)`, with `J_com,i` the linear rows of
    /// [`Self::point_jacobian`] at link `i`'s centre of mass. Computed from the joint
    /// axes, independently of [`Self::potential`] (of which it is the gradient).
    ///
    /// Gravity only: springs are in [`Self::spring_torque`], the sum in
    /// [`Self::total_torque`].
    pub fn gravity_torque(&self, q: &[f64]) -> DVector<f64> {
        let poses = self.link_poses(q);
        let mut tau = DVector::zeros(self.dof());
        for (i, link) in self.links.iter().enumerate() {
            if link.mass == 0.0 {
                continue;
            }
            let com = poses[i].transform_point(&link.com.into()).coords;
            let jacobian = self.point_jacobian(i, &com, &poses);
            let linear = jacobian.rows(0, 3);
            tau += linear.transpose() * (-self.gravity * link.mass);
        }
        tau
    }

    /// Gravity stiffness `∂τ/∂q` (`dof × dof`) by central differences of
    /// [`Self::gravity_torque`] with step [`FD_STEP`]; for cross-checks only.
    pub fn gravity_stiffness_fd(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let mut stiffness = DMatrix::zeros(n, n);
        for k in 0..n {
            let mut plus = q.to_vec();
            let mut minus = q.to_vec();
            plus[k] += FD_STEP;
            minus[k] -= FD_STEP;
            let column =
                (self.gravity_torque(&plus) - self.gravity_torque(&minus)) / (2.0 * FD_STEP);
            stiffness.set_column(k, &column);
        }
        stiffness
    }
}
