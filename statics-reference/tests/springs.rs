//! Springs of the oracle: torques against central differences of the spring energy for
//! every kind (including mimic and prismatic joints, extra frames with offsets, two
//! branches), hand values on a pendulum, the zero-length-spring gravity balancer, the
//! constant-force spring, and validation errors.

use std::f64::consts::PI;

use nalgebra::{DVector, Isometry3, Vector3};
use statics_reference::{
    load_fixture, pose_xyz_rpy, JointType, RefJoint, RefRobot, RefSpring, SplitMix64,
};

const G: f64 = 9.81;
const CONFIGURATIONS: usize = 200;
/// Step of the central differences of the energy.
const H: f64 = 1e-5;
/// Tolerance of the finite-difference checks, relative to `1 + |τ|∞`.
const FD_TOLERANCE: f64 = 1e-7;

fn joint_spring(name: &str, joint: &str, stiffness: f64, rest: f64) -> RefSpring {
    RefSpring::Joint {
        name: name.into(),
        joint: joint.into(),
        stiffness,
        rest,
    }
}

fn frame_spring(name: &str, a: &str, b: &str, stiffness: f64, rest_length: f64) -> RefSpring {
    RefSpring::Frames {
        name: name.into(),
        a: a.into(),
        b: b.into(),
        stiffness,
        rest_length,
    }
}

fn force_spring(name: &str, a: &str, b: &str, force: f64) -> RefSpring {
    RefSpring::Force {
        name: name.into(),
        a: a.into(),
        b: b.into(),
        force,
    }
}

/// Central differences of the spring energy.
fn energy_gradient_fd(robot: &RefRobot, q: &[f64]) -> DVector<f64> {
    DVector::from_fn(robot.dof(), |k, _| {
        let mut plus = q.to_vec();
        let mut minus = q.to_vec();
        plus[k] += H;
        minus[k] -= H;
        (robot.spring_potential(&plus) - robot.spring_potential(&minus)) / (2.0 * H)
    })
}

/// Worst `|τ − ∇V_fd|∞ / (1 + |τ|∞)` over random configurations; also checks that the
/// per-spring energies add up to the potential and that the FD stiffness is symmetric.
fn worst_gradient_error(robot: &RefRobot, seed: u64) -> f64 {
    let mut rng = SplitMix64::new(seed);
    let mut worst: f64 = 0.0;
    for _ in 0..CONFIGURATIONS {
        let q = robot.random_configuration(&mut rng);
        let tau = robot.spring_torque(&q);
        let fd = energy_gradient_fd(robot, &q);
        let scale = 1.0 + tau.amax();
        worst = worst.max((&tau - &fd).amax() / scale);

        let energies = robot.spring_energies(&q);
        assert_eq!(energies.len(), robot.springs().len());
        let sum: f64 = energies.iter().sum();
        assert!((sum - robot.spring_potential(&q)).abs() <= 1e-12 * (1.0 + sum.abs()));

        let k = robot.spring_stiffness_fd(&q);
        let asymmetry = (&k - k.transpose()).amax() / (1.0 + k.amax());
        assert!(
            asymmetry < 1e-6,
            "spring stiffness not symmetric: {asymmetry:e}"
        );
    }
    worst
}

