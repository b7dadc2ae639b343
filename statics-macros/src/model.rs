//! The validated robot model: every name resolved to an index, every tree property checked.
//! Built by `check` from the attributes or a URDF file's description; consumed by
//! `kinematics` and `statics`, and by `emit` for names.

/// A resolved expression over parameters, joint coordinates, numbers and frame coordinates.
#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    /// A number.
    Num(f64),
    /// Struct parameter by index.
    Param(usize),
    /// Joint coordinate by index in `q`.
    Coord(usize),
    /// Coordinate (0 = x, 1 = y, 2 = z) of a frame origin in world axes, frame by index.
    FramePos(usize, u8),
    /// Entry `(row, column)` of a frame's world rotation matrix.
    FrameRot(usize, u8, u8),
    /// Coordinate of the contact point inside a surface expression `ψ(x, y, z)`.
    Point(u8),
    /// `-e`.
    Neg(Box<Expr>),
    /// `a + b`.
    Add(Box<Expr>, Box<Expr>),
    /// `a - b`.
    Sub(Box<Expr>, Box<Expr>),
    /// `a * b`.
    Mul(Box<Expr>, Box<Expr>),
    /// `a / b`.
    Div(Box<Expr>, Box<Expr>),
    /// `sin e`.
    Sin(Box<Expr>),
    /// `cos e`.
    Cos(Box<Expr>),
    /// `√e`.
    Sqrt(Box<Expr>),
    /// `eⁿ`.
    Powi(Box<Expr>, i32),
}

impl Expr {
    /// The value when the expression is made of numbers only.
    pub fn as_constant(&self) -> Option<f64> {
        let un = |e: &Expr, f: fn(f64) -> f64| e.as_constant().map(f);
        let bin = |a: &Expr, b: &Expr, f: fn(f64, f64) -> f64| {
            Some(f(a.as_constant()?, b.as_constant()?))
        };
        match self {
            Expr::Num(v) => Some(*v),
            Expr::Param(_)
            | Expr::Coord(_)
            | Expr::FramePos(..)
            | Expr::FrameRot(..)
            | Expr::Point(_) => None,
            Expr::Neg(e) => un(e, |x| -x),
            Expr::Add(a, b) => bin(a, b, |x, y| x + y),
            Expr::Sub(a, b) => bin(a, b, |x, y| x - y),
            Expr::Mul(a, b) => bin(a, b, |x, y| x * y),
            Expr::Div(a, b) => bin(a, b, |x, y| x / y),
            Expr::Sin(e) => un(e, f64::sin),
            Expr::Cos(e) => un(e, f64::cos),
            Expr::Sqrt(e) => un(e, f64::sqrt),
            Expr::Powi(e, n) => e.as_constant().map(|x| x.powi(*n)),
        }
    }

    /// `[x, y, z]` of numbers.
    pub fn vec3(v: [f64; 3]) -> [Expr; 3] {
        v.map(Expr::Num)
    }
}

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis by the coordinate (radians).
    Revolute,
    /// Translation along the axis by the coordinate (metres).
    Prismatic,
    /// No motion.
    Fixed,
}

/// The limits of a joint coordinate; an absent bound is infinite (see the runtime's
/// `JointLimits`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    pub lower: f64,
    pub upper: f64,
    pub effort: f64,
    pub velocity: f64,
}

impl Limits {
    /// No limit at all.
    pub const UNBOUNDED: Limits = Limits {
        lower: f64::NEG_INFINITY,
        upper: f64::INFINITY,
        effort: f64::INFINITY,
        velocity: f64::INFINITY,
    };
}

/// A rigid body.
#[derive(Clone, Debug)]
pub struct Link {
    pub name: String,
    pub mass: Expr,
    /// Centre of mass in the link frame.
    pub com: [Expr; 3],
}

/// The motion of a non-fixed joint: `angle = multiplier · q[coord] + offset`.
#[derive(Clone, Debug)]
pub struct Motion {
    pub coord: usize,
    pub multiplier: f64,
    pub offset: f64,
}

