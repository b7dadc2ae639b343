// A robot is read from one file: `mjcf` and `urdf` together are refused.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_pendulum.xml", urdf = "tests/ui/robots/floating.urdf")]
struct Arm {}

fn main() {}
