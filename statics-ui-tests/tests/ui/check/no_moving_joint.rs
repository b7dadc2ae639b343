// A robot of fixed joints only has no coordinate.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(weld, fixed, parent = base, child = arm))]
struct Bracket {
    m: f64,
}

fn main() {}
