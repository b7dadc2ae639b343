use constrained_statics::ConstrainedStatics;

// A spring adds to `V`, and so to `g`, which the loops over masses do not compute.
#[derive(ConstrainedStatics)]
#[statics(
    form = recursive,
    link(base),
    link(arm, mass = 2.0, com = [0.3, 0.0, 0.0]),
    joint(shoulder, revolute, parent = base, child = arm, axis = y),
    spring(return_spring, joint = shoulder, stiffness = 5.0, rest = 0.0),
)]
struct Arm;

fn main() {}
