//! Springs in the potential: joint springs, springs between frames (zero-length and with a rest
//! length) and constant-force springs, against hand formulas, finite differences and the
//! reference; their parts (`weight_*`, `spring_*`) add up to `V` and `g`.

mod common;

use common::{assert_close, fd_columns};
use constrained_statics::nalgebra::{SVector, Vector1, Vector2};
use constrained_statics::ConstrainedStatics;

/// A pendulum upright at `q = 0` (its centre of mass at height `l cos q`) with a torsion spring
/// relaxed at `q0`: `V = m g l cos q + ½ k (q − q0)²`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, 0.0, -g])]
#[statics(link(base), link(rod, mass = m, com = [0.0, 0.0, l]))]
#[statics(joint(q, revolute, parent = base, child = rod, axis = y))]
#[statics(spring(torsion, joint = q, stiffness = k, rest = q0))]
struct SpringPendulum {
    m: f64,
    l: f64,
    g: f64,
    k: f64,
    q0: f64,
}

#[test]
fn joint_spring_matches_the_hand_formula() {
    let p = SpringPendulum {
        m: 1.5,
        l: 0.4,
        g: 9.81,
        k: 7.0,
        q0: 0.3,
    };
    for i in 0..100 {
        let q = -3.0 + 0.06 * i as f64;
        let qv = Vector1::new(q);
        let (mgl, k) = (p.m * p.g * p.l, p.k);
        let v = mgl * q.cos() + 0.5 * k * (q - p.q0).powi(2);
        assert_close("V", &[p.potential(&qv)], &[v], 1e-14);
        assert_close(
            "V_weight",
            &[p.weight_potential(&qv)],
            &[mgl * q.cos()],
            1e-14,
        );
        let vs = 0.5 * k * (q - p.q0).powi(2);
        assert_close("V_springs", &[p.spring_potential(&qv)], &[vs], 1e-14);
        let g = -mgl * q.sin() + k * (q - p.q0);
        assert_close("g", p.gravity_torque(&qv).as_slice(), &[g], 1e-14);
        assert_close(
            "spring torque",
            p.spring_torque(&qv).as_slice(),
            &[k * (q - p.q0)],
            1e-14,
        );
        let h = -mgl * q.cos() + k;
        assert_close(
            "stiffness",
            p.gravity_stiffness(&qv).as_slice(),
            &[h],
            1e-14,
        );
    }
    assert_eq!(SpringPendulum::SPRING_NAMES, ["torsion"]);
    assert!(SpringPendulum::MODEL_REPORT.contains("torsion: on joint q"));
    assert!(SpringPendulum::FORMULAS_TEXT.contains("V_springs"));
}

/// A pendulum balanced by a zero-length spring from `a` above the pivot to `b` along the rod:
/// `V = m g l cos q + ½ k (a² + b² − 2 a b cos q)`, constant when `k a b = m g l`.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, 0.0, -g])]
#[statics(link(base), link(rod, mass = m, com = [0.0, 0.0, l]))]
#[statics(joint(q, revolute, parent = base, child = rod, axis = y))]
#[statics(frame(anchor, link = base, xyz = [0.0, 0.0, a]), frame(eye, link = rod, xyz = [0.0, 0.0, b]))]
#[statics(spring(balancer, between = [anchor, eye], stiffness = k, rest_length = 0.0))]
struct BalancedPendulum {
    m: f64,
    l: f64,
    g: f64,
    a: f64,
    b: f64,
    k: f64,
}

#[test]
fn zero_length_spring_balances_a_pendulum_exactly() {
    let (m, l, g, a, b) = (2.0, 0.5, 9.81, 0.3, 0.2);
    let p = BalancedPendulum {
        m,
        l,
        g,
        a,
        b,
        k: m * g * l / (a * b),
    };
    let v0 = p.potential(&Vector1::new(0.0));
    let scale = m * g * l;
    for i in 0..=200 {
        let q = Vector1::new(-std::f64::consts::PI + std::f64::consts::TAU * i as f64 / 200.0);
        assert!((p.potential(&q) - v0).abs() <= 1e-14 * scale * 10.0);
        assert!(p.gravity_torque(&q)[0].abs() <= 1e-14 * scale * 10.0);
        assert!(p.gravity_stiffness(&q)[(0, 0)].abs() <= 1e-14 * scale * 10.0);
        // Each part alone is not zero: the spring holds the weight.
        let w = p.weight_torque(&q)[0];
        assert_close(
            "spring cancels weight",
            p.spring_torque(&q).as_slice(),
            &[-w],
            1e-13,
        );
    }
}

