//! A PAL Robotics Talos humanoid (its public URDF from example-robot-data 6.0.0,
//! `tests/robots/corpus/talos_reduced.urdf`, 32 joints) standing on two flat feet and leaning
//! sideways with its left hand on a wall: contacts that are not coplanar. Its centre of mass
//! is outside the feet's support polygon, so it cannot stand without the wall; the region its
//! centre of mass may be in is no longer the support polygon, and both are printed and drawn.
//!
//! The derive reads the file with the pelvis (`base_link`) as the base, as
//! `quadruped_stand` does with the A1's trunk: standing still, the pelvis is held by the
//! contacts alone, so together they must exert the robot's whole weight (`Load::gravity` of
//! `total_mass` and `center_of_mass`), and the joints carry `τ = g(q) + Σ J_cᵀ w_c` (the joint
//! columns of the contacts' Jacobians), within the file's effort limits. Axes are the
//! pelvis's, which stays upright: `z` up, `x` forward, `y` to the left.
//!
//! - The feet are `SoleContact`s: the URDF's foot collision geometry is a mesh
//!   (`meshes/v2/ankle_X_collision.stl` in the same package, not in this repository); its
//!   points within 2 mm of its lowest face span x ∈ [−0.1077, 0.0965] m and
//!   y ∈ [−0.0620, 0.0621] m in the ankle frame, so the sole is a 0.204 × 0.124 m rectangle
//!   centred 5.6 mm behind `left_sole_link`/`right_sole_link` (0.107 m below the ankle), with
//!   floor friction μ = 0.7.
//! - The hand is a `PointContact` at the gripper's base (`gripper_left_base_link`, on the
//!   forearm's axis) on a vertical wall (normal horizontal, −y) with friction μ = 0.5. The wall
//!   plane is placed through the hand's position, computed from the derived `frame_position`.
//!
//! The answer is checked again with the same file read with a **free pelvis**
//! (`base = floating`, [`FloatingBase`](constrained_statics::FloatingBase)), turned about the
//! vertical and placed elsewhere in the world: with the contact wrenches moved to the frames'
//! origins and turned into world axes, `floating_actuator_torque` must leave its six base rows
//! (what the contacts fail to balance) at zero and give the same joint torques.
//!
//! Forces are those the robot exerts on the floor and the wall (`constrained_statics::contact`'s
//! convention): a foot pushes down, the hand pushes into the wall (+y). The distribution is the
//! one with the largest slip margin on the inscribed pyramids (`distribute`, an LP): its answer
//! is a vertex, so centres of pressure may sit on a sole's edge and a joint at its limit.
//!
//! Run with `cargo run --example humanoid_multicontact [-- PATH]`: it also draws a top view
//! (soles, support polygon, centre-of-mass region, centre of mass, centres of pressure and
//! forces) and a front view (floor, wall, forces and friction cones) into `PATH.svg` (default
//! `target/humanoid_multicontact.svg`).

use constrained_statics::contact::{
    com_region, com_region_cells, distribute, ComRegion, Contact, ContactProblem, Distribution,
    JointRows, Load, Objective, PointContact, RegionOptions, SoleContact, Workspace,
};
use constrained_statics::nalgebra::{
    Isometry3, Matrix3, Rotation3, SMatrix, SVector, Translation3, UnitQuaternion, Vector2, Vector3,
};
use constrained_statics::{ConstrainedStatics, SolveError, Wrench};
use plotters::prelude::*;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/talos_reduced.urdf")]
struct Talos;

/// The same file with the pelvis free; the contacts' frames are wrench sites, in the order of
/// [`stance`]'s contacts, and the only frames with frame functions (`frames`: a smaller
/// expansion).
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/talos_reduced.urdf", base = floating)]
#[statics(frames = [left_sole_link, right_sole_link, gripper_left_base_link])]
#[statics(wrench(left_sole_link, right_sole_link, gripper_left_base_link))]
struct TalosFree;

/// Joint coordinates.
type Q = SVector<f64, 32>;

