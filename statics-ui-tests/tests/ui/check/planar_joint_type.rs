// There is no `planar` joint: the message says how to build one.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(puck, mass = m))]
#[statics(joint(slide, planar, parent = base, child = puck))]
struct Puck {
    m: f64,
}

fn main() {}
