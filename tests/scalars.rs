//! Generated functions for other scalars: `f32`, and forward-mode dual numbers giving exact
//! sensitivities with respect to parameters, checked against symbolic derivatives.

mod common;

use common::assert_close;
use constrained_statics::nalgebra::{SVector, Vector2, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};
use num_dual::Dual64;
use statics_reference::SplitMix64;

/// The seed's arm with `f64` parameters: every method is generic over the scalar of `q`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]), link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(constraint(wall = ee.x - x0))]
struct Arm {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

/// The same arm generic over its scalar, so its parameters can be dual numbers.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]), link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(constraint(wall = ee.x - x0))]
struct GenericArm<T> {
    l1: T,
    l2: T,
    m1: T,
    m2: T,
    g: T,
    x0: T,
}

const ARM: Arm = Arm {
    l1: 1.0,
    l2: 0.7,
    m1: 2.0,
    m2: 1.0,
    g: 9.81,
    x0: 1.0,
};

#[test]
fn f32_evaluation_agrees_with_f64() {
    let mut rng = SplitMix64::new(1);
    for _ in 0..200 {
        let q = Vector2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
        let qf: Vector2<f32> = q.cast();
        let w = Wrench::force(Vector3::new(0.0, -20.0, 0.0));
        let wf = Wrench::force(Vector3::new(0.0f32, -20.0, 0.0));
        let tau = ARM.actuator_torque(&q, &[w], &SVector::from([50.0]));
        let tauf = ARM.actuator_torque(&qf, &[wf], &SVector::from([50.0f32]));
        let tauf: Vector2<f64> = tauf.cast();
        assert_close("τ in f32", tauf.as_slice(), tau.as_slice(), 1e-5);
        let ee = Arm::frame("ee").unwrap();
        let jf: constrained_statics::nalgebra::SMatrix<f64, 6, 2> =
            ARM.frame_jacobian(ee, &qf).cast();
        assert_close(
            "J in f32",
            jf.as_slice(),
            ARM.frame_jacobian(ee, &q).as_slice(),
            1e-5,
        );
    }
    // Through the trait, with an explicit scalar.
    fn generic_gravity<R: ConstrainedStatics<2, 1, 1, f32>>(
        r: &R,
        q: &Vector2<f32>,
    ) -> Vector2<f32> {
        r.gravity_torque(q)
    }
    let q = Vector2::new(0.3f32, -0.2);
    assert_eq!(generic_gravity(&ARM, &q), ARM.gravity_torque(&q));
}

fn generic(m1: Dual64, l1: Dual64) -> GenericArm<Dual64> {
    let c = Dual64::from;
    GenericArm {
        l1,
        l2: c(0.7),
        m1,
        m2: c(1.0),
        g: c(9.81),
        x0: c(1.0),
    }
}

#[test]
fn dual_number_sensitivities_equal_symbolic_derivatives() {
    let mut rng = SplitMix64::new(2);
    let (m1, m2, l1, l2, g) = (2.0, 1.0, 1.0, 0.7, 9.81);
    for _ in 0..200 {
        let qv = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let q = Vector2::new(Dual64::from(qv[0]), Dual64::from(qv[1]));
        let (s1, c1) = qv[0].sin_cos();
        let (s12, c12) = (qv[0] + qv[1]).sin_cos();
        // ∂g/∂m1 = [l1/2 · g · cos q1, 0]
        let arm = generic(Dual64::new(m1, 1.0), Dual64::from(l1));
        let gt = arm.gravity_torque(&q);
        assert_close(
            "∂g/∂m1",
            &[gt[0].eps, gt[1].eps],
            &[l1 / 2.0 * g * c1, 0.0],
            1e-14,
        );
        assert_close(
            "g",
            &[gt[0].re, gt[1].re],
            ARM.gravity_torque(&Vector2::from(qv)).as_slice(),
            1e-14,
        );
        // ∂g/∂l1 = [(m1/2 + m2) g cos q1, 0]; the wall φ = l1 c1 + l2 c12 − x0 moves by cos q1.
        let arm = generic(Dual64::from(m1), Dual64::new(l1, 1.0));
        let gt = arm.gravity_torque(&q);
        assert_close(
            "∂g/∂l1",
            &[gt[0].eps, gt[1].eps],
            &[(m1 / 2.0 + m2) * g * c1, 0.0],
            1e-14,
        );
        assert_close("∂φ/∂l1", &[arm.constraints(&q)[0].eps], &[c1], 1e-14);
        // ∂τ_a/∂l1 with a push and a contact force: the derivative of the hand formula.
        let w = Wrench::force(Vector3::new(
            Dual64::from(0.0),
            Dual64::from(-20.0),
            Dual64::from(0.0),
        ));
        let tau = arm.actuator_torque(&q, &[w], &SVector::from([Dual64::from(50.0)]));
        let dtau1 = (m1 / 2.0 + m2) * g * c1 + c1 * -20.0 - s1 * 50.0;
        assert_close("∂τ_a/∂l1", &[tau[0].eps, tau[1].eps], &[dtau1, 0.0], 1e-13);
        let _ = (s12, c12, l2);
    }
}

#[test]
fn dual_numbers_in_q_give_the_jacobian_column() {
    // Seeding q1 gives ∂p/∂q1, the first linear column of the frame Jacobian.
    let arm = generic(Dual64::from(2.0), Dual64::from(1.0));
    let ee = GenericArm::<Dual64>::frame("ee").unwrap();
    let mut rng = SplitMix64::new(3);
    for _ in 0..100 {
        let qv = [rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)];
        let q = Vector2::new(Dual64::new(qv[0], 1.0), Dual64::from(qv[1]));
        let p = arm.frame_position(ee, &q);
        let j = ARM.frame_jacobian(Arm::frame("ee").unwrap(), &Vector2::from(qv));
        assert_close(
            "∂p/∂q1",
            &[p.x.eps, p.y.eps, p.z.eps],
            &[j[(0, 0)], j[(1, 0)], j[(2, 0)]],
            1e-14,
        );
    }
}

