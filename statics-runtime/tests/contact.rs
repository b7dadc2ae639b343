//! Contact models, force distribution on linearised cones and the centre-of-mass region,
//! against hand results (the `no_std` path; the exact cones are in `contact_socp.rs`).

use nalgebra::{Rotation3, SVector, Vector2, Vector3};
use statics_runtime::contact::{
    com_region, com_region_cells, distribute, Contact, ContactProblem, Distribution, Grasp,
    JointRows, Load, Objective, PointContact, RegionOptions, SoleContact, Workspace,
};
use statics_runtime::solve::Infeasibility;
use statics_runtime::{SolveError, Wrench};

const G: f64 = 9.81;

fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -G)
}

fn point(p: [f64; 3], n: [f64; 3], mu: f64) -> Contact {
    Contact::Point(PointContact::new(Vector3::from(p), Vector3::from(n), mu).unwrap())
}

/// Solves with a heap workspace of the exact size.
fn solve(
    problem: &ContactProblem<'_>,
    objective: Objective,
) -> Result<(Distribution, Vec<Wrench>), SolveError> {
    let mut cells = vec![0.0; Workspace::cells_needed(problem, objective)];
    let mut index = vec![0; Workspace::index_needed(problem, objective)];
    let mut out = vec![Wrench::zero(); problem.contacts.len()];
    let d = distribute(
        problem,
        objective,
        &mut Workspace::new(&mut cells, &mut index),
        &mut out,
    )?;
    Ok((d, out))
}

/// Balance to rounding and every wrench in its cone.
fn check_solution(problem: &ContactProblem<'_>, d: &Distribution, out: &[Wrench]) {
    assert!(d.residual <= 1e-12, "residual {:e}", d.residual);
    let scale = problem.load.scale();
    for (c, w) in problem.contacts.iter().zip(out) {
        // The pyramid solver's soles satisfy the closed-form face matrix itself.
        let inside = match c {
            Contact::Sole(s) => s.contains(w, 1e-12),
            Contact::Point(p) => p.contains(w, 1e-9 * scale),
        };
        assert!(inside, "{c:?} does not hold {w:?}");
    }
}

/// A unit-free rotation taking the sole's z to a slope tilted by `theta` about y.
fn slope(theta: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::y_axis(), theta)
}

// ---------------------------------------------------------------- contact models

#[test]
fn point_cone_pressing_and_pulling() {
    let c = PointContact::new(Vector3::zeros(), Vector3::new(0.0, 0.0, 2.0), 0.5).unwrap();
    assert_eq!(c.normal(), Vector3::z());
    let inside = Wrench::force(Vector3::new(3.0, 4.0, -10.0)); // ‖f_t‖ = 5 = μ f_n
    assert!(c.contains(&inside, 1e-12));
    assert!((c.friction_usage(&inside) - 1.0).abs() < 1e-15);
    assert!(!c.contains(&Wrench::force(Vector3::new(3.1, 4.0, -10.0)), 1e-9));
    assert!(!c.contains(&Wrench::force(Vector3::new(0.0, 0.0, 1.0)), 1e-9)); // pulls
    assert!(!c.contains(
        &Wrench::exerted_by_robot(Vector3::new(0.0, 0.0, -1.0), Vector3::x()),
        1e-9
    ));
    for e in c.pyramid_edges() {
        let w = Wrench::force(e);
        assert!((c.pressing_force(&e) - 1.0).abs() < 1e-15);
        assert!((c.friction_usage(&w) - 1.0).abs() < 1e-12); // edges on the cone
    }
    let [t1, t2] = c.tangents();
    assert!(t1.dot(&t2).abs() < 1e-15 && (t1.cross(&t2) - c.normal()).norm() < 1e-15);
}

#[test]
fn bad_contacts_are_errors() {
    let zero = PointContact::new(Vector3::zeros(), Vector3::new(0.0, 0.0, 1e-12), 0.5);
    assert!(matches!(zero, Err(SolveError::InvalidOption { .. })));
    let nan = PointContact::new(Vector3::new(f64::NAN, 0.0, 0.0), Vector3::z(), 0.5);
    assert!(matches!(nan, Err(SolveError::NonFiniteInput { .. })));
    let mu = PointContact::new(Vector3::zeros(), Vector3::z(), -0.1);
    assert!(matches!(mu, Err(SolveError::InvalidOption { .. })));
    let sole = SoleContact::new(Vector3::zeros(), Rotation3::identity(), 0.0, 0.05, 0.5);
    assert!(matches!(sole, Err(SolveError::InvalidOption { .. })));
    let sole = SoleContact::new(
        Vector3::zeros(),
        Rotation3::identity(),
        0.1,
        0.05,
        f64::INFINITY,
    );
    assert!(matches!(sole, Err(SolveError::NonFiniteInput { .. })));
    assert!(Load::gravity(f64::NAN, Vector3::zeros(), gravity()).is_err());
    assert!(Grasp::new(&[], Vector3::zeros()).is_err());
}

