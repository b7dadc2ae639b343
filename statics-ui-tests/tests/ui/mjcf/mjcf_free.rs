// A floating base is not supported yet.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_free.xml")]
struct Arm {}

fn main() {}
