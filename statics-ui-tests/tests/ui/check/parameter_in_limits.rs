// `JOINT_LIMITS` is a constant: its values are numbers, not parameters.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z, limits = [-1.0, q_max]))]
struct Pendulum {
    m: f64,
    q_max: f64,
}

fn main() {}