/// A deterministic generator in [−1, 1] (no dependency).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

fn sole_at(theta: f64) -> SoleContact {
    let r = slope(theta) * Rotation3::from_axis_angle(&Vector3::z_axis(), 0.3);
    SoleContact::new(Vector3::new(0.2, -0.1, 0.05), r, 0.11, 0.06, 0.8).unwrap()
}

#[test]
fn sole_face_matrix_holds_every_corner_edge_and_their_sums() {
    // V ⊆ H: the 16 edges and random non-negative combinations satisfy U w ≤ 0, and each
    // face row is tight on at least five edges (so it is a facet, not a loose bound).
    let sole = sole_at(0.2);
    let u = sole.face_matrix();
    let edges = sole.edges();
    let mut tight = [0usize; 16];
    for e in &edges {
        let v = u * sole.reaction_in_sole_axes(&Wrench::from_vector(e));
        assert!(v.max() <= 1e-14, "edge outside: {}", v.max());
        for r in 0..16 {
            if v[r].abs() <= 1e-14 {
                tight[r] += 1;
            }
        }
    }
    assert!(
        tight.iter().all(|&t| t >= 5),
        "tight edges per face: {tight:?}"
    );
    let mut rng = Lcg(7);
    for _ in 0..200 {
        let mut w = SVector::<f64, 6>::zeros();
        for e in &edges {
            w += e * (rng.next() + 1.0);
        }
        assert!(sole.contains(&Wrench::from_vector(&w), 1e-13));
    }
}

#[test]
fn sole_face_matrix_points_are_corner_combinations() {
    // H ⊆ V: a wrench with U w ≤ 0 is balanced by the four corners' pyramids (an LP), and one
    // just outside a face is not.
    let sole = sole_at(-0.15);
    let u = sole.face_matrix();
    let contacts = [Contact::Sole(sole)];
    let mut rng = Lcg(11);
    let (mut inside, mut outside) = (0, 0);
    for _ in 0..400 {
        // Sole axes reaction: a pressing force of 100 N, random shear, tilts and yaw.
        let f = Vector3::new(40.0 * rng.next(), 40.0 * rng.next(), 100.0);
        let m = Vector3::new(6.0 * rng.next(), 11.0 * rng.next(), 8.0 * rng.next());
        let reaction = SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z);
        let worst = (u * reaction).max();
        let r = sole.rotation();
        let w = Wrench::exerted_by_robot(-(r * f), -(r * m));
        let load = Load::about_origin(contacts[0].about_origin(&w)).unwrap();
        let result = solve(
            &ContactProblem::new(&contacts, load),
            Objective::MinNormalForce,
        );
        if worst <= -1e-6 {
            let (d, out) = result.expect("inside the face matrix but not a corner combination");
            assert!(d.residual < 1e-12);
            assert!((out[0].to_vector() - w.to_vector()).norm() < 1e-9);
            inside += 1;
        } else if worst >= 1e-6 {
            assert!(result.is_err(), "outside a face by {worst} but balanced");
            outside += 1;
        }
    }
    assert!(
        inside > 40 && outside > 40,
        "{inside} inside, {outside} outside"
    );
}

#[test]
fn sole_center_of_pressure_and_yaw_bounds() {
    let sole = SoleContact::new(Vector3::zeros(), Rotation3::identity(), 0.1, 0.05, 0.6).unwrap();
    // 100 N pressing at (0.1, 0.05): the corner, margin 0.
    let p = Vector3::new(0.1, 0.05, 0.0);
    let f = Vector3::new(0.0, 0.0, -100.0);
    let w = Wrench::exerted_by_robot(f, p.cross(&f));
    let cop = sole.center_of_pressure(&w).unwrap();
    assert!((cop - Vector2::new(0.1, 0.05)).norm() < 1e-15);
    assert!(sole.cop_margin(&w).abs() < 1e-15);
    // Centred, pure pressing: yaw bound μ_p (X + Y) f_z either way.
    let w = Wrench::force(f);
    let (lo, hi) = sole.yaw_bounds(&w);
    let expected = 0.6 / 2f64.sqrt() * 0.15 * 100.0;
    assert!((hi - expected).abs() < 1e-12 && (lo + expected).abs() < 1e-12);
    assert_eq!(sole.center_of_pressure(&Wrench::zero()), None);
}

