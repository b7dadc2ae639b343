//! A Unitree A1 (its public URDF, `tests/robots/corpus/a1.urdf`) standing still: on flat
//! ground, on a 20° slope where friction decides, and with one foot lifted, where the region
//! its centre of mass may be in shrinks from the support rectangle to a triangle.
//!
//! The derive reads the file with the trunk as the base (the legs' 12 joints are the
//! coordinates); standing, the trunk is held by the feet alone, so the contacts must exert the
//! robot's whole weight (`Load::gravity` of `total_mass` and `center_of_mass`), and the joints
//! carry `τ = g(q) + Σ J_footᵀ w_foot` (the joint columns of the feet's Jacobians), within the
//! file's effort limits. Axes are the trunk's: on the slope, gravity is tilted instead of the
//! ground. Forces are those the feet exert on the ground (`constrained_statics::contact`'s
//! convention): a foot standing pushes down.
//!
//! Every answer is then checked with the same file read with a **free trunk**
//! (`base = floating`, [`FloatingBase`](constrained_statics::FloatingBase)): the trunk posed in the world so that the world's
//! gravity is the field used here, the feet's wrenches turned into world axes, and
//! `floating_actuator_torque` must leave the six base rows (what the feet fail to balance)
//! at zero and give the same joint torques. That description's gravity torque comes from its
//! own recursion over the links, not from the total mass and centre of mass the solver used.
//!
//! Run with `cargo run --example quadruped_stand [-- PATH]`: it also draws the support
//! regions, the centre of mass and the flat-ground foot forces (top view) into `PATH.svg`
//! (default `target/quadruped_stand.svg`).

use constrained_statics::contact::{
    com_region, com_region_cells, distribute, Contact, ContactProblem, Distribution, JointRows,
    Load, Objective, PointContact, RegionOptions, Workspace,
};
use constrained_statics::nalgebra::{
    Isometry3, SVector, Translation3, UnitQuaternion, Vector2, Vector3,
};
use constrained_statics::{ConstrainedStatics, SolveError, Wrench};
use plotters::prelude::*;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/a1.urdf")]
struct A1;

/// The same file with the trunk free: its functions take the trunk's pose in the world, and
/// the feet are wrench sites and the only frames with frame functions.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/a1.urdf", base = floating)]
#[statics(frames = [FR_foot, FL_foot, RR_foot, RL_foot])]
#[statics(wrench(FR_foot, FL_foot, RR_foot, RL_foot))]
struct A1Free;

/// A foot's position and the wrench it exerts on the ground.
type FootForce = (Vector3<f64>, Wrench);

const FEET: [&str; 4] = ["FR_foot", "FL_foot", "RR_foot", "RL_foot"];

/// The standing pose: hips straight, thighs 0.8 rad forward, knees bent 1.6 rad.
fn stance() -> SVector<f64, 12> {
    SVector::from_fn(|i, _| [0.0, 0.8, -1.6][i % 3])
}

/// Every foot's contact with the ground below it (normal +z in trunk axes), and its joint
/// columns, for the feet in `standing`.
fn feet(
    q: &SVector<f64, 12>,
    mu: f64,
    standing: &[usize],
) -> Result<(Vec<Contact>, Vec<[f64; 6]>), SolveError> {
    let mut contacts = Vec::new();
    let mut columns = Vec::new();
    for &i in standing {
        let f = A1::frame(FEET[i]).expect("a foot frame");
        let p = A1.frame_position(f, q);
        contacts.push(Contact::Point(PointContact::new(p, Vector3::z(), mu)?));
        let j = A1.frame_jacobian(f, q);
        columns.extend((0..12).map(|c| core::array::from_fn(|r| j[(r, c)])));
    }
    Ok((contacts, columns))
}

