// A constraint on the coordinate of a frame that does not exist.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(wall = tp.x - x0))]
struct Pendulum {
    m: f64,
    l: f64,
    x0: f64,
}

fn main() {}