#[test]
fn grasp_matrix_and_internal_forces() {
    let fingers = [
        PointContact::new(Vector3::new(0.05, 0.0, 0.0), Vector3::x(), 0.5).unwrap(),
        PointContact::new(
            Vector3::new(-0.025, 0.04, 0.0),
            Vector3::new(-0.5, 0.8, 0.0),
            0.5,
        )
        .unwrap(),
        PointContact::new(
            Vector3::new(-0.025, -0.04, 0.01),
            Vector3::new(-0.5, -0.8, 0.1),
            0.5,
        )
        .unwrap(),
    ];
    let grasp = Grasp::new(&fingers, Vector3::new(0.0, 0.0, 0.01)).unwrap();
    let g = grasp.matrix::<9>().unwrap();
    assert!(grasp.matrix::<6>().is_err());
    let (basis, count) = grasp.internal_forces::<9>().unwrap();
    assert_eq!(count, 3);
    for c in 0..count {
        let v = basis.column(c).into_owned();
        assert!((g * v).norm() < 1e-13);
        let forces: Vec<_> = (0..3)
            .map(|i| Vector3::new(v[3 * i], v[3 * i + 1], v[3 * i + 2]))
            .collect();
        assert!(grasp.wrench_on_object(&forces).norm() < 1e-13);
    }
    let gram = basis.columns(0, 3).transpose() * basis.columns(0, 3);
    assert!((gram - nalgebra::Matrix3::identity()).norm() < 1e-13);
}

// ---------------------------------------------------------------- force distribution, hand cases

/// A box of weight W on a slope of angle θ (one sole): the friction needed is tan θ for the
/// cone, √2 tan θ for the inscribed pyramid whose faces are along the slope.
#[test]
fn box_on_a_slope_needs_tan_theta() {
    let theta: f64 = 0.3;
    let w = 50.0 * G;
    let needed = 2f64.sqrt() * theta.tan();
    for (mu, holds) in [
        (needed * (1.0 + 1e-6), true),
        (needed * (1.0 - 1e-6), false),
    ] {
        let sole = SoleContact::new(Vector3::zeros(), slope(theta), 0.2, 0.2, mu).unwrap();
        let contacts = [Contact::Sole(sole)];
        let com = slope(theta) * Vector3::new(0.0, 0.0, 0.1);
        let problem = ContactProblem::new(&contacts, Load::gravity(50.0, com, gravity()).unwrap());
        let result = solve(
            &problem,
            Objective::MaxMargin {
                normal_force_limit: f64::INFINITY,
            },
        );
        if holds {
            let (d, out) = result.unwrap();
            check_solution(&problem, &d, &out);
            // margin t = √2 (μ/√2 W cos θ − W sin θ) ≈ 0; the exact cone's margin is larger.
            let t = 2f64.sqrt() * (mu / 2f64.sqrt() * w * theta.cos() - w * theta.sin());
            assert!((d.objective - t).abs() < 1e-9 * w, "{} vs {t}", d.objective);
            let exact = mu * w * theta.cos() - w * theta.sin();
            assert!((d.slip_margin - exact).abs() < 1e-9 * w);
        } else {
            let Err(SolveError::ContactsInfeasible {
                cause,
                index,
                violation,
            }) = result
            else {
                panic!("{result:?}")
            };
            assert_eq!((cause, index), (Infeasibility::Slipping, 0));
            // The relaxed solution uses tan θ / μ of the cone: just above 1/√2·(1 + 1e-6)⁻¹·√2.
            assert!((violation - theta.tan() / mu).abs() < 1e-9, "{violation}");
        }
    }
}

