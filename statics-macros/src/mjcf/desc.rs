//! The plain description an MJCF file (with its includes) is read into: numbers only, every
//! default class, orientation form and angle unit already applied, with the position of
//! everything in it; and the collector of positioned error messages.

use std::collections::BTreeMap;

/// A position: the file (index into [`Description::files`]) and 1-based line and column.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pos {
    pub file: usize,
    pub row: u32,
    pub col: u32,
}

/// A rotation matrix (row-major).
pub type Rot = [[f64; 3]; 3];

/// The identity rotation.
pub const IDENTITY: Rot = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A `<body>` (index 0 is `<worldbody>`, named `world`).
#[derive(Clone, Debug)]
pub struct Body {
    /// As written, or `body<N>` (N its MuJoCo id) for an unnamed body.
    pub name: String,
    pub pos: Pos,
    /// The parent body (0 for the world's children; the world's own is 0 too).
    pub parent: usize,
    /// `pos` and orientation of the body frame in the parent's frame.
    pub xyz: [f64; 3],
    pub rot: Rot,
    /// Mass (kg) and centre of mass in the body frame: from `<inertial>` or from the geoms,
    /// as MuJoCo's compiler infers it.
    pub mass: f64,
    pub com: [f64; 3],
    /// Where the mass came from, for `MODEL_REPORT`.
    pub mass_from: MassFrom,
    /// The body's joints, in document order (indices into [`Description::joints`]).
    pub joints: Vec<usize>,
}

/// Where a body's mass came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MassFrom {
    /// No `<inertial>` and no geom that has mass.
    Nothing,
    Inertial,
    /// This many geoms.
    Geoms(usize),
}

/// The joint types read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    Hinge,
    Slide,
}

/// A free joint: its body floats (the check requires it to be a child of the world).
#[derive(Clone, Debug)]
pub struct Free {
    pub name: String,
    pub pos: Pos,
    pub body: usize,
}

/// A `<joint>` (hinge or slide).
#[derive(Clone, Debug)]
pub struct Joint {
    /// As written, or `joint<N>` (N its MuJoCo id) for an unnamed joint.
    pub name: String,
    pub pos: Pos,
    pub kind: JointType,
    /// The joint's `pos` (anchor) in the body frame.
    pub anchor: [f64; 3],
    /// Unit axis in the body frame.
    pub axis: [f64; 3],
    /// `ref` (radians for a hinge): MuJoCo's `qpos0`, the value at which the body is where
    /// the file draws it.
    pub reference: f64,
    /// `range` when the joint is limited (radians for a hinge), with the range's position.
    pub range: Option<(f64, f64, Pos)>,
    /// `stiffness` (a MuJoCo joint spring, not modelled: reported).
    pub stiffness: f64,
}

/// A `<site>`.
#[derive(Clone, Debug)]
pub struct Site {
    /// As written, or `site<N>` for an unnamed site.
    pub name: String,
    pub pos: Pos,
    pub body: usize,
    pub xyz: [f64; 3],
    pub rot: Rot,
}

/// A name with the position of the attribute that gave it.
#[derive(Clone, Debug)]
pub struct Named {
    pub name: String,
    pub pos: Pos,
}

/// An `<equality>` element.
#[derive(Clone, Debug)]
pub enum Equality {
    /// `<connect body1 body2 anchor>` (anchor in body1's frame) or `<connect site1 site2>`.
    Connect {
        name: Option<String>,
        pos: Pos,
        ends: Ends,
    },
    /// `<weld body1 body2 relpose anchor>` or `<weld site1 site2>`.
    Weld {
        name: Option<String>,
        pos: Pos,
        ends: Ends,
        /// `relpose` (position, quaternion w x y z); `None` when its quaternion is zero (the
        /// default): the pose at `qpos0`.
        relpose: Option<([f64; 3], [f64; 4])>,
    },
    /// `<joint joint1 joint2 polycoef>`: `q1 − ref1 = c0 + c1 (q2 − ref2)` (c2..c4 zero).
    Joint {
        name: Option<String>,
        pos: Pos,
        joint1: Named,
        joint2: Option<Named>,
        coef: [f64; 2],
    },
}

/// The two ends of a connect or weld constraint.
#[derive(Clone, Debug)]
pub enum Ends {
    /// `body1`, `body2` (the world when absent), `anchor` in body1's frame.
    Bodies {
        body1: Named,
        body2: Option<Named>,
        anchor: [f64; 3],
    },
    /// `site1`, `site2`.
    Sites { site1: Named, site2: Named },
}

/// An MJCF model as read: bodies in MuJoCo's order (depth-first, document order), joints
/// and sites in document order, and what was read past.
#[derive(Clone, Debug, Default)]
pub struct Description {
    /// The files read: the main file, then the included ones (as messages name them).
    pub files: Vec<String>,
    /// Where `<mujoco>` is.
    pub model: Pos,
    /// `<option gravity>` (default `0 0 -9.81`).
    pub gravity: [f64; 3],
    /// `<compiler settotalmass>` when positive.
    pub total_mass: Option<f64>,
    pub bodies: Vec<Body>,
    pub joints: Vec<Joint>,
    pub sites: Vec<Site>,
    pub equalities: Vec<Equality>,
    /// The free joint (`<freejoint>` or `type="free"`), if any: the floating base.
    pub free: Option<Free>,
    /// Elements (and joint springs) that were not read, with how many there are.
    pub ignored: BTreeMap<String, usize>,
}

/// Error messages, each `file:line:col: message`.
pub struct Diag {
    pub files: Vec<String>,
    pub errors: Vec<String>,
}

impl Diag {
    pub fn new(files: Vec<String>) -> Diag {
        Diag {
            files,
            errors: Vec::new(),
        }
    }

    /// `file:line:col` of a position.
    pub fn at(&self, pos: Pos) -> String {
        let file = self.files.get(pos.file).map_or("?", String::as_str);
        format!("{file}:{}:{}", pos.row, pos.col)
    }

    pub fn error(&mut self, pos: Pos, message: impl std::fmt::Display) {
        let at = self.at(pos);
        self.errors.push(format!("{at}: {message}"));
    }
}
