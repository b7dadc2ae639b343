// A spring on a joint and between frames at once.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m, com = [l, 0.0, 0.0]), link(tool, mass = 0.2))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(joint(flange, fixed, parent = arm, child = tool, xyz = [l, 0.0, 0.0]))]
#[statics(spring(torsion, joint = q1, between = [base, tool], stiffness = k, rest = 0.0))]
struct Arm {
    m: f64,
    l: f64,
    k: f64,
}

fn main() {}
