//! Real MuJoCo models (`tests/robots/mjcf/`, byte-for-byte as their packages ship them;
//! sources and licences in `SOURCES.md` there), derived at compile time from
//! `#[statics(mjcf = "...")]` and checked against MuJoCo 3.17 (`mujoco.json`, written by
//! `mujoco_oracle.py` outside CI): `g(q)` against `qfrc_bias` at zero velocity and `V(q) −
//! V(q₀)` on 50 configurations, every body's and site's pose and Jacobian (`mj_jacBody`,
//! `mj_jacSite`) on the same 50, and the limited joints' ranges. Our coordinates are
//! MuJoCo's `qpos` in MuJoCo's joint order. Relative tolerance 1e-9; `--nocapture` prints
//! the worst error of each model.

mod common;

use common::relative_error;
use constrained_statics::nalgebra::SVector;
use constrained_statics::ConstrainedStatics;
use serde_json::Value;
use std::path::Path;
use std::sync::OnceLock;

const TOLERANCE: f64 = 1e-9;

macro_rules! corpus {
    ($($name:ident = $file:literal),* $(,)?) => {
        $(
            #[derive(ConstrainedStatics)]
            #[statics(mjcf = $file)]
            struct $name;
        )*
    };
}

corpus! {
    Reacher = "tests/robots/mjcf/gymnasium/reacher.xml",
    InvertedDoublePendulum = "tests/robots/mjcf/gymnasium/inverted_double_pendulum.xml",
    Walker2d = "tests/robots/mjcf/gymnasium/walker2d.xml",
    Hopper = "tests/robots/mjcf/gymnasium/hopper.xml",
    Acrobot = "tests/robots/mjcf/dm_control/acrobot.xml",
    Cartpole = "tests/robots/mjcf/dm_control/cartpole.xml",
    Finger = "tests/robots/mjcf/dm_control/finger.xml",
    Oddities = "tests/robots/mjcf/synthetic/oddities.xml",
    Radians = "tests/robots/mjcf/synthetic/radians.xml",
}

fn mujoco() -> &'static Value {
    static JSON: OnceLock<Value> = OnceLock::new();
    JSON.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/robots/mjcf/mujoco.json");
        let text = std::fs::read_to_string(&path).expect("mujoco.json");
        serde_json::from_str(&text).expect("mujoco.json parses")
    })
}

fn floats(v: &Value) -> Vec<f64> {
    let a = v.as_array().expect("an array");
    a.iter().map(|x| x.as_f64().expect("a number")).collect()
}

