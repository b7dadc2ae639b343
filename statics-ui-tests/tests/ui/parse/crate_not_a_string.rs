// `crate = ...` takes the path of the renamed facade crate in a string.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(crate = 5)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