/// Two fingers squeezing a box of weight W across x: the least squeeze is W / (2μ) per finger
/// for the cone, √2 times that for the pyramid (its faces are along the weight).
#[test]
fn two_finger_squeeze() {
    let (mu, mass) = (0.4, 0.5);
    let weight = mass * G;
    let fingers = [
        PointContact::new(Vector3::new(-0.03, 0.0, 0.0), -Vector3::x(), mu).unwrap(),
        PointContact::new(Vector3::new(0.03, 0.0, 0.0), Vector3::x(), mu).unwrap(),
    ];
    let grasp = Grasp::new(&fingers, Vector3::zeros()).unwrap();
    let load = grasp
        .load(SVector::<f64, 6>::new(0.0, 0.0, -weight, 0.0, 0.0, 0.0))
        .unwrap();
    let contacts = fingers.map(Contact::Point);
    let problem = ContactProblem::new(&contacts, load);
    let (d, out) = solve(&problem, Objective::MinNormalForce).unwrap();
    check_solution(&problem, &d, &out);
    let squeeze = 2f64.sqrt() * weight / (2.0 * mu);
    assert!(
        (d.objective - 2.0 * squeeze).abs() < 1e-9 * weight,
        "{}",
        d.objective
    );
    for (c, w) in contacts.iter().zip(&out) {
        assert!((c.pressing_force(w) - squeeze).abs() < 1e-9 * weight);
        assert!((w.force.z - weight / 2.0).abs() < 1e-9 * weight); // fingers lift half each
    }
    let held: Vec<_> = out.iter().map(|w| w.force).collect();
    let on_object = grasp.wrench_on_object(&held);
    assert!((on_object - SVector::<f64, 6>::new(0.0, 0.0, weight, 0.0, 0.0, 0.0)).norm() < 1e-9);
    // Without a cap on the squeeze, the margin grows without bound: an error, not a loop.
    let unbounded = solve(
        &problem,
        Objective::MaxMargin {
            normal_force_limit: f64::INFINITY,
        },
    );
    assert!(matches!(unbounded, Err(SolveError::InvalidOption { .. })));
    // With a cap of 20 N, the margin is the cap's friction less the pyramid's share of W/2.
    let (d, out) = solve(
        &problem,
        Objective::MaxMargin {
            normal_force_limit: 20.0,
        },
    )
    .unwrap();
    check_solution(&problem, &d, &out);
    let t = 2f64.sqrt() * (mu / 2f64.sqrt() * 20.0 - weight / 2.0);
    assert!(
        (d.objective - t).abs() < 1e-9 * weight,
        "{} vs {t}",
        d.objective
    );
}

fn biped(com: Vector3<f64>, mu: f64) -> [Contact; 2] {
    [0.1, -0.1]
        .map(|y| {
            Contact::Sole(
                SoleContact::new(
                    Vector3::new(0.0, y, 0.0),
                    Rotation3::identity(),
                    0.1,
                    0.05,
                    mu,
                )
                .unwrap(),
            )
        })
        .map(|c| {
            let _ = com;
            c
        })
}

#[test]
fn biped_standing_symmetric() {
    let com = Vector3::new(0.0, 0.0, 0.9);
    let contacts = biped(com, 0.7);
    let load = Load::gravity(60.0, com, gravity()).unwrap();
    let problem = ContactProblem::new(&contacts, load);
    let (d, out) = solve(&problem, Objective::MinNormalForce).unwrap();
    check_solution(&problem, &d, &out);
    assert!((d.objective - 60.0 * G).abs() < 1e-9 * 60.0 * G);
    // The weight splits evenly about x = 0 only in moment: each sole's CoP stays inside.
    assert!(d.cop_nearest_edge.unwrap().1 >= -1e-12);
    // Max margin: no shear is needed, so the margin is the friction of the capped load.
    let (d, out) = solve(
        &problem,
        Objective::MaxMargin {
            normal_force_limit: 60.0 * G,
        },
    )
    .unwrap();
    check_solution(&problem, &d, &out);
    assert!(d.objective > 0.0 && d.slip_margin >= d.objective - 1e-9);
}

#[test]
fn com_outside_the_feet_is_unsupported() {
    let com = Vector3::new(0.3, 0.0, 0.9); // 20 cm beyond the toes
    let contacts = biped(com, 0.7);
    let problem = ContactProblem::new(&contacts, Load::gravity(60.0, com, gravity()).unwrap());
    let result = solve(&problem, Objective::MinNormalForce);
    let Err(SolveError::ContactsInfeasible {
        cause,
        index,
        violation,
    }) = result
    else {
        panic!("{result:?}")
    };
    assert_eq!(cause, Infeasibility::Unsupported);
    assert_eq!(index, 4, "the moment about y cannot be met"); // tipping forward
    assert!(violation > 0.0);
}

