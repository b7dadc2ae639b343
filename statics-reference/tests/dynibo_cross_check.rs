//! Cross-check of the oracle against an unrelated implementation, the `dynibo` crate
//! (recursive Newton–Euler gravity, geometric Jacobians), on the mimic-free fixtures.
//!
//! dynibo's conventions, mapped here:
//! - coordinates are its non-fixed joints in breadth-first order: matched by name;
//! - gravity is `(0, 0, −9.80665)` (fixed in dynibo), the oracle is set to the same;
//!   `gravity(q, &[], out)` is the holding torque, same sign as `gravity_torque`;
//! - `jacobian` is `6 × n` column-major with the **angular rows first**, world axes, at
//!   the link origin; the oracle has the linear rows first;
//! - it uses nalgebra 0.34, so poses are compared through plain arrays.

use statics_reference::{fixture_path, load_fixture, RefRobot, SplitMix64};

const FIXTURES: [&str; 3] = ["panda_nomimic.urdf", "torso_two_arms.urdf", "hand.urdf"];
const CONFIGURATIONS: usize = 200;
const TOLERANCE: f64 = 1e-10;

/// Maps an oracle configuration to dynibo's coordinate order.
fn dynibo_order(reference: &RefRobot, other: &dynibo::Robot) -> Vec<usize> {
    let names = reference.coordinate_names();
    (0..other.joint_count())
        .map(|i| {
            let name = other.joint_name(i).unwrap();
            names
                .iter()
                .position(|n| *n == name)
                .unwrap_or_else(|| panic!("dynibo joint {name} is no oracle coordinate"))
        })
        .collect()
}

#[derive(Default, Debug)]
struct MaxErrors {
    gravity: f64,
    jacobian: f64,
    pose: f64,
}

fn cross_check(file: &str) -> MaxErrors {
    let mut reference = load_fixture(file);
    reference.set_gravity(nalgebra::Vector3::new(0.0, 0.0, -9.80665));
    let mut other = dynibo::Robot::from_urdf(fixture_path(file)).expect("dynibo loads fixture");
    let n = reference.dof();
    assert_eq!(other.joint_count(), n, "{file}: coordinate count");
    let order = dynibo_order(&reference, &other);

    let mut rng = SplitMix64::new(2024);
    let mut errors = MaxErrors::default();
    let mut tau_other = vec![0.0; n];
    let mut jacobian_other = vec![0.0; 6 * n];
    for _ in 0..CONFIGURATIONS {
        let q = reference.random_configuration(&mut rng);
        let q_other: Vec<f64> = order.iter().map(|&k| q[k]).collect();

        let tau = reference.gravity_torque(&q);
        other.gravity(&q_other, &[], &mut tau_other).unwrap();
        for (i, &k) in order.iter().enumerate() {
            errors.gravity = errors.gravity.max((tau[k] - tau_other[i]).abs());
        }

        for link in reference.links() {
            let id = other.link_id(&link.name).unwrap();
            let jacobian = reference.frame_jacobian(&link.name, &q).unwrap();
            other.jacobian(&q_other, id, &mut jacobian_other).unwrap();
            for (i, &k) in order.iter().enumerate() {
                let column = &jacobian_other[6 * i..6 * i + 6];
                for r in 0..3 {
                    // dynibo: [angular; linear]. Oracle: [linear; angular].
                    let linear = (jacobian[(r, k)] - column[3 + r]).abs();
                    let angular = (jacobian[(3 + r, k)] - column[r]).abs();
                    errors.jacobian = errors.jacobian.max(linear).max(angular);
                }
            }

            let pose = reference.frame_pose(&link.name, &q).unwrap();
            let pose_other = other.forward_kinematics(&q_other, id).unwrap();
            let rotation = pose.rotation.to_rotation_matrix();
            let rotation_other = pose_other.rotation.to_rotation_matrix();
            for r in 0..3 {
                let dp = pose.translation.vector[r] - pose_other.translation.vector[r];
                errors.pose = errors.pose.max(dp.abs());
                for c in 0..3 {
                    let dr = rotation[(r, c)] - rotation_other[(r, c)];
                    errors.pose = errors.pose.max(dr.abs());
                }
            }
        }
    }
    errors
}

#[test]
fn oracle_agrees_with_dynibo() {
    for file in FIXTURES {
        let errors = cross_check(file);
        eprintln!("{file}: max |Δ| over {CONFIGURATIONS} configurations: {errors:?}");
        assert!(errors.gravity < TOLERANCE, "{file}: gravity {errors:?}");
        assert!(errors.jacobian < TOLERANCE, "{file}: jacobian {errors:?}");
        assert!(errors.pose < TOLERANCE, "{file}: pose {errors:?}");
    }
}

#[test]
fn dynibo_rejects_the_mimic_fixtures() {
    // Documents why the mimic fixtures are not cross-checked here.
    for file in ["panda.urdf", "mixed_joints.urdf"] {
        let error = dynibo::Robot::from_urdf(fixture_path(file)).unwrap_err();
        assert!(error.to_string().contains("mimic"), "{file}: {error}");
    }
}
