use constrained_statics::ConstrainedStatics;

// The tables of `form = recursive` are numbers: a mass read from a field cannot be one.
#[derive(ConstrainedStatics)]
#[statics(
    form = recursive,
    link(base),
    link(arm, mass = m, com = [0.3, 0.0, 0.0]),
    joint(shoulder, revolute, parent = base, child = arm, axis = y),
)]
struct Arm {
    m: f64,
}

fn main() {}
