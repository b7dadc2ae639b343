// A free joint makes its body the floating base, so it must be in a body directly under
// <worldbody>.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_free_nested.xml")]
struct NestedFree {}

fn main() {}
