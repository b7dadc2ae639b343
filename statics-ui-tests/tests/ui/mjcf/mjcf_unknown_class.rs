// A childclass that no <default> defines; the message suggests the close name.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_unknown_class.xml")]
struct Arm {}

fn main() {}