/// A joint between a parent and a child link.
#[derive(Clone, Debug)]
pub struct Joint {
    /// As declared (the pipeline refers to joints by index; `MODEL_REPORT` names them).
    pub name: String,
    pub kind: JointKind,
    pub parent: usize,
    pub child: usize,
    /// Unit axis in the joint frame (unused for fixed joints).
    pub axis: [f64; 3],
    /// Origin of the joint frame in the parent link frame.
    pub xyz: [Expr; 3],
    /// Roll-pitch-yaw of the joint frame relative to the parent (R = Rz(y)·Ry(p)·Rx(r)).
    pub rpy: [Expr; 3],
    /// `None` for fixed joints.
    pub motion: Option<Motion>,
}

/// A frame rigidly attached to a link.
#[derive(Clone, Debug)]
pub struct Frame {
    pub name: String,
    pub link: usize,
    pub xyz: [Expr; 3],
    pub rpy: [Expr; 3],
}

/// How a constraint row is formed.
#[derive(Clone, Debug)]
pub enum ConstraintKind {
    /// `φ = expr`.
    Plain,
    /// A contact at a frame whose outward unit normal is known in closed form; `φ = expr` is the
    /// penetration depth.
    Contact { normal: [Expr; 3] },
    /// A contact on the general surface `ψ(x, y, z) = 0` (`ψ > 0` on the robot's side) at frame
    /// `frame`: `φ = −ψ/|∇ψ|`, normal `∇ψ/|∇ψ|`, derived symbolically.
    Surface { frame: usize, psi: Expr },
}

/// A named constraint row `φᵢ(q) = 0`.
#[derive(Clone, Debug)]
pub struct Constraint {
    pub name: String,
    /// `φ` (unused for [`ConstraintKind::Surface`]).
    pub expr: Expr,
    /// A contact that can only push (`λ ≥ 0`).
    pub unilateral: bool,
    pub kind: ConstraintKind,
}

/// A spring: one term of the potential `V(q)`.
#[derive(Clone, Debug)]
pub struct Spring {
    pub name: String,
    /// What it acts on, in words (`MODEL_REPORT`).
    pub description: String,
    /// Its energy over parameters, joint coordinates and frame positions.
    pub energy: Expr,
}

/// What the derive made of the description, for `MODEL_REPORT`: the parts that the model
/// itself does not keep, worded for a reader.
#[derive(Clone, Debug, Default)]
pub struct Report {
    /// Where the robot comes from: `attributes`, or the file as the attribute writes it.
    pub source: String,
    /// Why the root link is the base, in words (`the first link declared`).
    pub root_rule: &'static str,
    /// The joint type of each coordinate, as its source names it.
    pub kinds: Vec<&'static str>,
    /// The rigid groups whose constant masses were merged into one body.
    pub merged: Vec<String>,
    /// The mimic joints and what became of each.
    pub mimics: Vec<String>,
    /// The elements read past, with how many there are.
    pub ignored: Vec<(String, usize)>,
}

/// A validated robot.
#[derive(Clone, Debug)]
pub struct Model {
    /// Struct field names, in declaration order.
    pub params: Vec<String>,
    /// Names of the joint coordinates, in `q` order.
    pub coords: Vec<String>,
    /// The limits of each coordinate, in `q` order.
    pub limits: Vec<Limits>,
    pub links: Vec<Link>,
    /// Joints in an order where every parent link is placed before its child.
    pub joints: Vec<Joint>,
    /// The root link, the base fixed to the world (`MODEL_REPORT` names it; every pose starts
    /// at the world origin; a floating base will be attached here).
    pub root: usize,
    /// Declared frames (frame index `links.len() + i`).
    pub frames: Vec<Frame>,
    pub gravity: [Expr; 3],
    /// Frame index of each wrench site.
    pub wrenches: Vec<usize>,
    pub constraints: Vec<Constraint>,
    /// Springs, in declaration order (their energies add to gravity's in `V`).
    pub springs: Vec<Spring>,
    /// What `MODEL_REPORT` says besides the model itself.
    pub report: Report,
}

impl Model {
    /// Names of all frames: links, then declared frames.
    pub fn frame_names(&self) -> Vec<String> {
        self.links
            .iter()
            .map(|l| l.name.clone())
            .chain(self.frames.iter().map(|f| f.name.clone()))
            .collect()
    }
}
