// An axis is a constant direction, not an expression of parameters.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = [cos(tilt), 0.0, sin(tilt)]))]
struct Pendulum {
    m: f64,
    tilt: f64,
}

fn main() {}
