// A sphere contact needs its radius.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(contact(ball, frame = tip, sphere = [0.0, -1.0, 0.0]))]
struct Pendulum {
    m: f64,
    l: f64,
}

fn main() {}
