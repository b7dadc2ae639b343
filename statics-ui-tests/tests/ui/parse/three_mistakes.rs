// Three independent mistakes are reported together, each at its token.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m1), link(fore, mas = m2))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = uper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(tip, link = fore, xyz = [l2, 0.0, 0.0]))]
#[statics(constraint(wall = tip.x - x))]
struct Planar2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    x0: f64,
}

fn main() {}
