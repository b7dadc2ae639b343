// Two derives of `ConstrainedStatics` would define every item twice: one error says so.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[derive(Debug, ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
