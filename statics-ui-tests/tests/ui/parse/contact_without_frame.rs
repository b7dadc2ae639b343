// A contact needs the frame that touches the surface.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(contact(floor, plane = [0.0, 1.0, 0.0], offset = -0.5))]
struct Pendulum {
    m: f64,
    l: f64,
}

fn main() {}
