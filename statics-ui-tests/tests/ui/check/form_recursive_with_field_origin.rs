use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(
    form = recursive,
    link(base),
    link(upper, mass = 2.0, com = [0.3, 0.0, 0.0]),
    link(fore, mass = 1.0, com = [0.2, 0.0, 0.0]),
    joint(shoulder, revolute, parent = base, child = upper, axis = y),
    joint(elbow, revolute, parent = upper, child = fore, axis = y, xyz = [l1, 0.0, 0.0]),
)]
struct Arm {
    l1: f64,
}

fn main() {}
