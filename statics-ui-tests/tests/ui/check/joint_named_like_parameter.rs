// A joint named like a struct field: joints and parameters share one namespace.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(theta, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
    theta: f64,
}

fn main() {}
