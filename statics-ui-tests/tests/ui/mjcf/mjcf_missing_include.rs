// An <include> whose file does not exist: the position is the include's.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_missing_include.xml")]
struct Arm {}

fn main() {}
