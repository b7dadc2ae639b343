//! The floating base meets the contact solvers: the A1 standing on a 20° slope, posed in the
//! world by its base pose, its feet's forces from `contact::distribute` with the floating
//! Jacobians. The derive's own `floating_actuator_torque` must then balance the base (its six
//! base rows vanish: the base rows of `g` agree with the weight and centre of mass the solver
//! used), and the joint torques must be those of the same robot with its base held and the
//! field tilted into base axes (the fixed-base functions): the statics is the same in either
//! description.

mod common;

use common::assert_close;
use constrained_statics::contact::{
    distribute, Contact, ContactProblem, JointRows, Load, Objective, PointContact, Workspace,
};
use constrained_statics::nalgebra::{Isometry3, SVector, Translation3, UnitQuaternion, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/a1.urdf", base = floating)]
#[statics(wrench(FR_foot, FL_foot, RR_foot, RL_foot))]
struct A1;

const FEET: [&str; 4] = ["FR_foot", "FL_foot", "RR_foot", "RL_foot"];

#[test]
fn a_quadruped_on_a_slope_balances_in_both_descriptions() {
    let slope = 20f64.to_radians();
    let q = SVector::<f64, 12>::from_fn(|i, _| [0.0, 0.8, -1.6][i % 3]);
    for (yaw, height) in [(0.0, 0.35), (0.7, 1.2), (-2.0, -0.4)] {
        // The trunk parallel to the slope (pitched about y), turned by `yaw` about the slope's
        // normal, anywhere in space.
        let tilt = UnitQuaternion::from_euler_angles(0.0, slope, 0.0);
        let rotation = tilt * UnitQuaternion::from_euler_angles(0.0, 0.0, yaw);
        let base = Isometry3::from_parts(Translation3::new(0.3, -0.1, height), rotation);
        let normal = tilt * Vector3::z();
        let gravity = Vector3::new(0.0, 0.0, -9.81);
        let mut contacts = Vec::new();
        let mut columns = Vec::new();
        for name in FEET {
            let f = A1::frame(name).unwrap();
            let p = A1.floating_frame_position(f, &base, &q);
            contacts.push(Contact::Point(PointContact::new(p, normal, 0.6).unwrap()));
            let j = A1.floating_frame_jacobian(f, &base, &q);
            columns.extend((6..18).map(|c| core::array::from_fn(|r| j[(r, c)])));
        }
        let mass = A1.total_mass::<f64>();
        let load = Load::gravity(mass, A1.floating_center_of_mass(&base, &q), gravity).unwrap();
        let g = A1.floating_gravity_torque(&base, &q);
        let tau0: Vec<f64> = g.as_slice()[6..].to_vec();
        let limit: Vec<f64> = A1::JOINT_LIMITS.iter().map(|l| l.effort).collect();
        let joints = JointRows {
            tau0: &tau0,
            limit: &limit,
            columns: &columns,
        };
        let problem = ContactProblem::new(&contacts, load).with_joints(joints);
        let objective = Objective::MaxMargin {
            normal_force_limit: 200.0,
        };
        let mut cells = vec![0.0; Workspace::cells_needed(&problem, objective)];
        let mut index = vec![0; Workspace::index_needed(&problem, objective)];
        let mut out = vec![Wrench::zero(); 4];
        let d = distribute(
            &problem,
            objective,
            &mut Workspace::new(&mut cells, &mut index),
            &mut out,
        )
        .expect("the A1 stands on a 20° slope with μ = 0.6");
        assert!(d.residual <= 1e-9);
        let wrenches: [Wrench; 4] = core::array::from_fn(|i| out[i]);
        // The derive balances the base with these forces.
        let tau = A1.floating_actuator_torque(&base, &q, &wrenches, &SVector::zeros());
        let weight = mass * 9.81;
        for r in 0..6 {
            assert!(
                tau[r].abs() <= 1e-9 * weight,
                "base row {r}: {} N (or N·m)",
                tau[r]
            );
        }
        let solver: Vec<f64> = (0..12).map(|j| joints.torque(j, &out)).collect();
        assert_close("joint rows", &tau.as_slice()[6..], &solver, 1e-9);
        // The same statics with the base held at the world origin: the field and the forces
        // turned into base axes.
        let inverse = base.rotation.inverse();
        let in_base: [Wrench; 4] = core::array::from_fn(|i| {
            Wrench::exerted_by_robot(inverse * out[i].force, inverse * out[i].moment)
        });
        let field = inverse * gravity;
        let held = -mass * A1.center_of_mass_jacobian(&q).transpose() * field
            + A1.wrench_torque(&q, &in_base);
        assert_close(
            "the held robot's torques",
            held.as_slice(),
            &tau.as_slice()[6..],
            1e-9,
        );
    }
}