/// A constant-force spring and a spring with a rest length between the ends of a 2R arm and
/// fixed anchors; parameters are struct fields.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(link(base), link(upper, mass = 1.0, com = [0.5, 0.0, 0.0]), link(fore, mass = 0.5, com = [0.35, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [1.0, 0.0, 0.0]))]
#[statics(frame(tip, link = fore, xyz = [0.7, 0.0, 0.0]), frame(post, link = base, xyz = [0.2, 1.1, 0.0]))]
#[statics(spring(gas, between = [tip, post], force = f))]
#[statics(spring(coil, between = [fore, post], stiffness = k, rest_length = l0))]
struct Sprung2R {
    f: f64,
    k: f64,
    l0: f64,
}

#[test]
fn frame_springs_match_hand_formulas_and_differences() {
    let r = Sprung2R {
        f: -40.0,
        k: 300.0,
        l0: 0.25,
    };
    let post = [0.2, 1.1];
    for i in 0..200 {
        let q = Vector2::new(-2.0 + 0.021 * i as f64, 1.7 - 0.013 * i as f64);
        let (q1, q12) = (q[0], q[0] + q[1]);
        let tip = [q1.cos() + 0.7 * q12.cos(), q1.sin() + 0.7 * q12.sin()];
        let elbow = [q1.cos(), q1.sin()];
        let dist = |p: [f64; 2]| ((p[0] - post[0]).powi(2) + (p[1] - post[1]).powi(2)).sqrt();
        let vs = r.f * dist(tip) + 0.5 * r.k * (dist(elbow) - r.l0).powi(2);
        assert_close("V_springs", &[r.spring_potential(&q)], &[vs], 1e-14);
        let vw = 9.81 * (0.5 * q1.sin() + 0.5 * (q1.sin() + 0.35 * q12.sin()));
        assert_close("V_weight", &[r.weight_potential(&q)], &[vw], 1e-14);
        assert_close("V", &[r.potential(&q)], &[vw + vs], 1e-14);
        let fd = fd_columns(&q, |q| SVector::<f64, 1>::new(r.spring_potential(q)));
        assert_close(
            "spring torque vs FD",
            r.spring_torque(&q).as_slice(),
            fd.as_slice(),
            1e-7,
        );
        let g = r.weight_torque(&q) + r.spring_torque(&q);
        assert_close(
            "g = weight + springs",
            r.gravity_torque(&q).as_slice(),
            g.as_slice(),
            1e-14,
        );
        let fd = fd_columns(&q, |q| r.gravity_torque(q));
        assert_close(
            "stiffness vs FD",
            r.gravity_stiffness(&q).as_slice(),
            fd.as_slice(),
            1e-6,
        );
    }
}

/// The Panda from its URDF with one spring of each kind on top (a gravity-balancing spring at
/// the shoulder, a torsion spring on joint 4, a linear spring on the mimic finger, a gas
/// spring from the base to the hand), parameters as struct fields.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
#[statics(frame(post, link = panda_link0, xyz = [0.0, 0.0, 0.6]), frame(eye, link = panda_link2, xyz = [0.0, -0.15, 0.0]))]
#[statics(spring(shoulder, between = [post, eye], stiffness = k_shoulder, rest_length = 0.0))]
#[statics(spring(elbow, joint = panda_joint4, stiffness = k_elbow, rest = -1.5))]
#[statics(spring(finger, joint = panda_finger_joint2, stiffness = 200.0, rest = 0.01))]
#[statics(spring(strut, between = [panda_link0, panda_hand_tcp], force = strut_force))]
#[statics(spring(coil, between = [panda_link1, panda_link5], stiffness = 150.0, rest_length = 0.3))]
struct SprungPanda {
    k_shoulder: f64,
    k_elbow: f64,
    strut_force: f64,
}

