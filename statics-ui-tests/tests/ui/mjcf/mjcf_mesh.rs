// A mesh geom gives its body's mass only with an explicit <inertial>: the message says to add one.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_mesh.xml")]
struct Arm {}

fn main() {}
