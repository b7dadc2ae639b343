// A joint of the file names a parent link the file does not have (`base_lnk`).
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/unknown_parent.urdf")]
struct Arm {}

fn main() {}