/// Distributes the weight under `gravity` over the feet in `standing`, with the largest margin
/// to slipping; prints forces, torques and margins.
fn stand(
    title: &str,
    gravity: Vector3<f64>,
    mu: f64,
    standing: &[usize],
) -> Result<(Distribution, Vec<FootForce>), SolveError> {
    let q = stance();
    let (contacts, columns) = feet(&q, mu, standing)?;
    let load = Load::gravity(A1.total_mass::<f64>(), A1.center_of_mass(&q), gravity)?;
    let tau0 = gravity_torque(&q, gravity);
    let limit: Vec<f64> = A1::JOINT_LIMITS.iter().map(|l| l.effort).collect();
    let joints = JointRows {
        tau0: tau0.as_slice(),
        limit: &limit,
        columns: &columns,
    };
    let problem = ContactProblem::new(&contacts, load).with_joints(joints);
    let objective = Objective::MaxMargin {
        normal_force_limit: 200.0,
    };
    let mut cells = vec![0.0; Workspace::cells_needed(&problem, objective)];
    let mut index = vec![0; Workspace::index_needed(&problem, objective)];
    let mut out = vec![Wrench::zero(); contacts.len()];
    println!("\n{title} (μ = {mu}):");
    let d = distribute(
        &problem,
        objective,
        &mut Workspace::new(&mut cells, &mut index),
        &mut out,
    );
    let d = match d {
        Ok(d) => d,
        Err(e) => {
            println!("  cannot stand: {e}");
            return Err(e);
        }
    };
    for ((&i, c), w) in standing.iter().zip(&contacts).zip(&out) {
        println!(
            "  {:8} pushes ({:+6.1}, {:+6.1}, {:+6.1}) N, {:5.1} N into the ground, {:4.1} % of its friction",
            FEET[i],
            w.force.x,
            w.force.y,
            w.force.z,
            c.pressing_force(w),
            100.0 * c.friction_usage(w)
        );
    }
    let tau: Vec<f64> = (0..12).map(|j| joints.torque(j, &out)).collect();
    for (leg, t) in tau.chunks(3).enumerate() {
        println!(
            "  {} leg: hip {:+6.2}, thigh {:+6.2}, calf {:+6.2} N·m (limit {} N·m)",
            &FEET[leg][..2],
            t[0],
            t[1],
            t[2],
            limit[3 * leg]
        );
    }
    println!(
        "  slip margin {:.2} N, balance residual {:.1e} of the load, {} pivots",
        d.slip_margin, d.residual, d.iterations
    );
    // What the answer must satisfy, checked here rather than trusted: balance, cones, limits.
    assert!(d.residual <= 1e-9, "balance residual {}", d.residual);
    assert!(contacts.iter().zip(&out).all(|(c, w)| c.contains(w, 1e-9)));
    assert!(tau.iter().zip(&limit).all(|(t, l)| t.abs() <= *l));
    let (unbalanced, joints_apart) = free_trunk_check(&q, gravity, standing, &out, &tau);
    println!(
        "  free trunk: base rows of τ = g + Σ Jᵀw {unbalanced:.1e} of the weight, joint rows \
         {joints_apart:.1e} N·m from the above"
    );
    assert!(unbalanced <= 1e-9 && joints_apart <= 1e-9);
    let forces = contacts.iter().map(Contact::reference).zip(out).collect();
    Ok((d, forces))
}

/// The answer seen by the free-trunk description ([`A1Free`]): the trunk turned so that the
/// world's gravity (the file's `−9.81 z`) is `gravity` in trunk axes, and placed anywhere; the
/// feet's wrenches (trunk axes, at the feet) turned into world axes. Returns the largest base
/// row of `floating_actuator_torque` over the weight, and the largest difference of its joint
/// rows from `tau`.
fn free_trunk_check(
    q: &SVector<f64, 12>,
    gravity: Vector3<f64>,
    standing: &[usize],
    out: &[Wrench],
    tau: &[f64],
) -> (f64, f64) {
    let down = Vector3::new(0.0, 0.0, -9.81);
    let turn = UnitQuaternion::rotation_between(&gravity, &down).expect("gravity is not up");
    let trunk = Isometry3::from_parts(Translation3::new(0.4, -1.3, 0.32), turn);
    let wrenches: [Wrench; 4] = core::array::from_fn(|i| {
        standing
            .iter()
            .zip(out)
            .find(|(&s, _)| s == i)
            .map_or(Wrench::zero(), |(_, w)| {
                Wrench::exerted_by_robot(turn * w.force, turn * w.moment)
            })
    });
    let t = A1Free.floating_actuator_torque(&trunk, q, &wrenches, &SVector::zeros());
    let weight = A1Free.total_mass::<f64>() * gravity.norm();
    let unbalanced = t.rows(0, 6).amax() / weight;
    let joints = t.fixed_rows::<12>(6);
    let apart = joints.iter().zip(tau).map(|(a, b)| (a - b).abs());
    (unbalanced, apart.fold(0.0, f64::max))
}

/// The joint part of the gravity torque under `gravity` (trunk axes): the derived robot's
/// gravity is the file's `−9.81 z`; a tilted field is its rotation, and the weight's torque is
/// linear in the field, `g(q) = −Σ mᵢ J_cᵢᵀ g⃗`, so it is `−M J_cᵀ g⃗`.
fn gravity_torque(q: &SVector<f64, 12>, gravity: Vector3<f64>) -> SVector<f64, 12> {
    -A1.total_mass::<f64>() * A1.center_of_mass_jacobian(q).transpose() * gravity
}

