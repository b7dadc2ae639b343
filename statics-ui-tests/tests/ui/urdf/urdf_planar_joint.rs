// `planar` joints are not supported yet; the message says how to model one.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/planar.urdf")]
struct TableArm {}

fn main() {}
