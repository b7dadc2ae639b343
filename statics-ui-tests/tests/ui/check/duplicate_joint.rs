// Two joints with one name (a joint's name is its coordinate).
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m1), link(fore, mass = m2))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q1, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
struct Planar2R {
    l1: f64,
    m1: f64,
    m2: f64,
}

fn main() {}