/// The robot against MuJoCo's values of `file`, printing the worst relative error;
/// `phi_rows` pairs our constraint rows with MuJoCo's equality residuals (the rows whose
/// form is the same; a weld's orientation rows are not: MuJoCo's are quaternion errors).
fn check<R, const N: usize, const K: usize>(robot: &R, file: &str, phi_rows: &[(usize, usize)])
where
    R: ConstrainedStatics<N, K, 0>,
{
    let entry = &mujoco()["models"][file];
    let names: Vec<&str> = entry["coordinates"]
        .as_array()
        .expect("coordinates")
        .iter()
        .map(|c| c.as_str().expect("a name"))
        .collect();
    assert_eq!(
        R::JOINT_NAMES,
        names.as_slice(),
        "{file}: MuJoCo's joint order"
    );
    for (k, l) in entry["limits"]
        .as_array()
        .expect("limits")
        .iter()
        .enumerate()
    {
        let ours = R::JOINT_LIMITS[k];
        let expected = match l.as_array() {
            Some(_) => {
                let v = floats(l);
                (v[0], v[1])
            }
            None => (f64::NEG_INFINITY, f64::INFINITY),
        };
        // MuJoCo stores the range in single steps of f64 too, but converts degrees with its
        // own constant: an ulp or two apart is the same.
        let same = |a: f64, b: f64| a == b || (a - b).abs() <= 4e-16 * a.abs().max(1.0);
        assert!(
            same(ours.lower, expected.0) && same(ours.upper, expected.1),
            "{file}: range of {}: {:?} vs MuJoCo's {expected:?}",
            names[k],
            (ours.lower, ours.upper)
        );
    }
    let mut worst = 0.0f64;
    let mut compare = |what: &str, ours: &[f64], theirs: &[f64]| {
        let e = relative_error(ours, theirs);
        assert!(
            e <= TOLERANCE,
            "{file}: {what}: relative error {e:e}\nours   {ours:?}\ntheirs {theirs:?}"
        );
        worst = worst.max(e);
    };
    let configs = entry["configs"].as_array().expect("configs");
    assert!(configs.len() >= 50, "{file}: 50 configurations");
    // At qpos0 the file draws every constraint satisfied, but for a coupling's offset c0.
    let q0 = SVector::<f64, N>::from_column_slice(&floats(&entry["qpos0"]));
    for (k, name) in R::CONSTRAINT_NAMES.iter().enumerate() {
        let phi = robot.constraints(&q0)[k];
        assert!(
            phi.abs() < 1e-12 || !name.contains('_'),
            "{file}: {name} at qpos0: {phi:e}"
        );
    }
    let mut v0 = None;
    let with_frames = configs.iter().filter(|c| c.get("frames").is_some()).count();
    assert!(
        configs.len() >= 50 && with_frames == configs.len(),
        "{file}: {} configurations, {with_frames} with frames (50 of each expected)",
        configs.len()
    );
    for (i, c) in configs.iter().enumerate() {
        let q = SVector::<f64, N>::from_column_slice(&floats(&c["q"]));
        let v = robot.potential(&q);
        let v0 = *v0.get_or_insert(v);
        let dv = c["dV"].as_f64().expect("dV");
        compare(&format!("config {i}: V − V₀"), &[v - v0], &[dv]);
        let g = robot.gravity_torque(&q);
        compare(&format!("config {i}: g"), g.as_slice(), &floats(&c["g"]));
        if let Some(theirs) = c.get("phi") {
            let (phi, theirs) = (robot.constraints(&q), floats(theirs));
            assert_eq!(theirs.len(), K, "{file}: as many equality rows as MuJoCo");
            for &(ours, mj) in phi_rows {
                let what = format!("config {i}: constraint row {}", R::CONSTRAINT_NAMES[ours]);
                compare(&what, &[phi[ours]], &[theirs[mj]]);
            }
        }
        let Some(frames) = c.get("frames").and_then(Value::as_object) else {
            continue;
        };
        for (name, frame) in frames {
            let f = R::frame(name).unwrap_or_else(|| panic!("{file}: no frame `{name}`"));
            let p = robot.frame_position(f, &q);
            compare(
                &format!("config {i}: position of {name}"),
                p.as_slice(),
                &floats(&frame["p"]),
            );
            let r = robot.frame_rotation(f, &q);
            let rows: Vec<f64> = (0..9).map(|e| r[(e / 3, e % 3)]).collect();
            compare(
                &format!("config {i}: rotation of {name}"),
                &rows,
                &floats(&frame["R"]),
            );
            let j = robot.frame_jacobian(f, &q);
            let rows: Vec<f64> = (0..6 * N).map(|e| j[(e / N, e % N)]).collect();
            compare(
                &format!("config {i}: Jacobian of {name}"),
                &rows,
                &floats(&frame["J"]),
            );
        }
    }
    println!(
        "{file}: {N} coordinates, {} frames, worst relative error against MuJoCo {worst:.1e}",
        R::FRAME_NAMES.len()
    );
}

#[test]
fn reacher() {
    check(&Reacher, "gymnasium/reacher.xml", &[]);
}

#[test]
fn inverted_double_pendulum() {
    check(
        &InvertedDoublePendulum,
        "gymnasium/inverted_double_pendulum.xml",
        &[],
    );
}

#[test]
fn walker2d() {
    check(&Walker2d, "gymnasium/walker2d.xml", &[]);
}

#[test]
fn hopper() {
    check(&Hopper, "gymnasium/hopper.xml", &[]);
}

#[test]
fn acrobot() {
    check(&Acrobot, "dm_control/acrobot.xml", &[]);
}

#[test]
fn cartpole() {
    check(&Cartpole, "dm_control/cartpole.xml", &[]);
}

#[test]
fn finger() {
    check(&Finger, "dm_control/finger.xml", &[]);
}

/// Our own file of accepted oddities (`synthetic/oddities.xml`: every orientation form, Euler
/// sequence `zYx`, degrees, nested defaults and `childclass`, three joints in one body with
/// anchors, geom masses of every shape with `fromto`, `inertiagrouprange`, an included body,
/// and connect, weld and joint equalities), against MuJoCo like the shipped models.
#[test]
fn oddities() {
    // tie_x/y/z and glue_x/y/z are MuJoCo's rows 0-5; gear is its row 9.
    let rows = [(0, 0), (1, 1), (2, 2), (3, 3), (4, 4), (5, 5), (9, 9)];
    check(&Oddities, "synthetic/oddities.xml", &rows);
}

/// Our own file of compiler settings (`synthetic/radians.xml`: radians, the extrinsic
/// sequence `XYZ`, `settotalmass`, `boundmass`, `inertiafromgeom="false"` (a body of geoms
/// only is massless, but for `boundmass`), `autolimits="false"`).
#[test]
fn radians() {
    check(&Radians, "synthetic/radians.xml", &[]);
}
