// A coupling names a joint that does not exist (`elbw` for `elbow`).
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m1), link(fore, mass = m2))]
#[statics(joint(shoulder, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(elbow, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(coupling(belt, joint = elbw, source = shoulder, ratio = -1.0))]
struct Planar2R {
    l1: f64,
    m1: f64,
    m2: f64,
}

fn main() {}
