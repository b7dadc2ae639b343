// `#[statics(...)]` on a field is not read: it is rejected where it stands, even when what it
// says would be valid on the struct.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
struct Pendulum {
    #[statics(link(bob, mass = m))]
    m: f64,
}

fn main() {}
