// A fixed joint does not move, so it has no axis.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m), link(tool, mass = mt))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(joint(flange, fixed, parent = arm, child = tool, axis = z, xyz = [l, 0.0, 0.0]))]
struct Pendulum {
    m: f64,
    mt: f64,
    l: f64,
}

fn main() {}
