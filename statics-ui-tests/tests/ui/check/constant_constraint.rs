// A constraint of parameters and numbers only constrains nothing that moves.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(constraint(c = m - 1.0))]
struct Pendulum {
    m: f64,
}

fn main() {}
