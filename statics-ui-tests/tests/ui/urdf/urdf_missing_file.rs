// The URDF file does not exist. (An absolute path keeps this test independent of the build
// directory; a relative path is resolved against the directory of the crate's Cargo.toml.)
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "/nonexistent/robots/arm.urdf")]
struct Arm {}

fn main() {}
