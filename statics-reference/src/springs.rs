//! Springs: joint springs, springs between two frames and constant-force springs,
//! computed the obvious way — energies from the joint values and the frame positions,
//! torques from the reference's own frame Jacobians.
//!
//! Contract (`q` the coordinates, `θ` a joint value, `p_f` the world position of the
//! origin of frame `f`, any link or extra frame name as in [`RefRobot::resolve_frame`]):
//!
//! - [`RefSpring::Joint`] on a non-fixed joint (torsional for a rotational joint, linear
//!   for a prismatic one): `V = ½ k (θ − θ₀)²`, where `θ` is the joint's value — for a
//!   mimic joint `θ = multiplier · q_source + offset` (see [`RefRobot::joint_values`] and
//!   [`RefRobot::drive`]). Torque `∂V/∂q = k (θ − θ₀) ∂θ/∂q`, so it acts on the column
//!   of the coordinate that drives the joint, scaled by the drive's `scale`.
//! - [`RefSpring::Frames`] between frames `a` and `b` with stiffness `k` and rest length
//!   `L₀ ≥ 0`: `d = p_a − p_b`, `L = |d|`, `V = ½ k (L − L₀)²`. For `L₀ = 0` this is the
//!   zero-length spring `½ k |d|²`. Force on the geometry
//!   `∂V/∂p_a = k (L − L₀) d / L` (for `L₀ = 0` simply `k d`, also at `L = 0`),
//!   `∂V/∂p_b = −∂V/∂p_a`.
//! - [`RefSpring::Force`], a constant-force spring between `a` and `b` with force `F`:
//!   `V = F L`. `F > 0` pulls the frames together, `F < 0` pushes them apart (like a
//!   gas spring). `∂V/∂p_a = F d / L`, `∂V/∂p_b = −∂V/∂p_a`.
//! - Joint torque of a frame or force spring:
//!   `∂V/∂q = J_a,linᵀ ∂V/∂p_a + J_b,linᵀ ∂V/∂p_b`, with `J_f,lin` rows 0–2 of
//!   [`RefRobot::point_jacobian`] at the origin of frame `f`.
//!
//! At `L = 0` the gradient of `|d|` does not exist; there the force of a
//! [`RefSpring::Frames`] spring with `L₀ > 0` and of a [`RefSpring::Force`] spring is
//! taken as zero (the energy is still `½ k L₀²` resp. 0). A zero-length spring has no
//! such point.
//!
//! The torques are the gradient of the energy, i.e. the torque that *holds* the robot
//! against the springs, the same sign convention as [`RefRobot::gravity_torque`].
//! Gravity and springs are kept apart: [`RefRobot::potential`] and
//! [`RefRobot::gravity_torque`] are gravity only, [`RefRobot::spring_potential`] and
//! [`RefRobot::spring_torque`] springs only, [`RefRobot::total_potential`] and
//! [`RefRobot::total_torque`] the sums.

use nalgebra::{DMatrix, DVector, Isometry3, Vector3};

use crate::kinematics::FD_STEP;
use crate::model::{JointType, RefRobot};

/// A spring acting on the robot (see the [module documentation](self) for the energy
/// and torque of each kind).
#[derive(Clone, Debug, PartialEq)]
pub enum RefSpring {
    /// Torsional (rotational joint) or linear (prismatic joint) spring on a non-fixed
    /// joint: `V = ½ k (θ − θ₀)²` with `θ` the joint value.
    Joint {
        /// Spring name (unique among the robot's springs).
        name: String,
        /// Name of the (non-fixed, possibly mimic) joint.
        joint: String,
        /// Stiffness `k` (N·m/rad or N/m).
        stiffness: f64,
        /// Rest value `θ₀` of the joint (rad or m).
        rest: f64,
    },
    /// Spring between the origins of two frames: `V = ½ k (L − L₀)²`, `L = |p_a − p_b|`.
    Frames {
        /// Spring name (unique among the robot's springs).
        name: String,
        /// First frame (link or extra frame name).
        a: String,
        /// Second frame (link or extra frame name).
        b: String,
        /// Stiffness `k` (N/m).
        stiffness: f64,
        /// Rest length `L₀ ≥ 0` (m); 0 makes a zero-length spring `½ k |p_a − p_b|²`.
        rest_length: f64,
    },
    /// Constant-force spring between the origins of two frames: `V = F L`,
    /// `L = |p_a − p_b|`.
    Force {
        /// Spring name (unique among the robot's springs).
        name: String,
        /// First frame (link or extra frame name).
        a: String,
        /// Second frame (link or extra frame name).
        b: String,
        /// Force `F` (N): positive pulls the frames together, negative pushes them apart.
        force: f64,
    },
}

