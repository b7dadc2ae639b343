//! The URDF reader: a file named by `#[statics(urdf = "robot.urdf")]` read at compile time
//! into a plain [`Description`] with the position of everything in it. This module checks
//! only what reading needs (well-formed XML, the elements and numbers it reads) and imports
//! nothing from `check`, which turns the description into the kinematic tree
//! (`check/urdf.rs`).
//!
//! Parts: `load` (path resolution, size cap, reading, the `include_bytes!` that tracks the
//! file) → `xml` (roxmltree to a [`Description`]) with `desc` (the description's types and the
//! collector of positioned messages).
//!
//! What is read: `<robot>`, its `<link>` children (`<inertial>` with `<origin xyz rpy>` and
//! `<mass value>`; a link without `<inertial>` is massless) and its `<joint>` children
//! (`type`, `<parent link>`, `<child link>`, `<origin xyz rpy>`, `<axis xyz>` — default
//! `1 0 0`, normalised as Pinocchio does — and `<mimic joint multiplier offset>`, ignored on a
//! fixed joint as urdfdom and Pinocchio do). Visuals, collisions, materials, inertia tensors,
//! limits, transmissions and tool-specific tags are ignored. A `floating` joint is read (the
//! check makes its child a floating base); `planar` joints are rejected ("not supported yet"). A file is xacro only when xacro markup is left outside
//! comments (an element or attribute in the xacro namespace, a `${…}`/`$(…)` substitution in
//! a value): xacro's output keeps the namespace declaration and mentions itself in comments.
//!
//! The meaning of what is read (joint kinds, mimic joints, coordinates, fixed-joint mass
//! merging) is given where it is built: `check/urdf.rs`.

pub mod desc;
mod load;
mod xml;

pub use desc::Description;
pub use load::tracking;
#[cfg(test)]
pub use load::MAX_URDF_BYTES;

use std::path::PathBuf;

/// A URDF file named by the attributes, and what reading it gave.
pub struct Source {
    /// The path as the attribute writes it: messages name the file so (shorter than the
    /// resolved path, and the same on every machine).
    pub written: String,
    /// The path resolved against the crate's manifest directory.
    pub resolved: PathBuf,
    /// The description, or the messages saying why there is none (`file:line:col: ...` for
    /// a malformed file).
    pub read: Result<Description, Vec<String>>,
}

/// Reads the file `written` (relative to `base_dir`, the crate's manifest directory).
pub fn read(written: &str, base_dir: Option<&std::path::Path>) -> Source {
    let resolved = load::resolve(written, base_dir);
    let read = match load::read(&resolved, written) {
        Err(e) => Err(vec![e]),
        Ok(text) => {
            let mut diag = desc::Diag::new(written.to_string());
            xml::parse(&text, &mut diag).ok_or(diag.errors)
        }
    };
    Source {
        written: written.to_string(),
        resolved,
        read,
    }
}
