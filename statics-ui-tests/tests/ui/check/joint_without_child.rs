// A joint must say which link it moves.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
