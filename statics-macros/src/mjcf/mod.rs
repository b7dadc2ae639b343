//! The MJCF (MuJoCo XML) reader: a file named by `#[statics(mjcf = "robot.xml")]`, with the
//! files it includes, read at compile time into a plain [`Description`] of numbers with the
//! position of everything in it. It imports nothing from `check`, which turns the
//! description into the kinematic tree (`check/mjcf.rs`).
//!
//! Parts: `load` (paths, size cap, `<include>`s, tracking) → `top` (`<mujoco>`,
//! `<compiler>`, `<option>`, the sections read past) with `defaults` (classes), `body`
//! (bodies, joints, sites, masses), `equality`, and the helpers `xml` (the document walk,
//! numbers), `text` (parsing options, XML errors), `reader` (the state the parts share),
//! `orient` (orientation forms) and `mass` (geom volumes).
//!
//! What is read, as MuJoCo 3's compiler reads it: body `pos` and orientation (`quat`,
//! `axisangle`, `euler` with `compiler eulerseq`, `xyaxes`, `zaxis`; angles in `compiler
//! angle`, degrees by default); `hinge` and `slide` joints (`pos`, `axis`, `ref`, `range`
//! with `limited` and `compiler autolimits`); sites; `<inertial mass pos>`, or the mass of
//! the geoms (`compiler inertiafromgeom`, `inertiagrouprange`, geom `mass`/`density`,
//! `size`/`fromto` of spheres, capsules, cylinders, ellipsoids and boxes); `settotalmass`,
//! `boundmass`; `option gravity`; `default` classes with `class`/`childclass`; `include`
//! (looked for in the main file's directory, then the including file's, as MuJoCo 3 does); `equality` connect, weld and linear joint couplings.
//! Refused with a positioned message: ball and free joints, meshes (and other shapes
//! without a closed-form volume) that would give a body its mass, `frame`/`replicate`/
//! `attach`/`composite`/`flexcomp`, other equality kinds. Everything else (visual
//! properties, assets, actuators, sensors, tendons, contacts, cameras, lights) is read
//! past and counted for `MODEL_REPORT`.

mod body;
mod defaults;
pub mod desc;
mod equality;
mod load;
mod mass;
pub mod orient;
mod reader;
mod text;
mod top;
mod xml;

pub use desc::Description;
pub use load::tracking;

use std::path::{Path, PathBuf};

/// The MJCF file named by the attributes, and what reading it gave.
pub struct Source {
    /// Every file read or tried (the main file first), for tracking.
    pub resolved: Vec<PathBuf>,
    /// The description, or the messages saying why there is none.
    pub read: Result<Description, Vec<String>>,
}

/// Reads the file `written` (relative to `base_dir`, the crate's manifest directory) and the
/// files it includes.
pub fn read(written: &str, base_dir: Option<&Path>) -> Source {
    let resolved = load::resolve(written, base_dir);
    let mut files = load::Files::default();
    let read = load::load(written, resolved.clone(), &mut files).and_then(|()| top::parse(&files));
    let mut tracked = files.resolved;
    if tracked.is_empty() {
        tracked.push(resolved);
    }
    Source {
        resolved: tracked,
        read,
    }
}
