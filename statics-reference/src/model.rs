//! The robot description the oracle works on, and its programmatic builder.
//!
//! Everything here is plain data: the tree structure is derived once, with validation,
//! in [`RefRobotBuilder::build`] (root link, parent joint of every link, coordinate
//! order, how each moving joint is driven by the coordinates).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::builder::RefRobotBuilder;
use crate::springs::RefSpring;

/// Standard gravity used by default: `(0, 0, -9.81)` m/s², world frame.
pub const DEFAULT_GRAVITY: Vector3<f64> = Vector3::new(0.0, 0.0, -9.81);

/// The motion type of a joint (URDF `type` attribute).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    /// Rotation about the axis, within limits.
    Revolute,
    /// Rotation about the axis, unlimited.
    Continuous,
    /// Translation along the axis.
    Prismatic,
    /// No motion: the child is rigidly attached to the parent.
    Fixed,
}

impl JointType {
    /// Whether the joint rotates (revolute or continuous).
    pub fn is_rotational(self) -> bool {
        matches!(self, JointType::Revolute | JointType::Continuous)
    }
}

/// A rigid body: name, mass and centre of mass in the link frame.
#[derive(Clone, Debug, PartialEq)]
pub struct RefLink {
    /// Link name (unique).
    pub name: String,
    /// Mass in kg; 0 for a massless link (URDF link without `<inertial>`).
    pub mass: f64,
    /// Centre of mass in the link frame.
    pub com: Vector3<f64>,
}

/// URDF `<mimic>`: this joint's value is `multiplier * value(joint) + offset`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mimic {
    /// Name of the joint that is mimicked.
    pub joint: String,
    /// Multiplier (URDF default 1).
    pub multiplier: f64,
    /// Offset (URDF default 0).
    pub offset: f64,
}

/// A joint between a parent and a child link.
///
/// The child frame is `parent_frame * origin * motion(value)` where the motion is a
/// rotation about `axis` (revolute, continuous), a translation along `axis`
/// (prismatic) or nothing (fixed). `axis` is expressed in the child (joint) frame.
#[derive(Clone, Debug, PartialEq)]
pub struct RefJoint {
    /// Joint name (unique).
    pub name: String,
    /// Motion type.
    pub joint_type: JointType,
    /// Parent link name.
    pub parent: String,
    /// Child link name.
    pub child: String,
    /// Pose of the joint frame in the parent link frame at zero joint value.
    pub origin: Isometry3<f64>,
    /// Unit motion axis in the joint frame.
    pub axis: Vector3<f64>,
    /// Position limits `(lower, upper)`, if any were given.
    pub limits: Option<(f64, f64)>,
    /// Mimic relation, if this joint mimics another one.
    pub mimic: Option<Mimic>,
}

impl RefJoint {
    /// A joint of the given type. `axis` is normalised here (it must not be zero;
    /// [`RefRobotBuilder::build`] reports a zero axis as an error).
    pub fn new(
        name: &str,
        joint_type: JointType,
        parent: &str,
        child: &str,
        origin: Isometry3<f64>,
        axis: Vector3<f64>,
    ) -> RefJoint {
        let norm = axis.norm();
        RefJoint {
            name: name.to_owned(),
            joint_type,
            parent: parent.to_owned(),
            child: child.to_owned(),
            origin,
            axis: if norm > 0.0 { axis / norm } else { axis },
            limits: None,
            mimic: None,
        }
    }

    /// Sets the position limits.
    pub fn with_limits(mut self, lower: f64, upper: f64) -> RefJoint {
        self.limits = Some((lower, upper));
        self
    }

    /// Makes this joint mimic `joint`: value = `multiplier * value(joint) + offset`.
    pub fn with_mimic(mut self, joint: &str, multiplier: f64, offset: f64) -> RefJoint {
        self.mimic = Some(Mimic {
            joint: joint.to_owned(),
            multiplier,
            offset,
        });
        self
    }
}

/// An extra named frame rigidly attached to a link (e.g. a tool point).
#[derive(Clone, Debug, PartialEq)]
pub struct RefFrame {
    /// Frame name (must not clash with a link name).
    pub name: String,
    /// Link the frame is attached to.
    pub parent: String,
    /// Pose of the frame in the parent link frame.
    pub origin: Isometry3<f64>,
}

/// A pose from URDF-style `xyz` and `rpy`, with `R = Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub fn pose_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Isometry3<f64> {
    let [roll, pitch, yaw] = rpy;
    let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), pitch)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll);
    Isometry3::from_parts(Translation3::new(xyz[0], xyz[1], xyz[2]), rotation)
}

