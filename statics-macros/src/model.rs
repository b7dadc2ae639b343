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
        self.fold(|e, args: Vec<Option<f64>>| e.constant_step(&args))
    }

    /// The value of this node from the values of its operands (`None`: not a number).
    pub fn constant_step(&self, operands: &[Option<f64>]) -> Option<f64> {
        let x = operands.first().copied().flatten();
        let y = operands.get(1).copied().flatten();
        match self {
            Expr::Num(v) => Some(*v),
            Expr::Param(_)
            | Expr::Coord(_)
            | Expr::FramePos(..)
            | Expr::FrameRot(..)
            | Expr::Point(_) => None,
            Expr::Neg(_) => x.map(|x| -x),
            Expr::Add(..) => Some(x? + y?),
            Expr::Sub(..) => Some(x? - y?),
            Expr::Mul(..) => Some(x? * y?),
            Expr::Div(..) => Some(x? / y?),
            Expr::Sin(_) => x.map(f64::sin),
            Expr::Cos(_) => x.map(f64::cos),
            Expr::Sqrt(_) => x.map(f64::sqrt),
            Expr::Powi(_, n) => x.map(|x| x.powi(*n)),
        }
    }

    /// The operands of this node, left to right (none for a leaf).
    pub fn operands(&self) -> Operands<'_> {
        match self {
            Expr::Num(_)
            | Expr::Param(_)
            | Expr::Coord(_)
            | Expr::FramePos(..)
            | Expr::FrameRot(..)
            | Expr::Point(_) => Operands::None,
            Expr::Neg(a) | Expr::Sin(a) | Expr::Cos(a) | Expr::Sqrt(a) | Expr::Powi(a, _) => {
                Operands::One(a)
            }
            Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
                Operands::Two(a, b)
            }
        }
    }

    /// Folds the expression bottom-up: `f(node, values of its operands)`, operands before the
    /// node that reads them, left to right. An explicit stack instead of recursion, so an
    /// expression nested ten thousand deep folds without a stack overflow.
    pub fn fold<T>(&self, mut f: impl FnMut(&Expr, Vec<T>) -> T) -> T {
        let mut work: Vec<(&Expr, bool)> = vec![(self, false)];
        let mut values: Vec<T> = Vec::new();
        while let Some((e, operands_done)) = work.pop() {
            let operands = e.operands();
            if operands_done || operands.len() == 0 {
                let args = values.split_off(values.len() - operands.len());
                values.push(f(e, args));
            } else {
                work.push((e, true));
                match operands {
                    Operands::Two(a, b) => work.extend([(b, false), (a, false)]),
                    Operands::One(a) => work.push((a, false)),
                    Operands::None => {}
                }
            }
        }
        // One value is left: the root's (every node pops its operands' values).
        values.pop().unwrap_or_else(|| f(self, Vec::new()))
    }

    /// Every node, parents before their operands, left to right (without recursion).
    pub fn nodes(&self) -> impl Iterator<Item = &Expr> {
        let mut stack = vec![self];
        std::iter::from_fn(move || {
            let e = stack.pop()?;
            match e.operands() {
                Operands::Two(a, b) => stack.extend([b, a]),
                Operands::One(a) => stack.push(a),
                Operands::None => {}
            }
            Some(e)
        })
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

/// A floating base: the root link is free in space.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Floating {
    /// How the description says it, for `MODEL_REPORT` (`joint `free` (attributes)`,
    /// `base = floating`, `the file's floating joint `root_joint``).
    pub said_by: String,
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
    /// `contact(..., friction = μ)`: the contact's Coulomb friction.
    pub friction: Option<Friction>,
}

/// A contact's Coulomb friction: the coefficient, and the frame whose origin touches.
#[derive(Clone, Debug)]
pub struct Friction {
    /// An expression of parameters and numbers.
    pub mu: Expr,
    pub frame: usize,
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
    /// `Some` when the root link is a floating base: its pose is an argument at run time and
    /// the generated `floating_*` functions have six base rows or columns first.
    pub floating: Option<Floating>,
    /// Declared frames (frame index `links.len() + i`).
    pub frames: Vec<Frame>,
    /// The frames that get frame functions (`FRAME_NAMES`, `frame()`), in frame order: every
    /// frame by default, else those of `frames = [...]` with the wrench sites and the friction
    /// contacts' frames.
    pub public_frames: Vec<usize>,
    pub gravity: [Expr; 3],
    /// Frame index of each wrench site.
    pub wrenches: Vec<usize>,
    pub constraints: Vec<Constraint>,
    /// Springs, in declaration order (their energies add to gravity's in `V`).
    pub springs: Vec<Spring>,
    /// What `MODEL_REPORT` says besides the model itself.
    pub report: Report,
    /// Straight-line code, loops over tables, or the derive's choice by size.
    pub form: Form,
}

