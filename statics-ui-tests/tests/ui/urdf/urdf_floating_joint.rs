// A floating joint joins the world (the root link) to the base: one in the middle of the tree
// is refused at its line.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/floating_not_root.urdf")]
struct ArmWithFreeTool {}

fn main() {}
