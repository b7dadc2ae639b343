// `urdf_mass` sets masses of a URDF file's links: without `urdf = "..."` there is none.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
#[statics(urdf_mass(arm = m))]
struct Pendulum {
    m: f64,
}

fn main() {}