/// The form of the functions that can be written as loops over tables (`gravity_torque`, the
/// frame functions of a fixed base).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Form {
    /// Loops where the straight-line function would be larger than a threshold.
    #[default]
    Auto,
    /// `form = straight`.
    Straight,
    /// `form = recursive`: checked to be possible.
    Recursive,
}

impl Model {
    /// Names of the frames with functions (`FRAME_NAMES`), in the order of their `FrameId`s.
    pub fn public_frame_names(&self) -> Vec<String> {
        let all = self.frame_names();
        self.public_frames.iter().map(|&f| all[f].clone()).collect()
    }

    /// What keeps a robot's kinematics from being tables: the first non-constant number, in words
    /// (`None`: they are constants).
    pub fn variable_kinematics(&self) -> Option<String> {
        for j in &self.joints {
            if !all_constant(&j.xyz) || !all_constant(&j.rpy) {
                return Some(format!("the origin of joint `{}` reads a field", j.name));
            }
        }
        for f in &self.frames {
            if !all_constant(&f.xyz) || !all_constant(&f.rpy) {
                return Some(format!("the placement of frame `{}` reads a field", f.name));
            }
        }
        None
    }

    /// What keeps a robot's gravity torque from being a loop over tables, in words (`None`: its
    /// masses, centres of mass and gravity are constants, and no spring adds to `V`).
    pub fn variable_masses(&self) -> Option<String> {
        for l in &self.links {
            if l.mass.as_constant().is_none() || !all_constant(&l.com) {
                return Some(format!(
                    "the mass or centre of mass of link `{}` reads a field",
                    l.name
                ));
            }
        }
        if !all_constant(&self.gravity) {
            return Some("gravity reads a field".to_string());
        }
        self.springs.first().map(|s| {
            format!(
                "the spring `{}` adds to `g` (the loops compute the weight's alone)",
                s.name
            )
        })
    }

    /// Names of all frames: links, then declared frames.
    pub fn frame_names(&self) -> Vec<String> {
        self.links
            .iter()
            .map(|l| l.name.clone())
            .chain(self.frames.iter().map(|f| f.name.clone()))
            .collect()
    }
}

/// The operands of one [`Expr`] node.
#[derive(Clone, Copy)]
pub enum Operands<'a> {
    /// A leaf.
    None,
    /// `-a`, `sin a`, `aⁿ`, ...
    One(&'a Expr),
    /// `a + b`, `a / b`, ...
    Two(&'a Expr, &'a Expr),
}

impl Operands<'_> {
    /// How many operands.
    pub fn len(self) -> usize {
        match self {
            Operands::None => 0,
            Operands::One(_) => 1,
            Operands::Two(..) => 2,
        }
    }
}

/// Drops an expression without recursion: the derived drop of a `Box` tree recurses once per
/// level, and a user's expression can be ten thousand levels deep.
impl Drop for Expr {
    fn drop(&mut self) {
        let mut stack: Vec<Expr> = Vec::new();
        take_operands(self, &mut stack);
        while let Some(mut e) = stack.pop() {
            take_operands(&mut e, &mut stack);
        }
    }
}

/// Moves the operands of `e` onto `stack`, leaving leaves in their place.
fn take_operands(e: &mut Expr, stack: &mut Vec<Expr>) {
    let mut take = |b: &mut Box<Expr>| stack.push(std::mem::replace(&mut **b, Expr::Num(0.0)));
    match e {
        Expr::Num(_)
        | Expr::Param(_)
        | Expr::Coord(_)
        | Expr::FramePos(..)
        | Expr::FrameRot(..)
        | Expr::Point(_) => {}
        Expr::Neg(a) | Expr::Sin(a) | Expr::Cos(a) | Expr::Sqrt(a) | Expr::Powi(a, _) => {
            if a.operands().len() > 0 {
                take(a)
            }
        }
        Expr::Add(a, b) | Expr::Sub(a, b) | Expr::Mul(a, b) | Expr::Div(a, b) => {
            for x in [a, b] {
                if x.operands().len() > 0 {
                    take(x)
                }
            }
        }
    }
}

fn all_constant(v: &[Expr; 3]) -> bool {
    v.iter().all(|e| e.as_constant().is_some())
}