#[test]
fn springs_on_a_urdf_robot_match_the_reference() {
    use statics_reference::{load_fixture, RefSpring};
    let robot = SprungPanda {
        k_shoulder: 900.0,
        k_elbow: 12.0,
        strut_force: -60.0,
    };
    let mut reference = load_fixture("panda.urdf");
    reference
        .add_frame("post", "panda_link0", [0.0, 0.0, 0.6], [0.0; 3])
        .expect("frame");
    reference
        .add_frame("eye", "panda_link2", [0.0, -0.15, 0.0], [0.0; 3])
        .expect("frame");
    let s = |name: &str| name.to_string();
    let springs = [
        RefSpring::Frames {
            name: s("shoulder"),
            a: s("post"),
            b: s("eye"),
            stiffness: 900.0,
            rest_length: 0.0,
        },
        RefSpring::Joint {
            name: s("elbow"),
            joint: s("panda_joint4"),
            stiffness: 12.0,
            rest: -1.5,
        },
        RefSpring::Joint {
            name: s("finger"),
            joint: s("panda_finger_joint2"),
            stiffness: 200.0,
            rest: 0.01,
        },
        RefSpring::Force {
            name: s("strut"),
            a: s("panda_link0"),
            b: s("panda_hand_tcp"),
            force: -60.0,
        },
        RefSpring::Frames {
            name: s("coil"),
            a: s("panda_link1"),
            b: s("panda_link5"),
            stiffness: 150.0,
            rest_length: 0.3,
        },
    ];
    for spring in springs {
        reference.add_spring(spring).expect("valid spring");
    }
    common::check_robot(&robot, &reference, 300, 41, &common::rows::none);
}

/// The classic parallelogram gravity balancer of a 2R arm: a crank at the base stays parallel
/// to the forearm through a coupler parallel to the upper arm (a loop closure), so each link's
/// absolute angle is that of one link pinned at the base; one zero-length spring from above
/// the base to the upper arm and one to the crank then cancel the weight exactly when
/// `k₁ a₁ b₁ = c₁` and `k₂ a₂ b₂ = c₂`, where `V_weight = c₁ sin θ₁ + c₂ sin θ₂` (θ from the
/// horizontal, gravity −y).
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]),
    link(crank, mass = mc, com = [r / 2.0, 0.0, 0.0]),
    link(coupler, mass = mp, com = [l1 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(joint(q3, revolute, parent = base, child = crank, axis = z))]
#[statics(joint(q4, revolute, parent = crank, child = coupler, axis = z, xyz = [r, 0.0, 0.0]))]
#[statics(
    frame(coupler_end, link = coupler, xyz = [l1, 0.0, 0.0]),
    frame(fore_pin, link = fore, xyz = [r, 0.0, 0.0]),
    frame(anchor1, link = base, xyz = [0.0, a1, 0.0]),
    frame(anchor2, link = base, xyz = [0.0, a2, 0.0]),
    frame(eye1, link = upper, xyz = [b1, 0.0, 0.0]),
    frame(eye2, link = crank, xyz = [b2, 0.0, 0.0])
)]
#[statics(closure(parallelogram, frames = [coupler_end, fore_pin], axes = [x, y]))]
#[statics(spring(upper_spring, between = [anchor1, eye1], stiffness = k1, rest_length = 0.0))]
#[statics(spring(fore_spring, between = [anchor2, eye2], stiffness = k2, rest_length = 0.0))]
pub struct ParallelogramBalancer {
    pub l1: f64,
    pub l2: f64,
    pub r: f64,
    pub m1: f64,
    pub m2: f64,
    pub mc: f64,
    pub mp: f64,
    pub g: f64,
    pub a1: f64,
    pub a2: f64,
    pub b1: f64,
    pub b2: f64,
    pub k1: f64,
    pub k2: f64,
}

impl ParallelogramBalancer {
    /// The arm with springs `k1`, `k2` (the rest as in the tests).
    pub fn with_springs(k1: f64, k2: f64) -> Self {
        ParallelogramBalancer {
            l1: 0.6,
            l2: 0.5,
            r: 0.12,
            m1: 3.0,
            m2: 2.0,
            mc: 0.4,
            mp: 0.8,
            g: 9.81,
            a1: 0.25,
            a2: 0.2,
            b1: 0.3,
            b2: 0.1,
            k1,
            k2,
        }
    }

