//! Real robot descriptions, used byte-for-byte as their authors ship them
//! (`tests/robots/corpus/`, sources and licences in `SOURCES.md` there), derived at compile
//! time and checked against two independent oracles:
//!
//! - `statics-reference` (this workspace's recursive implementation with its own URDF reader),
//!   live: potential, gravity torque, every frame's position, rotation and Jacobian on 50
//!   random configurations each, and every derivative against finite differences
//!   (`common::check_robot`);
//! - Pinocchio 4.1 (`pinocchio.json`, written by `pinocchio_oracle.py` outside CI): `V(q) −
//!   V(q₀)` and `g(q)` on 50 configurations, every frame's pose and Jacobian on the first 10,
//!   and the joint limits (`JOINT_LIMITS`, exactly).
//!
//! Relative tolerance 1e-9 for Pinocchio (the reference's is 1e-10). With `--nocapture` the
//! test prints the worst relative error of each robot against Pinocchio.

mod common;

use common::pinocchio::{corpus_file, floats, pinocchio};
use common::{check_robot, relative_error};
use constrained_statics::nalgebra::SVector;
use constrained_statics::ConstrainedStatics;
use serde_json::Value;
use statics_reference::RefRobot;

const REFERENCE_CONFIGS: usize = 50;
const PINOCCHIO_TOLERANCE: f64 = 1e-9;

macro_rules! corpus {
    ($($name:ident = $file:literal),* $(,)?) => {
        $(
            #[derive(ConstrainedStatics)]
            #[statics(urdf = $file)]
            struct $name;
        )*
    };
}

corpus! {
    Ur5 = "tests/robots/corpus/ur5_robot.urdf",
    Panda = "tests/robots/corpus/panda.urdf",
    Kinova = "tests/robots/corpus/kinova.urdf",
    Xarm7 = "tests/robots/corpus/xarm7.urdf",
    Z1 = "tests/robots/corpus/z1.urdf",
    So101 = "tests/robots/corpus/so101.urdf",
    AllegroRightHand = "tests/robots/corpus/allegro_right_hand.urdf",
    Baxter = "tests/robots/corpus/baxter.urdf",
    A1 = "tests/robots/corpus/a1.urdf",
    Solo12 = "tests/robots/corpus/solo12.urdf",
    TalosLeftArm = "tests/robots/corpus/talos_left_arm.urdf",
    DoublePendulum = "tests/robots/corpus/double_pendulum_continuous.urdf",
    TwoDofs = "tests/robots/corpus/TwoDofs.urdf",
    TiagoNoHand = "tests/robots/corpus/tiago_no_hand.urdf",
    Bolt = "tests/robots/corpus/bolt.urdf",
    G1 = "tests/robots/corpus/g1_29dof_rev_1_0.urdf",
    TalosReduced = "tests/robots/corpus/talos_reduced.urdf",
}

