// Ball joints are refused; the message says how to write one as three hinges.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_ball.xml")]
struct Arm {}

fn main() {}
