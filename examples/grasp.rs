//! Three fingertips hold a 0.3 kg object: the grasp matrix, its squeezing forces, and the
//! fingertip forces that hold the object with the least pressing force and with the largest
//! margin to slipping, on the inscribed friction pyramids (the `no_std` solver, on a stack
//! workspace).
//!
//! Conventions (`constrained_statics::contact`): the forces are those the fingers exert **on
//! the object**, each contact's normal is the object's outward surface normal, so a finger
//! presses along `−n`. The fingers must exert, in total, the opposite of the object's weight.
//!
//! Run with `cargo run --example grasp`.

use constrained_statics::contact::{
    distribute, Contact, ContactProblem, Grasp, Objective, PointContact, Workspace,
};
use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::{SolveError, Wrench};

fn main() -> Result<(), SolveError> {
    // A thumb on one side of a 6 cm wide object, two fingers on the other, friction μ = 0.5.
    let mu = 0.5;
    let fingers = [
        PointContact::new(Vector3::new(-0.03, 0.0, 0.0), -Vector3::x(), mu)?,
        PointContact::new(Vector3::new(0.03, 0.02, 0.01), Vector3::x(), mu)?,
        PointContact::new(Vector3::new(0.03, -0.02, 0.01), Vector3::x(), mu)?,
    ];
    let com = Vector3::new(0.0, 0.0, -0.02);
    let grasp = Grasp::new(&fingers, com)?;
    let (squeezes, count) = grasp.internal_forces::<9>()?;
    println!("grasp matrix G (6 x 9), about the centre of mass (m):");
    println!("{:.3}", grasp.matrix::<9>()?);
    println!("{count} internal (squeezing) forces span ker G; the first, per finger (N per unit):");
    for i in 0..fingers.len() {
        let f = squeezes.fixed_view::<3, 1>(3 * i, 0);
        println!("  finger {i}: ({:+.3}, {:+.3}, {:+.3})", f[0], f[1], f[2]);
    }

    // The object's weight, 0.3 kg · 9.81 m/s², acts at its centre of mass.
    let weight = SVector::<f64, 6>::new(0.0, 0.0, -0.3 * 9.81, 0.0, 0.0, 0.0);
    let contacts = fingers.map(Contact::Point);
    let problem = ContactProblem::new(&contacts, grasp.load(weight)?);
    let (mut cells, mut index) = ([0.0; 4096], [0usize; 64]);
    let mut out = [Wrench::zero(); 3];
    for (name, objective) in [
        ("least pressing force", Objective::MinNormalForce),
        (
            "largest slip margin, each finger <= 10 N",
            Objective::MaxMargin {
                normal_force_limit: 10.0,
            },
        ),
    ] {
        let mut ws = Workspace::new(&mut cells, &mut index);
        let d = distribute(&problem, objective, &mut ws, &mut out)?;
        println!(
            "\n{name}: objective {:.4} N, {} pivots",
            d.objective, d.iterations
        );
        for (i, (c, w)) in contacts.iter().zip(&out).enumerate() {
            println!(
                "  finger {i}: force ({:+.3}, {:+.3}, {:+.3}) N, presses {:.3} N, uses {:.1} % of its cone",
                w.force.x,
                w.force.y,
                w.force.z,
                c.pressing_force(w),
                100.0 * c.friction_usage(w)
            );
        }
        let held: Vec<_> = out.iter().map(|w| w.force).collect();
        let total = grasp.wrench_on_object(&held);
        println!(
            "  wrench on the object (N, N·m): ({:+.3}, {:+.3}, {:+.3}; {:+.1e}, {:+.1e}, {:+.1e}), balance residual {:.1e}",
            total[0], total[1], total[2], total[3], total[4], total[5], d.residual
        );
    }
    Ok(())
}
