//! The whole-robot centre of mass and its Jacobian against `statics-reference` (its links'
//! world centres of mass and point Jacobians, weighted by mass) and against finite
//! differences, and the relation to the weight: `V_weight = −M gᵀc`, `g_weight = −M J_cᵀ g`.

mod common;

use common::{assert_close, fd_columns, random_q, FD_TOLERANCE, REFERENCE_TOLERANCE};
use constrained_statics::nalgebra::{DMatrix, SMatrix, SVector, Vector3};
use constrained_statics::ConstrainedStatics;
use statics_reference::{load_fixture, read_fixture, RefRobot, SplitMix64};

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
struct Panda {
    m_hand: f64,
}

#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/torso_two_arms.urdf")]
struct TorsoTwoArms;

/// The reference's centre of mass and its Jacobian at `q`.
fn reference_com(reference: &RefRobot, q: &[f64]) -> (f64, Vector3<f64>, DMatrix<f64>) {
    let poses = reference.link_poses(q);
    let coms = reference.com_positions(q);
    let mass: f64 = reference.links().iter().map(|l| l.mass).sum();
    let mut c = Vector3::zeros();
    let mut jac = DMatrix::zeros(3, reference.dof());
    for (i, (link, p)) in reference.links().iter().zip(&coms).enumerate() {
        c += link.mass * p;
        jac += link.mass * reference.point_jacobian(i, p, &poses).rows(0, 3);
    }
    (mass, c / mass, jac / mass)
}

fn check<const N: usize>(
    reference: &RefRobot,
    mass: f64,
    com: impl Fn(&SVector<f64, N>) -> Vector3<f64>,
    jacobian: impl Fn(&SVector<f64, N>) -> SMatrix<f64, 3, N>,
    weight: impl Fn(&SVector<f64, N>) -> (f64, SVector<f64, N>),
    seed: u64,
) {
    let mut rng = SplitMix64::new(seed);
    let gravity = reference.gravity();
    for _ in 0..50 {
        let q: SVector<f64, N> = random_q(reference, &mut rng);
        let (m, c_ref, j_ref) = reference_com(reference, q.as_slice());
        assert_close("total_mass", &[mass], &[m], REFERENCE_TOLERANCE);
        let c = com(&q);
        assert_close(
            "center_of_mass",
            c.as_slice(),
            c_ref.as_slice(),
            REFERENCE_TOLERANCE,
        );
        let j = jacobian(&q);
        assert_close(
            "center_of_mass_jacobian",
            j.as_slice(),
            j_ref.as_slice(),
            REFERENCE_TOLERANCE,
        );
        let fd = fd_columns(&q, &com);
        assert_close(
            "center_of_mass_jacobian vs FD",
            j.as_slice(),
            fd.as_slice(),
            FD_TOLERANCE,
        );
        // The weight is the centre of mass's height in the gravity field: V = −M gᵀc (up to the
        // generated potential's own constant, none here) and g = −M J_cᵀ g.
        let (v, g) = weight(&q);
        assert_close(
            "V_weight = −M gᵀc",
            &[v],
            &[-mass * gravity.dot(&c)],
            REFERENCE_TOLERANCE,
        );
        let g_from_c = -mass * j.transpose() * gravity;
        assert_close(
            "g_weight = −M J_cᵀ g",
            g.as_slice(),
            g_from_c.as_slice(),
            REFERENCE_TOLERANCE,
        );
    }
}

#[test]
fn panda_center_of_mass_matches_the_reference() {
    let robot = Panda { m_hand: 1.2 };
    // The file with the hand's mass replaced, read by the reference.
    let text = read_fixture("panda.urdf");
    assert_eq!(text.matches("<mass value=\"0.73\"/>").count(), 1);
    let text = text.replace("<mass value=\"0.73\"/>", "<mass value=\"1.2\"/>");
    let reference = RefRobot::from_urdf(&text).expect("reference reads the Panda");
    check(
        &reference,
        robot.total_mass::<f64>(),
        |q| robot.center_of_mass(q),
        |q| robot.center_of_mass_jacobian(q),
        |q| (robot.weight_potential(q), robot.weight_torque(q)),
        7,
    );
}

#[test]
fn two_armed_torso_center_of_mass_matches_the_reference() {
    let reference = load_fixture("torso_two_arms.urdf");
    check(
        &reference,
        TorsoTwoArms.total_mass::<f64>(),
        |q| TorsoTwoArms.center_of_mass(q),
        |q| TorsoTwoArms.center_of_mass_jacobian(q),
        |q| {
            (
                TorsoTwoArms.weight_potential(q),
                TorsoTwoArms.weight_torque(q),
            )
        },
        8,
    );
}

/// A robot with no mass has no centre of mass: NaN, not a number that looks like one.
#[test]
fn a_massless_robot_has_no_center_of_mass() {
    #[derive(ConstrainedStatics)]
    #[statics(link(base), link(arm))]
    #[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
    struct Massless;
    assert_eq!(Massless.total_mass::<f64>(), 0.0);
    assert!(Massless
        .center_of_mass(&SVector::<f64, 1>::zeros())
        .iter()
        .all(|c| c.is_nan()));
}
