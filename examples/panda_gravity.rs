//! Gravity compensation of a Franka Emika Panda read from its URDF at compile time: the joint
//! torques that hold the arm still in its "ready" pose, with the hand, and with a payload in it.
//!
//! Run with `cargo run --example panda_gravity`; `cargo run --example panda_gravity -- --report`
//! first prints what the derive made of the file (`MODEL_REPORT`).

use constrained_statics::nalgebra::SVector;
use constrained_statics::ConstrainedStatics;
use std::f64::consts::PI;

/// The Panda of `tests/robots/panda.urdf` (7 revolute joints, the hand's prismatic finger joint;
/// the second finger mimics the first). The hand's mass is a run-time parameter, so a grasped
/// payload can be added to it.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
struct Panda {
    /// Mass of the hand and whatever it holds, kg (0.73 in the file).
    m_hand: f64,
}

fn print_torques(label: &str, tau: &SVector<f64, 8>) {
    println!("{label}");
    for (name, t) in Panda::JOINT_NAMES.iter().zip(tau.iter()) {
        let unit = if name.contains("finger") { "N" } else { "N·m" };
        println!("  {name:<20} {t:>10.4} {unit}");
    }
}

fn main() {
    if std::env::args().any(|a| a == "--report") {
        println!("{}", Panda::MODEL_REPORT);
    }
    // The "ready" pose, fingers 2 cm open.
    let ready = [
        0.0,
        -PI / 4.0,
        0.0,
        -3.0 * PI / 4.0,
        0.0,
        PI / 2.0,
        PI / 4.0,
        0.02,
    ];
    let q = SVector::<f64, 8>::from(ready);
    println!("Panda in the ready pose q = [0, −π/4, 0, −3π/4, 0, π/2, π/4] rad, fingers at 0.02 m");
    let tcp = Panda::frame("panda_hand_tcp").expect("a URDF link is a frame");
    let robot = Panda { m_hand: 0.73 };
    let p = robot.frame_position(tcp, &q);
    println!(
        "tool centre point at ({:.4}, {:.4}, {:.4}) m, potential energy {:.4} J",
        p.x,
        p.y,
        p.z,
        robot.potential(&q)
    );
    print_torques(
        "gravity-compensation torques g(q), hand 0.73 kg:",
        &robot.gravity_torque(&q),
    );
    let loaded = Panda { m_hand: 0.73 + 1.5 };
    print_torques(
        "with 1.5 kg more at the hand's centre of mass (a grasped payload):",
        &loaded.gravity_torque(&q),
    );
}
