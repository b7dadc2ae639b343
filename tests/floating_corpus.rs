//! The derive's floating-base functions (`base = floating` on public legged and humanoid URDF
//! files) against Pinocchio 4.1 with a free-flyer root (`pinocchio_floating.json`, written
//! outside CI by `tests/robots/corpus/pinocchio_floating_oracle.py`) on all 50 configurations
//! of each robot, 1e-9 relative: `g` (6 + n), the potential, the centre of mass and its
//! Jacobian, and each recorded frame's world position, rotation and `6 × (6 + n)` Jacobian.
//! (`tests/floating_reference.rs` checks `statics-reference` against the same file, and
//! `tests/floating_base.rs` the functions against central differences.)

mod common;

use common::pinocchio::{floating_robots, FloatingCase};
use common::relative_error;
use constrained_statics::nalgebra::{DMatrix, SVector};
use constrained_statics::{ConstrainedStatics, FloatingBase};

const TOLERANCE: f64 = 1e-9;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/a1.urdf", base = floating)]
struct A1;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/solo12.urdf", base = floating)]
struct Solo12;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/bolt.urdf", base = floating)]
struct Bolt;

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/g1_29dof_rev_1_0.urdf", base = floating)]
struct G1;

/// The worst relative error of `robot` over `cases`.
fn compare<R, const N: usize, const V: usize, const K: usize, const W: usize>(
    robot: &R,
    cases: &[FloatingCase],
) -> f64
where
    R: FloatingBase<N, V, K, W>,
{
    assert_eq!(
        R::JOINT_NAMES.to_vec(),
        cases[0].joint_names,
        "the coordinates, in order"
    );
    let mut worst = 0.0f64;
    let mut check = |what: String, ours: &[f64], theirs: &[f64]| {
        let e = relative_error(ours, theirs);
        assert!(
            e <= TOLERANCE,
            "{what}: relative error {e:e}\nours   {ours:?}\ntheirs {theirs:?}"
        );
        worst = worst.max(e);
    };
    let entries = |m: &DMatrix<f64>| m.iter().copied().collect::<Vec<f64>>();
    for case in cases {
        let (base, i) = (&case.base, case.index);
        let q = SVector::<f64, N>::from_column_slice(&case.q);
        let g = robot.floating_gravity_torque(base, &q);
        check(format!("{i}: g"), g.as_slice(), &case.g);
        check(
            format!("{i}: V"),
            &[robot.floating_potential(base, &q)],
            &[case.potential],
        );
        let c = robot.floating_center_of_mass(base, &q);
        check(format!("{i}: CoM"), c.as_slice(), case.com.as_slice());
        let jc = robot.floating_center_of_mass_jacobian(base, &q);
        check(
            format!("{i}: CoM Jacobian"),
            jc.as_slice(),
            &entries(&case.com_jacobian),
        );
        for frame in &case.frames {
            let f = R::frame(&frame.name).unwrap_or_else(|| panic!("frame {}", frame.name));
            let p = robot.floating_frame_position(f, base, &q);
            check(
                format!("{i}: {} position", frame.name),
                p.as_slice(),
                frame.position.as_slice(),
            );
            let r = robot.floating_frame_rotation(f, base, &q);
            check(
                format!("{i}: {} rotation", frame.name),
                r.as_slice(),
                frame.rotation.as_slice(),
            );
            let j = robot.floating_frame_jacobian(f, base, &q);
            check(
                format!("{i}: {} Jacobian", frame.name),
                j.as_slice(),
                &entries(&frame.jacobian),
            );
        }
    }
    worst
}

#[test]
fn floating_bases_agree_with_pinocchio() {
    let robots = floating_robots();
    let mut seen = Vec::new();
    for (file, cases) in &robots {
        assert_eq!(cases.len(), 50, "{file}: configurations");
        let worst = match file.as_str() {
            "a1.urdf" => compare(&A1, cases),
            "solo12.urdf" => compare(&Solo12, cases),
            "bolt.urdf" => compare(&Bolt, cases),
            "g1_29dof_rev_1_0.urdf" => compare(&G1, cases),
            other => panic!("{other} is in pinocchio_floating.json but not derived here"),
        };
        println!("{file}: worst relative error against Pinocchio {worst:.1e}");
        seen.push(file.clone());
    }
    assert_eq!(seen.len(), 4, "{seen:?}");
}