#[test]
fn frictionless_slope_slips() {
    let contacts = [point([0.0; 3], [0.0, 0.5, 1.0], 0.0)];
    let problem = ContactProblem::new(
        &contacts,
        Load::gravity(1.0, Vector3::new(0.0, 0.0, 0.0), gravity()).unwrap(),
    );
    let result = solve(&problem, Objective::MinNormalForce);
    assert!(
        matches!(
            result,
            Err(SolveError::ContactsInfeasible { cause: Infeasibility::Slipping, index: 0, violation })
                if violation.is_infinite()
        ),
        "{result:?}"
    );
    // On flat ground the same frictionless contact holds.
    let flat = [point([0.0; 3], [0.0, 0.0, 1.0], 0.0)];
    let problem = ContactProblem::new(
        &flat,
        Load::gravity(1.0, Vector3::zeros(), gravity()).unwrap(),
    );
    let (d, out) = solve(&problem, Objective::MinNormalForce).unwrap();
    check_solution(&problem, &d, &out);
}

/// A leg of one joint at the origin about y, its foot at (0.5, 0, −0.8): the joint's torque is
/// the moment of the foot's force about the joint, τ = ((p − 0) × f)_y.
#[test]
fn joint_limit_is_reported_and_respected() {
    let feet = [
        point([0.5, 0.0, -0.8], [0.0, 0.0, 1.0], 0.6),
        point([-0.5, 0.0, -0.8], [0.0, 0.0, 1.0], 0.6),
    ];
    let com = Vector3::new(0.2, 0.0, 0.0);
    let load = Load::gravity(10.0, com, gravity()).unwrap();
    // J column of joint y at the origin for a foot at p: linear v = ω × p = ŷ × p, angular ŷ.
    let col = |p: Vector3<f64>| {
        let v = Vector3::y().cross(&p);
        [v.x, v.y, v.z, 0.0, 1.0, 0.0]
    };
    let columns = [col(Vector3::new(0.5, 0.0, -0.8)), [0.0; 6]];
    let tau0 = [0.0];
    for (limit, feasible) in [(100.0, true), (20.0, false)] {
        let limits = [limit];
        let rows = JointRows {
            tau0: &tau0,
            limit: &limits,
            columns: &columns,
        };
        let problem = ContactProblem::new(&feet, load).with_joints(rows);
        let result = solve(&problem, Objective::MinNormalForce);
        if feasible {
            let (d, out) = result.unwrap();
            check_solution(&problem, &d, &out);
            let tau = rows.torque(0, &out);
            // Front foot carries 0.7 W straight down: τ = (p × f)_y = −0.5·(−68.67)... ≤ limit.
            assert!(tau.abs() <= limit + 1e-9, "{tau}");
            let (j, ratio) = d.joint_nearest_limit.unwrap();
            assert_eq!(j, 0);
            assert!((ratio - tau.abs() / limit).abs() < 1e-12);
        } else {
            assert!(
                matches!(
                    result,
                    Err(SolveError::ContactsInfeasible {
                        cause: Infeasibility::JointLimit,
                        index: 0,
                        ..
                    })
                ),
                "{result:?}"
            );
        }
    }
}

#[test]
fn bad_problems_are_errors() {
    let contacts = [point([0.0; 3], [0.0, 0.0, 1.0], 0.5)];
    let load = Load::gravity(1.0, Vector3::zeros(), gravity()).unwrap();
    let problem = ContactProblem::new(&contacts, load);
    let (mut cells, mut index) = ([0.0; 8], [0usize; 64]);
    let mut out = [Wrench::zero()];
    let r = distribute(
        &problem,
        Objective::MinNormalForce,
        &mut Workspace::new(&mut cells, &mut index),
        &mut out,
    );
    assert!(matches!(r, Err(SolveError::WrongLength { .. })));
    let mut two = [Wrench::zero(); 2];
    let (mut cells, mut index) = ([0.0; 4096], [0usize; 64]);
    let r = distribute(
        &problem,
        Objective::MinNormalForce,
        &mut Workspace::new(&mut cells, &mut index),
        &mut two,
    );
    assert!(matches!(r, Err(SolveError::WrongLength { .. })));
    let r = solve(&problem, Objective::MinForceSquared);
    assert!(matches!(r, Err(SolveError::InvalidOption { .. })));
    let r = solve(
        &problem,
        Objective::MaxMargin {
            normal_force_limit: -1.0,
        },
    );
    assert!(matches!(r, Err(SolveError::InvalidOption { .. })));
    let weights = [-1.0];
    let r = solve(
        &ContactProblem {
            contact_weights: Some(&weights),
            ..problem
        },
        Objective::MinNormalForce,
    );
    assert!(matches!(r, Err(SolveError::InvalidOption { .. })));
    let tau0 = [f64::NAN];
    let rows = JointRows {
        tau0: &tau0,
        limit: &[1.0],
        columns: &[[0.0; 6]],
    };
    let r = solve(&problem.with_joints(rows), Objective::MinNormalForce);
    assert!(matches!(r, Err(SolveError::NonFiniteInput { .. })));
}

