use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(
    form = recursive,
    link(base),
    link(arm, mass = 2.0, com = [0.3, 0.0, 0.0]),
    joint(shoulder, revolute, parent = base, child = arm, axis = y),
    form = straight,
)]
struct Arm;

fn main() {}