const GRAVITY: f64 = 9.81;
const FLOOR_MU: f64 = 0.7;
const WALL_MU: f64 = 0.5;
/// The sole rectangle in the ankle's sole frame: centre offset along x, half-length, half-width
/// (m), from the collision mesh's lowest face (module docs).
const SOLE_OFFSET: f64 = -0.0056;
const SOLE_HALF_LENGTH: f64 = 0.102;
const SOLE_HALF_WIDTH: f64 = 0.062;
/// How far (m) the centre of mass is moved inside and outside a region's vertex to test it.
const PROBE: f64 = 1e-3;

/// Sideways lean of both legs (hip roll −LEAN, ankle roll +LEAN keep the soles flat), rad.
const LEAN: f64 = 0.25;
/// Knee bend: hip pitch −BEND, knee +2 BEND, ankle pitch −BEND, rad.
const BEND: f64 = 0.25;
/// Left shoulder abduction toward the wall, rad.
const REACH: f64 = 1.5;

/// The leaning pose: legs bent and rolled to the right under the pelvis (the pelvis, and the
/// centre of mass, shift left toward the wall), left arm raised sideways to the wall.
fn pose() -> Q {
    let mut q = Q::zeros();
    let set = |q: &mut Q, name: &str, value: f64| {
        let i = Talos::JOINT_NAMES
            .iter()
            .position(|n| *n == name)
            .expect("a joint of the file");
        q[i] = value;
    };
    for leg in ["leg_left", "leg_right"] {
        set(&mut q, &format!("{leg}_2_joint"), -LEAN);
        set(&mut q, &format!("{leg}_3_joint"), -BEND);
        set(&mut q, &format!("{leg}_4_joint"), 2.0 * BEND);
        set(&mut q, &format!("{leg}_5_joint"), -BEND);
        set(&mut q, &format!("{leg}_6_joint"), LEAN);
    }
    set(&mut q, "arm_left_2_joint", REACH);
    set(&mut q, "arm_left_4_joint", -0.1);
    set(&mut q, "arm_right_2_joint", -0.1);
    q
}

/// The 6 × 32 Jacobian of the point `frame origin + r` (r in base axes) of a frame: the linear
/// rows gain `ω × r`, i.e. `−[r]× J_ω`.
fn shifted(j: SMatrix<f64, 6, 32>, r: Vector3<f64>) -> SMatrix<f64, 6, 32> {
    let mut out = j;
    let linear = j.fixed_rows::<3>(0) - r.cross_matrix() * j.fixed_rows::<3>(3);
    out.fixed_rows_mut::<3>(0).copy_from(&linear);
    out
}

/// The contacts of the pose: the two soles and, with `hand`, the left hand on the wall; their
/// Jacobians (at each contact's reference point); the wall's `y`.
struct Stance {
    contacts: Vec<Contact>,
    names: Vec<&'static str>,
    jacobians: Vec<SMatrix<f64, 6, 32>>,
    wall_y: f64,
    floor_z: f64,
}

fn stance(q: &Q, hand: bool) -> Result<Stance, SolveError> {
    let mut contacts = Vec::new();
    let mut jacobians = Vec::new();
    let mut names = Vec::new();
    let mut floor_z = 0.0;
    for (name, frame) in [
        ("left foot", "left_sole_link"),
        ("right foot", "right_sole_link"),
    ] {
        let f = Talos::frame(frame).expect("a sole frame");
        let r = Talos.frame_rotation(f, q);
        // Flat on the floor: the rolls and pitches cancel, the sole is level.
        assert!((r - Matrix3::identity()).norm() <= 1e-12, "{name} not flat");
        let offset = r * Vector3::new(SOLE_OFFSET, 0.0, 0.0);
        let centre = Talos.frame_position(f, q) + offset;
        floor_z = centre.z;
        let rotation = Rotation3::from_matrix_unchecked(r);
        contacts.push(Contact::Sole(SoleContact::new(
            centre,
            rotation,
            SOLE_HALF_LENGTH,
            SOLE_HALF_WIDTH,
            FLOOR_MU,
        )?));
        jacobians.push(shifted(Talos.frame_jacobian(f, q), offset));
        names.push(name);
    }
    let f = Talos::frame("gripper_left_base_link").expect("the left hand");
    let p = Talos.frame_position(f, q);
    if hand {
        contacts.push(Contact::Point(PointContact::new(
            p,
            -Vector3::y(),
            WALL_MU,
        )?));
        jacobians.push(Talos.frame_jacobian(f, q));
        names.push("left hand");
    }
    Ok(Stance {
        contacts,
        names,
        jacobians,
        wall_y: p.y,
        floor_z,
    })
}

