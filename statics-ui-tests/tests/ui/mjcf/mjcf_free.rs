// A free body without joints: it floats, but a robot needs a joint coordinate.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_free.xml")]
struct Arm {}

fn main() {}
