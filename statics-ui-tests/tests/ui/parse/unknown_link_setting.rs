// `mas` for `mass` inside `link(...)`.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mas = m, com = [l / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
    l: f64,
}

fn main() {}
