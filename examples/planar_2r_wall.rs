//! The lesson's planar 2R arm pressing its tip against the wall `x = x0`: the actuator torques
//! for a given contact force and a downward push.
//!
//! Run with `cargo run --example planar_2r_wall`.

use constrained_statics::nalgebra::{SVector, Vector2, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};

/// Link lengths `l1`, `l2` (m), masses `m1`, `m2` (kg) with their centres at mid-link, gravity
/// `g` (m/s²) along −y, and the wall at `x = x0` (m).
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

fn main() {
    let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
    let mut arm = Planar2R {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0: 0.0,
    };
    let ee = Planar2R::frame("ee").expect("declared frame");
    // Put the wall where the tip is, so the configuration is admissible.
    arm.x0 = arm.frame_position(ee, &q).x;

    // The robot pushes down with 20 N and presses the wall with λ = 50 N.
    let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0));
    let lambda = SVector::<f64, 1>::new(50.0);

    println!(
        "planar 2R arm at q = (40°, 30°), wall at x0 = {:.6} m",
        arm.x0
    );
    println!(
        "gravity torque g(q)      = [{:.6}, {:.6}] N·m",
        arm.gravity_torque(&q)[0],
        arm.gravity_torque(&q)[1]
    );
    let jphi = arm.constraint_jacobian(&q);
    println!(
        "constraint Jacobian J_φ  = [{:.6}, {:.6}] m",
        jphi[(0, 0)],
        jphi[(0, 1)]
    );
    println!(
        "constraint φ(q)          = {:.3e} m",
        arm.constraints(&q)[0]
    );
    let tau = arm.actuator_torque(&q, &[push], &lambda);
    println!(
        "required torques τ_a     = [{:?}, {:?}] N·m",
        tau[0], tau[1]
    );
    // Through the trait, as generic code would call it.
    let same =
        <Planar2R as ConstrainedStatics<2, 1, 1>>::actuator_torque(&arm, &q, &[push], &lambda);
    assert_eq!(tau, same);
}
