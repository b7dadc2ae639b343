//! Projection onto the constraint manifold.

#[allow(dead_code)]
mod support;

use nalgebra::SVector;
use statics_runtime::solve::{project, ProjectionOptions};
use statics_runtime::ConstrainedStatics;
use support::*;

#[test]
fn four_bar_closes_its_loop_from_a_rough_guess() {
    let fb = FourBar::crank_rocker();
    let rough = SVector::from([0.7, 1.2, 1.5]);
    let rep = project(&fb, &rough, &ProjectionOptions::default()).unwrap();
    assert!(fb.constraints(&rep.q).amax() < 1e-12);
    assert!(rep.residual_norm <= 1e-12);
    assert_eq!(rep.rank, 2);
    // From a small perturbation of a closed pose it returns to a nearby closed pose.
    let q0 = rep.q + SVector::from([0.03, -0.05, 0.02]);
    let near = project(&fb, &q0, &ProjectionOptions::default()).unwrap();
    assert!(fb.constraints(&near.q).amax() < 1e-12);
    assert!((near.q - rep.q).amax() < 0.1, "moved far: {}", near.q);
    assert!(near.iterations < 10);
    // Projecting a closed pose takes no step and still reports the rank of J_φ there.
    let again = project(&fb, &rep.q, &ProjectionOptions::default()).unwrap();
    assert_eq!((again.iterations, again.rank), (0, 2));
}

#[test]
fn arm_end_effector_lands_on_the_wall() {
    let arm = Arm2R {
        planes: [Plane::wall(1.2)],
    };
    let q0 = SVector::from([0.3, 0.4]);
    let rep = project(&arm, &q0, &ProjectionOptions::default()).unwrap();
    assert!((arm_tip(&rep.q)[0] - 1.2).abs() < 1e-12);
    // Minimum-norm steps from a nearby start move mostly across the constraint, so the
    // displacement is close to parallel to the constraint gradient.
    let grad = arm.constraint_jacobian(&q0).transpose();
    let d = rep.q - q0;
    let cos = d.dot(&grad.column(0)) / (d.norm() * grad.norm());
    assert!(cos.abs() > 0.95, "cos = {cos}");
}

#[test]
fn already_admissible_and_unconstrained_return_at_once() {
    let arm = Arm2R::<0> { planes: [] };
    let q0 = SVector::from([0.1, 0.2]);
    let rep = project(&arm, &q0, &ProjectionOptions::default()).unwrap();
    assert_eq!((rep.q, rep.iterations), (q0, 0));
    let p = RailPendulum {
        m: 1.0,
        l: 1.0,
        x0: 0.5,
    };
    let q = SVector::from([(0.5_f64).acos()]);
    let rep = project(&p, &q, &ProjectionOptions::default()).unwrap();
    assert!(rep.iterations <= 1);
}
