// A wrench site at a frame that does not exist (`tpi` for `tip`).
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(frame(tip, link = arm, xyz = [l, 0.0, 0.0]), wrench(tpi))]
struct Pendulum {
    m: f64,
    l: f64,
}

fn main() {}
