//! Every generated function of four robots (planar 2R, planar 3R, a spatial arm with a
//! prismatic joint, a branched tree) against the independent numeric reference and against
//! finite differences, on 200 random configurations each.

mod common;

use common::check_robot;
use common::rows::{plain, pos, Row};
use constrained_statics::nalgebra::{Isometry3, Vector3};
use constrained_statics::ConstrainedStatics;
use statics_reference::{pose_xyz_rpy, JointType, RefJoint, RefRobot};

const CONFIGS: usize = 200;

fn joint(
    name: &str,
    t: JointType,
    parent: &str,
    child: &str,
    origin: Isometry3<f64>,
    axis: [f64; 3],
) -> RefJoint {
    RefJoint::new(name, t, parent, child, origin, Vector3::from(axis))
}

#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(constraint(wall = ee.x - x0))]
struct Planar2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

/// The 2R arm and its reference twin.
fn planar_2r_and_reference() -> (Planar2R, RefRobot) {
    let arm = Planar2R {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0: 0.4,
    };
    let reference = RefRobot::builder("planar_2r")
        .link("base", 0.0, [0.0; 3])
        .link("upper", 2.0, [0.5, 0.0, 0.0])
        .link("fore", 1.0, [0.35, 0.0, 0.0])
        .joint(joint(
            "q1",
            JointType::Revolute,
            "base",
            "upper",
            Isometry3::identity(),
            [0.0, 0.0, 1.0],
        ))
        .joint(joint(
            "q2",
            JointType::Revolute,
            "upper",
            "fore",
            pose_xyz_rpy([1.0, 0.0, 0.0], [0.0; 3]),
            [0.0, 0.0, 1.0],
        ))
        .frame("ee", "fore", [0.7, 0.0, 0.0], [0.0; 3])
        .gravity([0.0, -9.81, 0.0])
        .build()
        .expect("reference robot");
    (arm, reference)
}

#[test]
fn planar_2r() {
    let (arm, reference) = planar_2r_and_reference();
    // wall = ee.x − x0
    let rows = |r: &RefRobot, q: &[f64]| -> Vec<Row> { vec![plain(pos(r, q, "ee").x - 0.4)] };
    check_robot(&arm, &reference, CONFIGS, 1, &rows);
}

/// The shared check compares φ with the expected rows: a wall 1 cm off is found.
#[test]
#[should_panic(expected = "constraints vs the kinds' formulas")]
fn constraint_rows_are_checked() {
    let (arm, reference) = planar_2r_and_reference();
    let rows = |r: &RefRobot, q: &[f64]| -> Vec<Row> { vec![plain(pos(r, q, "ee").x - 0.41)] };
    check_robot(&arm, &reference, CONFIGS, 1, &rows);
}

/// A planar 3R arm in the x–z plane (axes along y), with off-axis centres of mass and a
/// rotated last joint.
#[derive(ConstrainedStatics)]
#[statics(link(base), link(a, mass = 3.0, com = [0.2, 0.01, 0.0]), link(b, mass = 2.0, com = [0.15, 0.0, -0.02]))]
#[statics(link(c, mass = m3, com = [l3 / 2.0, 0.0, 0.0]))]
#[statics(joint(j1, revolute, parent = base, child = a, axis = y, xyz = [0.0, 0.0, 0.3]))]
#[statics(joint(j2, revolute, parent = a, child = b, axis = y, xyz = [0.4, 0.0, 0.0]))]
#[statics(joint(j3, revolute, parent = b, child = c, axis = -y, xyz = [0.3, 0.0, 0.0], rpy = [0.0, 0.3, 0.0]))]
#[statics(frame(tip, link = c, xyz = [l3, 0.0, 0.0]), wrench(tip))]
#[statics(constraint(height = tip.z - h, reach = powi(tip.x, 2) + tip.y * tip.y - r * r))]
struct Planar3R {
    l3: f64,
    m3: f64,
    h: f64,
    r: f64,
}

#[test]
fn planar_3r() {
    let arm = Planar3R {
        l3: 0.25,
        m3: 1.2,
        h: 0.2,
        r: 0.5,
    };
    let reference = RefRobot::builder("planar_3r")
        .link("base", 0.0, [0.0; 3])
        .link("a", 3.0, [0.2, 0.01, 0.0])
        .link("b", 2.0, [0.15, 0.0, -0.02])
        .link("c", 1.2, [0.125, 0.0, 0.0])
        .joint(joint(
            "j1",
            JointType::Revolute,
            "base",
            "a",
            pose_xyz_rpy([0.0, 0.0, 0.3], [0.0; 3]),
            [0.0, 1.0, 0.0],
        ))
        .joint(joint(
            "j2",
            JointType::Revolute,
            "a",
            "b",
            pose_xyz_rpy([0.4, 0.0, 0.0], [0.0; 3]),
            [0.0, 1.0, 0.0],
        ))
        .joint(joint(
            "j3",
            JointType::Revolute,
            "b",
            "c",
            pose_xyz_rpy([0.3, 0.0, 0.0], [0.0, 0.3, 0.0]),
            [0.0, -1.0, 0.0],
        ))
        .frame("tip", "c", [0.25, 0.0, 0.0], [0.0; 3])
        .build()
        .expect("reference robot");
    // height = tip.z − h, reach = tip.x² + tip.y² − r²
    let rows = |r: &RefRobot, q: &[f64]| -> Vec<Row> {
        let tip = pos(r, q, "tip");
        vec![
            plain(tip.z - 0.2),
            plain(tip.x * tip.x + tip.y * tip.y - 0.25),
        ]
    };
    check_robot(&arm, &reference, CONFIGS, 2, &rows);
}

