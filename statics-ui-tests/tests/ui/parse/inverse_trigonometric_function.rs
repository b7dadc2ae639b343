// There is no `atan2`: the message says how to constrain an angle without it.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(heading = atan2(tip.y, tip.x) - theta))]
struct Pendulum {
    m: f64,
    l: f64,
    theta: f64,
}

fn main() {}