/// A control loop: the centre of mass sways over four feet; each tick starts from the last
/// tick's basis. Same optima as cold solves, fewer pivots.
#[test]
fn warm_start_follows_a_swaying_load() {
    let feet = [(0.3, 0.2), (0.3, -0.2), (-0.3, 0.2), (-0.3, -0.2)]
        .map(|(x, y)| point([x, y, 0.0], [0.1 * x, -0.1 * y, 1.0], 0.6));
    let objective = Objective::MaxMargin {
        normal_force_limit: 150.0,
    };
    let probe = ContactProblem::new(
        &feet,
        Load::gravity(12.0, Vector3::zeros(), gravity()).unwrap(),
    );
    let mut cells = vec![0.0; Workspace::cells_needed(&probe, objective)];
    let mut index = vec![0; Workspace::index_needed(&probe, objective)];
    let mut ws = Workspace::new(&mut cells, &mut index);
    let (mut warm_pivots, mut cold_pivots, mut warm_ticks) = (0, 0, 0);
    for tick in 0..60 {
        let s = tick as f64 * 0.1;
        let com = Vector3::new(0.1 * s.sin(), 0.08 * (0.7 * s).cos(), 0.4);
        let problem = ContactProblem::new(&feet, Load::gravity(12.0, com, gravity()).unwrap());
        let mut out = [Wrench::zero(); 4];
        let d = distribute(&problem, objective, &mut ws, &mut out).unwrap();
        check_solution(&problem, &d, &out);
        let (cold, cold_out) = solve(&problem, objective).unwrap();
        assert!(!cold.warm_started);
        assert!(
            (d.objective - cold.objective).abs() < 1e-9 * 12.0 * G,
            "tick {tick}"
        );
        check_solution(&problem, &cold, &cold_out);
        if d.warm_started {
            warm_ticks += 1;
            warm_pivots += d.iterations;
            cold_pivots += cold.iterations;
        }
    }
    assert!(warm_ticks >= 30, "{warm_ticks} warm ticks");
    assert!(
        warm_pivots < cold_pivots,
        "{warm_pivots} warm vs {cold_pivots} cold pivots"
    );
    println!("{warm_ticks} warm ticks: {warm_pivots} pivots, cold {cold_pivots}");
}

/// 400 random stances (four point feet on uneven ground, or two tilted soles), two objectives:
/// every answer balances to rounding and lies in its linearised cones. (Seed 3's 25th stance
/// once ruined the tableau through a 6e-9 pivot: the ratio test now prefers large pivots.)
#[test]
fn random_stances_balance_to_rounding() {
    let mut rng = Lcg(3);
    let (mut solved, mut worst) = (0, 0.0f64);
    for k in 0..400 {
        let contacts: Vec<Contact> = if k % 2 == 0 {
            [(0.3, 0.2), (0.3, -0.2), (-0.3, 0.2), (-0.3, -0.2)]
                .iter()
                .map(|&(x, y)| {
                    let p = [x, y, 0.05 * rng.next()];
                    point(
                        p,
                        [0.4 * rng.next(), 0.4 * rng.next(), 1.0],
                        0.5 + 0.2 * rng.next(),
                    )
                })
                .collect()
        } else {
            [0.1, -0.1]
                .iter()
                .map(|&y| {
                    let c = Vector3::new(0.02 * rng.next(), y, 0.02 * rng.next());
                    let r = Rotation3::from_euler_angles(
                        0.1 * rng.next(),
                        0.1 * rng.next(),
                        0.3 * rng.next(),
                    );
                    Contact::Sole(SoleContact::new(c, r, 0.11, 0.06, 0.7).unwrap())
                })
                .collect()
        };
        let com = Vector3::new(0.03 * rng.next(), 0.03 * rng.next(), 0.6);
        let problem = ContactProblem::new(&contacts, Load::gravity(30.0, com, gravity()).unwrap());
        for objective in [
            Objective::MinNormalForce,
            Objective::MaxMargin {
                normal_force_limit: 400.0,
            },
        ] {
            match solve(&problem, objective) {
                Ok((d, out)) => {
                    check_solution(&problem, &d, &out);
                    worst = worst.max(d.residual);
                    solved += 1;
                }
                Err(SolveError::ContactsInfeasible { .. }) => {}
                Err(e) => panic!("stance {k}: {e}"),
            }
        }
    }
    assert!(solved >= 600, "{solved} solved");
    println!("{solved} solved, worst balance residual {worst:.1e} of the load");
}

