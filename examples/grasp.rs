//! Three fingertips hold a 0.3 kg object: the grasp matrix, its squeezing forces, and the
//! fingertip forces that hold the object with the least pressing force and with the largest
//! margin to slipping, on the inscribed friction pyramids (the `no_std` solver, on a stack
//! workspace).
//!
//! Conventions (`constrained_statics::contact`): the forces are those the fingers exert **on
//! the object**, each contact's normal is the object's outward surface normal, so a finger
//! presses along `−n`. The fingers must exert, in total, the opposite of the object's weight.
//!
//! Run with `cargo run --example grasp [-- PATH]`: it also draws the object, the fingertips,
//! their friction cones and the least-pressing-force answer's forces (a front and a top view)
//! into `PATH.svg` (default `target/grasp.svg`).

use constrained_statics::contact::{
    distribute, Contact, ContactProblem, Grasp, Objective, PointContact, Workspace,
};
use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::Wrench;
use plotters::prelude::*;

/// The drawn object: a box of half-sizes 3 × 4 × 4 cm centred on its centre of mass (the
/// fingertips touch its ±x faces).
const HALF: [f64; 3] = [0.03, 0.04, 0.04];

fn main() -> Result<(), Box<dyn std::error::Error>> {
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
    let mass = 0.3;
    let weight = SVector::<f64, 6>::new(0.0, 0.0, -mass * 9.81, 0.0, 0.0, 0.0);
    let contacts = fingers.map(Contact::Point);
    let problem = ContactProblem::new(&contacts, grasp.load(weight)?);
    let (mut cells, mut index) = ([0.0; 4096], [0usize; 64]);
    let mut out = [Wrench::zero(); 3];
    let mut least = [Wrench::zero(); 3];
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
        // Checked, not trusted: the fingers hold the weight, each force inside its cone.
        let off = (total + weight).norm();
        assert!(off <= 1e-9 * weight.norm(), "unbalanced by {off} N");
        assert!(d.residual <= 1e-9, "balance residual {}", d.residual);
        assert!(contacts.iter().zip(&out).all(|(c, w)| c.contains(w, 1e-9)));
        if objective == Objective::MinNormalForce {
            least = out;
        }
    }

    // The squeeze the grasp needs at this μ: the least pressing forces that hold the object.
    let pressing: Vec<f64> = contacts
        .iter()
        .zip(&least)
        .map(|(c, w)| c.pressing_force(w))
        .collect();
    let total: f64 = pressing.iter().sum();
    let w = mass * 9.81;
    println!(
        "\nsqueezing force needed at μ = {mu} (inscribed pyramids): the thumb presses {:.3} N against the fingers' {:.3} + {:.3} N, {total:.3} N in all",
        pressing[0], pressing[1], pressing[2]
    );
    // Friction carries the whole weight, Σ ‖f_t‖ ≥ W with ‖f_t‖ ≤ μ f_n: no grasp at this μ
    // presses less than W/μ in all (the exact cones' bound; the pyramids can only need more).
    println!(
        "  lower bound W/μ = {:.3} N (exact cones); the thumb's push balances the fingers' ({:+.1e} N)",
        w / mu,
        pressing[0] - pressing[1] - pressing[2]
    );
    assert!(total >= w / mu * (1.0 - 1e-12));
    assert!((pressing[0] - pressing[1] - pressing[2]).abs() <= 1e-9);

    let stem = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/grasp".to_string());
    let svg = format!("{stem}.svg");
    draw(&svg, &fingers, &least, com)?;
    println!("\n  written: {svg}");
    Ok(())
}

/// A front view (x–z) and a top view (x–y): the box, the fingertips, each cone of the forces a
/// fingertip may exert (its projection, into the object), and the forces (5 mm per newton).
fn draw(
    path: &str,
    fingers: &[PointContact],
    forces: &[Wrench],
    com: Vector3<f64>,
) -> Result<(), Box<dyn std::error::Error>> {
    const SCALE: f64 = 0.005;
    let root = SVGBackend::new(path, (1000, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "Three fingertips holding 0.3 kg with the least pressing force: forces (red, 5 mm per N), friction cones (cyan)",
        ("sans-serif", 18),
    )?;
    let (front, top) = root.split_horizontally(500);
    for (area, (axis, name)) in [(front, (2, "z, up (m)")), (top, (1, "y, left (m)"))] {
        let mut chart = ChartBuilder::on(&area)
            .caption(
                if axis == 2 { "front view" } else { "top view" },
                ("sans-serif", 15),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(55)
            .build_cartesian_2d(-0.1..0.1, -0.1..0.1)?;
        chart.configure_mesh().x_desc("x (m)").y_desc(name).draw()?;
        let (cx, cv) = (com.x, com[axis]);
        let (hx, hv) = (HALF[0], HALF[axis]);
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![
                    (cx - hx, cv - hv),
                    (cx + hx, cv - hv),
                    (cx + hx, cv + hv),
                    (cx - hx, cv + hv),
                    (cx - hx, cv - hv),
                ],
                BLACK.stroke_width(2),
            )))?
            .label("object, 0.3 kg")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
        chart
            .draw_series(std::iter::once(Cross::new(
                (cx, cv),
                6,
                BLUE.stroke_width(2),
            )))?
            .label("centre of mass")
            .legend(|(x, y)| Cross::new((x + 10, y), 5, BLUE.stroke_width(2)));
        for (i, (finger, w)) in fingers.iter().zip(forces).enumerate() {
            let p = finger.position();
            let base = (p.x, p[axis]);
            // The cone's edges in this plane: into the object (−n), at ±atan μ (3 cm long).
            let n = -finger.normal();
            let edge = |sign: f64| {
                let (a, b) = (n.x, sign * finger.mu() * n.x.abs());
                let len = (a * a + b * b).sqrt();
                (base.0 + 0.03 * a / len, base.1 + 0.03 * b / len)
            };
            chart.draw_series(std::iter::once(PathElement::new(
                vec![edge(1.0), base, edge(-1.0)],
                ShapeStyle::from(&CYAN).stroke_width(2),
            )))?;
            let tip = (base.0 + SCALE * w.force.x, base.1 + SCALE * w.force[axis]);
            chart.draw_series(std::iter::once(PathElement::new(
                vec![base, tip],
                RED.stroke_width(2),
            )))?;
            chart.draw_series([
                Circle::new(base, 4, BLACK.filled()),
                Circle::new(tip, 2, RED.filled()),
            ])?;
            let label = format!("{i}: ({:+.2}, {:+.2}) N", w.force.x, w.force[axis]);
            let at = (
                if p.x < 0.0 { -0.098 } else { 0.035 },
                base.1 + 0.012 * (i as f64) - 0.03,
            );
            chart.draw_series(std::iter::once(Text::new(label, at, ("sans-serif", 12))))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()?;
    }
    root.present()?;
    Ok(())
}
