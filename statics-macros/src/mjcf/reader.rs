//! The state the reader's parts share while walking a model: the documents, the default
//! classes, the compiler settings and the description being built.

use super::defaults::Classes;
use super::desc::Description;
use super::xml::Doc;

/// `inertiafromgeom`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FromGeom {
    /// Only for a body without `<inertial>` (`auto`, the default).
    Auto,
    /// Always, `<inertial>` or not.
    Always,
    /// Never.
    Never,
}

/// What `<compiler>` says that the reader uses.
#[derive(Clone, Copy, Debug)]
pub struct Compiler {
    /// `angle="degree"` (the default) or `"radian"`.
    pub degree: bool,
    pub eulerseq: [u8; 3],
    pub from_geom: FromGeom,
    pub autolimits: bool,
    /// `inertiagrouprange`: the geom groups that give mass.
    pub groups: (i64, i64),
    /// `boundmass`: a lower bound on every body's mass.
    pub boundmass: f64,
}

impl Default for Compiler {
    fn default() -> Self {
        Compiler {
            degree: true,
            eulerseq: *b"xyz",
            from_geom: FromGeom::Auto,
            autolimits: true,
            groups: (0, 5),
            boundmass: 0.0,
        }
    }
}

/// The reader's state while walking the bodies.
pub struct Reader<'a, 'i> {
    pub doc: Doc<'a, 'i>,
    pub classes: Classes<'a, 'i>,
    pub compiler: Compiler,
    pub desc: Description,
    /// `<option><flag gravity="disable"/>`: MuJoCo then applies no gravity.
    pub gravity_off: bool,
}
