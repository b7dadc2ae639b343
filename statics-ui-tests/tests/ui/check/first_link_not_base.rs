// The first link declared is the base, fixed to the world: a joint with `parent` and `child`
// swapped would fix another link to the world.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = arm, child = base, axis = z))]
struct Pendulum {
    m: f64,
}

fn main() {}
