// `axes` for `axis` inside `joint(...)`: one error, not a second "needs an axis".
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axes = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
