// A file that still needs xacro is refused at the first piece of xacro markup.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/xacro_leftover.urdf")]
struct Arm;

fn main() {}