impl RefSpring {
    /// The spring's name.
    pub fn name(&self) -> &str {
        match self {
            RefSpring::Joint { name, .. }
            | RefSpring::Frames { name, .. }
            | RefSpring::Force { name, .. } => name,
        }
    }
}

/// The ends of a frame or force spring resolved against the robot: link and offset in
/// that link of `a` and `b`.
struct FramePair {
    a: (usize, Isometry3<f64>),
    b: (usize, Isometry3<f64>),
}

impl FramePair {
    fn new(robot: &RefRobot, a: &str, b: &str) -> FramePair {
        let resolve = |n: &str| robot.resolve_frame(n).expect("spring frames are validated");
        FramePair {
            a: resolve(a),
            b: resolve(b),
        }
    }

    /// World origins of both frames, given the link poses.
    fn origins(&self, poses: &[Isometry3<f64>]) -> (Vector3<f64>, Vector3<f64>) {
        let origin =
            |(link, offset): (usize, Isometry3<f64>)| (poses[link] * offset).translation.vector;
        (origin(self.a), origin(self.b))
    }
}

/// The energy law of a spring between two frames, as a function of their distance `L`.
#[derive(Clone, Copy)]
enum PairLaw {
    /// `½ k (L − L₀)²` with `(k, L₀)`.
    Elastic(f64, f64),
    /// `F L` with `F`.
    Constant(f64),
}

impl RefRobot {
    /// The robot's springs, in the order they were added (none for a robot read from
    /// URDF).
    pub fn springs(&self) -> &[RefSpring] {
        &self.springs
    }

    /// Adds a spring after checking it against the robot; on error the robot is
    /// unchanged.
    ///
    /// # Errors
    /// An empty or duplicate spring name; for a joint spring an unknown or fixed joint;
    /// for a frame or force spring an unknown link/frame name or both ends the same
    /// name; a negative rest length; a non-finite stiffness, rest value, rest length or
    /// force.
    pub fn add_spring(&mut self, spring: RefSpring) -> Result<(), String> {
        self.check_spring(&spring)?;
        self.springs.push(spring);
        Ok(())
    }

    fn check_spring(&self, spring: &RefSpring) -> Result<(), String> {
        let name = spring.name();
        if name.is_empty() {
            return Err("a spring needs a non-empty name".to_owned());
        }
        if self.springs.iter().any(|s| s.name() == name) {
            return Err(format!("duplicate spring name `{name}`"));
        }
        let finite = |what: &str, value: f64| {
            if value.is_finite() {
                Ok(())
            } else {
                Err(format!(
                    "spring `{name}`: {what} must be finite, got {value}"
                ))
            }
        };
        let frames = |a: &str, b: &str| -> Result<(), String> {
            for end in [a, b] {
                self.resolve_frame(end)
                    .map_err(|e| format!("spring `{name}`: {e}"))?;
            }
            if a == b {
                return Err(format!(
                    "spring `{name}`: both ends are the same frame `{a}`"
                ));
            }
            Ok(())
        };
        match spring {
            RefSpring::Joint {
                joint,
                stiffness,
                rest,
                ..
            } => {
                let index = self
                    .joint_index(joint)
                    .ok_or_else(|| format!("spring `{name}`: no joint named `{joint}`"))?;
                if self.joints[index].joint_type == JointType::Fixed {
                    return Err(format!(
                        "spring `{name}`: joint `{joint}` is fixed and cannot carry a spring"
                    ));
                }
                finite("stiffness", *stiffness)?;
                finite("rest value", *rest)
            }
            RefSpring::Frames {
                a,
                b,
                stiffness,
                rest_length,
                ..
            } => {
                frames(a, b)?;
                finite("stiffness", *stiffness)?;
                finite("rest length", *rest_length)?;
                if *rest_length < 0.0 {
                    return Err(format!(
                        "spring `{name}`: rest length must be ≥ 0, got {rest_length}"
                    ));
                }
                Ok(())
            }
            RefSpring::Force { a, b, force, .. } => {
                frames(a, b)?;
                finite("force", *force)
            }
        }
    }

