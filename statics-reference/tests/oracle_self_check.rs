//! Self-checks of the oracle: its analytic gravity torque and Jacobians against central
//! differences of its own forward kinematics and potential, on every fixture robot and
//! many random configurations.

use nalgebra::{DMatrix, Matrix3, Vector3};
use statics_reference::{load_fixture, RefRobot, SplitMix64};

const FIXTURES: [&str; 5] = [
    "panda.urdf",
    "panda_nomimic.urdf",
    "torso_two_arms.urdf",
    "mixed_joints.urdf",
    "hand.urdf",
];
const CONFIGURATIONS: usize = 40;
const H: f64 = 1e-6;

fn shifted(q: &[f64], k: usize, delta: f64) -> Vec<f64> {
    let mut q = q.to_vec();
    q[k] += delta;
    q
}

/// Axial vector of the (nearly) skew-symmetric matrix `m`.
fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        0.5 * (m[(2, 1)] - m[(1, 2)]),
        0.5 * (m[(0, 2)] - m[(2, 0)]),
        0.5 * (m[(1, 0)] - m[(0, 1)]),
    )
}

/// All names `frame_jacobian` accepts: every link and extra frame.
fn frame_names(robot: &RefRobot) -> Vec<String> {
    let links = robot.links().iter().map(|l| l.name.clone());
    links
        .chain(robot.frames().iter().map(|f| f.name.clone()))
        .collect()
}

fn check_potential_gradient(robot: &RefRobot, q: &[f64], label: &str) {
    let tau = robot.gravity_torque(q);
    for k in 0..robot.dof() {
        let fd =
            (robot.potential(&shifted(q, k, H)) - robot.potential(&shifted(q, k, -H))) / (2.0 * H);
        assert!(
            (fd - tau[k]).abs() < 1e-6 * (1.0 + tau[k].abs()),
            "{label}: dV/dq[{k}] = {fd}, gravity_torque = {}",
            tau[k]
        );
    }
}

fn check_jacobian(robot: &RefRobot, name: &str, q: &[f64], label: &str) {
    let jacobian = robot.frame_jacobian(name, q).unwrap();
    let rotation = robot
        .frame_pose(name, q)
        .unwrap()
        .rotation
        .to_rotation_matrix();
    for k in 0..robot.dof() {
        let plus = robot.frame_pose(name, &shifted(q, k, H)).unwrap();
        let minus = robot.frame_pose(name, &shifted(q, k, -H)).unwrap();
        let linear = (plus.translation.vector - minus.translation.vector) / (2.0 * H);
        let dr = (plus.rotation.to_rotation_matrix().matrix()
            - minus.rotation.to_rotation_matrix().matrix())
            / (2.0 * H);
        let angular = vee(&(dr * rotation.matrix().transpose()));
        let analytic_linear = jacobian.fixed_view::<3, 1>(0, k).into_owned();
        let analytic_angular = jacobian.fixed_view::<3, 1>(3, k).into_owned();
        assert!(
            (linear - analytic_linear).amax() < 1e-7,
            "{label}: frame {name}, column {k}: linear {analytic_linear} vs fd {linear}"
        );
        assert!(
            (angular - analytic_angular).amax() < 1e-7,
            "{label}: frame {name}, column {k}: angular {analytic_angular} vs fd {angular}"
        );
    }
}

#[test]
fn gravity_torque_is_the_gradient_of_the_potential_on_all_fixtures() {
    for file in FIXTURES {
        let robot = load_fixture(file);
        let mut rng = SplitMix64::new(7);
        for i in 0..CONFIGURATIONS {
            let q = robot.random_configuration(&mut rng);
            check_potential_gradient(&robot, &q, &format!("{file} #{i}"));
        }
    }
}

#[test]
fn frame_jacobians_match_finite_differences_on_all_fixtures() {
    for file in FIXTURES {
        let robot = load_fixture(file);
        let mut rng = SplitMix64::new(11);
        for i in 0..CONFIGURATIONS {
            let q = robot.random_configuration(&mut rng);
            for name in frame_names(&robot) {
                check_jacobian(&robot, &name, &q, &format!("{file} #{i}"));
            }
        }
    }
}

#[test]
fn gravity_stiffness_is_symmetric() {
    // ∂τ/∂q is the Hessian of the potential, hence symmetric.
    for file in FIXTURES {
        let robot = load_fixture(file);
        let mut rng = SplitMix64::new(13);
        for _ in 0..10 {
            let q = robot.random_configuration(&mut rng);
            let k: DMatrix<f64> = robot.gravity_stiffness_fd(&q);
            let asymmetry = (&k - k.transpose()).amax();
            assert!(asymmetry < 1e-5 * (1.0 + k.amax()), "{file}: {asymmetry}");
        }
    }
}

#[test]
fn fixture_coordinate_orders() {
    let expect = |file: &str, names: &[&str]| {
        assert_eq!(load_fixture(file).coordinate_names(), names, "{file}");
    };
    let panda = [
        "panda_joint1",
        "panda_joint2",
        "panda_joint3",
        "panda_joint4",
        "panda_joint5",
        "panda_joint6",
        "panda_joint7",
        "panda_finger_joint1",
    ];
    expect("panda.urdf", &panda);
    expect("panda_nomimic.urdf", &panda);
    expect(
        "torso_two_arms.urdf",
        &[
            "waist_joint",
            "left_shoulder_yaw",
            "left_shoulder_pitch",
            "left_elbow",
            "right_shoulder_roll",
            "right_shoulder_pitch",
            "right_elbow",
        ],
    );
    expect(
        "mixed_joints.urdf",
        &["j_cont", "j_slide", "j_tilt", "j_side", "j_side_slide"],
    );
    expect(
        "hand.urdf",
        &[
            "thumb_abduct",
            "thumb_flex",
            "index_abduct",
            "index_flex",
            "middle_abduct",
            "middle_flex",
        ],
    );
}

#[test]
fn panda_zero_pose_matches_published_kinematics() {
    let robot = load_fixture("panda.urdf");
    let q = vec![0.0; robot.dof()];
    // Flange (link8) at (0.088, 0, 0.926) pointing down; TCP 0.1034 further down.
    let flange = robot.frame_pose("panda_link8", &q).unwrap();
    assert!((flange.translation.vector - Vector3::new(0.088, 0.0, 0.926)).amax() < 1e-12);
    let down = flange.rotation * Vector3::z();
    assert!((down - Vector3::new(0.0, 0.0, -1.0)).amax() < 1e-12);
    let tcp = robot.frame_pose("panda_hand_tcp", &q).unwrap();
    assert!((tcp.translation.vector - Vector3::new(0.088, 0.0, 0.8226)).amax() < 1e-12);
}

#[test]
fn panda_mimic_finger_moves_opposite() {
    let robot = load_fixture("panda.urdf");
    let mut q = vec![0.0; robot.dof()];
    q[7] = 0.03;
    let left = robot.frame_pose("panda_leftfinger", &q).unwrap();
    let right = robot.frame_pose("panda_rightfinger", &q).unwrap();
    let gap = (left.translation.vector - right.translation.vector).norm();
    assert!((gap - 0.06).abs() < 1e-12);
    // Both fingers' masses act on the single finger coordinate, in opposite directions,
    // so in this pose (finger axis horizontal) gravity does no work on it.
    assert!(robot.gravity_torque(&q)[7].abs() < 1e-12);
}