/// How a moving joint's value depends on the coordinates: `scale * q[coordinate] + offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    /// Index into the coordinate vector `q`.
    pub coordinate: usize,
    /// Factor applied to `q[coordinate]` (1 for a coordinate joint; the product of the
    /// multipliers along a mimic chain otherwise).
    pub scale: f64,
    /// Constant added (0 for a coordinate joint).
    pub offset: f64,
}

/// A validated robot tree with gravity and springs, ready for the numeric functions in
/// [`crate::kinematics`] and [`crate::springs`].
#[derive(Clone, Debug)]
pub struct RefRobot {
    pub(crate) name: String,
    pub(crate) links: Vec<RefLink>,
    pub(crate) joints: Vec<RefJoint>,
    pub(crate) frames: Vec<RefFrame>,
    pub(crate) gravity: Vector3<f64>,
    pub(crate) root: usize,
    /// For each link, the index of the joint whose child it is (None for the root).
    pub(crate) parent_joint: Vec<Option<usize>>,
    /// For each link, the joints whose parent it is, in joint (document) order.
    pub(crate) child_joints: Vec<Vec<usize>>,
    /// For each joint, its parent and child link indices.
    pub(crate) joint_links: Vec<(usize, usize)>,
    /// For each joint: how it is driven (None for fixed joints).
    pub(crate) drives: Vec<Option<Drive>>,
    /// Joint index of each coordinate, in coordinate order.
    pub(crate) coordinates: Vec<usize>,
    /// Validated springs (see [`RefRobot::add_spring`]); empty for a robot from URDF.
    pub(crate) springs: Vec<RefSpring>,
}

impl RefRobot {
    /// Starts a programmatic description (no URDF text needed).
    pub fn builder(name: &str) -> RefRobotBuilder {
        RefRobotBuilder::new(name)
    }

    /// Robot name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// All links, in description order (the order of [`Self::link_poses`]).
    pub fn links(&self) -> &[RefLink] {
        &self.links
    }

    /// All joints, in description order.
    pub fn joints(&self) -> &[RefJoint] {
        &self.joints
    }

    /// The extra frames.
    pub fn frames(&self) -> &[RefFrame] {
        &self.frames
    }

    /// Adds an extra frame attached to link `parent` at URDF-style `xyz`/`rpy` (for robots
    /// read from a file, which the builder does not make).
    ///
    /// # Errors
    /// If `parent` is not a link, or `name` is already a link or a frame.
    pub fn add_frame(
        &mut self,
        name: &str,
        parent: &str,
        xyz: [f64; 3],
        rpy: [f64; 3],
    ) -> Result<(), String> {
        if self.link_index(parent).is_none() {
            return Err(format!("frame `{name}`: no link named `{parent}`"));
        }
        if self.link_index(name).is_some() || self.frames.iter().any(|f| f.name == name) {
            return Err(format!("`{name}` is already a link or frame"));
        }
        self.frames.push(RefFrame {
            name: name.to_owned(),
            parent: parent.to_owned(),
            origin: pose_xyz_rpy(xyz, rpy),
        });
        Ok(())
    }

    /// Gravity acceleration in the world frame.
    pub fn gravity(&self) -> Vector3<f64> {
        self.gravity
    }

    /// Replaces the gravity vector.
    pub fn set_gravity(&mut self, gravity: Vector3<f64>) {
        self.gravity = gravity;
    }

    /// The root link (the only link that is no joint's child).
    pub fn root_link(&self) -> &RefLink {
        &self.links[self.root]
    }

    /// Number of coordinates (length of `q`).
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    /// Names of the coordinate joints in `q` order: the non-fixed, non-mimic joints in
    /// depth-first order from the root, children in description order.
    pub fn coordinate_names(&self) -> Vec<&str> {
        self.coordinates
            .iter()
            .map(|&j| self.joints[j].name.as_str())
            .collect()
    }

    /// Index of a link by name.
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }

    /// Index of a joint by name.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// How a joint is driven by the coordinates (None for fixed joints).
    pub fn drive(&self, joint: usize) -> Option<Drive> {
        self.drives[joint]
    }

    /// Value of every joint at `q` (0 for fixed joints), in joint order.
    ///
    /// # Panics
    /// If `q.len() != self.dof()`.
    pub fn joint_values(&self, q: &[f64]) -> Vec<f64> {
        assert_eq!(q.len(), self.dof(), "q has the wrong length");
        self.drives
            .iter()
            .map(|d| d.map_or(0.0, |d| d.scale * q[d.coordinate] + d.offset))
            .collect()
    }
}
