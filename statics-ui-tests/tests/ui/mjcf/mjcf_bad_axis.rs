// A joint axis needs three numbers.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_bad_axis.xml")]
struct Arm {}

fn main() {}
