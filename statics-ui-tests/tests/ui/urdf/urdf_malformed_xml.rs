// `tests/ui/robots/malformed.urdf` does not close its <inertial>: the error names the file,
// line and column, on the path literal.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/malformed.urdf")]
struct Arm {}

fn main() {}
