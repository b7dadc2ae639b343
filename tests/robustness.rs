//! Numerical robustness: generated functions at extreme inputs — angles up to ±1e3 rad, lengths
//! from 1e-6 to 1e3 m, masses up to 1e4 kg — against the numeric reference, and non-finite
//! inputs, which give non-finite outputs (never a plausible-looking number) and are rejected by
//! the solvers with a reason.
//!
//! Stated tolerance: every entry agrees with the reference to 1e-9 relative to the largest
//! entry of the quantity (the worst seen here is printed; it is about 1e-13).

mod common;

use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::solve::{
    equilibrium, multipliers, project, EquilibriumOptions, ProjectionOptions,
};
use constrained_statics::{ConstrainedStatics, SolveError, Wrench};
use statics_reference::{pose_xyz_rpy, JointType, RefJoint, RefRobot, SplitMix64};

const TOLERANCE: f64 = 1e-9;

/// A spatial 4-DOF arm with every length scaled by `s` and every mass by `m`.
#[derive(ConstrainedStatics)]
#[statics(link(base), link(turret, mass = 4.0 * m, com = [0.0, 0.0, 0.1 * s]), link(arm, mass = 2.5 * m, com = [0.2 * s, 0.01 * s, 0.0]))]
#[statics(link(fore, mass = 1.5 * m, com = [0.15 * s, 0.0, 0.02 * s]), link(slider, mass = 0.5 * m, com = [0.05 * s, 0.0, 0.0]))]
#[statics(joint(yaw, revolute, parent = base, child = turret, axis = z, xyz = [0.0, 0.0, 0.4 * s]))]
#[statics(joint(pitch, revolute, parent = turret, child = arm, axis = y, xyz = [0.05 * s, 0.0, 0.1 * s], rpy = [0.3, 0.0, 0.0]))]
#[statics(joint(elbow, revolute, parent = arm, child = fore, axis = [0.0, 1.0, 1.0], xyz = [0.4 * s, 0.0, 0.0]))]
#[statics(joint(extend, prismatic, parent = fore, child = slider, axis = x, xyz = [0.3 * s, 0.0, 0.0], rpy = [0.0, 0.2, 0.1]))]
#[statics(frame(tip, link = slider, xyz = [0.1 * s, 0.0, 0.0]), wrench(tip))]
#[statics(constraint(table = tip.z - 0.1 * s))]
struct Scaled {
    s: f64,
    m: f64,
}

fn reference(s: f64, m: f64) -> RefRobot {
    let j =
        |name: &str, t, parent: &str, child: &str, xyz: [f64; 3], rpy: [f64; 3], axis: [f64; 3]| {
            RefJoint::new(
                name,
                t,
                parent,
                child,
                pose_xyz_rpy(xyz, rpy),
                Vector3::from(axis),
            )
        };
    RefRobot::builder("scaled")
        .link("base", 0.0, [0.0; 3])
        .link("turret", 4.0 * m, [0.0, 0.0, 0.1 * s])
        .link("arm", 2.5 * m, [0.2 * s, 0.01 * s, 0.0])
        .link("fore", 1.5 * m, [0.15 * s, 0.0, 0.02 * s])
        .link("slider", 0.5 * m, [0.05 * s, 0.0, 0.0])
        .joint(j(
            "yaw",
            JointType::Revolute,
            "base",
            "turret",
            [0.0, 0.0, 0.4 * s],
            [0.0; 3],
            [0.0, 0.0, 1.0],
        ))
        .joint(j(
            "pitch",
            JointType::Revolute,
            "turret",
            "arm",
            [0.05 * s, 0.0, 0.1 * s],
            [0.3, 0.0, 0.0],
            [0.0, 1.0, 0.0],
        ))
        .joint(j(
            "elbow",
            JointType::Revolute,
            "arm",
            "fore",
            [0.4 * s, 0.0, 0.0],
            [0.0; 3],
            [0.0, 1.0, 1.0],
        ))
        .joint(j(
            "extend",
            JointType::Prismatic,
            "fore",
            "slider",
            [0.3 * s, 0.0, 0.0],
            [0.0, 0.2, 0.1],
            [1.0, 0.0, 0.0],
        ))
        .frame("tip", "slider", [0.1 * s, 0.0, 0.0], [0.0; 3])
        .build()
        .expect("reference robot")
}

