//! Small robots whose answers are known in closed form, the builder, the rpy
//! convention, and URDF error reporting.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{Isometry3, Matrix3, Vector3};
use statics_reference::{pose_xyz_rpy, JointType, RefJoint, RefRobot};

const G: f64 = 9.81;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

/// A point mass `m` at distance `l` along x from a revolute joint about y.
fn pendulum(m: f64, l: f64) -> RefRobot {
    RefRobot::builder("pendulum")
        .link("base", 0.0, [0.0; 3])
        .link("arm", m, [l, 0.0, 0.0])
        .joint(RefJoint::new(
            "hinge",
            JointType::Revolute,
            "base",
            "arm",
            Isometry3::identity(),
            Vector3::y(),
        ))
        .frame("tip", "arm", [l, 0.0, 0.0], [0.0; 3])
        .build()
        .unwrap()
}

#[test]
fn pendulum_gravity_torque_and_potential() {
    let (m, l) = (2.0, 0.5);
    let robot = pendulum(m, l);
    for q in [0.0, 0.3, -1.2, 2.5] {
        // Rotating about +y by q sends (l, 0, 0) to (l cos q, 0, −l sin q).
        assert!(close(robot.potential(&[q]), -m * G * l * q.sin()));
        assert!(close(robot.gravity_torque(&[q])[0], -m * G * l * q.cos()));
        let j = robot.frame_jacobian("tip", &[q]).unwrap();
        let expected = [-l * q.sin(), 0.0, -l * q.cos(), 0.0, 1.0, 0.0];
        for (r, e) in expected.iter().enumerate() {
            assert!(close(j[(r, 0)], *e), "row {r}: {} vs {e}", j[(r, 0)]);
        }
    }
}

#[test]
fn vertical_prismatic_holds_the_weight() {
    let robot = RefRobot::builder("lift")
        .link("base", 5.0, [0.0; 3])
        .link("carriage", 3.0, [0.1, 0.2, 0.3])
        .joint(RefJoint::new(
            "z",
            JointType::Prismatic,
            "base",
            "carriage",
            pose_xyz_rpy([0.0, 0.0, 1.0], [0.0; 3]),
            Vector3::new(0.0, 0.0, 2.0), // normalised by RefJoint::new
        ))
        .build()
        .unwrap();
    assert!(close(robot.gravity_torque(&[0.4])[0], 3.0 * G));
    let pose = robot.link_pose("carriage", &[0.4]).unwrap();
    assert!(close(pose.translation.vector.z, 1.4));
}

#[test]
fn mimic_columns_add_to_the_source_column() {
    // Two joints about z; the second mimics the first with multiplier 2 and offset 0.5.
    let robot = RefRobot::builder("mimic")
        .link("base", 0.0, [0.0; 3])
        .link("a", 1.0, [1.0, 0.0, 0.0])
        .link("b", 1.0, [1.0, 0.0, 0.0])
        .joint(RefJoint::new(
            "first",
            JointType::Revolute,
            "base",
            "a",
            Isometry3::identity(),
            Vector3::z(),
        ))
        .joint(
            RefJoint::new(
                "second",
                JointType::Continuous,
                "a",
                "b",
                pose_xyz_rpy([1.0, 0.0, 0.0], [0.0; 3]),
                Vector3::z(),
            )
            .with_mimic("first", 2.0, 0.5),
        )
        .build()
        .unwrap();
    assert_eq!(robot.coordinate_names(), ["first"]);
    let q = [0.2];
    assert_eq!(robot.joint_values(&q), vec![0.2, 2.0 * 0.2 + 0.5]);
    // Frame b rotates at 1 + 2 = 3 times the coordinate rate.
    let j = robot.frame_jacobian("b", &q).unwrap();
    assert!(close(j[(5, 0)], 3.0));
    // Origin of b is at (cos q, sin q, 0): its velocity is only from the first joint.
    assert!(close(j[(0, 0)], -q[0].sin()) && close(j[(1, 0)], q[0].cos()));
}

