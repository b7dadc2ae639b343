// `sqr` for `sqrt`.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m, com = [sqr(a * b), 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
    a: f64,
    b: f64,
}

fn main() {}
