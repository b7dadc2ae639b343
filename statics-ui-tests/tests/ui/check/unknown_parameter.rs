// `lenght` for the struct field `length` in an expression.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m, com = [lenght / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
    length: f64,
}

fn main() {}