/// Largest difference relative to the largest entry.
fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    let scale = a
        .iter()
        .chain(b)
        .fold(f64::MIN_POSITIVE, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / scale)
        .fold(0.0, f64::max)
}

#[test]
fn extreme_angles_lengths_and_masses_agree_with_the_reference() {
    let mut rng = SplitMix64::new(99);
    let mut worst = 0.0f64;
    for s in [1e-6, 1e-3, 1.0, 1e3] {
        for m in [1e-3, 1.0, 1e4] {
            let robot = Scaled { s, m };
            let reference = reference(s, m);
            let tip = Scaled::frame("tip").expect("declared");
            for _ in 0..50 {
                let q = SVector::<f64, 4>::new(
                    rng.uniform(-1e3, 1e3),
                    rng.uniform(-1e3, 1e3),
                    rng.uniform(-1e3, 1e3),
                    rng.uniform(-0.5, 0.5) * s,
                );
                let qs = q.as_slice();
                let checks = [
                    relative_error(&[robot.potential(&q)], &[reference.potential(qs)]),
                    relative_error(
                        robot.gravity_torque(&q).as_slice(),
                        reference.gravity_torque(qs).as_slice(),
                    ),
                    relative_error(
                        robot.frame_position(tip, &q).as_slice(),
                        reference
                            .frame_pose("tip", qs)
                            .expect("tip")
                            .translation
                            .vector
                            .as_slice(),
                    ),
                    relative_error(
                        robot.frame_jacobian(tip, &q).as_slice(),
                        reference.frame_jacobian("tip", qs).expect("tip").as_slice(),
                    ),
                ];
                for (what, e) in [
                    "potential",
                    "gravity_torque",
                    "frame_position",
                    "frame_jacobian",
                ]
                .iter()
                .zip(checks)
                {
                    assert!(
                        e <= TOLERANCE,
                        "{what} at s = {s:e}, m = {m:e}, q = {q:?}: relative error {e:e}"
                    );
                    worst = worst.max(e);
                }
            }
        }
    }
    eprintln!("worst relative error at extreme inputs: {worst:e}");
}

#[test]
fn non_finite_configurations_give_non_finite_outputs_and_solver_errors() {
    let robot = Scaled { s: 1.0, m: 1.0 };
    let tip = Scaled::frame("tip").expect("declared");
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for k in 0..4 {
            let mut q = SVector::<f64, 4>::new(0.1, 0.2, 0.3, 0.1);
            q[k] = bad;
            // Every coordinate moves the tip, so its position cannot be finite; heights (the
            // potential, the table constraint) do not depend on the base yaw `q[0]`.
            assert!(
                !robot.frame_position(tip, &q).iter().all(|x| x.is_finite()),
                "p with q[{k}] = {bad}"
            );
            if k > 0 {
                assert!(!robot.potential(&q).is_finite(), "V with q[{k}] = {bad}");
                assert!(
                    !robot.constraints(&q)[0].is_finite(),
                    "φ with q[{k}] = {bad}"
                );
            }
            let tau = SVector::<f64, 4>::zeros();
            let w = [Wrench::zero()];
            assert!(matches!(
                multipliers(&robot, &q, &tau, &w),
                Err(SolveError::NonFiniteInput { .. })
            ));
            assert!(matches!(
                project(&robot, &q, &ProjectionOptions::default()),
                Err(SolveError::NonFiniteInput { .. })
            ));
            let eq = equilibrium(
                &robot,
                &tau,
                &w,
                &q,
                &SVector::zeros(),
                &EquilibriumOptions::default(),
            );
            assert!(matches!(eq, Err(SolveError::NonFiniteInput { .. })));
        }
    }
}
