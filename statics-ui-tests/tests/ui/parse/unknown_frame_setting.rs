// `lnk` for `link` inside `frame(...)`: one error, not a second "must be attached to a link".
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, lnk = arm, xyz = [l, 0.0, 0.0]))]
struct Pendulum {
    m: f64,
    l: f64,
}

fn main() {}
