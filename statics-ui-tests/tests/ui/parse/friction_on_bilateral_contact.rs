// A friction cone needs a contact that only pushes.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = 1.0), frame(tip, link = arm, xyz = [1.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = y))]
#[statics(contact(floor, frame = tip, plane = [0.0, 0.0, 1.0], bilateral, friction = 0.5))]
struct Arm;

fn main() {}
