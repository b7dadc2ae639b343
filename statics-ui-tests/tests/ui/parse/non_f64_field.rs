// Every field is a parameter, and parameters are `f64`.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f32,
}

fn main() {}
