//! `form = recursive`: `gravity_torque` and the frame functions as loops over tables of
//! constants (`statics_runtime::recursive`), checked like every other generated function:
//! against `statics-reference` and central differences (`common::check_robot`) on robots that
//! exercise every part of the tables — a tree with fixed joints folded in (A1, Baxter, Talos,
//! G1), prismatic joints (Baxter, TIAGo, `mixed_joints.urdf`), mimic joints with a multiplier
//! and an offset (the Panda's fingers, `mixed_joints.urdf`), axes along no coordinate axis and
//! frames with their own rotation (the random 16-joint chain, an attribute robot); then against
//! the same robot's straight-line code, entry by entry, to rounding.

mod common;

use common::rows::none;
use common::{check_robot, random_q, relative_error};
use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::ConstrainedStatics;
use statics_reference::{pose_xyz_rpy, JointType, RefJoint, RefRobot, SplitMix64};

const CONFIGS: usize = 50;

macro_rules! recursive {
    ($($name:ident = $file:literal),* $(,)?) => {
        $(
            #[derive(ConstrainedStatics)]
            #[statics(urdf = $file, form = recursive)]
            struct $name;
        )*
    };
}

recursive! {
    Panda = "tests/robots/corpus/panda.urdf",
    A1 = "tests/robots/corpus/a1.urdf",
    Baxter = "tests/robots/corpus/baxter.urdf",
    Tiago = "tests/robots/corpus/tiago_no_hand.urdf",
    TalosReduced = "tests/robots/corpus/talos_reduced.urdf",
    G1 = "tests/robots/corpus/g1_29dof_rev_1_0.urdf",
    MixedJoints = "tests/robots/mixed_joints.urdf",
    Chain16 = "statics-bench/robots/chain_16.urdf",
}

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/panda.urdf", form = straight)]
struct PandaStraight;

#[derive(ConstrainedStatics)]
#[statics(urdf = "statics-bench/robots/chain_16.urdf", form = straight)]
struct Chain16Straight;

fn reference(file: &str) -> RefRobot {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
    RefRobot::from_urdf(&text).unwrap_or_else(|e| panic!("statics-reference reads {file}: {e}"))
}

fn check<R: ConstrainedStatics<N, 0, 0>, const N: usize>(robot: &R, file: &str, seed: u64) {
    check_robot(robot, &reference(file), CONFIGS, seed, &none);
}

#[test]
fn panda_with_mimic_fingers() {
    check(&Panda, "tests/robots/corpus/panda.urdf", 201);
}

#[test]
fn a1_tree() {
    check(&A1, "tests/robots/corpus/a1.urdf", 202);
}

#[test]
fn baxter_tree_with_prismatic_grippers() {
    check(&Baxter, "tests/robots/corpus/baxter.urdf", 203);
}

#[test]
fn tiago_prismatic_torso() {
    check(&Tiago, "tests/robots/corpus/tiago_no_hand.urdf", 204);
}

#[test]
fn talos_32_joints() {
    check(&TalosReduced, "tests/robots/corpus/talos_reduced.urdf", 205);
}

#[test]
fn g1_29_joints() {
    check(&G1, "tests/robots/corpus/g1_29dof_rev_1_0.urdf", 206);
}

#[test]
fn mixed_joints_with_offset_mimic() {
    check(&MixedJoints, "tests/robots/mixed_joints.urdf", 207);
}

#[test]
fn dense_16_joint_chain() {
    check(&Chain16, "statics-bench/robots/chain_16.urdf", 208);
}

/// An attribute robot: a prismatic joint on a tilted axis, a revolute joint about an axis
/// along no coordinate axis, a fixed joint with a rotation, and a frame with its own `rpy`.
#[derive(ConstrainedStatics)]
#[statics(
    form = recursive,
    gravity = [0.5, -1.0, -9.81],
    link(base),
    link(slider, mass = 1.5, com = [0.1, 0.0, 0.05]),
    link(arm, mass = 2.0, com = [0.3, 0.02, -0.01]),
    link(bracket, mass = 0.4, com = [0.0, 0.05, 0.0]),
    link(forearm, mass = 0.8, com = [0.2, 0.0, 0.0]),
    joint(slide, prismatic, parent = base, child = slider, axis = [0.6, 0.0, 0.8], xyz = [0.0, 0.0, 0.1]),
    joint(shoulder, revolute, parent = slider, child = arm, axis = [0.48, 0.6, 0.64], xyz = [0.1, 0.0, 0.2], rpy = [0.1, 0.2, 0.3]),
    joint(weld, fixed, parent = arm, child = bracket, xyz = [0.5, 0.0, 0.0], rpy = [0.0, 1.5707963267948966, 0.0]),
    joint(elbow, revolute, parent = bracket, child = forearm, axis = -y, xyz = [0.0, 0.1, 0.0]),
    frame(tool, link = forearm, xyz = [0.4, 0.0, 0.05], rpy = [0.3, -0.2, 0.7]),
)]
struct TiltedArm;

