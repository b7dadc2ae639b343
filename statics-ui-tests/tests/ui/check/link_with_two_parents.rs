// Two joints move the same link.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m1), link(fore, mass = m2))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = base, child = upper, axis = y))]
#[statics(joint(q3, revolute, parent = upper, child = fore, axis = z))]
struct Arm {
    m1: f64,
    m2: f64,
}

fn main() {}
