// The lower limit comes first.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z, limits = [2.9, -2.9]))]
struct Pendulum {
    m: f64,
}

fn main() {}