// ---------------------------------------------------------------- centre-of-mass region

fn region(contacts: &[Contact]) -> statics_runtime::contact::ComRegion {
    let (c, i) = com_region_cells(contacts);
    let (mut cells, mut index) = (vec![0.0; c], vec![0; i]);
    com_region(
        contacts,
        RegionOptions::default(),
        &mut Workspace::new(&mut cells, &mut index),
    )
    .unwrap()
}

/// Can the contacts hold a unit weight with its centre of mass at `(x, y)`?
fn can_stand(contacts: &[Contact], p: Vector2<f64>) -> bool {
    let load = Load::gravity(
        1.0,
        Vector3::new(p.x, p.y, 0.7),
        Vector3::new(0.0, 0.0, -1.0),
    )
    .unwrap();
    match solve(
        &ContactProblem::new(contacts, load),
        Objective::MinNormalForce,
    ) {
        Ok((d, _)) => d.residual < 1e-9,
        Err(SolveError::ContactsInfeasible { .. }) => false,
        Err(e) => panic!("{e}"),
    }
}

/// Each edge: feasible just inside its midpoint, infeasible just outside.
fn check_edges(contacts: &[Contact], region: &statics_runtime::contact::ComRegion) {
    let v = region.vertices();
    for k in 0..v.len() {
        let (a, b) = (v[k], v[(k + 1) % v.len()]);
        let e = b - a;
        let n = Vector2::new(e.y, -e.x) / e.norm();
        let mid = (a + b) / 2.0;
        assert!(can_stand(contacts, mid - n * 1e-6), "inside edge {k} fails");
        assert!(
            !can_stand(contacts, mid + n * 1e-6),
            "outside edge {k} holds"
        );
        assert!(can_stand(contacts, a), "vertex {k} fails");
    }
}

#[test]
fn flat_ground_region_is_the_support_polygon() {
    // Five feet, one inside the hull of the other four.
    let feet = [[0.0, 0.0], [0.6, -0.1], [0.7, 0.5], [0.1, 0.4], [0.3, 0.2]]
        .map(|[x, y]| point([x, y, 0.0], [0.0, 0.0, 1.0], 2.0));
    let r = region(&feet);
    assert!(r.exact && r.bounded);
    assert_eq!(r.vertices().len(), 4, "{:?}", r.vertices());
    // Shoelace area of the hull (0,0), (0.6,−0.1), (0.7,0.5), (0.1,0.4).
    let hull = [[0.0, 0.0], [0.6, -0.1], [0.7, 0.5], [0.1, 0.4]];
    let mut area = 0.0;
    for k in 0..4 {
        let (p, q) = (hull[k], hull[(k + 1) % 4]);
        area += (p[0] * q[1] - p[1] * q[0]) / 2.0;
    }
    assert!((r.area() - area).abs() < 1e-12, "{} vs {area}", r.area());
    for h in hull {
        assert!(r
            .vertices()
            .iter()
            .any(|v| (v - Vector2::new(h[0], h[1])).norm() < 1e-12));
    }
    check_edges(&feet, &r);
}

#[test]
fn soles_region_is_their_hull() {
    let com = Vector3::zeros();
    let r = region(&biped(com, 0.7));
    assert!(r.exact);
    // Hull of two 0.2 × 0.1 soles at y = ±0.1: 0.2 × 0.3.
    assert!((r.area() - 0.06).abs() < 1e-12, "{}", r.area());
    check_edges(&biped(com, 0.7), &r);
}

