// `^` is XOR in Rust syntax, not a power.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = rho * l ^ 3))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Cube {
    rho: f64,
    l: f64,
}

fn main() {}