    /// The weight coefficients `(c₁, c₂)` of `V_weight = c₁ sin θ₁ + c₂ sin θ₂`.
    pub fn weight_coefficients(&self) -> (f64, f64) {
        let c1 = self.g * (self.m1 * self.l1 / 2.0 + self.m2 * self.l1 + self.mp * self.l1 / 2.0);
        let c2 = self.g * (self.m2 * self.l2 / 2.0 + self.mc * self.r / 2.0 + self.mp * self.r);
        (c1, c2)
    }

    /// The stiffnesses that balance the arm exactly: `kᵢ = cᵢ / (aᵢ bᵢ)`.
    pub fn balancing_springs(&self) -> (f64, f64) {
        let (c1, c2) = self.weight_coefficients();
        (c1 / (self.a1 * self.b1), c2 / (self.a2 * self.b2))
    }
}

/// The configuration of the parallelogram branch with upper arm at `θ₁` and forearm at `θ₂`
/// (absolute angles): `q = (θ₁, θ₂ − θ₁, θ₂, θ₁ − θ₂)`.
pub fn parallelogram_q(theta1: f64, theta2: f64) -> constrained_statics::nalgebra::Vector4<f64> {
    constrained_statics::nalgebra::Vector4::new(theta1, theta2 - theta1, theta2, theta1 - theta2)
}

/// The gradient of `V` along the mechanism: `gᵀ ∂q/∂θᵢ` for the two absolute angles (the
/// tangent directions of the parallelogram branch, from `parallelogram_q`).
fn tangent_gradient(
    r: &ParallelogramBalancer,
    q: &constrained_statics::nalgebra::Vector4<f64>,
) -> f64 {
    use constrained_statics::nalgebra::Vector4;
    let g = r.gravity_torque(q);
    let along = [
        Vector4::new(1.0, -1.0, 0.0, 1.0),
        Vector4::new(0.0, 1.0, 1.0, -1.0),
    ];
    // Both directions keep φ = 0 to first order.
    for t in &along {
        assert!((r.constraint_jacobian(q) * t).amax() < 1e-14);
    }
    along.iter().map(|t| g.dot(t).abs()).fold(0.0, f64::max)
}

#[test]
fn parallelogram_balancer_is_weightless_on_its_whole_range() {
    let (k1, k2) = ParallelogramBalancer::with_springs(0.0, 0.0).balancing_springs();
    let arm = ParallelogramBalancer::with_springs(k1, k2);
    let unbalanced = ParallelogramBalancer::with_springs(0.0, 0.0);
    let (c1, _) = arm.weight_coefficients();
    let v0 = arm.potential(&parallelogram_q(0.0, 0.0));
    let (mut worst_v, mut worst_g, mut unbalanced_g) = (0.0_f64, 0.0_f64, 0.0_f64);
    for i in 0..40 {
        for j in 0..40 {
            let t1 = -1.5 + 3.0 * i as f64 / 39.0;
            let t2 = -2.5 + 5.0 * j as f64 / 39.0;
            let q = parallelogram_q(t1, t2);
            assert!(arm.constraints(&q).amax() < 1e-14, "on the mechanism");
            worst_v = worst_v.max((arm.potential(&q) - v0).abs());
            worst_g = worst_g.max(tangent_gradient(&arm, &q));
            unbalanced_g = unbalanced_g.max(tangent_gradient(&unbalanced, &q));
        }
    }
    assert!(worst_v <= 1e-14 * c1 * 10.0, "V varies by {worst_v}");
    assert!(worst_g <= 1e-13 * c1, "tangent gradient {worst_g}");
    assert!(
        unbalanced_g > 0.1 * c1,
        "without springs the arm is not balanced"
    );
}

