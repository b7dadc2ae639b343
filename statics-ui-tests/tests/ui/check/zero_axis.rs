// An axis of length zero has no direction.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = [0.0, 0.0, 0.0]))]
struct Pendulum {
    m: f64,
}

fn main() {}
