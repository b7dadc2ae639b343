// A joint needs a type right after its name.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
