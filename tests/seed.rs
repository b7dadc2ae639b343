//! The lesson's worked example and problems, checked against its numbers and against
//! hand-derived closed forms.

mod common;

use common::assert_close;
use constrained_statics::nalgebra::{SVector, Vector1, Vector2, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};
use statics_reference::SplitMix64;

#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(constraint(wall = ee.x - x0))]
struct Planar2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

const SEED_ARM: Planar2R = Planar2R {
    l1: 1.0,
    l2: 0.7,
    m1: 2.0,
    m2: 1.0,
    g: 9.81,
    x0: 1.0,
};

#[test]
fn seed_example_torques_to_1e12() {
    let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
    let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0));
    let tau = SEED_ARM.actuator_torque(&q, &[push], &Vector1::new(50.0));
    let expected = [-68.93367494466963, -36.50319757195747];
    for i in 0..2 {
        assert!(
            (tau[i] - expected[i]).abs() <= 1e-12,
            "τ[{i}] = {:?}, expected {:?}",
            tau[i],
            expected[i]
        );
    }
}

#[test]
fn seed_example_through_the_trait_and_the_opposite_wrench_convention() {
    fn torques<R: ConstrainedStatics<2, 1, 1>>(r: &R, q: &Vector2<f64>, w: Wrench) -> Vector2<f64> {
        r.actuator_torque(q, &[w], &Vector1::new(50.0))
    }
    let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
    // The environment pushing up on the tip with 20 N is the robot pushing down with 20 N.
    let load = Wrench::applied_to_robot(Vector3::new(0.0, 20.0, 0.0), Vector3::zeros());
    let tau = torques(&SEED_ARM, &q, load);
    assert_close(
        "τ",
        tau.as_slice(),
        &[-68.93367494466963, -36.50319757195747],
        1e-14,
    );
}

/// Hand-derived closed forms of the lesson (Section 5): x, y of the tip, J_φ, g.
fn hand_closed_form(a: &Planar2R, q: &Vector2<f64>, fy: f64, lambda: f64) -> [f64; 2] {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let g1 = (a.m1 * a.l1 / 2.0 + a.m2 * a.l1) * a.g * c1 + a.m2 * a.l2 / 2.0 * a.g * c12;
    let g2 = a.m2 * a.l2 / 2.0 * a.g * c12;
    let jphi = [-a.l1 * s1 - a.l2 * s12, -a.l2 * s12];
    let jy = [a.l1 * c1 + a.l2 * c12, a.l2 * c12];
    [
        g1 + jy[0] * fy + jphi[0] * lambda,
        g2 + jy[1] * fy + jphi[1] * lambda,
    ]
}

#[test]
fn seed_arm_matches_hand_derivation_on_many_configurations() {
    let mut rng = SplitMix64::new(7);
    for _ in 0..500 {
        let q = Vector2::new(rng.uniform(-3.2, 3.2), rng.uniform(-3.2, 3.2));
        let (fy, lambda) = (rng.uniform(-30.0, 30.0), rng.uniform(-80.0, 80.0));
        let tau = SEED_ARM.actuator_torque(
            &q,
            &[Wrench::force(Vector3::new(0.0, fy, 0.0))],
            &Vector1::new(lambda),
        );
        assert_close(
            "τ",
            tau.as_slice(),
            &hand_closed_form(&SEED_ARM, &q, fy, lambda),
            1e-13,
        );
        // φ = x − x0 exactly.
        let x = SEED_ARM.l1 * q[0].cos() + SEED_ARM.l2 * (q[0] + q[1]).cos();
        assert_close(
            "φ",
            SEED_ARM.constraints(&q).as_slice(),
            &[x - SEED_ARM.x0],
            1e-14,
        );
    }
}

