// The constants of `f64::consts` are numbers (`PI`, `std::f64::consts::FRAC_PI_2`, ...); a
// misspelt one is named, with the one that was likely meant.
use constrained_statics::ConstrainedStatics;

#[derive(ConstrainedStatics)]
#[statics(link(base), link(arm, mass = m))]
#[statics(joint(q1, revolute, parent = base, child = arm, axis = z, rpy = [0.0, PI / 2.0, 0.0]))]
#[statics(frame(tip, link = arm, rpy = [core::f64::consts::FRAC_PI_2, 0.0, 0.0]))]
#[statics(constraint(c = q1 - std::f64::consts::FRAC_PI_5))]
struct Pendulum {
    m: f64,
}

fn main() {}
