// A spring added to a URDF robot names a joint of the file, misspelt.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/arm.urdf")]
#[statics(spring(balancer, joint = shouldr, stiffness = k, rest = 0.0))]
struct Arm {
    k: f64,
}

fn main() {}