    /// Energy of every spring at `q` (J), in [`Self::springs`] order.
    ///
    /// # Panics
    /// If `q.len() != self.dof()`.
    pub fn spring_energies(&self, q: &[f64]) -> Vec<f64> {
        let values = self.joint_values(q);
        let poses = self.link_poses(q);
        self.springs
            .iter()
            .map(|spring| match spring {
                RefSpring::Joint {
                    joint,
                    stiffness,
                    rest,
                    ..
                } => {
                    let theta = values[self.joint_index(joint).expect("validated joint")];
                    0.5 * stiffness * (theta - rest).powi(2)
                }
                RefSpring::Frames {
                    a,
                    b,
                    stiffness,
                    rest_length,
                    ..
                } => {
                    let (pa, pb) = FramePair::new(self, a, b).origins(&poses);
                    let d = pa - pb;
                    if *rest_length == 0.0 {
                        0.5 * stiffness * d.norm_squared()
                    } else {
                        0.5 * stiffness * (d.norm() - rest_length).powi(2)
                    }
                }
                RefSpring::Force { a, b, force, .. } => {
                    let (pa, pb) = FramePair::new(self, a, b).origins(&poses);
                    force * (pa - pb).norm()
                }
            })
            .collect()
    }

    /// Total spring energy `Σ V_s(q)` (J); 0 without springs.
    pub fn spring_potential(&self, q: &[f64]) -> f64 {
        self.spring_energies(q).iter().sum()
    }

    /// Joint torque of the springs, `∂V_springs/∂q` (the torque that holds the robot
    /// against them): `k (θ − θ₀) ∂θ/∂q` for a joint spring,
    /// `J_a,linᵀ ∂V/∂p_a + J_b,linᵀ ∂V/∂p_b` for a frame or force spring. Computed from
    /// the drives and the Jacobians, independently of [`Self::spring_potential`].
    ///
    /// # Panics
    /// If `q.len() != self.dof()`.
    pub fn spring_torque(&self, q: &[f64]) -> DVector<f64> {
        let values = self.joint_values(q);
        let poses = self.link_poses(q);
        let mut tau = DVector::zeros(self.dof());
        for spring in &self.springs {
            let (a, b, law) = match spring {
                RefSpring::Joint {
                    joint,
                    stiffness,
                    rest,
                    ..
                } => {
                    let j = self.joint_index(joint).expect("validated joint");
                    let drive = self.drives[j].expect("a spring joint is not fixed");
                    tau[drive.coordinate] += stiffness * (values[j] - rest) * drive.scale;
                    continue;
                }
                RefSpring::Frames {
                    a,
                    b,
                    stiffness,
                    rest_length,
                    ..
                } => (a, b, PairLaw::Elastic(*stiffness, *rest_length)),
                RefSpring::Force { a, b, force, .. } => (a, b, PairLaw::Constant(*force)),
            };
            let pair = FramePair::new(self, a, b);
            let (pa, pb) = pair.origins(&poses);
            let d = pa - pb;
            let length = d.norm();
            // ∂V/∂p_a; ∂V/∂p_b is its negative.
            let grad_a = match law {
                PairLaw::Elastic(k, 0.0) => d * k,
                _ if length == 0.0 => Vector3::zeros(),
                PairLaw::Elastic(k, rest) => d * (k * (length - rest) / length),
                PairLaw::Constant(force) => d * (force / length),
            };
            let ja = self.point_jacobian(pair.a.0, &pa, &poses);
            let jb = self.point_jacobian(pair.b.0, &pb, &poses);
            tau += ja.rows(0, 3).transpose() * grad_a - jb.rows(0, 3).transpose() * grad_a;
        }
        tau
    }

    /// Spring stiffness `∂τ_springs/∂q` (`dof × dof`) by central differences of
    /// [`Self::spring_torque`] with step [`FD_STEP`]; for cross-checks only.
    pub fn spring_stiffness_fd(&self, q: &[f64]) -> DMatrix<f64> {
        let n = self.dof();
        let mut stiffness = DMatrix::zeros(n, n);
        for k in 0..n {
            let mut plus = q.to_vec();
            let mut minus = q.to_vec();
            plus[k] += FD_STEP;
            minus[k] -= FD_STEP;
            let column = (self.spring_torque(&plus) - self.spring_torque(&minus)) / (2.0 * FD_STEP);
            stiffness.set_column(k, &column);
        }
        stiffness
    }

    /// Gravity plus springs: [`Self::potential`] `+` [`Self::spring_potential`] (J).
    pub fn total_potential(&self, q: &[f64]) -> f64 {
        self.potential(q) + self.spring_potential(q)
    }

    /// Gravity plus springs: [`Self::gravity_torque`] `+` [`Self::spring_torque`], the
    /// gradient of [`Self::total_potential`].
    pub fn total_torque(&self, q: &[f64]) -> DVector<f64> {
        self.gravity_torque(q) + self.spring_torque(q)
    }
}