/// `columns[i · 32 + j]`: column `j` of contact `i`'s Jacobian ([`JointRows`]).
fn columns(jacobians: &[SMatrix<f64, 6, 32>]) -> Vec<[f64; 6]> {
    jacobians
        .iter()
        .flat_map(|j| (0..32).map(move |c| core::array::from_fn(|r| j[(r, c)])))
        .collect()
}

/// Distributes the weight of the robot with its centre of mass at `com` over the contacts
/// (with the joint rows when given): `Ok` when they can hold it.
fn solve(
    contacts: &[Contact],
    com: Vector3<f64>,
    joints: Option<JointRows<'_>>,
    objective: Objective,
    out: &mut [Wrench],
) -> Result<Distribution, SolveError> {
    let load = Load::gravity(
        Talos.total_mass::<f64>(),
        com,
        Vector3::new(0.0, 0.0, -GRAVITY),
    )?;
    let mut problem = ContactProblem::new(contacts, load);
    if let Some(j) = joints {
        problem = problem.with_joints(j);
    }
    let mut cells = vec![0.0; Workspace::cells_needed(&problem, objective)];
    let mut index = vec![0; Workspace::index_needed(&problem, objective)];
    distribute(
        &problem,
        objective,
        &mut Workspace::new(&mut cells, &mut index),
        out,
    )
}

/// The answer seen by the free-pelvis description ([`TalosFree`]): the pelvis turned 0.6 rad
/// about the vertical (gravity stays along −z) and moved; each contact wrench (pelvis axes,
/// about the contact's reference point) moved to its frame's origin and turned into world
/// axes. Returns the largest base row of `floating_actuator_torque` over the weight, and the
/// largest difference of its joint rows from `tau`.
fn free_pelvis_check(q: &Q, s: &Stance, out: &[Wrench], tau: &[f64]) -> (f64, f64) {
    let turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.6);
    let pelvis = Isometry3::from_parts(Translation3::new(2.0, -0.5, 1.1), turn);
    let frames = [
        "left_sole_link",
        "right_sole_link",
        "gripper_left_base_link",
    ];
    let mut wrenches = [Wrench::zero(); 3];
    for ((w, c), (site, frame)) in out
        .iter()
        .zip(&s.contacts)
        .zip(wrenches.iter_mut().zip(frames))
    {
        let f = Talos::frame(frame).expect("a contact frame");
        let lever = c.reference() - Talos.frame_position(f, q);
        let moment = w.moment + lever.cross(&w.force);
        *site = Wrench::exerted_by_robot(turn * w.force, turn * moment);
    }
    let t = TalosFree.floating_actuator_torque(&pelvis, q, &wrenches, &SVector::zeros());
    let weight = TalosFree.total_mass::<f64>() * GRAVITY;
    let joints = t.fixed_rows::<32>(6);
    let apart = joints.iter().zip(tau).map(|(a, b)| (a - b).abs());
    (
        t.fixed_rows::<6>(0).amax() / weight,
        apart.fold(0.0, f64::max),
    )
}

/// The centre-of-mass region of the contacts (their inscribed pyramids, gravity along −z).
fn region(contacts: &[Contact]) -> Result<ComRegion, SolveError> {
    let (n_cells, n_index) = com_region_cells(contacts);
    let (mut cells, mut index) = (vec![0.0; n_cells], vec![0; n_index]);
    com_region(
        contacts,
        RegionOptions::default(),
        &mut Workspace::new(&mut cells, &mut index),
    )
}

