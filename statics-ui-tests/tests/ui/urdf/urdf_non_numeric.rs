// `<mass value="2,5"/>`: a decimal comma.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/non_numeric.urdf")]
struct Arm {}

fn main() {}
