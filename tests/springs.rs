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
    common::check_robot(&robot, &reference, 300, 41);
}
