//! Paths and hygiene: the `crate = "..."` override for a renamed dependency, and names that
//! could clash with the generated code's own locals.

extern crate constrained_statics as renamed_statics;

use renamed_statics::nalgebra::{SVector, Vector1};

/// Reached through the alias only: the derive must use the path it is given.
#[derive(renamed_statics::ConstrainedStatics)]
#[statics(crate = "renamed_statics", gravity = [0.0, -9.81, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
struct Renamed {
    l: f64,
    m: f64,
}

#[test]
fn crate_override_reaches_the_renamed_dependency() {
    let p = Renamed { l: 1.0, m: 2.0 };
    assert_eq!(p.gravity_torque(&Vector1::new(0.0))[0], 2.0 * 9.81);
}

/// Parameter and joint names equal to the generated code's argument and helper names.
#[derive(renamed_statics::ConstrainedStatics)]
#[statics(crate = "renamed_statics")]
#[statics(link(base), link(a, mass = num, com = [lambda, 0.0, t0]), link(b, mass = 1.0, com = [s1, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = a, axis = y))]
#[statics(joint(wrenches, revolute, parent = a, child = b, axis = y, xyz = [c1, 0.0, 0.0]))]
#[statics(frame(tip, link = b, xyz = [1.0, 0.0, 0.0]), wrench(tip))]
#[statics(constraint(lambda_c = tip.z - lambda))]
struct Clashing {
    num: f64,
    lambda: f64,
    t0: f64,
    s1: f64,
    c1: f64,
}

#[test]
fn user_names_that_clash_with_generated_locals() {
    let r = Clashing {
        num: 2.0,
        lambda: 0.3,
        t0: 0.1,
        s1: 0.2,
        c1: 0.5,
    };
    let q = SVector::<f64, 2>::new(0.4, -0.7);
    // V = −Σ m g·c with g = (0, 0, −9.81): heights of the two centres of mass.
    let (q1, q2) = (q[0], q[1]);
    let z_a = -0.3 * q1.sin() + 0.1 * q1.cos();
    let z_b = -0.5 * q1.sin() - 0.2 * (q1 + q2).sin();
    let v = 9.81 * (2.0 * z_a + 1.0 * z_b);
    assert!((r.potential(&q) - v).abs() < 1e-12);
    let tau = r.actuator_torque(&q, &[renamed_statics::Wrench::zero()], &Vector1::new(0.0));
    assert!((tau - r.gravity_torque(&q)).norm() < 1e-12);
}
