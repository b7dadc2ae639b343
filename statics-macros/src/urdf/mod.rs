//! Robots described by a URDF file, read at compile time: `#[statics(urdf = "robot.urdf")]`.
//!
//! Stages: `attr` (the `urdf`, `urdf_mass` and `urdf_mimic` items) → `load` (path resolution,
//! size cap, reading) → `xml` (roxmltree to a plain [`xml::Description`] with positions) →
//! `tree` (the structural checks and the [`crate::check::Tree`] the rest of the pipeline
//! uses) with `mass` (fixed-joint merging of masses).
//!
//! What is read: `<robot>`, its `<link>` children (`<inertial>` with `<origin xyz rpy>` and
//! `<mass value>`; a link without `<inertial>` is massless) and its `<joint>` children
//! (`type`, `<parent link>`, `<child link>`, `<origin xyz rpy>`, `<axis xyz>` — default
//! `1 0 0`, normalised — and `<mimic joint multiplier offset>`). Visuals, collisions,
//! inertia tensors, limits, transmissions and tool-specific tags are ignored.
//!
//! Semantics:
//! - `revolute` and `continuous` joints rotate about their axis by their coordinate (a
//!   continuous joint is a revolute joint without limits: its coordinate is the angle itself,
//!   not wrapped);
//! - `prismatic` joints translate along their axis; `fixed` joints do not move;
//! - `floating` and `planar` joints are rejected ("not supported yet");
//! - a `<mimic>` joint is, by default, no coordinate: its value `multiplier · q_source +
//!   offset` is substituted symbolically (chains of mimics compose). With
//!   `urdf_mimic = constraint` it is a coordinate of its own, tied by a constraint row
//!   `q_joint − (multiplier · q_source + offset)` named `<joint>_mimic`;
//! - coordinates are the moving (non-mimic) joints in depth-first order from the root link,
//!   children in document order; every link is a frame named after it;
//! - masses on fixed joints are merged at compile time into one body per rigid group (see
//!   [`mass`]), while every link stays a frame.

mod attr;
mod desc;
mod load;
mod mass;
mod tree;
mod xml;

pub use attr::parse_item;
#[cfg(test)]
pub use load::MAX_URDF_BYTES;
pub use load::{resolve, tracking};
pub use tree::tree;

use crate::uexpr::UExpr;
use proc_macro2::Span;
use std::path::PathBuf;

/// How `<mimic>` joints are modelled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MimicMode {
    /// No coordinate; the mimic's value is substituted (the default).
    #[default]
    Substitute,
    /// A coordinate of its own, plus a coupling constraint row.
    Constraint,
}

/// A link whose mass is given by an expression of parameters instead of the file's value.
#[derive(Clone, Debug)]
pub struct RawMass {
    /// The URDF link name.
    pub link: String,
    /// Span of the link name in the attribute.
    pub span: Span,
    pub mass: UExpr,
}

/// The URDF items of the attributes, unresolved.
#[derive(Clone, Debug, Default)]
pub struct RawUrdf {
    /// The file, as written (`urdf = "..."`).
    pub path: Option<syn::LitStr>,
    /// The file resolved against the crate's manifest directory (set by [`resolve`]).
    pub resolved: Option<PathBuf>,
    /// `urdf_mass(link = expr, ...)`.
    pub masses: Vec<RawMass>,
    /// `urdf_mimic = substitute | constraint`, with the span of the value.
    pub mimic: Option<(MimicMode, Span)>,
}

impl RawUrdf {
    /// Whether any URDF item was given (the robot is then read from the file).
    pub fn is_used(&self) -> bool {
        self.path.is_some() || !self.masses.is_empty() || self.mimic.is_some()
    }
}

/// Appends the constraint rows the URDF file implies (mimic couplings under
/// `urdf_mimic = constraint`) after the declared ones; a name clash is an error.
pub fn append_rows(
    cx: &mut crate::ctxt::Ctxt,
    raw: &crate::attr::RawRobot,
    constraints: &mut Vec<crate::model::Constraint>,
    rows: Vec<crate::model::Constraint>,
) {
    let span = raw
        .urdf
        .path
        .as_ref()
        .map_or_else(Span::call_site, |l| l.span());
    for row in rows {
        if constraints.iter().any(|c| c.name == row.name) {
            cx.error(
                span,
                format!(
                    "the mimic joint's coupling row `{}` has the name of a declared constraint: rename the declared one",
                    row.name
                ),
            );
        }
        constraints.push(row);
    }
}
