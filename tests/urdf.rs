//! Robots read from URDF at compile time (`#[statics(urdf = "...")]`) against the independent
//! reference, which reads the same files with its own parser: potential, gravity torque, every
//! frame's position, rotation and 6×n Jacobian on 500 random configurations each (to 1e-10
//! relative), and every derivative against finite differences (`common::check_robot`).

mod common;

use common::rows::{none, plain, pos, Row};
use common::{assert_close, check_robot, random_q, REFERENCE_TOLERANCE};
use constrained_statics::nalgebra::{Point3, SMatrix, SVector, Vector3};
use constrained_statics::ConstrainedStatics;
use statics_reference::{load_fixture, read_fixture, RefRobot, SplitMix64};

const CONFIGS: usize = 500;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
struct Panda;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda_nomimic.urdf")]
struct PandaNoMimic;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/torso_two_arms.urdf")]
struct TorsoTwoArms;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/mixed_joints.urdf")]
struct MixedJoints;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/hand.urdf")]
struct Hand;

#[test]
fn panda_matches_reference() {
    assert_eq!(Panda::DOF, 8);
    check_robot(&Panda, &load_fixture("panda.urdf"), CONFIGS, 11, &none);
}

#[test]
fn panda_nomimic_matches_reference() {
    assert_eq!(PandaNoMimic::DOF, 8);
    check_robot(
        &PandaNoMimic,
        &load_fixture("panda_nomimic.urdf"),
        CONFIGS,
        12,
        &none,
    );
}

#[test]
fn torso_two_arms_matches_reference() {
    check_robot(
        &TorsoTwoArms,
        &load_fixture("torso_two_arms.urdf"),
        CONFIGS,
        13,
        &none,
    );
}

#[test]
fn mixed_joints_matches_reference() {
    check_robot(
        &MixedJoints,
        &load_fixture("mixed_joints.urdf"),
        CONFIGS,
        14,
        &none,
    );
}

#[test]
fn hand_matches_reference() {
    check_robot(&Hand, &load_fixture("hand.urdf"), CONFIGS, 15, &none);
}

#[test]
fn joint_and_frame_names_follow_the_file() {
    assert_eq!(
        Panda::JOINT_NAMES,
        [
            "panda_joint1",
            "panda_joint2",
            "panda_joint3",
            "panda_joint4",
            "panda_joint5",
            "panda_joint6",
            "panda_joint7",
            "panda_finger_joint1"
        ]
    );
    assert_eq!(
        MixedJoints::JOINT_NAMES,
        ["j_cont", "j_slide", "j_tilt", "j_side", "j_side_slide"]
    );
    // Every link is a frame, in document order; mimic and fixed children included.
    let reference = load_fixture("panda.urdf");
    let links: Vec<&str> = reference.links().iter().map(|l| l.name.as_str()).collect();
    assert_eq!(Panda::FRAME_NAMES.to_vec(), links);
    assert!(Panda::frame("panda_rightfinger").is_some());
    assert!(Panda::frame("panda_hand_tcp").is_some());
}

/// The Panda with its flange (`panda_link8`) held on the plane `z = 0.3`, a wrench site at the
/// tool centre point, and a frame of its own 10 cm beyond the TCP.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
#[statics(frame(probe, link = panda_hand_tcp, xyz = [0.0, 0.0, 0.1], rpy = [0.0, 0.0, 0.5]))]
#[statics(wrench(panda_hand_tcp), constraint(flange_plane = panda_link8.z - 0.3))]
struct PandaOnPlane;

#[test]
fn panda_with_attribute_constraint() {
    let reference = load_fixture("panda.urdf");
    // The shared checks cover the URDF frames, the wrench site and the constraint's
    // derivatives; the declared frame is compared below.
    let mut rng = SplitMix64::new(21);
    for _ in 0..CONFIGS {
        let q: SVector<f64, 8> = random_q(&reference, &mut rng);
        let qs = q.as_slice();
        let flange = reference.frame_pose("panda_link8", qs).expect("flange");
        assert_close(
            "flange_plane",
            PandaOnPlane.constraints(&q).as_slice(),
            &[flange.translation.z - 0.3],
            REFERENCE_TOLERANCE,
        );
        let j = reference.frame_jacobian("panda_link8", qs).expect("flange");
        let row: Vec<f64> = (0..8).map(|c| j[(2, c)]).collect();
        let jphi = PandaOnPlane.constraint_jacobian(&q);
        assert_close("J_φ", jphi.as_slice(), &row, REFERENCE_TOLERANCE);
        let tcp = reference.frame_pose("panda_hand_tcp", qs).expect("tcp");
        let probe = PandaOnPlane::frame("probe").expect("declared frame");
        let expected = tcp.transform_point(&Point3::new(0.0, 0.0, 0.1)).coords;
        let p = PandaOnPlane.frame_position(probe, &q);
        assert_close(
            "probe",
            p.as_slice(),
            expected.as_slice(),
            REFERENCE_TOLERANCE,
        );
    }
    assert_eq!(PandaOnPlane::CONSTRAINT_NAMES, ["flange_plane"]);
    assert_eq!(PandaOnPlane::WRENCH_FRAMES, ["panda_hand_tcp"]);
    // Everything except the declared frame, which the reference does not know.
    // flange_plane = panda_link8.z − 0.3
    let rows =
        |r: &RefRobot, q: &[f64]| -> Vec<Row> { vec![plain(pos(r, q, "panda_link8").z - 0.3)] };
    check_robot(&PandaOnPlaneLinksOnly, &reference, CONFIGS, 22, &rows);
}

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
#[statics(wrench(panda_hand_tcp), constraint(flange_plane = panda_link8.z - 0.3))]
struct PandaOnPlaneLinksOnly;

