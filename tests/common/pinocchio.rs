//! Reading the Pinocchio oracles of `tests/robots/corpus/`: the fixed-base `pinocchio.json`
//! (used by `tests/corpus.rs`) and the floating-base `pinocchio_floating.json` (written by
//! `pinocchio_floating_oracle.py`, whose docstring says what each value is), as typed cases.
//!
//! Floating-base conventions (those of `statics_reference::floating`): `base` is the root
//! link's pose in the world (world ← base); columns follow `ν = [v_b; ω_b; q̇]` with the base
//! twist in base axes and the joint columns in `joint_names` order (the order of the
//! workspace's URDF readers); Jacobians have world axes.

use constrained_statics::nalgebra::{
    DMatrix, Isometry3, Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3,
};
use serde_json::Value;
use std::path::Path;
use std::sync::OnceLock;

/// The text of a file of `tests/robots/corpus/`.
///
/// # Panics
/// If it cannot be read.
pub fn corpus_file(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/robots/corpus")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// A JSON array of numbers.
///
/// # Panics
/// If `v` is not one.
pub fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// A JSON array of strings.
///
/// # Panics
/// If `v` is not one.
pub fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_str().expect("a string").to_owned())
        .collect()
}

/// `pinocchio.json` (fixed base), parsed once.
pub fn pinocchio() -> &'static Value {
    static JSON: OnceLock<Value> = OnceLock::new();
    JSON.get_or_init(|| {
        serde_json::from_str(&corpus_file("pinocchio.json")).expect("pinocchio.json parses")
    })
}

/// `pinocchio_floating.json` (floating base), parsed once.
pub fn pinocchio_floating() -> &'static Value {
    static JSON: OnceLock<Value> = OnceLock::new();
    JSON.get_or_init(|| {
        serde_json::from_str(&corpus_file("pinocchio_floating.json"))
            .expect("pinocchio_floating.json parses")
    })
}

/// A row-major JSON array as a `rows × cols` matrix.
fn matrix(v: &Value, rows: usize) -> DMatrix<f64> {
    let values = floats(v);
    assert_eq!(
        values.len() % rows,
        0,
        "{} entries in {rows} rows",
        values.len()
    );
    DMatrix::from_row_slice(rows, values.len() / rows, &values)
}

/// One frame of a [`FloatingCase`], as Pinocchio computes it.
#[derive(Clone, Debug)]
pub struct FloatingFrame {
    /// Link name.
    pub name: String,
    /// World position of its origin.
    pub position: Vector3<f64>,
    /// World rotation (world ← frame).
    pub rotation: Matrix3<f64>,
    /// `6 × (6 + n)`: rows 0–2 linear, 3–5 angular velocity, world axes (`LOCAL_WORLD_ALIGNED`).
    pub jacobian: DMatrix<f64>,
}

/// One configuration of one robot of `pinocchio_floating.json`.
#[derive(Clone, Debug)]
pub struct FloatingCase {
    /// The robot file in `tests/robots/corpus/` (e.g. `"a1.urdf"`).
    pub file: String,
    /// The joint coordinates' names, in `q` order (the order of the workspace's URDF readers).
    pub joint_names: Vec<String>,
    /// Index of this configuration among the robot's.
    pub index: usize,
    /// The root link's pose in the world (world ← base).
    pub base: Isometry3<f64>,
    /// Joint coordinates, `joint_names` order.
    pub q: Vec<f64>,
    /// `computeGeneralizedGravity` (`6 + n`): force and moment about the base origin in base
    /// axes, then the joint rows.
    pub g: Vec<f64>,
    /// `computePotentialEnergy` (absolute: nothing is welded to the world).
    pub potential: f64,
    /// Centre of mass, world coordinates.
    pub com: Vector3<f64>,
    /// `jacobianCenterOfMass`, `3 × (6 + n)`, world axes.
    pub com_jacobian: DMatrix<f64>,
    /// The recorded frames (feet, hands, trunk), in the robot's `frames` order.
    pub frames: Vec<FloatingFrame>,
}

/// The robots of `pinocchio_floating.json`, in file order, each with its cases.
pub fn floating_robots() -> Vec<(String, Vec<FloatingCase>)> {
    let robots = pinocchio_floating()["robots"].as_object().expect("robots");
    robots
        .iter()
        .map(|(file, entry)| (file.clone(), robot_cases(file, entry)))
        .collect()
}

/// Every case of `pinocchio_floating.json`, robot by robot (see [`floating_robots`]).
pub fn floating_cases() -> Vec<FloatingCase> {
    floating_robots()
        .into_iter()
        .flat_map(|(_, cases)| cases)
        .collect()
}

fn robot_cases(file: &str, entry: &Value) -> Vec<FloatingCase> {
    let joint_names = strings(&entry["coordinates"]);
    let frame_names = strings(&entry["frames"]);
    let n = joint_names.len();
    let configs = entry["configs"].as_array().expect("configs");
    configs
        .iter()
        .enumerate()
        .map(|(index, c)| {
            let p = floats(&c["base_p"]);
            let [x, y, z, w] = floats(&c["base_quat"])[..] else {
                panic!("{file}: a quaternion has 4 entries");
            };
            let base = Isometry3::from_parts(
                Translation3::new(p[0], p[1], p[2]),
                UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z)),
            );
            let frames = frame_names
                .iter()
                .map(|name| {
                    let f = &c["frames"][name];
                    let r = floats(&f["R"]);
                    FloatingFrame {
                        name: name.clone(),
                        position: Vector3::from_column_slice(&floats(&f["p"])),
                        rotation: Matrix3::from_row_slice(&r),
                        jacobian: matrix(&f["J"], 6),
                    }
                })
                .collect();
            let case = FloatingCase {
                file: file.to_owned(),
                joint_names: joint_names.clone(),
                index,
                base,
                q: floats(&c["q"]),
                g: floats(&c["g"]),
                potential: c["V"].as_f64().expect("V"),
                com: Vector3::from_column_slice(&floats(&c["com"])),
                com_jacobian: matrix(&c["com_J"], 3),
                frames,
            };
            assert_eq!(case.q.len(), n, "{file}: q");
            assert_eq!(case.g.len(), 6 + n, "{file}: g");
            assert_eq!(case.com_jacobian.ncols(), 6 + n, "{file}: CoM Jacobian");
            case
        })
        .collect()
}