/// The centre-of-mass region of the feet in `standing` (flat ground, μ), and whether the
/// robot's centre of mass is inside it.
fn region(standing: &[usize], mu: f64) -> Result<Vec<Vector2<f64>>, SolveError> {
    let q = stance();
    let (contacts, _) = feet(&q, mu, standing)?;
    let (n_cells, n_index) = com_region_cells(&contacts);
    let (mut cells, mut index) = (vec![0.0; n_cells], vec![0; n_index]);
    let r = com_region(
        &contacts,
        RegionOptions::default(),
        &mut Workspace::new(&mut cells, &mut index),
    )?;
    let c = A1.center_of_mass(&q);
    let c = Vector2::new(c.x, c.y);
    let inside = r.contains(c, 0.0);
    print!(
        "  {} feet: {} vertices, area {:.4} m², centre of mass ({:+.4}, {:+.4}) m {}; vertices",
        standing.len(),
        r.vertices().len(),
        r.area(),
        c.x,
        c.y,
        if inside { "inside" } else { "OUTSIDE" }
    );
    for v in r.vertices() {
        print!(" ({:+.3}, {:+.3})", v.x, v.y);
    }
    println!();
    Ok(r.vertices().to_vec())
}

/// Top view: the regions (four feet, three feet), the centre of mass, and each foot's
/// horizontal force on flat ground as an arrow (1 cm per newton).
fn draw(
    path: &str,
    regions: &[(&str, Vec<Vector2<f64>>, RGBColor)],
    com: Vector2<f64>,
    forces: &[FootForce],
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (720, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Unitree A1 standing: where its centre of mass may be (top view)",
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-0.3..0.3, -0.25..0.25)?;
    chart
        .configure_mesh()
        .x_desc("x, forward (m)")
        .y_desc("y, left (m)")
        .draw()?;
    for (label, vertices, colour) in regions {
        let mut ring: Vec<(f64, f64)> = vertices.iter().map(|v| (v.x, v.y)).collect();
        ring.extend(ring.first().copied());
        let style = ShapeStyle::from(colour).stroke_width(2);
        chart
            .draw_series(std::iter::once(PathElement::new(ring, style)))?
            .label(*label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    for (p, w) in forces {
        let tip = (p.x + 0.01 * w.force.x, p.y + 0.01 * w.force.y);
        chart.draw_series([
            Circle::new((p.x, p.y), 5, BLACK.filled()),
            Circle::new(tip, 2, RED.filled()),
        ])?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(p.x, p.y), tip],
            RED.stroke_width(2),
        )))?;
    }
    chart
        .draw_series(std::iter::once(Cross::new(
            (com.x, com.y),
            8,
            BLUE.stroke_width(3),
        )))?
        .label("centre of mass")
        .legend(|(x, y)| Cross::new((x + 10, y), 6, BLUE.stroke_width(3)));
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let q = stance();
    let c = A1.center_of_mass(&q);
    println!(
        "Unitree A1, {:.2} kg, centre of mass ({:+.4}, {:+.4}, {:+.4}) m in trunk axes, standing at q = (0, 0.8, -1.6) per leg",
        A1.total_mass::<f64>(),
        c.x,
        c.y,
        c.z
    );
    let down = Vector3::new(0.0, 0.0, -9.81);
    // The gravity torque through the centre of mass is the derived one in the file's field.
    let through_com = gravity_torque(&q, down);
    assert!((through_com - A1.gravity_torque(&q)).norm() <= 1e-12 * through_com.norm());
    let all = [0, 1, 2, 3];
    let (_, flat) = stand("Flat ground, four feet", down, 0.6, &all)?;
    // Facing uphill on a 20° slope: in the trunk's axes gravity points down the slope (−x) and
    // into it. Each foot needs a friction of tan 20° = 0.364.
    let slope = 20f64.to_radians();
    let tilted = 9.81 * Vector3::new(-slope.sin(), 0.0, -slope.cos());
    stand("20° slope, four feet", tilted, 0.6, &all)?;
    let slippery = stand("20° slope, four feet, slippery", tilted, 0.3, &all);
    assert!(slippery.is_err(), "μ = 0.3 < tan 20° cannot hold the robot");
    println!("\nWhere the centre of mass may be (flat ground, μ = 0.6):");
    let four = region(&all, 0.6)?;
    let three = region(&[1, 2, 3], 0.6)?;
    // Standing on three feet needs the centre of mass inside their triangle.
    stand(
        "Flat ground, front-right foot lifted",
        down,
        0.6,
        &[1, 2, 3],
    )?;
    let stem = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/quadruped_stand".to_string());
    let svg = format!("{stem}.svg");
    draw(
        &svg,
        &[
            ("four feet", four, GREEN),
            ("front-right foot lifted", three, MAGENTA),
        ],
        Vector2::new(c.x, c.y),
        &flat,
    )?;
    println!("\n  written: {svg}");
    Ok(())
}
