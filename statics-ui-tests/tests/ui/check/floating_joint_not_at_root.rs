use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(
    link(torso, mass = 10.0),
    link(leg, mass = 2.0),
    joint(free, floating, child = leg),
    joint(hip, revolute, parent = torso, child = leg, axis = y),
)]
struct Walker;

fn main() {}
