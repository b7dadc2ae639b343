// `frames = [...]` names frames that exist.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = 1.0), frame(tip, link = arm, xyz = [1.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z), frames = [tpi])]
struct Arm;

fn main() {}