/// A chain with every joint kind and extra frames offset from their links:
/// revolute `r1` (z), prismatic `p1` (tilted axis), fixed `weld`, revolute `r2` (x),
/// `m_rev` mimicking `r2` (−0.7, 0.2), a second branch with prismatic `p2` and
/// `m_pri` (prismatic) mimicking `p2` (1.5, −0.05).
fn test_robot() -> RefRobot {
    RefRobot::builder("spring_test")
        .link("base", 1.0, [0.0, 0.0, 0.05])
        .link("l1", 1.2, [0.1, 0.0, 0.0])
        .link("l2", 0.7, [0.0, 0.05, 0.1])
        .link("l3", 0.3, [0.02, 0.0, 0.0])
        .link("l4", 0.5, [0.1, 0.02, 0.0])
        .link("l5", 0.2, [0.05, 0.0, 0.01])
        .link("s1", 0.4, [0.0, 0.0, 0.03])
        .link("s2", 0.1, [0.01, 0.0, 0.0])
        .joint(RefJoint::new(
            "r1",
            JointType::Revolute,
            "base",
            "l1",
            pose_xyz_rpy([0.0, 0.0, 0.3], [0.1, -0.2, 0.3]),
            Vector3::z(),
        ))
        .joint(
            RefJoint::new(
                "p1",
                JointType::Prismatic,
                "l1",
                "l2",
                pose_xyz_rpy([0.25, 0.0, 0.0], [0.4, 0.0, -0.3]),
                Vector3::new(0.3, 0.0, 1.0),
            )
            .with_limits(-0.2, 0.3),
        )
        .joint(RefJoint::new(
            "weld",
            JointType::Fixed,
            "l2",
            "l3",
            pose_xyz_rpy([0.0, 0.05, 0.2], [0.3, 0.2, 0.1]),
            Vector3::z(),
        ))
        .joint(RefJoint::new(
            "r2",
            JointType::Revolute,
            "l3",
            "l4",
            pose_xyz_rpy([0.1, 0.0, 0.0], [-0.3, 0.6, 0.2]),
            Vector3::new(1.0, 1.0, 0.0),
        ))
        .joint(
            RefJoint::new(
                "m_rev",
                JointType::Revolute,
                "l4",
                "l5",
                pose_xyz_rpy([0.2, 0.0, 0.0], [0.0, 0.0, 0.5]),
                Vector3::y(),
            )
            .with_mimic("r2", -0.7, 0.2),
        )
        .joint(
            RefJoint::new(
                "p2",
                JointType::Prismatic,
                "base",
                "s1",
                pose_xyz_rpy([0.0, 0.2, 0.1], [0.0, 0.0, 0.4]),
                Vector3::x(),
            )
            .with_limits(-0.3, 0.3),
        )
        .joint(
            RefJoint::new(
                "m_pri",
                JointType::Prismatic,
                "s1",
                "s2",
                pose_xyz_rpy([0.0, 0.1, 0.0], [0.2, 0.0, 0.0]),
                Vector3::new(0.0, 1.0, 1.0),
            )
            .with_mimic("p2", 1.5, -0.05),
        )
        .frame("tool", "l5", [0.12, -0.03, 0.04], [0.3, 0.1, 0.0])
        .frame("l3_pad", "l3", [0.0, 0.07, -0.02], [0.0; 3])
        .frame("anchor", "base", [0.4, -0.3, 0.6], [0.0; 3])
        .frame("side_pad", "s2", [0.05, 0.0, 0.02], [0.0; 3])
        .build()
        .unwrap()
}

fn with_springs(mut robot: RefRobot, springs: Vec<RefSpring>) -> RefRobot {
    for s in springs {
        robot.add_spring(s).unwrap();
    }
    robot
}

#[test]
fn joint_spring_torque_is_energy_gradient() {
    let springs = vec![
        joint_spring("r1", "r1", 3.0, 0.4),
        joint_spring("p1", "p1", 250.0, 0.05),      // prismatic
        joint_spring("m_rev", "m_rev", 2.0, -0.3),  // mimic of r2
        joint_spring("r2", "r2", 1.5, 0.1),         // same coordinate as m_rev
        joint_spring("m_pri", "m_pri", 80.0, 0.02), // prismatic mimic
    ];
    let robot = with_springs(test_robot(), springs);
    let worst = worst_gradient_error(&robot, 1);
    eprintln!("joint springs, built robot: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");

    let fixture = with_springs(
        load_fixture("mixed_joints.urdf"),
        vec![
            joint_spring("cont", "j_cont", 4.0, 1.0),
            joint_spring("slide", "j_slide", 300.0, 0.1),
            joint_spring("follow", "j_follow", 2.5, 0.3), // mimic, multiplier −0.5
            joint_spring("side_slide", "j_side_slide", 120.0, -0.02),
        ],
    );
    let worst = worst_gradient_error(&fixture, 2);
    eprintln!("joint springs, mixed_joints.urdf: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");
}

