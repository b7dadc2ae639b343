// `revolut` for `revolute`.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolut, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
