// A rest length is a distance, never negative.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m, com = [l, 0.0, 0.0]), link(tool, mass = 0.2))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(joint(flange, fixed, parent = arm, child = tool, xyz = [l, 0.0, 0.0]))]
#[statics(frame(post, link = base, xyz = [0.0, 0.5, 0.0]))]
#[statics(spring(coil, between = [post, tool], stiffness = k, rest_length = -0.1))]
struct Arm {
    m: f64,
    l: f64,
    k: f64,
}

fn main() {}
