// A frame is a point: a constraint needs one of its coordinates, `tip.x`.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(wall = tip - x0))]
struct Pendulum {
    m: f64,
    l: f64,
    x0: f64,
}

fn main() {}
