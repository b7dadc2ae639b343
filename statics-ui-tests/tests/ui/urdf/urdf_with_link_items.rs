// The URDF file describes every link and joint: `link(...)` items cannot be added to it.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/arm.urdf")]
#[statics(link(tool, mass = m_tool))]
struct Arm {
    m_tool: f64,
}

fn main() {}