#[test]
fn the_linear_design_finds_the_balancing_springs() {
    use constrained_statics::balance::{balance_linear, LinearBalanceOptions};
    use constrained_statics::nalgebra::{Vector2, Vector4};
    // The pendulum: one stiffness.
    let (m, l, g, a, b) = (2.0, 0.5, 9.81, 0.3, 0.2);
    let pendulum = |k: f64| BalancedPendulum { m, l, g, a, b, k };
    let poses: Vec<Vector1<f64>> = (0..=50)
        .map(|i| Vector1::new(-3.0 + 0.12 * i as f64))
        .collect();
    let design = balance_linear(
        &poses,
        |th: &Vector1<f64>, q: &Vector1<f64>| pendulum(th[0]).gravity_torque(q),
        &LinearBalanceOptions::default(),
    )
    .expect("design");
    let exact = m * g * l / (a * b);
    assert!(
        (design.theta[0] - exact).abs() <= 1e-12 * exact,
        "k = {}",
        design.theta[0]
    );
    assert!(design.rms_after <= 1e-12 * design.rms_before);
    // The parallelogram: two stiffnesses, the torque along the mechanism.
    let (k1, k2) = ParallelogramBalancer::with_springs(0.0, 0.0).balancing_springs();
    let grid: Vec<Vector4<f64>> = (0..100)
        .map(|i| parallelogram_q(-1.5 + 0.03 * i as f64, 2.0 - 0.045 * i as f64))
        .collect();
    let along = |r: &ParallelogramBalancer, q: &Vector4<f64>| {
        let g = r.gravity_torque(q);
        let t = [
            Vector4::new(1.0, -1.0, 0.0, 1.0),
            Vector4::new(0.0, 1.0, 1.0, -1.0),
        ];
        Vector4::new(g.dot(&t[0]), g.dot(&t[1]), 0.0, 0.0)
    };
    let design = balance_linear(
        &grid,
        |th: &Vector2<f64>, q: &Vector4<f64>| {
            along(&ParallelogramBalancer::with_springs(th[0], th[1]), q)
        },
        &LinearBalanceOptions {
            probe_scales: Vector2::new(100.0, 100.0),
            ..LinearBalanceOptions::default()
        },
    )
    .expect("design");
    assert_eq!(design.rank, 2);
    assert!(
        (design.theta[0] - k1).abs() <= 1e-10 * k1,
        "k1 = {} vs {k1}",
        design.theta[0]
    );
    assert!(
        (design.theta[1] - k2).abs() <= 1e-10 * k2,
        "k2 = {} vs {k2}",
        design.theta[1]
    );
    assert!(design.rms_after <= 1e-12 * design.rms_before);
}

/// The zero-length balancer with its anchor height `a` as a design parameter, generic over
/// the scalar so that dual numbers give the exact Jacobian of the generated torque.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, 0.0, -9.81])]
#[statics(link(base), link(rod, mass = 2.0, com = [0.0, 0.0, 0.5]))]
#[statics(joint(q, revolute, parent = base, child = rod, axis = y))]
#[statics(frame(anchor, link = base, xyz = [0.0, 0.0, a]), frame(eye, link = rod, xyz = [0.0, 0.0, b]))]
#[statics(spring(balancer, between = [anchor, eye], stiffness = k, rest_length = l0))]
struct AnchorDesign<T> {
    a: T,
    b: T,
    k: T,
    l0: T,
}

#[test]
fn the_nonlinear_design_finds_an_anchor_through_the_generated_code() {
    use constrained_statics::balance::{balance_nonlinear, NonlinearBalanceOptions};
    use constrained_statics::nalgebra::{SMatrix, U1};
    use num_dual::DualSVec64;
    type D = DualSVec64<1>;
    let (b, k) = (0.2, 400.0);
    let residual = |th: &Vector1<f64>, q: &Vector1<f64>| {
        let c = D::from;
        let arm = AnchorDesign {
            a: D::from_re(th[0]).derivative(0),
            b: c(b),
            k: c(k),
            l0: c(0.0),
        };
        let tau = arm.gravity_torque(&q.map(D::from));
        let jac = SMatrix::<f64, 1, 1>::new(tau[0].eps.unwrap_generic(U1, U1)[0]);
        (tau.map(|t| t.re), jac)
    };
    let poses: Vec<Vector1<f64>> = (0..=30)
        .map(|i| Vector1::new(-2.5 + i as f64 / 6.0))
        .collect();
    let fit = balance_nonlinear(
        &poses,
        &Vector1::new(0.01),
        residual,
        &NonlinearBalanceOptions::default(),
    )
    .expect("converges");
    let exact = 2.0 * 9.81 * 0.5 / (k * b);
    assert!(
        (fit.theta[0] - exact).abs() < 1e-12,
        "a = {} vs {exact}",
        fit.theta[0]
    );
    assert!(fit.final_rms < 1e-12 * fit.initial_rms);
    // The formulas show the springs' part of V, in text and LaTeX.
    assert!(AnchorDesign::<f64>::FORMULAS_TEXT.contains("V_springs = "));
    assert!(AnchorDesign::<f64>::FORMULAS_LATEX.contains(r"V_{\mathrm{springs}}"));
}
