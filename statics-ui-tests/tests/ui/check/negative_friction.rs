// A friction coefficient is at least zero.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = 1.0), frame(tip, link = arm, xyz = [1.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = y))]
#[statics(contact(floor, frame = tip, plane = [0.0, 0.0, 1.0], friction = -0.3))]
struct Arm;

fn main() {}