/// A spatial 3-DOF arm: base yaw, shoulder pitch on a tilted mount, and a prismatic forearm,
/// with a rotated tool frame.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, 0.0, -g])]
#[statics(link(base), link(turret, mass = 4.0, com = [0.0, 0.0, 0.1]), link(arm, mass = 2.5, com = [0.2, 0.0, 0.0]))]
#[statics(link(slider, mass = ms, com = [0.05, 0.02, 0.0]))]
#[statics(joint(yaw, revolute, parent = base, child = turret, axis = z, xyz = [0.0, 0.0, h]))]
#[statics(joint(pitch, revolute, parent = turret, child = arm, axis = y, xyz = [0.1, 0.0, 0.2], rpy = [0.2, 0.0, 0.0]))]
#[statics(joint(extend, prismatic, parent = arm, child = slider, axis = x, xyz = [0.3, 0.0, 0.0], rpy = [0.0, 0.0, 0.4]))]
#[statics(frame(tool, link = slider, xyz = [0.1, 0.0, 0.05], rpy = [0.1, 0.2, 0.3]), wrench(tool, arm))]
#[statics(constraint(table = tool.z - 0.1, coupling = pitch - 0.5 * yaw + extend * extend))]
struct SpatialArm {
    h: f64,
    ms: f64,
    g: f64,
}

#[test]
fn spatial_arm_with_prismatic_joint() {
    let arm = SpatialArm {
        h: 0.5,
        ms: 1.5,
        g: 9.81,
    };
    let reference = RefRobot::builder("spatial")
        .link("base", 0.0, [0.0; 3])
        .link("turret", 4.0, [0.0, 0.0, 0.1])
        .link("arm", 2.5, [0.2, 0.0, 0.0])
        .link("slider", 1.5, [0.05, 0.02, 0.0])
        .joint(joint(
            "yaw",
            JointType::Revolute,
            "base",
            "turret",
            pose_xyz_rpy([0.0, 0.0, 0.5], [0.0; 3]),
            [0.0, 0.0, 1.0],
        ))
        .joint(joint(
            "pitch",
            JointType::Revolute,
            "turret",
            "arm",
            pose_xyz_rpy([0.1, 0.0, 0.2], [0.2, 0.0, 0.0]),
            [0.0, 1.0, 0.0],
        ))
        .joint(joint(
            "extend",
            JointType::Prismatic,
            "arm",
            "slider",
            pose_xyz_rpy([0.3, 0.0, 0.0], [0.0, 0.0, 0.4]),
            [1.0, 0.0, 0.0],
        ))
        .frame("tool", "slider", [0.1, 0.0, 0.05], [0.1, 0.2, 0.3])
        .build()
        .expect("reference robot");
    // table = tool.z − 0.1, coupling = pitch − 0.5 yaw + extend² (q = [yaw, pitch, extend])
    let rows = |r: &RefRobot, q: &[f64]| -> Vec<Row> {
        vec![
            plain(pos(r, q, "tool").z - 0.1),
            plain(q[1] - 0.5 * q[0] + q[2] * q[2]),
        ]
    };
    check_robot(&arm, &reference, CONFIGS, 3, &rows);
}

/// A branched tree: a torso with a waist and two arms, one ending in a massive tool on a fixed
/// joint rotated by a quarter turn (written as URDF files write it).
#[derive(ConstrainedStatics)]
#[statics(link(ground), link(torso, mass = 10.0, com = [0.0, 0.0, 0.3]))]
#[statics(link(left_arm, mass = 2.0, com = [0.15, 0.0, 0.0]), link(left_fore, mass = 1.0, com = [0.1, 0.01, 0.0]))]
#[statics(link(right_arm, mass = 2.0, com = [0.15, 0.0, 0.0]), link(right_tool, mass = mt, com = [0.0, 0.0, 0.05]))]
#[statics(joint(waist, revolute, parent = ground, child = torso, axis = z, xyz = [0.0, 0.0, 0.8]))]
#[statics(joint(left_shoulder, revolute, parent = torso, child = left_arm, axis = x, xyz = [0.0, 0.2, 0.5], rpy = [0.1, 0.0, 0.0]))]
#[statics(joint(left_elbow, revolute, parent = left_arm, child = left_fore, axis = [0.0, 1.0, 1.0], xyz = [0.3, 0.0, 0.0]))]
#[statics(joint(right_shoulder, revolute, parent = torso, child = right_arm, axis = -y, xyz = [0.0, -0.2, 0.5]))]
#[statics(joint(right_wrist, fixed, parent = right_arm, child = right_tool, xyz = [0.25, 0.0, 0.0], rpy = [0.0, 1.5707963267948966, 0.0]))]
#[statics(frame(left_tip, link = left_fore, xyz = [0.2, 0.0, 0.0]), frame(right_tip, link = right_tool, xyz = [0.0, 0.0, 0.1]))]
#[statics(wrench(left_tip, right_tip))]
#[statics(constraint(level = left_tip.z - right_tip.z))]
struct Torso {
    mt: f64,
}

