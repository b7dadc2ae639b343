// Expressions refer to parameters by name: a tuple struct has none.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum(f64);

fn main() {}
