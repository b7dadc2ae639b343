// The derive goes on a struct.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
enum Pendulum {
    Light,
    Heavy,
}

fn main() {}
