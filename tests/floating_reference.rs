//! `statics-reference`'s floating-base functions against Pinocchio 4.1 with a free-flyer root
//! (`tests/robots/corpus/pinocchio_floating.json`, written by `pinocchio_floating_oracle.py`
//! outside CI): on every robot there (legged robots and a humanoid) and all 50 configurations
//! each, the generalized gravity `g` (6 + n), the potential, the centre of mass and its
//! Jacobian, and each recorded frame's world position, rotation and `6 × (6 + n)` Jacobian
//! (`LOCAL_WORLD_ALIGNED`), all to 1e-9 relative. With `--nocapture` the test prints each
//! robot's worst relative error.
//!
//! The cases are read by `common::pinocchio::floating_robots`, which the derive-side
//! comparison of the same file can reuse.

mod common;

use common::pinocchio::{corpus_file, floating_robots, pinocchio_floating};
use common::relative_error;
use constrained_statics::nalgebra::DMatrix;
use statics_reference::RefRobot;

const TOLERANCE: f64 = 1e-9;
const ROBOTS: usize = 4;
const CONFIGS: usize = 50;

fn entries(m: &DMatrix<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}

#[test]
fn floating_reference_agrees_with_pinocchio() {
    let robots = floating_robots();
    assert!(
        robots.len() >= ROBOTS,
        "{} robots in pinocchio_floating.json",
        robots.len()
    );
    let json = &pinocchio_floating()["robots"];
    let mut overall = 0.0f64;
    for (file, cases) in &robots {
        assert_eq!(cases.len(), CONFIGS, "{file}: configurations");
        let reference = RefRobot::from_urdf(&corpus_file(file))
            .unwrap_or_else(|e| panic!("statics-reference reads {file}: {e}"));
        let names = reference.coordinate_names();
        assert_eq!(
            names, cases[0].joint_names,
            "{file}: the coordinates, in order"
        );
        let mass = json[file]["mass"].as_f64().expect("mass");
        assert!(
            (reference.total_mass() - mass).abs() <= 1e-12 * mass,
            "{file}: mass {} vs Pinocchio's {mass}",
            reference.total_mass()
        );
        let mut worst = 0.0f64;
        let mut worst_what = String::new();
        let mut check = |what: String, ours: &[f64], theirs: &[f64]| {
            let e = relative_error(ours, theirs);
            assert!(
                e <= TOLERANCE,
                "{file}: {what}: relative error {e:e}\nours   {ours:?}\ntheirs {theirs:?}"
            );
            if e > worst {
                worst = e;
                worst_what = what;
            }
        };
        for case in cases {
            let (base, q, i) = (&case.base, &case.q[..], case.index);
            let g = reference.floating_gravity_torque(base, q);
            check(format!("config {i}: g"), g.as_slice(), &case.g);
            check(
                format!("config {i}: V"),
                &[reference.floating_potential(base, q)],
                &[case.potential],
            );
            check(
                format!("config {i}: CoM"),
                reference.floating_center_of_mass(base, q).as_slice(),
                case.com.as_slice(),
            );
            check(
                format!("config {i}: CoM Jacobian"),
                &entries(&reference.floating_center_of_mass_jacobian(base, q)),
                &entries(&case.com_jacobian),
            );
            for frame in &case.frames {
                let name = &frame.name;
                let pose = reference
                    .floating_frame_pose(name, base, q)
                    .unwrap_or_else(|e| panic!("{file}: {e}"));
                check(
                    format!("config {i}: position of {name}"),
                    pose.translation.vector.as_slice(),
                    frame.position.as_slice(),
                );
                let rotation = pose.rotation.to_rotation_matrix().into_inner();
                check(
                    format!("config {i}: rotation of {name}"),
                    rotation.as_slice(),
                    frame.rotation.as_slice(),
                );
                let jacobian = reference
                    .floating_frame_jacobian(name, base, q)
                    .unwrap_or_else(|e| panic!("{file}: {e}"));
                check(
                    format!("config {i}: Jacobian of {name}"),
                    &entries(&jacobian),
                    &entries(&frame.jacobian),
                );
            }
        }
        println!(
            "{file}: {} coordinates, {} frames, {} configurations, worst relative error \
             against Pinocchio {worst:.1e} ({worst_what})",
            names.len(),
            cases[0].frames.len(),
            cases.len()
        );
        overall = overall.max(worst);
    }
    println!("worst overall {overall:.1e}");
}
