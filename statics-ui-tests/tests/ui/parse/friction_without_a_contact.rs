// Friction belongs to contacts: a loop closure has no friction cone.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(a, mass = 1.0), link(b, mass = 1.0))]
#[statics(joint(q1, revolute, parent = base, child = a, axis = z))]
#[statics(joint(q2, revolute, parent = base, child = b, axis = z, xyz = [1.0, 0.0, 0.0]))]
#[statics(frame(ea, link = a, xyz = [0.5, 0.0, 0.0]), frame(eb, link = b, xyz = [-0.5, 0.0, 0.0]))]
#[statics(closure(loop, frames = [ea, eb], axes = [x, y], friction = 0.5))]
struct Linkage;

fn main() {}
