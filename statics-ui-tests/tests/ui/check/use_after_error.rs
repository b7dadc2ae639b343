// After a mistake in the description, code that uses the robot adds no errors of its own: the
// derive emits placeholder items with the real signatures (dimensions inferred from the
// arguments), so the one error that matters is the only one.
use constrained_statics::nalgebra::{SVector, Vector2, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m1), link(fore, mass = m2))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(tip, link = fore, xyz = [l2, 0.0, 0.0]), wrench(tip))]
#[statics(constraint(wall = tip.x - x_wall))]
struct Planar2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    x0: f64,
}

/// Code generic over robots.
fn lift<R: ConstrainedStatics<2, 1, 1>>(robot: &R, q: &SVector<f64, 2>) -> f64 {
    robot.potential(q)
}

fn main() {
    let arm = Planar2R {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        x0: 1.0,
    };
    let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
    let g = arm.gravity_torque(&q);
    let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0));
    let tau = arm.actuator_torque(&q, &[push], &SVector::from([50.0]));
    let tip = Planar2R::frame("tip").unwrap();
    let p = arm.frame_position(tip, &q);
    let j = arm.frame_jacobian(tip, &q);
    let phi: SVector<f64, 1> = arm.constraints(&q);
    println!("{} {} {} {} {}", g[0], tau.norm(), p.x, j.transpose(), phi);
    println!(
        "{:?} {} {}",
        Planar2R::JOINT_NAMES,
        Planar2R::DOF,
        lift(&arm, &q)
    );
}