/// The hand's mass as a run-time parameter (say, to account for a grasped payload).
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand, panda_link7 = m7))]
struct PandaSymbolicMass {
    m_hand: f64,
    m7: f64,
}

/// The Panda fixture with other masses for the hand and link 7.
fn panda_with_masses(m_hand: f64, m7: f64) -> RefRobot {
    let text = read_fixture("panda.urdf");
    assert_eq!(text.matches("<mass value=\"0.73\"/>").count(), 1);
    assert_eq!(text.matches("<mass value=\"7.35522e-01\"/>").count(), 1);
    let text = text
        .replace(
            "<mass value=\"0.73\"/>",
            &format!("<mass value=\"{m_hand:e}\"/>"),
        )
        .replace(
            "<mass value=\"7.35522e-01\"/>",
            &format!("<mass value=\"{m7:e}\"/>"),
        );
    RefRobot::from_urdf(&text).expect("modified fixture")
}

/// Only link 7 symbolic: the hand's constant mass is merged into `panda_link8`, the first
/// constant-mass link of link 7's rigid group.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_link7 = m7))]
struct PandaLink7Mass {
    m7: f64,
}

#[test]
fn panda_symbolic_link_mass_with_merged_hand() {
    for (k, m7) in [0.735522, 2.0].into_iter().enumerate() {
        let robot = PandaLink7Mass { m7 };
        check_robot(
            &robot,
            &panda_with_masses(0.73, m7),
            200,
            35 + k as u64,
            &none,
        );
    }
}

#[test]
fn panda_symbolic_masses() {
    for (k, (m_hand, m7)) in [(0.73, 0.735522), (2.5, 0.735522), (0.0, 1.2), (4.0, 0.0)]
        .into_iter()
        .enumerate()
    {
        let robot = PandaSymbolicMass { m_hand, m7 };
        check_robot(
            &robot,
            &panda_with_masses(m_hand, m7),
            200,
            30 + k as u64,
            &none,
        );
    }
    // Same numbers as the constant-mass derive at the file's masses.
    let robot = PandaSymbolicMass {
        m_hand: 0.73,
        m7: 0.735522,
    };
    let mut rng = SplitMix64::new(39);
    let reference = load_fixture("panda.urdf");
    for _ in 0..100 {
        let q: SVector<f64, 8> = random_q(&reference, &mut rng);
        assert_close(
            "gravity_torque",
            robot.gravity_torque(&q).as_slice(),
            Panda.gravity_torque(&q).as_slice(),
            1e-12,
        );
    }
}

/// Gravity overridden on top of the file (here: the robot mounted on a wall).
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/torso_two_arms.urdf", gravity = [0.0, -9.81, 0.0])]
struct TorsoOnWall;

#[test]
fn gravity_override() {
    let mut reference = load_fixture("torso_two_arms.urdf");
    reference.set_gravity(Vector3::new(0.0, -9.81, 0.0));
    check_robot(&TorsoOnWall, &reference, CONFIGS, 40, &none);
}

/// The mimic joint of `mixed_joints.urdf` as a coordinate of its own, tied by a constraint row.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/mixed_joints.urdf", urdf_mimic = constraint)]
struct MixedJointsCoupled;

#[test]
fn mimic_as_constraint() {
    assert_eq!(
        MixedJointsCoupled::JOINT_NAMES,
        [
            "j_cont",
            "j_slide",
            "j_tilt",
            "j_follow",
            "j_side",
            "j_side_slide"
        ]
    );
    assert_eq!(MixedJointsCoupled::CONSTRAINT_NAMES, ["j_follow_mimic"]);
    let reference = load_fixture("mixed_joints.urdf");
    // q_full = T q + b, with j_follow = −0.5 j_tilt + 0.1.
    let mut t = SMatrix::<f64, 6, 5>::zeros();
    for (full, r) in [(0, 0), (1, 1), (2, 2), (4, 3), (5, 4)] {
        t[(full, r)] = 1.0;
    }
    t[(3, 2)] = -0.5;
    let b = SVector::<f64, 6>::from([0.0, 0.0, 0.0, 0.1, 0.0, 0.0]);
    let robot = MixedJointsCoupled;
    let mut rng = SplitMix64::new(50);
    for _ in 0..CONFIGS {
        let q: SVector<f64, 5> = random_q(&reference, &mut rng);
        let qs = q.as_slice();
        let qf = t * q + b;
        assert_close("φ", robot.constraints(&qf).as_slice(), &[0.0], 1e-14);
        assert_close(
            "J_φ",
            robot.constraint_jacobian(&qf).as_slice(),
            &[0.0, 0.0, 0.5, 1.0, 0.0, 0.0],
            0.0,
        );
        assert_close(
            "potential",
            &[robot.potential(&qf)],
            &[reference.potential(qs)],
            REFERENCE_TOLERANCE,
        );
        let g = t.transpose() * robot.gravity_torque(&qf);
        assert_close(
            "Tᵀ g",
            g.as_slice(),
            reference.gravity_torque(qs).as_slice(),
            REFERENCE_TOLERANCE,
        );
        for name in MixedJointsCoupled::FRAME_NAMES {
            let f = MixedJointsCoupled::frame(name).expect("frame");
            let pose = reference.frame_pose(name, qs).expect("reference frame");
            assert_close(
                name,
                robot.frame_position(f, &qf).as_slice(),
                pose.translation.vector.as_slice(),
                REFERENCE_TOLERANCE,
            );
            let j = robot.frame_jacobian(f, &qf) * t;
            let jref = reference
                .frame_jacobian(name, qs)
                .expect("reference Jacobian");
            let jref: Vec<f64> = jref.iter().copied().collect();
            assert_close(name, j.as_slice(), &jref, REFERENCE_TOLERANCE);
        }
    }
}
