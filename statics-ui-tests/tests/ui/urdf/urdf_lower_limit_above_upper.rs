// A <limit> whose lower bound is above its upper bound.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/bad_limit.urdf")]
struct Arm;

fn main() {}