#[test]
fn joint_spring_hand_values_with_mimic_and_prismatic() {
    let robot = with_springs(
        test_robot(),
        vec![
            joint_spring("m_rev", "m_rev", 2.0, -0.3),
            joint_spring("m_pri", "m_pri", 80.0, 0.02),
            joint_spring("p1", "p1", 250.0, 0.05),
        ],
    );
    let names = robot.coordinate_names();
    let index = |n: &str| names.iter().position(|c| *c == n).unwrap();
    let mut rng = SplitMix64::new(3);
    let mut worst: f64 = 0.0;
    for _ in 0..50 {
        let q = robot.random_configuration(&mut rng);
        let (r2, p2, p1) = (q[index("r2")], q[index("p2")], q[index("p1")]);
        let theta_rev = -0.7 * r2 + 0.2;
        let theta_pri = 1.5 * p2 - 0.05;
        let energies = [
            0.5 * 2.0 * (theta_rev + 0.3).powi(2),
            0.5 * 80.0 * (theta_pri - 0.02).powi(2),
            0.5 * 250.0 * (p1 - 0.05).powi(2),
        ];
        for (got, want) in robot.spring_energies(&q).iter().zip(energies) {
            worst = worst.max((got - want).abs());
        }
        let mut tau = DVector::zeros(robot.dof());
        tau[index("r2")] = 2.0 * (theta_rev + 0.3) * -0.7;
        tau[index("p2")] = 80.0 * (theta_pri - 0.02) * 1.5;
        tau[index("p1")] = 250.0 * (p1 - 0.05);
        worst = worst.max((robot.spring_torque(&q) - tau).amax());
        // Stiffness: k · scale² on the diagonal, nothing else.
        let mut k = nalgebra::DMatrix::zeros(robot.dof(), robot.dof());
        k[(index("r2"), index("r2"))] = 2.0 * 0.49;
        k[(index("p2"), index("p2"))] = 80.0 * 2.25;
        k[(index("p1"), index("p1"))] = 250.0;
        let k_err = (robot.spring_stiffness_fd(&q) - k).amax();
        assert!(k_err < 1e-6, "stiffness error {k_err:e}");
    }
    eprintln!("joint spring hand values: worst error {worst:e}");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn frame_spring_torque_is_energy_gradient() {
    let springs = vec![
        frame_spring("zero", "tool", "anchor", 40.0, 0.0),
        frame_spring("rest", "tool", "side_pad", 60.0, 0.15),
        // Both ends on the same chain: the shared columns partly cancel.
        frame_spring("chain", "l3_pad", "tool", 25.0, 0.05),
        frame_spring("links", "l1", "s2", 30.0, 0.0), // link names, no offsets
        frame_spring("long_rest", "base", "l5", 10.0, 2.0), // compressed: L < L0
    ];
    let robot = with_springs(test_robot(), springs);
    let worst = worst_gradient_error(&robot, 4);
    eprintln!("frame springs, built robot: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");

    let fixture = with_springs(
        load_fixture("mixed_joints.urdf"),
        vec![
            frame_spring("branches", "link_tip", "link_g", 50.0, 0.1),
            frame_spring("zero", "base", "link_e", 20.0, 0.0),
            frame_spring("chain", "link_b", "link_tip", 35.0, 0.2),
        ],
    );
    let worst = worst_gradient_error(&fixture, 5);
    eprintln!("frame springs, mixed_joints.urdf: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");
}

#[test]
fn force_spring_torque_is_energy_gradient() {
    let springs = vec![
        force_spring("pull", "tool", "anchor", 15.0),
        force_spring("push", "side_pad", "l3_pad", -25.0), // gas spring
        force_spring("chain", "l1", "tool", 8.0),
    ];
    let robot = with_springs(test_robot(), springs);
    let worst = worst_gradient_error(&robot, 6);
    eprintln!("force springs, built robot: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");

    let fixture = with_springs(
        load_fixture("mixed_joints.urdf"),
        vec![
            force_spring("branches", "link_tip", "link_g", 12.0),
            force_spring("gas", "link_a", "link_e", -30.0),
        ],
    );
    let worst = worst_gradient_error(&fixture, 7);
    eprintln!("force springs, mixed_joints.urdf: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");
}

#[test]
fn all_kinds_together_and_totals() {
    let robot = with_springs(
        test_robot(),
        vec![
            joint_spring("j", "m_rev", 2.0, -0.3),
            joint_spring("p", "p1", 250.0, 0.05),
            frame_spring("f0", "tool", "anchor", 40.0, 0.0),
            frame_spring("f1", "tool", "side_pad", 60.0, 0.15),
            force_spring("c", "side_pad", "l3_pad", -25.0),
        ],
    );
    let worst = worst_gradient_error(&robot, 8);
    eprintln!("all kinds together: worst FD error {worst:e}");
    assert!(worst < FD_TOLERANCE, "{worst:e}");
    let mut rng = SplitMix64::new(9);
    for _ in 0..20 {
        let q = robot.random_configuration(&mut rng);
        let v = robot.total_potential(&q);
        assert_eq!(v, robot.potential(&q) + robot.spring_potential(&q));
        let tau = robot.total_torque(&q);
        assert_eq!(tau, robot.gravity_torque(&q) + robot.spring_torque(&q));
    }
    // Gravity-only functions are unchanged by springs.
    let bare = test_robot();
    let q = bare.random_configuration(&mut SplitMix64::new(10));
    assert_eq!(bare.potential(&q), robot.potential(&q));
    assert_eq!(bare.gravity_torque(&q), robot.gravity_torque(&q));
    assert_eq!(bare.spring_potential(&q), 0.0);
    assert_eq!(bare.spring_torque(&q), DVector::zeros(bare.dof()));
}

/// Point mass `m` at distance `l` along x from a revolute joint about y at the origin;
/// frame `anchor` at height `a` above the pivot, frame `attach` at `b` along the link.
/// Rotating about +y by q sends (x, 0, 0) to (x cos q, 0, −x sin q).
fn pendulum(m: f64, l: f64, a: f64, b: f64) -> RefRobot {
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
        .frame("anchor", "base", [0.0, 0.0, a], [0.0; 3])
        .frame("attach", "arm", [b, 0.0, 0.0], [0.0; 3])
        .build()
        .unwrap()
}

#[test]
fn pendulum_with_joint_spring() {
    let (m, l, k, rest) = (2.0, 0.5, 7.0, 0.4);
    let mut robot = pendulum(m, l, 0.3, 0.2);
    robot
        .add_spring(joint_spring("hinge_spring", "hinge", k, rest))
        .unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..100 {
        let q = -PI + 2.0 * PI * i as f64 / 100.0;
        let v = -m * G * l * q.sin() + 0.5 * k * (q - rest).powi(2);
        let tau = -m * G * l * q.cos() + k * (q - rest);
        worst = worst.max((robot.total_potential(&[q]) - v).abs());
        worst = worst.max((robot.total_torque(&[q])[0] - tau).abs());
        worst = worst.max((robot.spring_torque(&[q])[0] - k * (q - rest)).abs());
        let stiffness = m * G * l * q.sin() + k;
        let fd = robot.gravity_stiffness_fd(&[q])[(0, 0)] + robot.spring_stiffness_fd(&[q])[(0, 0)];
        assert!((fd - stiffness).abs() < 1e-6, "{fd} vs {stiffness}");
    }
    eprintln!("pendulum with joint spring: worst error {worst:e}");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn zero_length_spring_balances_pendulum() {
    // |attach − anchor|² = a² + b² + 2ab sin q, so V = const + (k a b − m g l) sin q.
    let (m, l, a, b) = (2.0, 0.5, 0.3, 0.2);
    let k = m * G * l / (a * b);
    let robot = RefRobot::builder("balanced")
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
        .frame("anchor", "base", [0.0, 0.0, a], [0.0; 3])
        .frame("attach", "arm", [b, 0.0, 0.0], [0.0; 3])
        .frame_spring("balancer", "attach", "anchor", k, 0.0)
        .build()
        .unwrap();
    let scale = m * G * l + 0.5 * k * (a * a + b * b);
    let v0 = robot.total_potential(&[0.0]);
    assert!((v0 - 0.5 * k * (a * a + b * b)).abs() <= 1e-12 * scale);
    let (mut worst_v, mut worst_tau, mut worst_k): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for i in 0..100 {
        let q = -PI + 2.0 * PI * i as f64 / 100.0;
        worst_v = worst_v.max((robot.total_potential(&[q]) - v0).abs());
        worst_tau = worst_tau.max(robot.total_torque(&[q]).amax());
        // Spring alone: k a b cos q, cancelling gravity's −m g l cos q.
        let spring = robot.spring_torque(&[q])[0];
        assert!((spring - k * a * b * q.cos()).abs() <= 1e-12 * scale);
        let stiffness = robot.gravity_stiffness_fd(&[q]) + robot.spring_stiffness_fd(&[q]);
        worst_k = worst_k.max(stiffness.amax());
    }
    eprintln!(
        "balanced pendulum: worst |V(q) − V(0)| {worst_v:e}, worst |τ| {worst_tau:e}, \
         worst |K_fd| {worst_k:e} (scale {scale})"
    );
    assert!(worst_v <= 1e-12 * scale, "{worst_v:e}");
    assert!(worst_tau <= 1e-12 * scale, "{worst_tau:e}");
    assert!(worst_k <= 1e-7 * scale, "{worst_k:e}");
}

#[test]
fn frame_spring_with_rest_length_by_hand() {
    let (a, b, k, rest) = (0.3, 0.2, 90.0, 0.35);
    let mut robot = pendulum(0.0, 0.5, a, b);
    robot
        .add_spring(frame_spring("s", "anchor", "attach", k, rest))
        .unwrap();
    let mut worst: f64 = 0.0;
    for i in 0..100 {
        let q = -PI + 2.0 * PI * i as f64 / 100.0;
        let length = (a * a + b * b + 2.0 * a * b * q.sin()).sqrt();
        let dl = a * b * q.cos() / length;
        worst = worst.max((robot.spring_potential(&[q]) - 0.5 * k * (length - rest).powi(2)).abs());
        worst = worst.max((robot.spring_torque(&[q])[0] - k * (length - rest) * dl).abs());
    }
    eprintln!("frame spring with rest length: worst error {worst:e}");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn constant_force_spring_by_hand() {
    let (a, b) = (0.3, 0.2);
    let mut worst: f64 = 0.0;
    for force in [12.0, -20.0] {
        let mut robot = pendulum(1.0, 0.5, a, b);
        robot
            .add_spring(force_spring("c", "attach", "anchor", force))
            .unwrap();
        for i in 0..100 {
            let q = -PI + 2.0 * PI * i as f64 / 100.0;
            // L(q) = √(a² + b² + 2ab sin q), dL/dq = ab cos q / L.
            let length = (a * a + b * b + 2.0 * a * b * q.sin()).sqrt();
            let dl = a * b * q.cos() / length;
            worst = worst.max((robot.spring_potential(&[q]) - force * length).abs());
            worst = worst.max((robot.spring_torque(&[q])[0] - force * dl).abs());
        }
    }
    eprintln!("constant-force spring: worst error {worst:e}");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn coincident_frames_give_finite_torques() {
    // Anchor and attach coincide at q = 0: L = 0 there.
    let robot = RefRobot::builder("coincident")
        .link("base", 0.0, [0.0; 3])
        .link("arm", 1.0, [0.5, 0.0, 0.0])
        .joint(RefJoint::new(
            "hinge",
            JointType::Revolute,
            "base",
            "arm",
            Isometry3::identity(),
            Vector3::y(),
        ))
        .frame("anchor", "base", [0.2, 0.0, 0.0], [0.0; 3])
        .frame("attach", "arm", [0.2, 0.0, 0.0], [0.0; 3])
        .frame_spring("zero", "attach", "anchor", 10.0, 0.0)
        .frame_spring("rest", "attach", "anchor", 10.0, 0.1)
        .force_spring("force", "attach", "anchor", 5.0)
        .build()
        .unwrap();
    let energies = robot.spring_energies(&[0.0]);
    assert_eq!((energies[0], energies[2]), (0.0, 0.0));
    assert!((energies[1] - 0.05).abs() < 1e-15, "{}", energies[1]);
    let tau = robot.spring_torque(&[0.0]);
    assert!(tau.iter().all(|t| t.is_finite()));
    assert_eq!(tau[0], 0.0);
    // Zero-length spring: V = ½ k |d|² = k r² (1 − cos q) with r = 0.2; τ = k r² sin q.
    let q = 0.3;
    let zero_only = RefRobot::builder("c")
        .link("base", 0.0, [0.0; 3])
        .link("arm", 0.0, [0.0; 3])
        .joint(RefJoint::new(
            "hinge",
            JointType::Revolute,
            "base",
            "arm",
            Isometry3::identity(),
            Vector3::y(),
        ))
        .frame("anchor", "base", [0.2, 0.0, 0.0], [0.0; 3])
        .frame("attach", "arm", [0.2, 0.0, 0.0], [0.0; 3])
        .frame_spring("zero", "attach", "anchor", 10.0, 0.0)
        .build()
        .unwrap();
    assert!((zero_only.spring_potential(&[q]) - 10.0 * 0.04 * (1.0 - q.cos())).abs() < 1e-14);
    assert!((zero_only.spring_torque(&[q])[0] - 10.0 * 0.04 * q.sin()).abs() < 1e-14);
}

fn err_of(result: Result<RefRobot, String>) -> String {
    result.expect_err("expected a validation error")
}

#[test]
fn validation_errors() {
    let base = || pendulum(1.0, 0.5, 0.3, 0.2);
    let builder = || {
        RefRobot::builder("v")
            .link("base", 0.0, [0.0; 3])
            .link("arm", 1.0, [0.5, 0.0, 0.0])
            .link("flange", 0.1, [0.0; 3])
            .joint(RefJoint::new(
                "hinge",
                JointType::Revolute,
                "base",
                "arm",
                Isometry3::identity(),
                Vector3::y(),
            ))
            .joint(RefJoint::new(
                "weld",
                JointType::Fixed,
                "arm",
                "flange",
                pose_xyz_rpy([0.5, 0.0, 0.0], [0.0; 3]),
                Vector3::z(),
            ))
            .frame("tip", "flange", [0.1, 0.0, 0.0], [0.0; 3])
    };

    // Unknown frame (builder and add_spring, either end, both kinds).
    let e = err_of(
        builder()
            .frame_spring("s", "tip", "nowhere", 1.0, 0.0)
            .build(),
    );
    assert!(e.contains("`s`") && e.contains("nowhere"), "{e}");
    let e = err_of(builder().force_spring("f", "ghost", "base", 1.0).build());
    assert!(e.contains("`f`") && e.contains("ghost"), "{e}");
    let mut robot = base();
    let e = robot
        .add_spring(frame_spring("s", "attach", "missing", 1.0, 0.1))
        .unwrap_err();
    assert!(e.contains("missing"), "{e}");
    assert!(
        robot.springs().is_empty(),
        "a rejected spring must not be added"
    );

    // Fixed joint; unknown joint.
    let e = err_of(builder().joint_spring("js", "weld", 1.0, 0.0).build());
    assert!(e.contains("weld") && e.contains("fixed"), "{e}");
    let e = robot
        .add_spring(joint_spring("js", "nojoint", 1.0, 0.0))
        .unwrap_err();
    assert!(e.contains("nojoint"), "{e}");

    // Negative rest length.
    let e = err_of(
        builder()
            .frame_spring("neg", "tip", "base", 1.0, -0.1)
            .build(),
    );
    assert!(e.contains("neg") && e.contains("rest length"), "{e}");
    let e = robot
        .add_spring(frame_spring("neg", "attach", "anchor", 1.0, -1e-9))
        .unwrap_err();
    assert!(e.contains("rest length"), "{e}");

    // Further checks: duplicate name, same frame at both ends, non-finite numbers.
    let e = err_of(
        builder()
            .joint_spring("dup", "hinge", 1.0, 0.0)
            .frame_spring("dup", "tip", "base", 1.0, 0.0)
            .build(),
    );
    assert!(e.contains("duplicate") && e.contains("dup"), "{e}");
    let e = err_of(builder().force_spring("self", "tip", "tip", 1.0).build());
    assert!(e.contains("same frame"), "{e}");
    let e = err_of(
        builder()
            .joint_spring("nan", "hinge", f64::NAN, 0.0)
            .build(),
    );
    assert!(e.contains("finite"), "{e}");
    let e = err_of(
        builder()
            .force_spring("inf", "tip", "base", f64::INFINITY)
            .build(),
    );
    assert!(e.contains("finite"), "{e}");

    // Valid springs pass and are kept in order; URDF robots have none.
    let ok = builder()
        .joint_spring("a", "hinge", 1.0, 0.0)
        .frame_spring("b", "tip", "base", 2.0, 0.3)
        .force_spring("c", "flange", "base", -4.0)
        .build()
        .unwrap();
    let names: Vec<&str> = ok.springs().iter().map(RefSpring::name).collect();
    assert_eq!(names, ["a", "b", "c"]);
    assert!(load_fixture("panda.urdf").springs().is_empty());
}
