// A frame of the base link (or of a link fixed to it) does not move: a constraint of its
// coordinates alone, or a contact at it, constrains nothing.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(plate), link(arm, mass = m))]
#[statics(joint(mount, fixed, parent = base, child = plate, xyz = [0.0, 0.0, h]))]
#[statics(joint(q1, revolute, parent = plate, child = arm, axis = z))]
#[statics(frame(anchor, link = plate, xyz = [0.1, 0.0, 0.0]))]
#[statics(constraint(height = anchor.z - h))]
#[statics(contact(rest, frame = anchor, plane = [0.0, 0.0, 1.0]))]
struct Pendulum {
    m: f64,
    h: f64,
}

fn main() {}
