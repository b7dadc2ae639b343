// The link above a floating joint is the world: a mass on it would be fixed to the world while
// the robot floats.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/floating_heavy_world.urdf")]
struct HeavyWorld {}

fn main() {}
