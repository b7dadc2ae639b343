// A link that no joint attaches: the robot would have two roots.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m), link(tool, mass = mt))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
    mt: f64,
}

fn main() {}
