// Only sin, cos, sqrt and powi: `tan` gets the identity to write instead.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(slope = tip.y - tan(alpha) * tip.x))]
struct Pendulum {
    m: f64,
    l: f64,
    alpha: f64,
}

fn main() {}
