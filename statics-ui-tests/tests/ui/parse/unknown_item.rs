// `lnk` for `link`: the item is named in the error, with the list of items and the fix.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), lnk(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