#[test]
fn rpy_is_rz_ry_rx() {
    let (roll, pitch, yaw) = (0.3_f64, -0.7_f64, 1.1_f64);
    let rx = Matrix3::new(
        1.0,
        0.0,
        0.0,
        0.0,
        roll.cos(),
        -roll.sin(),
        0.0,
        roll.sin(),
        roll.cos(),
    );
    let ry = Matrix3::new(
        pitch.cos(),
        0.0,
        pitch.sin(),
        0.0,
        1.0,
        0.0,
        -pitch.sin(),
        0.0,
        pitch.cos(),
    );
    let rz = Matrix3::new(
        yaw.cos(),
        -yaw.sin(),
        0.0,
        yaw.sin(),
        yaw.cos(),
        0.0,
        0.0,
        0.0,
        1.0,
    );
    let pose = pose_xyz_rpy([1.0, 2.0, 3.0], [roll, pitch, yaw]);
    let r = pose.rotation.to_rotation_matrix();
    assert!((r.matrix() - rz * ry * rx).amax() < 1e-15);
    assert_eq!(pose.translation.vector, Vector3::new(1.0, 2.0, 3.0));
    let quarter = pose_xyz_rpy([0.0; 3], [0.0, 0.0, FRAC_PI_2]);
    assert!((quarter.rotation * Vector3::x() - Vector3::y()).amax() < 1e-15);
}

#[test]
fn urdf_and_builder_agree() {
    let urdf = r#"<robot name="two">
        <link name="base"/>
        <link name="arm"><inertial><origin xyz="0.5 0 0" rpy="1 2 3"/><mass value="2"/></inertial></link>
        <joint name="hinge" type="revolute">
          <parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
          <limit lower="-1" upper="1" effort="1" velocity="1"/>
        </joint>
        <link name="tip_link"/>
        <joint name="tip" type="fixed"><origin xyz="0.5 0 0"/><parent link="arm"/><child link="tip_link"/></joint>
    </robot>"#;
    let from_urdf = RefRobot::from_urdf(urdf).unwrap();
    let built = pendulum(2.0, 0.5);
    assert_eq!(from_urdf.joints()[0].limits, Some((-1.0, 1.0)));
    for q in [0.0, 0.7, -2.0] {
        assert!(close(
            from_urdf.gravity_torque(&[q])[0],
            built.gravity_torque(&[q])[0]
        ));
        let a = from_urdf.frame_jacobian("tip_link", &[q]).unwrap();
        let b = built.frame_jacobian("tip", &[q]).unwrap();
        assert!((a - b).amax() < 1e-15);
    }
}

#[test]
fn urdf_defaults() {
    // No origin, no axis (defaults to x), mimic defaults (multiplier 1, offset 0).
    let urdf = r#"<robot name="d">
        <link name="a"/><link name="b"/><link name="c"/>
        <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
        <joint name="j2" type="continuous"><parent link="b"/><child link="c"/><mimic joint="j1"/></joint>
    </robot>"#;
    let robot = RefRobot::from_urdf(urdf).unwrap();
    assert_eq!(robot.joints()[0].axis, Vector3::x());
    assert_eq!(robot.joint_values(&[0.4]), vec![0.4, 0.4]);
    assert_eq!(robot.root_link().name, "a");
}

#[test]
fn urdf_errors_are_reported() {
    let cases = [
        ("<robot><link name='a'/><link name='b'/></robot>", "exactly one root"),
        (
            "<robot><link name='a'/><joint name='j' type='fixed'><parent link='a'/><child link='x'/></joint></robot>",
            "unknown child link",
        ),
        (
            "<robot><link name='a'/><link name='b'/><joint name='j' type='floating'><parent link='a'/><child link='b'/></joint></robot>",
            "1:40: joint `j`: unsupported type `floating`",
        ),
        (
            "<robot><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><mimic joint='k'/></joint></robot>",
            "mimics unknown joint `k`",
        ),
        (
            "<robot><link name='a'><inertial><mass value='heavy'/></inertial></link></robot>",
            "`heavy` is not a finite number",
        ),
        (
            "<robot><link name='a'/><link name='b'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 0'/></joint></robot>",
            "zero axis",
        ),
        ("<robot><link name='a'/><link name='a'/></robot>", "duplicate link name"),
        ("<robot", "invalid XML"),
    ];
    for (text, expected) in cases {
        let error = RefRobot::from_urdf(text).unwrap_err();
        assert!(error.contains(expected), "{text}\n  gave: {error}");
    }
}

#[test]
fn unknown_frame_is_an_error() {
    let robot = pendulum(1.0, 1.0);
    assert!(robot.frame_pose("nope", &[0.0]).is_err());
    assert!(robot.frame_jacobian("nope", &[0.0]).is_err());
}
