// A frame has no `.yaw`: the message points to `closure(..., align = ...)`.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(ee, link = arm, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(level = ee.yaw - 0.5))]
struct Pendulum {
    m: f64,
    l: f64,
}

fn main() {}
