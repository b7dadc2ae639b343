// URDF's `continuous` is spelt `revolute` in the attributes.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(wheel, mass = m))]
#[statics(joint(spin, continuous, parent = base, child = wheel, axis = y))]
struct Wheel {
    m: f64,
}

fn main() {}
