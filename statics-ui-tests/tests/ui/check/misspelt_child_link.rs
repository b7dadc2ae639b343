// `froe` for `fore` in `child = ...`: one error, not a second "`fore` is not connected".
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(upper, mass = m1), link(fore, mass = m2))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = froe, axis = z, xyz = [l1, 0.0, 0.0]))]
struct Planar2R {
    l1: f64,
    m1: f64,
    m2: f64,
}

fn main() {}