/// The convex hull (counter-clockwise) of the soles' corners in the floor plane: the support
/// polygon (Andrew's monotone chain).
fn support_polygon(contacts: &[Contact]) -> Vec<Vector2<f64>> {
    let mut points: Vec<Vector2<f64>> = contacts
        .iter()
        .filter_map(|c| match c {
            Contact::Sole(s) => Some(s.corners()),
            Contact::Point(_) => None,
        })
        .flatten()
        .map(|p| Vector2::new(p.x, p.y))
        .collect();
    points.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let cross = |o: Vector2<f64>, a: Vector2<f64>, b: Vector2<f64>| {
        (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x)
    };
    let mut hull: Vec<Vector2<f64>> = Vec::new();
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &Vector2<f64>>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

fn polygon_area(v: &[Vector2<f64>]) -> f64 {
    (0..v.len())
        .map(|k| {
            let (p, q) = (v[k], v[(k + 1) % v.len()]);
            p.x * q.y - p.y * q.x
        })
        .sum::<f64>()
        / 2.0
}

fn polygon_contains(v: &[Vector2<f64>], p: Vector2<f64>) -> bool {
    (0..v.len()).all(|k| {
        let (a, b) = (v[k], v[(k + 1) % v.len()]);
        (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) >= 0.0
    })
}

fn print_polygon(name: &str, v: &[Vector2<f64>]) {
    print!(
        "  {name}: {} vertices, area {:.4} m²; vertices (x, y) m:",
        v.len(),
        polygon_area(v)
    );
    for p in v {
        print!(" ({:+.3}, {:+.3})", p.x, p.y);
    }
    println!();
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let q = pose();
    let mass = Talos.total_mass::<f64>();
    let weight = mass * GRAVITY;
    let com = Talos.center_of_mass(&q);
    println!(
        "Talos (talos_reduced.urdf, {} joints), {mass:.2} kg ({weight:.1} N), centre of mass ({:+.4}, {:+.4}, {:+.4}) m in pelvis axes",
        Talos::DOF,
        com.x,
        com.y,
        com.z
    );
    println!(
        "  pose: legs rolled {LEAN} rad under the pelvis and bent {BEND} rad (hip −, knee 2×, ankle −), left arm raised {REACH} rad toward the wall"
    );
    let s = stance(&q, true)?;
    println!(
        "  floor at z = {:+.4} m, wall at y = {:+.4} m (through the left hand, {:.3} m above the floor)",
        s.floor_z,
        s.wall_y,
        s.contacts[2].reference().z - s.floor_z
    );

    // The contact wrenches with the largest margin to slipping, joints within their limits.
    let tau0 = Talos.gravity_torque(&q);
    let limit: Vec<f64> = Talos::JOINT_LIMITS.iter().map(|l| l.effort).collect();
    let cols = columns(&s.jacobians);
    let joints = JointRows {
        tau0: tau0.as_slice(),
        limit: &limit,
        columns: &cols,
    };
    let objective = Objective::MaxMargin {
        normal_force_limit: weight,
    };
    let mut out = vec![Wrench::zero(); s.contacts.len()];
    let d = solve(&s.contacts, com, Some(joints), objective, &mut out)?;
    println!("\nLeaning on the wall (floor μ = {FLOOR_MU}, wall μ = {WALL_MU}), largest slip margin, each contact presses at most the weight:");
    let mut cops = Vec::new();
    for ((name, c), w) in s.names.iter().zip(&s.contacts).zip(&out) {
        print!(
            "  {name:10} force ({:+7.1}, {:+7.1}, {:+7.1}) N, presses {:6.1} N, {:4.1} % of its friction",
            w.force.x,
            w.force.y,
            w.force.z,
            c.pressing_force(w),
            100.0 * c.friction_usage(w)
        );
        if let Contact::Sole(sole) = c {
            let cop = sole.center_of_pressure(w).expect("a pressing foot");
            print!(
                "; moment ({:+6.1}, {:+6.1}, {:+6.1}) N·m, centre of pressure ({:+.1}, {:+.1}) mm from the sole centre, {}",
                w.moment.x,
                w.moment.y,
                w.moment.z,
                1e3 * cop.x,
                1e3 * cop.y,
                match 1e3 * sole.cop_margin(w) {
                    m if m.abs() < 1e-6 => "on its edge".to_string(),
                    m => format!("{m:.1} mm inside its edge"),
                }
            );
            let world = sole.center() + sole.rotation() * Vector3::new(cop.x, cop.y, 0.0);
            cops.push(Vector2::new(world.x, world.y));
        }
        println!();
    }
    println!(
        "  slip margin {:.2} N, balance residual {:.1e} of the load, {} pivots",
        d.slip_margin, d.residual, d.iterations
    );

    // Joint torques, from JointRows and again straight from the Jacobians.
    let tau: Vec<f64> = (0..32).map(|j| joints.torque(j, &out)).collect();
    let mut direct = tau0;
    for (j, w) in s.jacobians.iter().zip(&out) {
        direct += j.transpose() * w.to_vector();
    }
    println!("  joint torques (N·m, limit in brackets):");
    for (group, prefix) in [
        ("left leg ", "leg_left"),
        ("right leg", "leg_right"),
        ("left arm ", "arm_left"),
        ("torso    ", "torso"),
    ] {
        print!("    {group}");
        for (j, name) in Talos::JOINT_NAMES.iter().enumerate() {
            if name.starts_with(prefix) {
                print!(" {:+6.1} [{}]", tau[j], limit[j]);
            }
        }
        println!();
    }
    let (worst, share) = (0..32)
        .map(|j| (j, tau[j].abs() / limit[j]))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .expect("joints");
    println!(
        "    nearest its limit: {} at {:.1} % ({:+.2} of {} N·m)",
        Talos::JOINT_NAMES[worst],
        100.0 * share,
        tau[worst],
        limit[worst]
    );

    // Checked here rather than trusted: balance, cones, centres of pressure, torques.
    // Balance, summed here about the centre of mass: the forces add up to the weight and
    // their moments (each wrench's own plus its force's lever) to zero.
    let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
    for (c, w) in s.contacts.iter().zip(&out) {
        force += w.force;
        moment += w.moment + (c.reference() - com).cross(&w.force);
    }
    let residual = (force - Vector3::new(0.0, 0.0, -weight)).norm() + moment.norm();
    assert!(
        residual <= 1e-9 * weight,
        "balance residual {residual} (N, N·m)"
    );
    // The gravity torque the derive generated is the weight's through the centre of mass.
    let through_com =
        -mass * Talos.center_of_mass_jacobian(&q).transpose() * Vector3::new(0.0, 0.0, -GRAVITY);
    assert!((through_com - tau0).norm() <= 1e-12 * tau0.norm());
    for (c, w) in s.contacts.iter().zip(&out) {
        assert!(c.contains(w, 1e-9), "outside its cone: {c:?} {w:?}");
        if let Contact::Sole(sole) = c {
            assert!(sole.contains(w, 1e-9), "outside the sole's wrench cone");
            assert!(
                sole.cop_margin(w) >= -1e-9,
                "centre of pressure outside the sole"
            );
        }
    }
    assert!(tau
        .iter()
        .zip(&limit)
        .all(|(t, l)| t.abs() <= l * (1.0 + 1e-9)));
    assert!(
        (0..32).all(|j| (tau[j] - direct[j]).abs() <= 1e-9 * (1.0 + limit[j])),
        "JointRows::torque against g + Σ Jᵀ w"
    );
    let (unbalanced, joints_apart) = free_pelvis_check(&q, &s, &out, &tau);
    assert!(
        unbalanced <= 1e-9
            && joints_apart <= 1e-9 * (1.0 + limit.iter().copied().fold(0.0, f64::max))
    );
    println!(
        "  checked: balance about the centre of mass to {:.1e} of the weight; every force in its cone, both centres of pressure in their soles; all 32 |τ| within limits; τ from JointRows = g + Σ Jᵀ w; g = −M J_comᵀ g⃗",
        residual / weight
    );
    println!(
        "  free pelvis: base rows of τ = g + Σ Jᵀw {unbalanced:.1e} of the weight, joint rows {joints_apart:.1e} N·m from the above"
    );

    // The support polygon of the feet, and the centre-of-mass regions.
    println!("\nWhere the centre of mass may be (top view, pelvis axes):");
    let feet = stance(&q, false)?;
    let polygon = support_polygon(&feet.contacts);
    print_polygon("support polygon of the soles", &polygon);
    let on_feet = region(&feet.contacts)?;
    let with_hand = region(&s.contacts)?;
    // Coplanar contacts: the region is the support polygon (Bretl & Lall).
    let gap = (on_feet.area() - polygon_area(&polygon)).abs();
    assert!(
        gap <= 1e-9,
        "feet-only region differs from the support polygon by {gap} m²"
    );
    assert!(on_feet.exact && with_hand.exact && with_hand.bounded);
    print_polygon("CoM region, feet only", on_feet.vertices());
    print_polygon(
        "CoM region, feet and hand on the wall",
        with_hand.vertices(),
    );
    let c2 = Vector2::new(com.x, com.y);
    let in_polygon = polygon_contains(&polygon, c2);
    let in_region = with_hand.contains(c2, 0.0);
    println!(
        "  centre of mass ({:+.4}, {:+.4}) m: {} the support polygon ({:.1} mm beyond its left edge), {} the region with the hand",
        c2.x,
        c2.y,
        if in_polygon { "inside" } else { "outside" },
        1e3 * (c2.y - polygon.iter().map(|v| v.y).fold(f64::MIN, f64::max)),
        if in_region { "inside" } else { "OUTSIDE" }
    );
    assert!(!in_polygon && in_region, "the pose must need the wall");
    // Without the hand the robot falls: the feet alone cannot hold it.
    let mut two = vec![Wrench::zero(); 2];
    let refused = solve(
        &feet.contacts,
        com,
        None,
        Objective::MinNormalForce,
        &mut two,
    );
    assert!(
        refused.is_err(),
        "two feet hold a centre of mass outside their polygon"
    );
    println!(
        "  feet alone: {}",
        refused.err().map(|e| e.to_string()).unwrap_or_default()
    );

    // Each vertex of the region with the hand, checked by the force distribution itself: the
    // centre of mass moved 1 mm toward the region's centroid stands, 1 mm away does not.
    let vertices = with_hand.vertices();
    let centroid = vertices.iter().sum::<Vector2<f64>>() / vertices.len() as f64;
    let mut three = vec![Wrench::zero(); 3];
    for v in vertices {
        let out_dir = (v - centroid).normalize();
        let at = |p: Vector2<f64>| Vector3::new(p.x, p.y, com.z);
        let inside = solve(
            &s.contacts,
            at(v - PROBE * out_dir),
            None,
            Objective::MinNormalForce,
            &mut three,
        );
        let outside = solve(
            &s.contacts,
            at(v + PROBE * out_dir),
            None,
            Objective::MinNormalForce,
            &mut three,
        );
        assert!(inside.is_ok(), "{v:?}: 1 mm inside is refused: {inside:?}");
        assert!(outside.is_err(), "{v:?}: 1 mm outside stands");
    }
    println!(
        "  each of its {} vertices checked by `distribute`: {} mm inside stands, {} mm outside is refused",
        vertices.len(),
        1e3 * PROBE,
        1e3 * PROBE
    );

    let stem = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/humanoid_multicontact".to_string());
    let svg = format!("{stem}.svg");
    draw(&svg, &s, &out, &polygon, vertices, com, &cops, &q)?;
    println!("\n  written: {svg}");
    Ok(())
}

/// Closed ring of a polygon, for drawing.
fn ring(v: &[Vector2<f64>]) -> Vec<(f64, f64)> {
    let mut r: Vec<(f64, f64)> = v.iter().map(|p| (p.x, p.y)).collect();
    r.extend(r.first().copied());
    r
}

/// Top view (x forward, y left) and front view (y left, z up, heights above the floor): soles, support polygon, region,
/// centre of mass, centres of pressure; forces as arrows (1 mm per newton), friction cones as
/// their projections in the front view, the robot's frames as stick chains.
#[allow(clippy::too_many_arguments)]
fn draw(
    path: &str,
    s: &Stance,
    forces: &[Wrench],
    polygon: &[Vector2<f64>],
    region: &[Vector2<f64>],
    com: Vector3<f64>,
    cops: &[Vector2<f64>],
    q: &Q,
) -> Result<(), Box<dyn std::error::Error>> {
    const SCALE: f64 = 1e-3;
    let root = SVGBackend::new(path, (1200, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "Talos leaning on a wall with its left hand: forces it exerts (red, 1 mm per N), friction cones (cyan)",
        ("sans-serif", 20),
    )?;
    let (top, rear) = root.split_horizontally(600);

    let mut chart = ChartBuilder::on(&top)
        .caption("top view", ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-0.45..1.2, -0.45..0.6)?;
    chart
        .configure_mesh()
        .x_desc("y, left (m)")
        .y_desc("x, forward (m)")
        .draw()?;
    // Plotted as (y, x): the horizontal axis is y (left), the vertical one x (forward).
    let flip = |p: Vector2<f64>| (p.y, p.x);
    for c in &s.contacts {
        if let Contact::Sole(sole) = c {
            let corners = sole.corners();
            let v: Vec<Vector2<f64>> = [0, 1, 3, 2]
                .iter()
                .map(|&k| Vector2::new(corners[k].x, corners[k].y))
                .collect();
            let r: Vec<(f64, f64)> = ring(&v).into_iter().map(|(x, y)| (y, x)).collect();
            chart.draw_series(std::iter::once(PathElement::new(r, BLACK.stroke_width(1))))?;
        }
    }
    let flipped = |v: &[Vector2<f64>]| -> Vec<(f64, f64)> {
        ring(v).into_iter().map(|(x, y)| (y, x)).collect()
    };
    let green = ShapeStyle::from(&GREEN).stroke_width(2);
    chart
        .draw_series(std::iter::once(PathElement::new(flipped(polygon), green)))?
        .label("support polygon (soles)")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], green));
    let magenta = ShapeStyle::from(&MAGENTA).stroke_width(2);
    chart
        .draw_series(std::iter::once(PathElement::new(flipped(region), magenta)))?
        .label("CoM region, feet + hand")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], magenta));
    let wall = ShapeStyle::from(&BLACK).stroke_width(3);
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(s.wall_y, -0.45), (s.wall_y, 0.3)],
            wall,
        )))?
        .label("wall")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], wall));
    for (c, w) in s.contacts.iter().zip(forces) {
        let p = c.reference();
        let tip = (p.y + SCALE * w.force.y, p.x + SCALE * w.force.x);
        chart.draw_series([
            Circle::new((p.y, p.x), 4, BLACK.filled()),
            Circle::new(tip, 2, RED.filled()),
        ])?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(p.y, p.x), tip],
            RED.stroke_width(2),
        )))?;
    }
    chart
        .draw_series(
            cops.iter()
                .map(|p| Circle::new(flip(*p), 5, BLUE.stroke_width(2))),
        )?
        .label("centres of pressure")
        .legend(|(x, y)| Circle::new((x + 10, y), 4, BLUE.stroke_width(2)));
    chart
        .draw_series(std::iter::once(Cross::new(
            (com.y, com.x),
            8,
            BLUE.stroke_width(3),
        )))?
        .label("centre of mass")
        .legend(|(x, y)| Cross::new((x + 10, y), 6, BLUE.stroke_width(3)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;

    let z0 = s.floor_z;
    let mut chart = ChartBuilder::on(&rear)
        .caption("front view (height above the floor)", ("sans-serif", 16))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-0.55..1.3, -0.9..1.75)?;
    chart
        .configure_mesh()
        .x_desc("y, left (m)")
        .y_desc("z, up (m)")
        .draw()?;
    chart.draw_series([
        PathElement::new(vec![(-0.55, 0.0), (1.3, 0.0)], BLACK.stroke_width(3)),
        PathElement::new(
            vec![(s.wall_y, -0.9), (s.wall_y, 1.75)],
            BLACK.stroke_width(3),
        ),
    ])?;
    for (c, w) in s.contacts.iter().zip(forces) {
        let p = c.reference();
        let base = (p.y, p.z - z0);
        // The cone of forces the contact may exert, projected on the y–z plane (0.25 m long).
        let n = -c.normal();
        let t = Vector3::new(0.0, -n.z, n.y);
        let (nn, tt) = (Vector2::new(n.y, n.z), Vector2::new(t.y, t.z));
        let mu = c.mu();
        let edge = |sign: f64| {
            let e = (nn + tt * (sign * mu)).normalize() * 0.25;
            (base.0 + e.x, base.1 + e.y)
        };
        chart.draw_series(std::iter::once(PathElement::new(
            vec![edge(1.0), base, edge(-1.0)],
            ShapeStyle::from(&CYAN).stroke_width(1),
        )))?;
        let tip = (base.0 + SCALE * w.force.y, base.1 + SCALE * w.force.z);
        chart.draw_series(std::iter::once(PathElement::new(
            vec![base, tip],
            RED.stroke_width(2),
        )))?;
        chart.draw_series([
            Circle::new(base, 4, BLACK.filled()),
            Circle::new(tip, 2, RED.filled()),
        ])?;
        chart.draw_series(std::iter::once(Text::new(
            format!("({:+.0}, {:+.0}) N", w.force.y, w.force.z),
            match c {
                Contact::Point(_) => (base.0 - 0.3, base.1 + 0.08),
                Contact::Sole(_) => (tip.0 + 0.02, tip.1 + 0.04),
            },
            ("sans-serif", 13),
        )))?;
    }
    // The robot as the chains of its frames' origins.
    for chain in [
        &[
            "left_sole_link",
            "leg_left_5_link",
            "leg_left_4_link",
            "leg_left_1_link",
            "base_link",
        ][..],
        &[
            "right_sole_link",
            "leg_right_5_link",
            "leg_right_4_link",
            "leg_right_1_link",
            "base_link",
        ],
        &["base_link", "torso_2_link", "head_1_link", "rgbd_link"],
        &[
            "torso_2_link",
            "arm_left_1_link",
            "arm_left_2_link",
            "arm_left_4_link",
            "arm_left_5_link",
            "gripper_left_base_link",
        ],
        &[
            "torso_2_link",
            "arm_right_1_link",
            "arm_right_2_link",
            "arm_right_4_link",
            "arm_right_5_link",
            "gripper_right_base_link",
        ],
    ] {
        let points = chain.iter().map(|n| {
            let p = Talos.frame_position(Talos::frame(n).expect("a frame"), q);
            (p.y, p.z - z0)
        });
        chart.draw_series(std::iter::once(PathElement::new(
            points.collect::<Vec<_>>(),
            ShapeStyle::from(&BLACK.mix(0.4)).stroke_width(3),
        )))?;
    }
    chart.draw_series(std::iter::once(Cross::new(
        (com.y, com.z - z0),
        8,
        BLUE.stroke_width(3),
    )))?;
    chart.draw_series(std::iter::once(Text::new(
        format!("CoM, {:.1} kg", Talos.total_mass::<f64>()),
        (com.y + 0.02, com.z - z0 + 0.02),
        ("sans-serif", 13),
    )))?;
    root.present()?;
    Ok(())
}
