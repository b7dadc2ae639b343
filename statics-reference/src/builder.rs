//! The programmatic builder and the validation that turns a description into a
//! [`RefRobot`] (shared by [`RefRobot::from_urdf`]).

use nalgebra::Vector3;

use crate::model::{pose_xyz_rpy, Drive, JointType, RefFrame, RefJoint, RefLink, RefRobot};
use crate::springs::RefSpring;

/// Collects links, joints, frames and springs, then validates them into a [`RefRobot`].
#[derive(Clone, Debug)]
pub struct RefRobotBuilder {
    name: String,
    links: Vec<RefLink>,
    joints: Vec<RefJoint>,
    frames: Vec<RefFrame>,
    gravity: Vector3<f64>,
    springs: Vec<RefSpring>,
}

impl RefRobotBuilder {
    /// An empty description with gravity [`crate::DEFAULT_GRAVITY`].
    pub fn new(name: &str) -> RefRobotBuilder {
        RefRobotBuilder {
            name: name.to_owned(),
            links: Vec::new(),
            joints: Vec::new(),
            frames: Vec::new(),
            gravity: crate::DEFAULT_GRAVITY,
            springs: Vec::new(),
        }
    }

    /// Adds a link with mass and centre of mass (link frame).
    pub fn link(mut self, name: &str, mass: f64, com: [f64; 3]) -> Self {
        self.links.push(RefLink {
            name: name.to_owned(),
            mass,
            com: Vector3::from(com),
        });
        self
    }

    /// Adds a joint.
    pub fn joint(mut self, joint: RefJoint) -> Self {
        self.joints.push(joint);
        self
    }

    /// Adds an extra frame attached to `parent` at URDF-style `xyz`/`rpy`.
    pub fn frame(mut self, name: &str, parent: &str, xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        self.frames.push(RefFrame {
            name: name.to_owned(),
            parent: parent.to_owned(),
            origin: pose_xyz_rpy(xyz, rpy),
        });
        self
    }

    /// Sets the gravity vector (default [`crate::DEFAULT_GRAVITY`]).
    pub fn gravity(mut self, gravity: [f64; 3]) -> Self {
        self.gravity = Vector3::from(gravity);
        self
    }

    /// Adds a joint spring `V = ½ k (θ − θ₀)²` on the non-fixed joint `joint`, with
    /// stiffness `k = stiffness` and rest value `θ₀ = rest` (see [`RefSpring::Joint`]).
    pub fn joint_spring(mut self, name: &str, joint: &str, stiffness: f64, rest: f64) -> Self {
        self.springs.push(RefSpring::Joint {
            name: name.to_owned(),
            joint: joint.to_owned(),
            stiffness,
            rest,
        });
        self
    }

    /// Adds a spring `V = ½ k (L − L₀)²` between the origins of the links or frames `a`
    /// and `b`, with `k = stiffness` and `L₀ = rest_length ≥ 0` (0: zero-length spring;
    /// see [`RefSpring::Frames`]).
    pub fn frame_spring(
        mut self,
        name: &str,
        a: &str,
        b: &str,
        stiffness: f64,
        rest_length: f64,
    ) -> Self {
        self.springs.push(RefSpring::Frames {
            name: name.to_owned(),
            a: a.to_owned(),
            b: b.to_owned(),
            stiffness,
            rest_length,
        });
        self
    }

    /// Adds a constant-force spring `V = F L` between the origins of the links or frames
    /// `a` and `b`, with `F = force` (positive pulls them together; see
    /// [`RefSpring::Force`]).
    pub fn force_spring(mut self, name: &str, a: &str, b: &str, force: f64) -> Self {
        self.springs.push(RefSpring::Force {
            name: name.to_owned(),
            a: a.to_owned(),
            b: b.to_owned(),
            force,
        });
        self
    }

