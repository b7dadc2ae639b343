//! The contact force problems of `tests/data/contact_cvxpy.json` (written by cvxpy with
//! Clarabel, checked against SCS / HiGHS; see the script beside it) solved by the crate: the
//! exact cones by `socp::distribute` (against cvxpy's Clarabel, 1e-6 relative: it answers to
//! about 1e-8), the inscribed pyramid's LPs by `distribute` (against HiGHS, 1e-8 relative).
//!
//! `cargo test -p statics-runtime --features socp --test contact_cvxpy -- --nocapture`

use nalgebra::{Matrix3, Rotation3, SVector, Vector3};
use serde_json::Value;
use statics_runtime::contact::{
    distribute, socp, Contact, ContactProblem, JointRows, Load, Objective, PointContact,
    SoleContact, Workspace,
};
use statics_runtime::Wrench;

fn vec3(v: &Value) -> Vector3<f64> {
    Vector3::new(
        v[0].as_f64().unwrap(),
        v[1].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    )
}

fn contact(c: &Value) -> Contact {
    let mu = c["mu"].as_f64().unwrap();
    if c["kind"] == "point" {
        return Contact::Point(
            PointContact::new(vec3(&c["position"]), vec3(&c["normal"]), mu).unwrap(),
        );
    }
    let r = &c["rotation"];
    let m = Matrix3::from_fn(|i, j| r[i][j].as_f64().unwrap());
    let x = c["half_length"].as_f64().unwrap();
    let y = c["half_width"].as_f64().unwrap();
    Contact::Sole(
        SoleContact::new(
            vec3(&c["center"]),
            Rotation3::from_matrix_unchecked(m),
            x,
            y,
            mu,
        )
        .unwrap(),
    )
}

fn objective(name: &str) -> Objective {
    match name {
        "min_normal_force" => Objective::MinNormalForce,
        "min_force_squared" => Objective::MinForceSquared,
        "min_torque_squared" => Objective::MinTorqueSquared,
        _ => {
            let cap = name.strip_prefix("max_margin:").unwrap();
            let normal_force_limit = if cap == "inf" {
                f64::INFINITY
            } else {
                cap.parse().unwrap()
            };
            Objective::MaxMargin { normal_force_limit }
        }
    }
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn optima_match_cvxpy() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/contact_cvxpy.json"
    ))
    .unwrap();
    let data: Value = serde_json::from_str(&text).unwrap();
    let (mut worst_exact, mut worst_pyramid, mut compared) = (0.0f64, 0.0f64, 0);
    for case in data["cases"].as_array().unwrap() {
        let contacts: Vec<Contact> = case["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .map(contact)
            .collect();
        let load = Load::about_origin(SVector::<f64, 6>::from_vec(floats(&case["load"]))).unwrap();
        let (tau0, limit, columns);
        let mut problem = ContactProblem::new(&contacts, load);
        if let Some(j) = case.get("joints") {
            tau0 = floats(&j["tau0"]);
            limit = floats(&j["limit"]);
            columns = j["columns"]
                .as_array()
                .unwrap()
                .iter()
                .map(|c| {
                    let v = floats(c);
                    [v[0], v[1], v[2], v[3], v[4], v[5]]
                })
                .collect::<Vec<_>>();
            problem = problem.with_joints(JointRows {
                tau0: &tau0,
                limit: &limit,
                columns: &columns,
            });
        }
        for r in case["results"].as_array().unwrap() {
            assert_eq!(r["status"], "optimal");
            // The pyramid LPs against HiGHS (a simplex: a vertex, like ours), the cones against
            // cvxpy's Clarabel.
            let highs = r["second_solver"] == "HIGHS";
            let reference = r[if highs { "second_value" } else { "value" }]
                .as_f64()
                .unwrap();
            let o = objective(r["objective"].as_str().unwrap());
            let mut out = vec![Wrench::zero(); contacts.len()];
            let ours = if r["model"] == "exact" {
                let s = socp::distribute(&problem, o, &mut out).unwrap();
                assert!(s.distribution.residual < 1e-12);
                s.distribution.objective
            } else if matches!(o, Objective::MinNormalForce | Objective::MaxMargin { .. }) {
                let mut cells = vec![0.0; Workspace::cells_needed(&problem, o)];
                let mut index = vec![0; Workspace::index_needed(&problem, o)];
                let d = distribute(
                    &problem,
                    o,
                    &mut Workspace::new(&mut cells, &mut index),
                    &mut out,
                )
                .unwrap();
                assert!(d.residual < 1e-12);
                d.objective
            } else {
                continue; // quadratic objectives on the pyramid: cvxpy only
            };
            let rel = (ours - reference).abs() / reference.abs().max(1.0);
            println!(
                "{:42} {:20} {:8} ours {ours:.10e} cvxpy {reference:.10e} rel {rel:.1e}",
                case["name"].as_str().unwrap(),
                r["objective"].as_str().unwrap(),
                r["model"].as_str().unwrap()
            );
            if r["model"] == "exact" {
                worst_exact = worst_exact.max(rel);
            } else {
                worst_pyramid = worst_pyramid.max(rel);
            }
            let tolerance = if highs { 1e-8 } else { 1e-6 };
            assert!(rel < tolerance, "{}: {ours} vs {reference}", case["name"]);
            compared += 1;
        }
    }
    println!("worst relative difference: exact {worst_exact:.1e}, pyramid {worst_pyramid:.1e}, {compared} optima");
    assert!(compared >= 20);
}
