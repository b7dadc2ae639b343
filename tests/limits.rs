//! Joint limits from the attributes (`limits = [lower, upper]`, `effort`, `velocity`) and
//! from URDF (`<limit>`), as `JOINT_LIMITS` on the robot and through the trait.

use constrained_statics::{ConstrainedStatics, JointLimits};

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m), link(fore, mass = m), link(hand, mass = m))]
#[statics(joint(shoulder, revolute, parent = base, child = upper, axis = z,
                limits = [-0.5 * 3.0, 1.5], effort = 87.0, velocity = 2.175))]
#[statics(joint(elbow, prismatic, parent = upper, child = fore, axis = x, limits = [0.0, 0.25]))]
#[statics(joint(wrist, revolute, parent = fore, child = hand, axis = y, effort = 12.0))]
struct Arm {
    m: f64,
}

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/panda.urdf")]
struct Panda;

fn limits_of<R: ConstrainedStatics<N, K, W>, const N: usize, const K: usize, const W: usize>(
) -> [JointLimits; N] {
    R::JOINT_LIMITS
}

#[test]
fn attribute_limits() {
    let inf = f64::INFINITY;
    let expected = [
        JointLimits::new(-1.5, 1.5, 87.0, 2.175),
        JointLimits::new(0.0, 0.25, inf, inf),
        JointLimits::new(-inf, inf, 12.0, inf),
    ];
    assert_eq!(Arm::JOINT_LIMITS, expected);
    assert_eq!(limits_of::<Arm, 3, 0, 0>(), expected);
    assert!(Arm::JOINT_LIMITS[0].contains(1.0) && !Arm::JOINT_LIMITS[0].contains(1.6));
    let _ = Arm { m: 1.0 }.m;
}

#[test]
fn urdf_limits_follow_the_file() {
    // panda.urdf, as shipped: joint 4's range is all negative, the finger's is 0..0.04 m.
    assert_eq!(Panda::JOINT_NAMES[3], "panda_joint4");
    assert_eq!(
        Panda::JOINT_LIMITS[3],
        JointLimits::new(-3.0718, -0.0698, 87.0, 2.175)
    );
    assert_eq!(Panda::JOINT_NAMES[7], "panda_finger_joint1");
    assert_eq!(
        Panda::JOINT_LIMITS[7],
        JointLimits::new(0.0, 0.04, 100.0, 0.2)
    );
    assert_eq!(limits_of::<Panda, 8, 0, 0>(), Panda::JOINT_LIMITS);
}