/// The robot against Pinocchio's values of `file`; returns the worst relative error.
fn against_pinocchio<R, const N: usize>(robot: &R, file: &str) -> f64
where
    R: ConstrainedStatics<N, 0, 0>,
{
    let entry = &pinocchio()["robots"][file];
    let names: Vec<&str> = entry["coordinates"]
        .as_array()
        .expect("coordinates")
        .iter()
        .map(|c| c.as_str().expect("a name"))
        .collect();
    // Pinocchio's coordinate k is our coordinate order[k].
    let order: Vec<usize> = names
        .iter()
        .map(|n| {
            R::JOINT_NAMES
                .iter()
                .position(|j| j == n)
                .unwrap_or_else(|| panic!("{file}: Pinocchio's coordinate `{n}` is not ours"))
        })
        .collect();
    assert_eq!(order.len(), N, "{file}: the same coordinates");
    // Limits as Pinocchio reads them (a continuous joint has no range there; ours is ±∞).
    // urdfdom's number parsing is not always correctly rounded: an ulp apart is the same.
    let same = |a: f64, b: f64| a == b || (a - b).abs() <= 1e-15 * a.abs().max(1.0);
    for (k, l) in entry["limits"]
        .as_array()
        .expect("limits")
        .iter()
        .enumerate()
    {
        let ours = R::JOINT_LIMITS[order[k]];
        let theirs: Vec<Option<f64>> = l
            .as_array()
            .expect("4 limits")
            .iter()
            .map(Value::as_f64)
            .collect();
        let expected = [
            theirs[0].unwrap_or(f64::NEG_INFINITY),
            theirs[1].unwrap_or(f64::INFINITY),
            theirs[2].unwrap_or(f64::NAN),
            theirs[3].unwrap_or(f64::NAN),
        ];
        let got = [ours.lower, ours.upper, ours.effort, ours.velocity];
        for ((what, a), b) in ["lower", "upper", "effort", "velocity"]
            .iter()
            .zip(got)
            .zip(expected)
        {
            assert!(
                same(a, b),
                "{file}: {what} limit of {}: {a} vs Pinocchio's {b}",
                names[k]
            );
        }
    }
    let mut worst = 0.0f64;
    let mut check = |what: &str, ours: &[f64], theirs: &[f64]| {
        let e = relative_error(ours, theirs);
        assert!(
            e <= PINOCCHIO_TOLERANCE,
            "{file}: {what}: relative error {e:e}\nours   {ours:?}\ntheirs {theirs:?}"
        );
        worst = worst.max(e);
    };
    let configs = entry["configs"].as_array().expect("configs");
    assert!(configs.len() >= 50, "{file}: 50 configurations");
    let mut v0 = None;
    for (i, c) in configs.iter().enumerate() {
        let values = floats(&c["q"]);
        let mut q = SVector::<f64, N>::zeros();
        for (k, &o) in order.iter().enumerate() {
            q[o] = values[k];
        }
        let v = robot.potential(&q);
        let v0 = *v0.get_or_insert(v);
        check(
            &format!("config {i}: V − V₀"),
            &[v - v0],
            &[c["dV"].as_f64().expect("dV")],
        );
        let g = robot.gravity_torque(&q);
        let g_ours: Vec<f64> = order.iter().map(|&o| g[o]).collect();
        check(&format!("config {i}: g"), &g_ours, &floats(&c["g"]));
        for (name, frame) in c["frames"].as_object().expect("frames") {
            let f = R::frame(name).unwrap_or_else(|| panic!("{file}: no frame `{name}`"));
            let p = robot.frame_position(f, &q);
            check(
                &format!("config {i}: position of {name}"),
                p.as_slice(),
                &floats(&frame["p"]),
            );
            let r = robot.frame_rotation(f, &q);
            let r_rows: Vec<f64> = (0..9).map(|e| r[(e / 3, e % 3)]).collect();
            check(
                &format!("config {i}: rotation of {name}"),
                &r_rows,
                &floats(&frame["R"]),
            );
            let j = robot.frame_jacobian(f, &q);
            let j_rows: Vec<f64> = (0..6)
                .flat_map(|row| order.iter().map(move |&o| (row, o)))
                .map(|(row, o)| j[(row, o)])
                .collect();
            check(
                &format!("config {i}: Jacobian of {name}"),
                &j_rows,
                &floats(&frame["J"]),
            );
        }
    }
    worst
}

fn check<R, const N: usize>(robot: &R, file: &str, seed: u64)
where
    R: ConstrainedStatics<N, 0, 0>,
{
    let reference = RefRobot::from_urdf(&corpus_file(file))
        .unwrap_or_else(|e| panic!("statics-reference reads {file}: {e}"));
    check_robot(
        robot,
        &reference,
        REFERENCE_CONFIGS,
        seed,
        &common::rows::none,
    );
    let worst = against_pinocchio(robot, file);
    println!(
        "{file}: {N} coordinates, {} frames, worst relative error against Pinocchio {worst:.1e}",
        R::FRAME_NAMES.len()
    );
}

#[test]
fn ur5() {
    check(&Ur5, "ur5_robot.urdf", 101);
}

#[test]
fn panda() {
    check(&Panda, "panda.urdf", 102);
}

#[test]
fn kinova() {
    check(&Kinova, "kinova.urdf", 103);
}

#[test]
fn xarm7() {
    check(&Xarm7, "xarm7.urdf", 104);
}

#[test]
fn z1() {
    check(&Z1, "z1.urdf", 105);
}

#[test]
fn so101() {
    check(&So101, "so101.urdf", 106);
}

#[test]
fn allegro_right_hand() {
    check(&AllegroRightHand, "allegro_right_hand.urdf", 107);
}

#[test]
fn baxter() {
    check(&Baxter, "baxter.urdf", 108);
}

#[test]
fn a1() {
    check(&A1, "a1.urdf", 109);
}

#[test]
fn solo12() {
    check(&Solo12, "solo12.urdf", 110);
}

#[test]
fn talos_left_arm() {
    check(&TalosLeftArm, "talos_left_arm.urdf", 111);
}

#[test]
fn double_pendulum_continuous() {
    check(&DoublePendulum, "double_pendulum_continuous.urdf", 112);
}

#[test]
fn two_dofs() {
    check(&TwoDofs, "TwoDofs.urdf", 113);
}

#[test]
fn tiago_no_hand() {
    check(&TiagoNoHand, "tiago_no_hand.urdf", 114);
}

#[test]
fn bolt() {
    check(&Bolt, "bolt.urdf", 115);
}

#[test]
fn g1_29dof() {
    check(&G1, "g1_29dof_rev_1_0.urdf", 116);
}

#[test]
fn talos_reduced() {
    check(&TalosReduced, "talos_reduced.urdf", 117);
}
