//! Contact force distribution, one solve per iteration:
//!
//! - `quadruped/*`: 4 point feet on uneven ground (12 kg, μ ≈ 0.6), objectives min pressing
//!   force and max margin (cap 150 N);
//! - `humanoid/*`: 2 rectangular soles (60 kg, μ = 0.7), the same objectives;
//! - `talos_wall/*`: the stance of `examples/humanoid_multicontact.rs` (Talos,
//!   `talos_reduced.urdf`, 32 joints: two soles and the left hand on a wall, its centre of mass
//!   outside the soles' polygon), the same objectives with the example's per-contact limit (the
//!   robot's weight), and `talos_wall_joints/*` the example's own problem: the largest slip
//!   margin with the 32 joint torques within their effort limits (`with_joints`);
//! - `*_warm`: the same, the workspace kept from the previous iteration (a control loop's tick
//!   whose load is unchanged: the warm start factorises the last basis and stops);
//! - with `--features socp`, `*/socp_*`: the exact cones on Clarabel.
//!
//! `cargo bench -p statics-bench --bench contact [--features socp]`

#[path = "support/talos.rs"]
mod talos;

use constrained_statics::contact::{
    distribute, Contact, ContactProblem, JointRows, Load, Objective, PointContact, SoleContact,
    Workspace,
};
use constrained_statics::nalgebra::{Rotation3, Vector3};
use constrained_statics::Wrench;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

fn quadruped() -> (Vec<Contact>, Load) {
    let feet = [
        (0.3, 0.2, 0.01),
        (0.3, -0.2, -0.02),
        (-0.3, 0.2, 0.0),
        (-0.3, -0.2, 0.03),
    ]
    .iter()
    .map(|&(x, y, z)| {
        let n = Vector3::new(0.1 * x, -0.1 * y, 1.0);
        Contact::Point(PointContact::new(Vector3::new(x, y, z), n, 0.6).unwrap())
    })
    .collect();
    let load = Load::gravity(
        12.0,
        Vector3::new(0.03, -0.02, 0.4),
        Vector3::new(0.0, 0.0, -9.81),
    );
    (feet, load.unwrap())
}

fn humanoid() -> (Vec<Contact>, Load) {
    let soles = [(0.05, 0.1, 0.2), (-0.05, -0.12, -0.1)]
        .iter()
        .map(|&(x, y, yaw)| {
            let r = Rotation3::from_axis_angle(&Vector3::z_axis(), yaw);
            Contact::Sole(SoleContact::new(Vector3::new(x, y, 0.0), r, 0.11, 0.06, 0.7).unwrap())
        })
        .collect();
    let load = Load::gravity(
        60.0,
        Vector3::new(0.01, 0.0, 0.9),
        Vector3::new(0.0, 0.0, -9.81),
    );
    (soles, load.unwrap())
}

/// `normal_force_limit`: the pressing limit of each contact under `MaxMargin`.
fn bench_case(c: &mut Criterion, name: &str, problem: ContactProblem<'_>, normal_force_limit: f64) {
    let contacts = problem.contacts;
    let objectives = [
        ("min_normal_force", Objective::MinNormalForce),
        ("max_margin", Objective::MaxMargin { normal_force_limit }),
    ];
    let mut group = c.benchmark_group(name);
    for (label, objective) in objectives {
        // The benchmarked solve succeeds (and warm-starts from a solution, not an error).
        {
            let mut cells = vec![0.0; Workspace::cells_needed(&problem, objective)];
            let mut index = vec![0; Workspace::index_needed(&problem, objective)];
            let mut out = vec![Wrench::zero(); contacts.len()];
            let d = distribute(
                &problem,
                objective,
                &mut Workspace::new(&mut cells, &mut index),
                &mut out,
            )
            .unwrap_or_else(|e| panic!("{name}/{label}: {e}"));
            println!(
                "{name}/{label}: {} pivots, slip margin {:.3} N, residual {:.1e}",
                d.iterations, d.slip_margin, d.residual
            );
        }
        let mut cells = vec![0.0; Workspace::cells_needed(&problem, objective)];
        let mut index = vec![0; Workspace::index_needed(&problem, objective)];
        let mut out = vec![Wrench::zero(); contacts.len()];
        group.bench_function(format!("pyramid_{label}"), |b| {
            b.iter(|| {
                let mut ws = Workspace::new(&mut cells, &mut index);
                distribute(black_box(&problem), objective, &mut ws, &mut out).unwrap()
            })
        });
        let mut ws = Workspace::new(&mut cells, &mut index);
        group.bench_function(format!("pyramid_{label}_warm"), |b| {
            b.iter(|| distribute(black_box(&problem), objective, &mut ws, &mut out).unwrap())
        });
        #[cfg(feature = "socp")]
        group.bench_function(format!("socp_{label}"), |b| {
            b.iter(|| {
                constrained_statics::contact::socp::distribute(
                    black_box(&problem),
                    objective,
                    &mut out,
                )
                .unwrap()
            })
        });
    }
    #[cfg(feature = "socp")]
    {
        let mut out = vec![Wrench::zero(); contacts.len()];
        group.bench_function("socp_min_force_squared", |b| {
            b.iter(|| {
                constrained_statics::contact::socp::distribute(
                    black_box(&problem),
                    Objective::MinForceSquared,
                    &mut out,
                )
                .unwrap()
            })
        });
    }
    group.finish();
}

fn contact(c: &mut Criterion) {
    let (feet, load) = quadruped();
    let limit = 150.0 * feet.len() as f64;
    bench_case(c, "quadruped", ContactProblem::new(&feet, load), limit);
    let (soles, load) = humanoid();
    let limit = 150.0 * soles.len() as f64;
    bench_case(c, "humanoid", ContactProblem::new(&soles, load), limit);
    let t = talos::stance();
    let problem = ContactProblem::new(&t.contacts, t.load);
    bench_case(c, "talos_wall", problem, t.weight);
    let joints = JointRows {
        tau0: &t.tau0,
        limit: &t.limit,
        columns: &t.columns,
    };
    // The example's solve is MaxMargin with the joints; MinNormalForce with them too.
    bench_case(
        c,
        "talos_wall_joints",
        problem.with_joints(joints),
        t.weight,
    );
}

criterion_group!(benches, contact);
criterion_main!(benches);