    /// Validates the description and derives the tree structure.
    ///
    /// # Errors
    /// Duplicate names, unknown links, a link with two parents, not exactly one root,
    /// a disconnected or cyclic graph, a zero axis, a negative or non-finite mass,
    /// a mimic of an unknown or fixed joint, a mimic cycle; every spring error of
    /// [`RefRobot::add_spring`] (springs are checked in the order they were added).
    pub fn build(self) -> Result<RefRobot, String> {
        let RefRobotBuilder {
            name,
            links,
            joints,
            frames,
            gravity,
            springs,
        } = self;
        let find_link = |n: &str| links.iter().position(|l| l.name == n);
        for (i, link) in links.iter().enumerate() {
            if links[..i].iter().any(|l| l.name == link.name) {
                return Err(format!("duplicate link name `{}`", link.name));
            }
            if !(link.mass.is_finite() && link.mass >= 0.0) {
                return Err(format!("link `{}` has an invalid mass", link.name));
            }
        }
        let mut parent_joint = vec![None; links.len()];
        let mut child_joints = vec![Vec::new(); links.len()];
        let mut joint_links = Vec::with_capacity(joints.len());
        for (j, joint) in joints.iter().enumerate() {
            if joints[..j].iter().any(|k| k.name == joint.name) {
                return Err(format!("duplicate joint name `{}`", joint.name));
            }
            let parent = find_link(&joint.parent).ok_or_else(|| {
                format!(
                    "joint `{}`: unknown parent link `{}`",
                    joint.name, joint.parent
                )
            })?;
            let child = find_link(&joint.child).ok_or_else(|| {
                format!(
                    "joint `{}`: unknown child link `{}`",
                    joint.name, joint.child
                )
            })?;
            if parent_joint[child].is_some() {
                return Err(format!("link `{}` is the child of two joints", joint.child));
            }
            if joint.joint_type != JointType::Fixed && (joint.axis.norm() - 1.0).abs() > 1e-9 {
                return Err(format!(
                    "joint `{}`: axis is zero or not normalised",
                    joint.name
                ));
            }
            parent_joint[child] = Some(j);
            child_joints[parent].push(j);
            joint_links.push((parent, child));
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        if roots.len() != 1 {
            return Err(format!(
                "expected exactly one root link, found {}",
                roots.len()
            ));
        }
        let root = roots[0];

        // Depth-first walk from the root: check connectivity, number the coordinates.
        let mut visited = vec![false; links.len()];
        let mut coordinates = Vec::new();
        let mut stack = vec![root];
        while let Some(link) = stack.pop() {
            visited[link] = true;
            // Push children in reverse so they are visited in description order.
            for &j in child_joints[link].iter().rev() {
                stack.push(joint_links[j].1);
            }
            // Pre-order: the joint above a link is numbered when the link is reached.
            if let Some(j) = parent_joint[link] {
                let joint: &RefJoint = &joints[j];
                if joint.joint_type != JointType::Fixed && joint.mimic.is_none() {
                    coordinates.push(j);
                }
            }
        }
        if let Some(l) = visited.iter().position(|v| !v) {
            return Err(format!(
                "link `{}` is not connected to the root",
                links[l].name
            ));
        }

        let mut drives: Vec<Option<Drive>> = vec![None; joints.len()];
        for (c, &j) in coordinates.iter().enumerate() {
            drives[j] = Some(Drive {
                coordinate: c,
                scale: 1.0,
                offset: 0.0,
            });
        }
        for j in 0..joints.len() {
            if joints[j].mimic.is_some() {
                drives[j] = Some(resolve_mimic(&joints, &drives, j)?);
            }
        }

        for frame in &frames {
            if find_link(&frame.parent).is_none() {
                return Err(format!(
                    "frame `{}`: unknown parent link `{}`",
                    frame.name, frame.parent
                ));
            }
            if find_link(&frame.name).is_some()
                || frames.iter().filter(|f| f.name == frame.name).count() > 1
            {
                return Err(format!("frame name `{}` is not unique", frame.name));
            }
        }

        let mut robot = RefRobot {
            name,
            links,
            joints,
            frames,
            gravity,
            root,
            parent_joint,
            child_joints,
            joint_links,
            drives,
            coordinates,
            springs: Vec::new(),
        };
        for spring in springs {
            robot.add_spring(spring)?;
        }
        Ok(robot)
    }
}

/// Follows a chain of mimic joints down to a coordinate joint and composes the
/// affine maps along it.
fn resolve_mimic(
    joints: &[RefJoint],
    coordinate_drives: &[Option<Drive>],
    start: usize,
) -> Result<Drive, String> {
    let mut scale = 1.0;
    let mut offset = 0.0;
    let mut current = start;
    for _ in 0..=joints.len() {
        let joint = &joints[current];
        let Some(mimic) = &joint.mimic else {
            let base = coordinate_drives[current].expect("non-mimic moving joint is a coordinate");
            return Ok(Drive {
                coordinate: base.coordinate,
                scale: scale * base.scale,
                offset: scale * base.offset + offset,
            });
        };
        if joint.joint_type == JointType::Fixed {
            return Err(format!("fixed joint `{}` cannot mimic", joint.name));
        }
        // value(current) = m * value(source) + o, and the accumulated map applies to
        // value(current): scale * (m * v + o) + offset.
        offset += scale * mimic.offset;
        scale *= mimic.multiplier;
        current = joints
            .iter()
            .position(|k| k.name == mimic.joint)
            .ok_or_else(|| {
                format!(
                    "joint `{}` mimics unknown joint `{}`",
                    joint.name, mimic.joint
                )
            })?;
        if joints[current].joint_type == JointType::Fixed {
            return Err(format!(
                "joint `{}` mimics fixed joint `{}`",
                joint.name, mimic.joint
            ));
        }
    }
    Err(format!(
        "mimic cycle through joint `{}`",
        joints[start].name
    ))
}
