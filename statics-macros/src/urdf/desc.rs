//! The plain description a URDF file is read into, with the position of everything in it,
//! and the collector of positioned error messages.

/// A position in the file, 1-based.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Pos {
    pub row: u32,
    pub col: u32,
}

/// A name with the position of the element that gave it.
#[derive(Clone, Debug)]
pub struct Named {
    pub name: String,
    pub pos: Pos,
}

/// `<inertial>`: mass and centre of mass (its `rpy` is parsed and checked, but does not move
/// the centre of mass of a point mass).
#[derive(Clone, Debug)]
pub struct Inertial {
    pub mass: f64,
    pub xyz: [f64; 3],
    #[allow(dead_code)]
    pub rpy: [f64; 3],
}

/// `<link>`.
#[derive(Clone, Debug)]
pub struct Link {
    pub name: String,
    pub pos: Pos,
    pub inertial: Option<Inertial>,
}

/// The joint types read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    /// The root link's free joint to the world (the floating base; it has no coordinate).
    Floating,
}

/// `<mimic joint multiplier offset>`.
#[derive(Clone, Debug)]
pub struct Mimic {
    pub joint: String,
    pub pos: Pos,
    pub multiplier: f64,
    pub offset: f64,
}

/// `<limit lower upper effort velocity>`, each attribute as written (absent: `None`).
#[derive(Clone, Debug)]
pub struct Limit {
    pub pos: Pos,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub effort: Option<f64>,
    pub velocity: Option<f64>,
}

/// `<joint>`.
#[derive(Clone, Debug)]
pub struct Joint {
    pub name: String,
    pub pos: Pos,
    pub kind: JointType,
    pub parent: Named,
    pub child: Named,
    pub xyz: [f64; 3],
    pub rpy: [f64; 3],
    /// Unit axis (`1 0 0` when `<axis>` is absent; unused for fixed joints).
    pub axis: [f64; 3],
    pub mimic: Option<Mimic>,
    pub limit: Option<Limit>,
}

/// The links and joints of a URDF file, in document order, and what was read past.
#[derive(Clone, Debug, Default)]
pub struct Description {
    /// Where `<robot>` is.
    pub robot: Pos,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
    /// Elements that were not read (`<visual> in <link>`, `<transmission> in <robot>`), with
    /// how many there are.
    pub ignored: std::collections::BTreeMap<String, usize>,
}

/// Error messages, each `file:line:col: message`.
pub struct Diag {
    pub file: String,
    pub errors: Vec<String>,
}

impl Diag {
    pub fn new(file: String) -> Diag {
        Diag {
            file,
            errors: Vec::new(),
        }
    }

    pub fn error(&mut self, pos: Pos, message: impl std::fmt::Display) {
        self.errors
            .push(format!("{}:{}:{}: {message}", self.file, pos.row, pos.col));
    }
}
