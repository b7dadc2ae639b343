// The MJCF file describes every body and joint: `link(...)` items are refused, and the
// message says how to attach an extra point instead.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/ui/robots/mjcf_pendulum.xml", link(extra, mass = 1.0))]
struct Arm {}

fn main() {}
