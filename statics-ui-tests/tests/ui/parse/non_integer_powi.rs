// `powi` takes an integer literal; `2.0` is a float.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = rho * powi(l, 3.0)))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Cube {
    rho: f64,
    l: f64,
}

fn main() {}
