// A scalar type parameter takes no bounds: the derive adds `T: Real` itself.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum<T: Copy> {
    m: T,
}

fn main() {}
