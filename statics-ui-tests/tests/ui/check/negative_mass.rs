// A constant mass below zero.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = -1.5))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {}

fn main() {}