/// A 2R arm with a spring of each kind whose parameters are dual numbers: the derivative of
/// `V` and `g` with respect to a spring parameter, exact, against central differences.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(link(base), link(upper, mass = 2.0, com = [0.5, 0.0, 0.0]), link(fore, mass = 1.0, com = [0.35, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [1.0, 0.0, 0.0]))]
#[statics(frame(post, link = base, xyz = [0.0, a, 0.0]), frame(tip, link = fore, xyz = [0.7, 0.0, 0.0]))]
#[statics(spring(elbow, joint = q2, stiffness = k2, rest = r2))]
#[statics(spring(balancer, between = [post, fore], stiffness = k1, rest_length = 0.0))]
#[statics(spring(coil, between = [post, tip], stiffness = 50.0, rest_length = l0))]
#[statics(spring(gas, between = [post, tip], force = f))]
struct SprungArm<T> {
    a: T,
    k1: T,
    k2: T,
    r2: T,
    l0: T,
    f: T,
}

fn sprung(p: [Dual64; 6]) -> SprungArm<Dual64> {
    let [a, k1, k2, r2, l0, f] = p;
    SprungArm {
        a,
        k1,
        k2,
        r2,
        l0,
        f,
    }
}

#[test]
fn spring_parameter_sensitivities_are_exact() {
    let base = [0.4, 300.0, 12.0, 0.3, 0.2, -20.0];
    let mut rng = SplitMix64::new(7);
    for _ in 0..50 {
        let q = Vector2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)).map(Dual64::from);
        for p in 0..6 {
            let seeded = |h: f64, d: f64| {
                core::array::from_fn(|i| {
                    let v = base[i] + if i == p { h } else { 0.0 };
                    Dual64::new(v, if i == p { d } else { 0.0 })
                })
            };
            let arm = sprung(seeded(0.0, 1.0));
            let (v, g) = (arm.potential(&q), arm.gravity_torque(&q));
            let h = 1e-6 * base[p].abs().max(1.0);
            let (up, down) = (sprung(seeded(h, 0.0)), sprung(seeded(-h, 0.0)));
            let dv = (up.potential(&q).re - down.potential(&q).re) / (2.0 * h);
            assert!((v.eps - dv).abs() <= 1e-6 * dv.abs().max(1.0), "dV/dp{p}");
            let dg = (up.gravity_torque(&q) - down.gravity_torque(&q)).map(|x| x.re / (2.0 * h));
            for i in 0..2 {
                assert!(
                    (g[i].eps - dg[i]).abs() <= 1e-6 * dg[i].abs().max(1.0),
                    "dg/dp{p}"
                );
            }
        }
    }
}
