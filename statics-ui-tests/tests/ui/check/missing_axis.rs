// A revolute joint needs its axis.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm))]
struct Pendulum {
    m: f64,
}

fn main() {}