#[test]
fn branched_tree_with_fixed_joint() {
    let torso = Torso { mt: 0.8 };
    let reference = RefRobot::builder("torso")
        .link("ground", 0.0, [0.0; 3])
        .link("torso", 10.0, [0.0, 0.0, 0.3])
        .link("left_arm", 2.0, [0.15, 0.0, 0.0])
        .link("left_fore", 1.0, [0.1, 0.01, 0.0])
        .link("right_arm", 2.0, [0.15, 0.0, 0.0])
        .link("right_tool", 0.8, [0.0, 0.0, 0.05])
        .joint(joint(
            "waist",
            JointType::Revolute,
            "ground",
            "torso",
            pose_xyz_rpy([0.0, 0.0, 0.8], [0.0; 3]),
            [0.0, 0.0, 1.0],
        ))
        .joint(joint(
            "left_shoulder",
            JointType::Revolute,
            "torso",
            "left_arm",
            pose_xyz_rpy([0.0, 0.2, 0.5], [0.1, 0.0, 0.0]),
            [1.0, 0.0, 0.0],
        ))
        .joint(joint(
            "left_elbow",
            JointType::Revolute,
            "left_arm",
            "left_fore",
            pose_xyz_rpy([0.3, 0.0, 0.0], [0.0; 3]),
            [0.0, 1.0, 1.0],
        ))
        .joint(joint(
            "right_shoulder",
            JointType::Revolute,
            "torso",
            "right_arm",
            pose_xyz_rpy([0.0, -0.2, 0.5], [0.0; 3]),
            [0.0, -1.0, 0.0],
        ))
        .joint(joint(
            "right_wrist",
            JointType::Fixed,
            "right_arm",
            "right_tool",
            pose_xyz_rpy([0.25, 0.0, 0.0], [0.0, std::f64::consts::FRAC_PI_2, 0.0]),
            [1.0, 0.0, 0.0],
        ))
        .frame("left_tip", "left_fore", [0.2, 0.0, 0.0], [0.0; 3])
        .frame("right_tip", "right_tool", [0.0, 0.0, 0.1], [0.0; 3])
        .build()
        .expect("reference robot");
    // level = left_tip.z − right_tip.z
    let rows = |r: &RefRobot, q: &[f64]| -> Vec<Row> {
        vec![plain(pos(r, q, "left_tip").z - pos(r, q, "right_tip").z)]
    };
    check_robot(&torso, &reference, CONFIGS, 4, &rows);
}

/// The Jacobian's linear rows are checked against their own scale: a 1e-9 relative error in
/// millimetre-sized linear rows passes the whole-matrix comparison but not the block one.
#[test]
fn jacobian_blocks_catch_errors_in_small_linear_rows() {
    use constrained_statics::nalgebra::{DMatrix, SMatrix};
    let reference = DMatrix::from_fn(6, 2, |r, c| {
        if r < 3 {
            1e-3 * (1.0 + (r + c) as f64)
        } else {
            1.0
        }
    });
    let mut ours = SMatrix::<f64, 6, 2>::from_fn(|r, c| reference[(r, c)]);
    common::assert_jacobian_blocks("exact", &ours, &reference);
    ours[(1, 0)] += 2e-12;
    common::assert_close(
        "whole",
        ours.as_slice(),
        reference.as_slice(),
        common::REFERENCE_TOLERANCE,
    );
    let caught =
        std::panic::catch_unwind(|| common::assert_jacobian_blocks("perturbed", &ours, &reference));
    assert!(caught.is_err(), "the linear block's error is found");
}

/// A frame on the base has a zero Jacobian: rounding noise of 1e-17 on one side passes (the
/// absolute floor), a real error of 1e-12 does not.
#[test]
fn jacobian_blocks_of_a_fixed_frame_have_an_absolute_floor() {
    use constrained_statics::nalgebra::{DMatrix, SMatrix};
    let reference = DMatrix::<f64>::zeros(6, 2);
    let mut ours = SMatrix::<f64, 6, 2>::zeros();
    ours[(0, 1)] = 1e-17;
    common::assert_jacobian_blocks("noise", &ours, &reference);
    ours[(4, 0)] = 1e-12;
    let caught =
        std::panic::catch_unwind(|| common::assert_jacobian_blocks("error", &ours, &reference));
    assert!(caught.is_err(), "an error above the floor is found");
}
