//! The derive's floating-base functions on MJCF files with a free joint (gymnasium's Ant and
//! Humanoid as shipped, and our own `synthetic/floating_legs.xml`) against MuJoCo 3.17
//! (`tests/robots/mjcf/mujoco_floating.json`, written outside CI by `mujoco_floating_oracle.py`,
//! which turns MuJoCo's free-joint rows and columns into our convention): on 50 random base
//! poses and joint configurations each, `g` (6 + n), the potential, the centre of mass and its
//! Jacobian, and every body's and site's world pose and `6 × (6 + n)` Jacobian, 1e-9 relative.

mod common;

use common::relative_error;
use constrained_statics::nalgebra::{Isometry3, Quaternion, SVector, Translation3, UnitQuaternion};
use constrained_statics::{ConstrainedStatics, FloatingBase};
use serde_json::Value;

const TOLERANCE: f64 = 1e-9;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/robots/mjcf/gymnasium/ant.xml")]
struct Ant;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/robots/mjcf/gymnasium/humanoid.xml")]
struct Humanoid;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/robots/mjcf/synthetic/floating_legs.xml")]
struct FloatingLegs;

fn oracle() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/robots/mjcf/mujoco_floating.json"
    );
    let text = std::fs::read_to_string(path).expect("mujoco_floating.json");
    serde_json::from_str(&text).expect("JSON")
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("an array")
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}

/// Row-major entries of a column-major nalgebra matrix.
fn rows<const R: usize, const C: usize>(
    m: &constrained_statics::nalgebra::SMatrix<f64, R, C>,
) -> Vec<f64> {
    m.transpose().as_slice().to_vec()
}

fn compare<R, const N: usize, const V: usize, const K: usize, const W: usize>(
    robot: &R,
    model: &Value,
) -> f64
where
    R: FloatingBase<N, V, K, W>,
{
    let names: Vec<&str> = model["coordinates"]
        .as_array()
        .expect("coordinates")
        .iter()
        .map(|c| c.as_str().expect("a name"))
        .collect();
    assert_eq!(
        R::JOINT_NAMES.to_vec(),
        names,
        "the coordinates, in MuJoCo's order"
    );
    let configs = model["configs"].as_array().expect("configs");
    assert_eq!(configs.len(), 50);
    let mut worst = 0.0f64;
    let mut check = |what: String, ours: &[f64], theirs: &[f64]| {
        let e = relative_error(ours, theirs);
        assert!(
            e <= TOLERANCE,
            "{what}: relative error {e:e}\nours   {ours:?}\ntheirs {theirs:?}"
        );
        worst = worst.max(e);
    };
    for (i, c) in configs.iter().enumerate() {
        let p = floats(&c["base_p"]);
        let xyzw = floats(&c["base_quat"]);
        let rotation =
            UnitQuaternion::from_quaternion(Quaternion::new(xyzw[3], xyzw[0], xyzw[1], xyzw[2]));
        let base = Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), rotation);
        let q = SVector::<f64, N>::from_column_slice(&floats(&c["q"]));
        check(
            format!("{i}: g"),
            robot.floating_gravity_torque(&base, &q).as_slice(),
            &floats(&c["g"]),
        );
        check(
            format!("{i}: V"),
            &[robot.floating_potential(&base, &q)],
            &[c["V"].as_f64().expect("V")],
        );
        check(
            format!("{i}: CoM"),
            robot.floating_center_of_mass(&base, &q).as_slice(),
            &floats(&c["com"]),
        );
        check(
            format!("{i}: CoM Jacobian"),
            &rows(&robot.floating_center_of_mass_jacobian(&base, &q)),
            &floats(&c["com_J"]),
        );
        let frames = c["frames"].as_object().expect("frames");
        for (name, fr) in frames {
            let f = R::frame(name).unwrap_or_else(|| panic!("frame {name}"));
            check(
                format!("{i}: {name} position"),
                robot.floating_frame_position(f, &base, &q).as_slice(),
                &floats(&fr["p"]),
            );
            check(
                format!("{i}: {name} rotation"),
                &rows(&robot.floating_frame_rotation(f, &base, &q)),
                &floats(&fr["R"]),
            );
            check(
                format!("{i}: {name} Jacobian"),
                &rows(&robot.floating_frame_jacobian(f, &base, &q)),
                &floats(&fr["J"]),
            );
        }
    }
    worst
}

#[test]
fn free_joints_agree_with_mujoco() {
    let json = oracle();
    let models = json["models"].as_object().expect("models");
    assert_eq!(models.len(), 3);
    for (file, model) in models {
        let (worst, frames) = match file.as_str() {
            "gymnasium/ant.xml" => (compare(&Ant, model), Ant::FRAME_NAMES.len()),
            "gymnasium/humanoid.xml" => (compare(&Humanoid, model), Humanoid::FRAME_NAMES.len()),
            "synthetic/floating_legs.xml" => (
                compare(&FloatingLegs, model),
                FloatingLegs::FRAME_NAMES.len(),
            ),
            other => panic!("{other} is in mujoco_floating.json but not derived here"),
        };
        println!("{file}: {frames} frames, worst relative error against MuJoCo {worst:.1e}");
    }
}