#[test]
fn problem_2_massless_arm_torque_is_jxy_transpose_of_contact_and_load() {
    // τ = J_xyᵀ [λ, F_y] with negligible link masses.
    let arm = Planar2R {
        m1: 0.0,
        m2: 0.0,
        ..SEED_ARM
    };
    let mut rng = SplitMix64::new(2);
    for _ in 0..300 {
        let q = Vector2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
        let (lambda, fy) = (rng.uniform(0.0, 100.0), rng.uniform(-50.0, 0.0));
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let (l1, l2) = (arm.l1, arm.l2);
        let tau1 = (-l1 * s1 - l2 * s12) * lambda + (l1 * c1 + l2 * c12) * fy;
        let tau2 = (-l2 * s12) * lambda + (l2 * c12) * fy;
        let tau = arm.actuator_torque(
            &q,
            &[Wrench::force(Vector3::new(0.0, fy, 0.0))],
            &Vector1::new(lambda),
        );
        assert_close("τ", tau.as_slice(), &[tau1, tau2], 1e-13);
        assert_eq!(arm.gravity_torque(&q), Vector2::zeros());
        assert_eq!(arm.potential(&q), 0.0);
    }
}

/// The lesson's Problem 4: a pendulum whose end slides on the vertical rail `x = x0`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(rail = tip.x - x0))]
struct Pendulum {
    l: f64,
    m: f64,
    g: f64,
    x0: f64,
}

#[test]
fn problem_4_pendulum_potential_constraint_and_equilibrium_equation() {
    let p = Pendulum {
        l: 0.8,
        m: 1.5,
        g: 9.81,
        x0: 0.3,
    };
    let mut rng = SplitMix64::new(4);
    for _ in 0..300 {
        let qv = rng.uniform(-6.0, 6.0);
        let q = SVector::<f64, 1>::new(qv);
        let (l, m, g) = (p.l, p.m, p.g);
        assert_close(
            "V = m g l sin q",
            &[p.potential(&q)],
            &[m * g * l * qv.sin()],
            1e-14,
        );
        assert_close(
            "g = m g l cos q",
            p.gravity_torque(&q).as_slice(),
            &[m * g * l * qv.cos()],
            1e-14,
        );
        assert_close(
            "φ = l cos q − x0",
            p.constraints(&q).as_slice(),
            &[l * qv.cos() - p.x0],
            1e-14,
        );
        assert_close(
            "J_φ = −l sin q",
            p.constraint_jacobian(&q).as_slice(),
            &[-l * qv.sin()],
            1e-14,
        );
        // τ_a − m g l cos q = −l sin q λ
        let lambda = rng.uniform(-20.0, 20.0);
        let tau = p.actuator_torque(&q, &[], &Vector1::new(lambda));
        assert_close(
            "τ_a",
            tau.as_slice(),
            &[m * g * l * qv.cos() - l * qv.sin() * lambda],
            1e-13,
        );
        assert_close(
            "∂g/∂q",
            p.gravity_stiffness(&q).as_slice(),
            &[-m * g * l * qv.sin()],
            1e-14,
        );
        assert_close(
            "λ ∂²φ",
            p.constraint_curvature(&q, &Vector1::new(lambda)).as_slice(),
            &[-l * qv.cos() * lambda],
            1e-14,
        );
    }
    assert_eq!(Pendulum::DOF, 1);
    assert_eq!(Pendulum::CONSTRAINT_NAMES, ["rail"]);
    assert_eq!(Pendulum::FRAME_NAMES, ["base", "bob", "tip"]);
    assert!(Pendulum::frame("nope").is_none());
}

#[test]
fn formulas_are_available_in_both_notations() {
    use constrained_statics::Notation;
    assert_eq!(Planar2R::formulas(Notation::Text), Planar2R::FORMULAS_TEXT);
    assert_eq!(
        Planar2R::formulas(Notation::Latex),
        Planar2R::FORMULAS_LATEX
    );
    assert!(Planar2R::FORMULAS_TEXT.contains("g_q2 = "));
    assert!(Planar2R::FORMULAS_TEXT.contains("phi_wall = "));
    assert!(Pendulum::FORMULAS_LATEX
        .contains(r"\phi_{\mathrm{rail}} &= l \, \cos\left(q\right) - x_{0}"));
}
