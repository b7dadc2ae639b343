// `urdf_mass` for a link the file does not have (`uper` for `upper`).
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/ui/robots/arm.urdf", urdf_mass(uper = m_upper))]
struct Arm {
    m_upper: f64,
}

fn main() {}