#[test]
fn attribute_robot_with_tilted_axes() {
    let joint = |name, kind, parent, child, xyz, rpy, axis: [f64; 3]| {
        RefJoint::new(
            name,
            kind,
            parent,
            child,
            pose_xyz_rpy(xyz, rpy),
            Vector3::from(axis),
        )
    };
    let reference = RefRobot::builder("tilted")
        .gravity([0.5, -1.0, -9.81])
        .link("base", 0.0, [0.0; 3])
        .link("slider", 1.5, [0.1, 0.0, 0.05])
        .link("arm", 2.0, [0.3, 0.02, -0.01])
        .link("bracket", 0.4, [0.0, 0.05, 0.0])
        .link("forearm", 0.8, [0.2, 0.0, 0.0])
        .joint(joint(
            "slide",
            JointType::Prismatic,
            "base",
            "slider",
            [0.0, 0.0, 0.1],
            [0.0; 3],
            [0.6, 0.0, 0.8],
        ))
        .joint(joint(
            "shoulder",
            JointType::Revolute,
            "slider",
            "arm",
            [0.1, 0.0, 0.2],
            [0.1, 0.2, 0.3],
            [0.48, 0.6, 0.64],
        ))
        .joint(joint(
            "weld",
            JointType::Fixed,
            "arm",
            "bracket",
            [0.5, 0.0, 0.0],
            [0.0, std::f64::consts::FRAC_PI_2, 0.0],
            [1.0, 0.0, 0.0],
        ))
        .joint(joint(
            "elbow",
            JointType::Revolute,
            "bracket",
            "forearm",
            [0.0, 0.1, 0.0],
            [0.0; 3],
            [0.0, -1.0, 0.0],
        ))
        .frame("tool", "forearm", [0.4, 0.0, 0.05], [0.3, -0.2, 0.7])
        .build()
        .expect("a valid reference robot");
    check_robot(&TiltedArm, &reference, CONFIGS, 209, &none);
}

/// The loops and the straight-line code compute the same numbers to rounding.
fn same_as_straight<A, B, const N: usize>(a: &A, b: &B, file: &str, seed: u64) -> f64
where
    A: ConstrainedStatics<N, 0, 0>,
    B: ConstrainedStatics<N, 0, 0>,
{
    assert_eq!(A::FRAME_NAMES, B::FRAME_NAMES);
    let reference = reference(file);
    let mut rng = SplitMix64::new(seed);
    let mut worst = 0.0f64;
    for _ in 0..200 {
        let q: SVector<f64, N> = random_q(&reference, &mut rng);
        let mut pairs = vec![(
            a.gravity_torque(&q).as_slice().to_vec(),
            b.gravity_torque(&q).as_slice().to_vec(),
        )];
        for name in A::FRAME_NAMES {
            let (fa, fb) = (
                A::frame(name).expect("a frame"),
                B::frame(name).expect("a frame"),
            );
            pairs.push((
                a.frame_position(fa, &q).as_slice().to_vec(),
                b.frame_position(fb, &q).as_slice().to_vec(),
            ));
            pairs.push((
                a.frame_rotation(fa, &q).as_slice().to_vec(),
                b.frame_rotation(fb, &q).as_slice().to_vec(),
            ));
            pairs.push((
                a.frame_jacobian(fa, &q).as_slice().to_vec(),
                b.frame_jacobian(fb, &q).as_slice().to_vec(),
            ));
        }
        for (x, y) in pairs {
            let e = relative_error(&x, &y);
            assert!(e < 1e-13, "{file}: {e:e}\nrecursive {x:?}\nstraight  {y:?}");
            worst = worst.max(e);
        }
    }
    worst
}

#[test]
fn agrees_with_the_straight_line_code() {
    let panda = same_as_straight(
        &Panda,
        &PandaStraight,
        "tests/robots/corpus/panda.urdf",
        210,
    );
    let chain = same_as_straight(
        &Chain16,
        &Chain16Straight,
        "statics-bench/robots/chain_16.urdf",
        211,
    );
    println!("recursive against straight-line: Panda {panda:.1e}, 16-joint chain {chain:.1e}");
}
