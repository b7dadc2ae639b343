//! Force distribution with exact friction cones (feature `socp`, Clarabel): hand cases, the
//! pyramid bound, KKT conditions and failure modes.
//!
//! `cargo test -p statics-runtime --features socp --test contact_socp`

use nalgebra::{DMatrix, DVector, Rotation3, Vector3};
use statics_runtime::contact::socp::{self, SocpDistribution};
use statics_runtime::contact::{
    distribute, Contact, ContactProblem, Distribution, JointRows, Load, Objective, PointContact,
    SoleContact, Workspace,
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

fn exact(
    p: &ContactProblem<'_>,
    o: Objective,
) -> Result<(SocpDistribution, Vec<Wrench>), SolveError> {
    let mut out = vec![Wrench::zero(); p.contacts.len()];
    let s = socp::distribute(p, o, &mut out)?;
    Ok((s, out))
}

fn pyramid(
    p: &ContactProblem<'_>,
    o: Objective,
) -> Result<(Distribution, Vec<Wrench>), SolveError> {
    let mut cells = vec![0.0; Workspace::cells_needed(p, o)];
    let mut index = vec![0; Workspace::index_needed(p, o)];
    let mut out = vec![Wrench::zero(); p.contacts.len()];
    let d = distribute(p, o, &mut Workspace::new(&mut cells, &mut index), &mut out)?;
    Ok((d, out))
}

/// Polished balance at rounding level, every cone within Clarabel's tolerance.
fn check(p: &ContactProblem<'_>, s: &SocpDistribution, out: &[Wrench]) {
    assert!(
        s.distribution.residual <= 1e-12,
        "residual {:e}",
        s.distribution.residual
    );
    assert!(
        s.residual_before_polish <= 1e-7,
        "before polish {:e}",
        s.residual_before_polish
    );
    let scale = p.load.scale();
    assert!(
        s.cone_violation <= 1e-8 * scale,
        "cone violation {:e}",
        s.cone_violation
    );
    for (c, w) in p.contacts.iter().zip(out) {
        assert!(c.slip_margin(w) >= -1e-8 * scale, "{c:?}: {w:?}");
    }
}

#[test]
fn box_on_a_slope_needs_tan_theta() {
    let theta: f64 = 0.3;
    let w = 50.0 * G;
    let n = [-theta.sin(), 0.0, theta.cos()];
    for (mu, holds) in [(theta.tan() * 1.001, true), (theta.tan() * 0.999, false)] {
        let contacts = [point([0.0; 3], n, mu)];
        let problem = ContactProblem::new(
            &contacts,
            Load::gravity(50.0, Vector3::zeros(), gravity()).unwrap(),
        );
        let result = exact(
            &problem,
            Objective::MaxMargin {
                normal_force_limit: f64::INFINITY,
            },
        );
        if holds {
            let (s, out) = result.unwrap();
            check(&problem, &s, &out);
            let t = mu * w * theta.cos() - w * theta.sin();
            assert!(
                (s.distribution.objective - t).abs() < 1e-7 * w,
                "{} vs {t}",
                s.distribution.objective
            );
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
            assert!((violation - theta.tan() / mu).abs() < 1e-6, "{violation}");
        }
    }
}

#[test]
fn two_finger_squeeze_is_weight_over_two_mu() {
    let (mu, weight) = (0.4, 0.5 * G);
    let contacts = [
        point([-0.03, 0.0, 0.0], [-1.0, 0.0, 0.0], mu),
        point([0.03, 0.0, 0.0], [1.0, 0.0, 0.0], mu),
    ];
    let load = Load::about_origin(nalgebra::SVector::<f64, 6>::new(
        0.0, 0.0, weight, 0.0, 0.0, 0.0,
    ))
    .unwrap();
    let problem = ContactProblem::new(&contacts, load);
    for objective in [Objective::MinNormalForce, Objective::MinForceSquared] {
        let (s, out) = exact(&problem, objective).unwrap();
        check(&problem, &s, &out);
        for (c, w) in contacts.iter().zip(&out) {
            let squeeze = c.pressing_force(w);
            assert!(
                (squeeze - weight / (2.0 * mu)).abs() < 1e-6 * weight,
                "{objective:?}: {squeeze}"
            );
        }
    }
    // The pyramid needs √2 times the squeeze: the exact optimum is better.
    let (d, _) = pyramid(&problem, Objective::MinNormalForce).unwrap();
    let (s, _) = exact(&problem, Objective::MinNormalForce).unwrap();
    assert!((d.objective / s.distribution.objective - 2f64.sqrt()).abs() < 1e-6);
}

fn biped(mu: f64) -> [Contact; 2] {
    [0.1, -0.1].map(|y| {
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
}

/// Symmetric stance: half the weight on each sole, centres of pressure at the centres. With
/// no cone active the optimum of `Σ‖f‖²` is the least-norm balance (KKT: `2f = Mᵀy`).
#[test]
fn biped_standing_symmetric_and_kkt() {
    let contacts = biped(0.8);
    let load = Load::gravity(60.0, Vector3::new(0.0, 0.0, 0.9), gravity()).unwrap();
    let problem = ContactProblem::new(&contacts, load);
    let (s, out) = exact(&problem, Objective::MinForceSquared).unwrap();
    check(&problem, &s, &out);
    for (c, w) in contacts.iter().zip(&out) {
        assert!((c.pressing_force(w) - 30.0 * G).abs() < 1e-6 * G);
        let Contact::Sole(sole) = c else {
            unreachable!()
        };
        assert!(sole.center_of_pressure(w).unwrap().norm() < 1e-8);
    }
    // KKT with inactive cones: the eight corner forces are M⁺ load.
    let mut m = DMatrix::zeros(6, 24);
    let mut k = 0;
    for c in &contacts {
        let Contact::Sole(sole) = c else {
            unreachable!()
        };
        for corner in sole.corners() {
            for axis in 0..3 {
                let e = Vector3::ith(axis, 1.0);
                let mo = corner.cross(&e);
                for r in 0..3 {
                    m[(r, k)] = e[r];
                    m[(r + 3, k)] = mo[r];
                }
                k += 1;
            }
        }
    }
    let least_norm = m.clone().pseudo_inverse(1e-12).unwrap()
        * DVector::from_column_slice(load.wrench().as_slice());
    let objective: f64 = least_norm.norm_squared();
    assert!(
        (s.distribution.objective - objective).abs() < 1e-7 * objective,
        "{} vs {objective}",
        s.distribution.objective
    );
}

/// Quadruped-like stances on uneven ground: the exact optimum is never worse than the
/// pyramid's (min pressing force: ≤; max margin: ≥), and both balance.
#[test]
fn exact_cones_beat_the_inscribed_pyramid() {
    let mut seed = 3u64;
    let mut rnd = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    let mut compared = 0;
    for _ in 0..12 {
        let feet: Vec<Contact> = [(0.3, 0.2), (0.3, -0.2), (-0.3, 0.2), (-0.3, -0.2)]
            .iter()
            .map(|&(x, y)| {
                point(
                    [x, y, 0.05 * rnd()],
                    [0.4 * rnd(), 0.4 * rnd(), 1.0],
                    0.5 + 0.2 * rnd(),
                )
            })
            .collect();
        let com = Vector3::new(0.05 * rnd(), 0.05 * rnd(), 0.4);
        let problem = ContactProblem::new(&feet, Load::gravity(12.0, com, gravity()).unwrap());
        let margin = Objective::MaxMargin {
            normal_force_limit: 200.0,
        };
        for objective in [Objective::MinNormalForce, margin] {
            let (Ok((d, _)), Ok((s, out))) =
                (pyramid(&problem, objective), exact(&problem, objective))
            else {
                continue;
            };
            check(&problem, &s, &out);
            let (lp, socp) = (d.objective, s.distribution.objective);
            match objective {
                Objective::MinNormalForce => assert!(socp <= lp + 1e-7 * lp.abs(), "{socp} > {lp}"),
                _ => assert!(socp >= lp - 1e-7 * lp.abs().max(1.0), "{socp} < {lp}"),
            }
            compared += 1;
        }
    }
    assert!(compared >= 12, "{compared}");
}

/// Two feet of a one-joint leg (see tests/contact.rs): the torque objective lowers |τ| below
/// the force objective's, and a tight limit is diagnosed.
#[test]
fn torque_objective_and_joint_limit() {
    let feet = [
        point([0.5, 0.0, -0.8], [0.0, 0.0, 1.0], 0.6),
        point([-0.5, 0.0, -0.8], [0.0, 0.0, 1.0], 0.6),
    ];
    let load = Load::gravity(10.0, Vector3::new(0.2, 0.0, 0.0), gravity()).unwrap();
    let v = Vector3::y().cross(&Vector3::new(0.5, 0.0, -0.8));
    let columns = [[v.x, v.y, v.z, 0.0, 1.0, 0.0], [0.0; 6]];
    let (tau0, big) = ([0.0], [1e3]);
    let rows = JointRows {
        tau0: &tau0,
        limit: &big,
        columns: &columns,
    };
    let problem = ContactProblem::new(&feet, load).with_joints(rows);
    let (s_force, out_force) = exact(&problem, Objective::MinForceSquared).unwrap();
    check(&problem, &s_force, &out_force);
    let (s_tau, out_tau) = exact(&problem, Objective::MinTorqueSquared).unwrap();
    check(&problem, &s_tau, &out_tau);
    let (tf, tt) = (rows.torque(0, &out_force), rows.torque(0, &out_tau));
    assert!(tt.abs() < tf.abs(), "{tt} vs {tf}");
    assert!((s_tau.distribution.objective - tt * tt).abs() < 1e-6 * (1.0 + tt * tt));
    // The least |τ|: the back foot's friction (0.6 · 29.43 N) pulls the front foot's x force.
    let tight = [tt.abs() * 0.99];
    let rows = JointRows {
        tau0: &tau0,
        limit: &tight,
        columns: &columns,
    };
    let result = exact(
        &ContactProblem::new(&feet, load).with_joints(rows),
        Objective::MinNormalForce,
    );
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
    let loose = [tt.abs() * 1.01];
    let rows = JointRows {
        tau0: &tau0,
        limit: &loose,
        columns: &columns,
    };
    let (s, out) = exact(
        &ContactProblem::new(&feet, load).with_joints(rows),
        Objective::MinNormalForce,
    )
    .unwrap();
    check(&problem, &s, &out);
    assert!(rows.torque(0, &out).abs() <= loose[0] * (1.0 + 1e-9));
}

#[test]
fn failures() {
    // μ = 0 on a slope slips; the centre of mass beyond the feet is unsupported.
    let slope = [point([0.0; 3], [0.0, 0.5, 1.0], 0.0)];
    let load = Load::gravity(1.0, Vector3::zeros(), gravity()).unwrap();
    let r = exact(
        &ContactProblem::new(&slope, load),
        Objective::MinNormalForce,
    );
    assert!(
        matches!(
            r,
            Err(SolveError::ContactsInfeasible {
                cause: Infeasibility::Slipping,
                index: 0,
                ..
            })
        ),
        "{r:?}"
    );
    let contacts = biped(0.7);
    let load = Load::gravity(60.0, Vector3::new(0.3, 0.0, 0.9), gravity()).unwrap();
    let r = exact(
        &ContactProblem::new(&contacts, load),
        Objective::MinForceSquared,
    );
    assert!(
        matches!(
            r,
            Err(SolveError::ContactsInfeasible {
                cause: Infeasibility::Unsupported,
                index: 4,
                ..
            })
        ),
        "{r:?}"
    );
    // Unbounded margin, torque objective without joints, a wrong output length.
    let fingers = [
        point([-0.03, 0.0, 0.0], [-1.0, 0.0, 0.0], 0.4),
        point([0.03, 0.0, 0.0], [1.0, 0.0, 0.0], 0.4),
    ];
    let hold = Load::about_origin(nalgebra::SVector::<f64, 6>::new(
        0.0, 0.0, 4.0, 0.0, 0.0, 0.0,
    ))
    .unwrap();
    let r = exact(
        &ContactProblem::new(&fingers, hold),
        Objective::MaxMargin {
            normal_force_limit: f64::INFINITY,
        },
    );
    assert!(matches!(r, Err(SolveError::InvalidOption { .. })), "{r:?}");
    let r = exact(
        &ContactProblem::new(&fingers, hold),
        Objective::MinTorqueSquared,
    );
    assert!(matches!(r, Err(SolveError::InvalidOption { .. })));
    let mut one = [Wrench::zero()];
    let r = socp::distribute(
        &ContactProblem::new(&fingers, hold),
        Objective::MinNormalForce,
        &mut one,
    );
    assert!(matches!(r, Err(SolveError::WrongLength { .. })));
}
