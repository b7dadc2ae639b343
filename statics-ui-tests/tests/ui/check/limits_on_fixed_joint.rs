// A fixed joint does not move, so it has no limits.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m), link(tool))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(joint(weld, fixed, parent = arm, child = tool, limits = [-1.0, 1.0]))]
struct Pendulum {
    m: f64,
}

fn main() {}