#[test]
fn feet_on_slopes_and_a_hand_on_a_wall_change_the_region() {
    // Two feet on slopes facing each other (a V-shaped valley), low friction.
    let slopes = [
        point([-0.3, 0.0, 0.1], [0.5, 0.0, 1.0], 0.3),
        point([0.3, 0.2, 0.1], [-0.5, 0.0, 1.0], 0.3),
        point([0.3, -0.2, 0.1], [-0.5, 0.0, 1.0], 0.3),
        point([-0.3, 0.3, 0.0], [0.0, 0.0, 1.0], 0.3),
    ];
    let r = region(&slopes);
    assert!(r.exact && r.bounded);
    check_edges(&slopes, &r);
    let hull_area = 0.5 * 0.6 * 0.4 + 0.5 * 0.1 * 0.6; // (−0.3,0),(0.3,−0.2),(0.3,0.2),(−0.3,0.3)
    assert!(
        (r.area() - hull_area).abs() > 1e-3,
        "{} vs {hull_area}",
        r.area()
    );
    // A hand on a wall at x = 1 (normal −x) lets the centre of mass lean past the feet.
    let mut with_hand = vec![
        point([0.0, 0.1, 0.0], [0.0, 0.0, 1.0], 0.5),
        point([0.0, -0.1, 0.0], [0.0, 0.0, 1.0], 0.5),
        point([0.2, 0.1, 0.0], [0.0, 0.0, 1.0], 0.5),
        point([0.2, -0.1, 0.0], [0.0, 0.0, 1.0], 0.5),
    ];
    let feet_only = region(&with_hand);
    with_hand.push(point([1.0, 0.0, 1.2], [-1.0, 0.0, 0.0], 0.5));
    let r = region(&with_hand);
    assert!(r.exact);
    check_edges(&with_hand, &r);
    let furthest = r.vertices().iter().map(|v| v.x).fold(f64::MIN, f64::max);
    assert!(furthest > 0.2 + 1e-3, "the hand does not help: {furthest}");
    assert!(r.area() > feet_only.area() + 1e-3);
}

#[test]
fn no_support_region_is_an_error() {
    // A single wall contact cannot hold a weight.
    let wall = [point([1.0, 0.0, 1.0], [-1.0, 0.0, 0.0], 0.0)];
    let (c, i) = com_region_cells(&wall);
    let (mut cells, mut index) = (vec![0.0; c], vec![0; i]);
    let r = com_region(
        &wall,
        RegionOptions::default(),
        &mut Workspace::new(&mut cells, &mut index),
    );
    assert!(matches!(
        r,
        Err(SolveError::ContactsInfeasible {
            cause: Infeasibility::Unsupported,
            ..
        })
    ));
}

/// Four feet on a slope (gravity tilted by θ in the feet's axes) with too little friction: the
/// diagnosis names the friction needed, the least one that balances on the pyramids over μ,
/// between tan θ / μ (what exact cones need) and √2 tan θ / μ — not the 10³ / μ of the
/// relaxed problem's answer, which may lean on any one foot.
#[test]
fn slipping_feet_report_the_friction_they_need() {
    let (theta, mu) = (20f64.to_radians(), 0.3);
    let contacts = [
        point([0.2, 0.15, 0.0], [0.0, 0.0, 1.0], mu),
        point([0.2, -0.15, 0.0], [0.0, 0.0, 1.0], mu),
        point([-0.2, 0.15, 0.0], [0.0, 0.0, 1.0], mu),
        point([-0.2, -0.15, 0.0], [0.0, 0.0, 1.0], mu),
    ];
    let tilted = G * Vector3::new(-theta.sin(), 0.0, -theta.cos());
    let load = Load::gravity(12.0, Vector3::new(0.0, 0.0, 0.3), tilted).unwrap();
    let problem = ContactProblem::new(&contacts, load);
    let result = solve(
        &problem,
        Objective::MaxMargin {
            normal_force_limit: 500.0,
        },
    );
    let Err(SolveError::ContactsInfeasible {
        cause: Infeasibility::Slipping,
        violation,
        ..
    }) = result
    else {
        panic!("{result:?}")
    };
    let needed = theta.tan() / mu;
    assert!(
        violation >= needed * (1.0 - 1e-6) && violation <= 2f64.sqrt() * needed * (1.0 + 1e-6),
        "{violation} not in [{needed}, √2·{needed}]"
    );
}
