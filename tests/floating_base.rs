//! Floating bases: every `floating_*` function against hand formulas, against the robot's own
//! fixed-base functions composed with the base pose by hand, and against central differences
//! along world perturbations of the base (position) and along the base twist in base axes
//! (`X_b · exp(ε)`), on many configurations.

mod common;

use common::assert_close;
use constrained_statics::nalgebra::{
    Isometry3, Matrix3, SMatrix, SVector, Translation3, UnitQuaternion, Vector3, Vector6,
};
use constrained_statics::{ConstrainedStatics, FloatingBase, Wrench};
use statics_reference::SplitMix64;

/// A planar-ish walker: a torso with two legs, a hand on an arm, a contact of the left foot
/// with the ground plane and a wrench at the hand.
#[derive(ConstrainedStatics)]
#[statics(
    base = floating,
    link(torso, mass = m_torso, com = [0.02, -0.01, 0.15]),
    link(thigh_l, mass = 2.0, com = [0.0, 0.0, -0.2]),
    link(shin_l, mass = 1.5, com = [0.0, 0.01, -0.2]),
    link(thigh_r, mass = 2.0, com = [0.0, 0.0, -0.2]),
    link(arm, mass = 1.0, com = [0.1, 0.0, 0.0]),
    joint(hip_l, revolute, parent = torso, child = thigh_l, axis = y, xyz = [0.0, 0.1, 0.0]),
    joint(knee_l, revolute, parent = thigh_l, child = shin_l, axis = [0.0, 0.6, 0.8], xyz = [0.0, 0.0, -0.4]),
    joint(hip_r, revolute, parent = torso, child = thigh_r, axis = x, xyz = [0.0, -0.1, 0.0], rpy = [0.1, 0.2, 0.3]),
    joint(shoulder, prismatic, parent = torso, child = arm, axis = z, xyz = [0.1, 0.0, 0.3]),
    frame(foot_l, link = shin_l, xyz = [0.0, 0.0, -0.4]),
    frame(hand, link = arm, xyz = [0.25, 0.0, 0.0], rpy = [0.0, 0.5, 0.0]),
    wrench(hand, foot_l),
    contact(ground, frame = foot_l, plane = [0.0, 0.0, 1.0]),
    spring(knee_spring, joint = knee_l, stiffness = 30.0, rest = 0.2),
)]
struct Walker {
    m_torso: f64,
}

/// The same robot written with a floating joint instead of `base = floating`.
#[derive(ConstrainedStatics)]
#[statics(
    link(body, mass = 3.0, com = [0.1, 0.2, 0.3]),
    link(tail, mass = 0.5, com = [0.3, 0.0, 0.0]),
    joint(free, floating, child = body),
    joint(wag, revolute, parent = body, child = tail, axis = z),
)]
struct Fish;

fn random_base(rng: &mut SplitMix64) -> Isometry3<f64> {
    let mut u = || 2.0 * rng.next_f64() - 1.0;
    let t = Translation3::new(u(), u(), u());
    let axis = Vector3::new(u(), u(), u());
    let angle = 3.0 * u();
    Isometry3::from_parts(
        t,
        UnitQuaternion::from_scaled_axis(axis.normalize() * angle),
    )
}

fn random_joints<const N: usize>(rng: &mut SplitMix64) -> SVector<f64, N> {
    SVector::from_fn(|_, _| 2.0 * rng.next_f64() - 1.0)
}

/// `X_b · exp(ε)`: the base moved by the twist `ε` in base axes (`ε = (v, ω)`, first order
/// exact, as a rotation vector).
fn moved(base: &Isometry3<f64>, e: &Vector6<f64>) -> Isometry3<f64> {
    let v = Vector3::new(e[0], e[1], e[2]);
    let w = Vector3::new(e[3], e[4], e[5]);
    let step = Isometry3::new(v, w);
    base * step
}

/// `exp(ε) · X_b`: the base moved by the twist `ε = (v, ω)` in world axes at the world origin.
fn moved_in_world(base: &Isometry3<f64>, e: &Vector6<f64>) -> Isometry3<f64> {
    let step = Isometry3::new(
        Vector3::new(e[0], e[1], e[2]),
        Vector3::new(e[3], e[4], e[5]),
    );
    step * base
}

/// The base twist in base axes of the world twist `e` (at the world origin):
/// `v_b = R_bᵀ (v + ω × p_b)`, `ω_b = R_bᵀ ω`.
fn world_to_base(base: &Isometry3<f64>, e: &Vector6<f64>) -> Vector6<f64> {
    let (v, w) = (
        Vector3::new(e[0], e[1], e[2]),
        Vector3::new(e[3], e[4], e[5]),
    );
    let r = base.rotation.inverse();
    let vb = r * (v + w.cross(&base.translation.vector));
    let wb = r * w;
    Vector6::new(vb.x, vb.y, vb.z, wb.x, wb.y, wb.z)
}

/// Central differences of `f` along the world twist (6 columns).
fn fd_world<const R: usize>(
    base: &Isometry3<f64>,
    f: impl Fn(&Isometry3<f64>) -> SVector<f64, R>,
) -> Vec<SVector<f64, R>> {
    let h = 1e-6;
    (0..6)
        .map(|k| {
            let mut e = Vector6::zeros();
            e[k] = h;
            (f(&moved_in_world(base, &e)) - f(&moved_in_world(base, &(-e)))) / (2.0 * h)
        })
        .collect()
}

/// Central differences of `f` along the base twist (6 columns) and the joints.
fn fd<const N: usize, const R: usize>(
    base: &Isometry3<f64>,
    q: &SVector<f64, N>,
    f: impl Fn(&Isometry3<f64>, &SVector<f64, N>) -> SVector<f64, R>,
) -> Vec<SVector<f64, R>> {
    let h = 1e-6;
    let mut cols = Vec::new();
    for k in 0..6 {
        let mut e = Vector6::zeros();
        e[k] = h;
        let plus = f(&moved(base, &e), q);
        let minus = f(&moved(base, &(-e)), q);
        cols.push((plus - minus) / (2.0 * h));
    }
    for k in 0..N {
        let mut dq = SVector::<f64, N>::zeros();
        dq[k] = h;
        cols.push((f(base, &(q + dq)) - f(base, &(q - dq))) / (2.0 * h));
    }
    cols
}

#[test]
fn base_rows_are_the_total_weight_and_its_moment() {
    let robot = Walker { m_torso: 8.0 };
    let mass = 8.0 + 2.0 + 1.5 + 2.0 + 1.0;
    assert_close("total_mass", &[robot.total_mass::<f64>()], &[mass], 1e-14);
    let mut rng = SplitMix64::new(17);
    let gravity = Vector3::new(0.0, 0.0, -9.81);
    for _ in 0..50 {
        let base = random_base(&mut rng);
        let q: SVector<f64, 4> = random_joints(&mut rng);
        let g = robot.floating_gravity_torque(&base, &q);
        let r = base.rotation.to_rotation_matrix();
        let gamma = r.inverse() * gravity;
        // Base force: −M R_bᵀ g⃗; base moment: −M c_b × R_bᵀ g⃗ (c_b: CoM in base coordinates).
        let c_b = robot.center_of_mass(&q);
        let force = -mass * gamma;
        let moment = -mass * c_b.cross(&gamma);
        assert_close("base force", &g.as_slice()[..3], force.as_slice(), 1e-10);
        assert_close("base moment", &g.as_slice()[3..6], moment.as_slice(), 1e-10);
        // Joint rows: the weight in the base's gravity, plus the spring.
        let joints =
            -mass * robot.center_of_mass_jacobian(&q).transpose() * gamma + robot.spring_torque(&q);
        assert_close("joint rows", &g.as_slice()[6..], joints.as_slice(), 1e-10);
        // The CoM in the world.
        let c = robot.floating_center_of_mass(&base, &q);
        assert_close(
            "com",
            c.as_slice(),
            (base * constrained_statics::nalgebra::Point3::from(c_b))
                .coords
                .as_slice(),
            1e-12,
        );
    }
}

#[test]
fn operation_counts_list_the_floating_functions() {
    let counted = |name: &str| Walker::OPERATION_COUNTS.iter().find(|(n, _)| *n == name);
    let g = counted("floating_gravity_torque").expect("floating_gravity_torque is counted");
    assert!(g.1.arithmetic() > 0);
    assert!(counted("floating_frame_jacobian(hand)").is_some());
    assert!(counted("floating_frame_pose(foot_l)").is_some());
}

#[test]
fn identity_base_is_the_fixed_base_view() {
    let robot = Walker { m_torso: 5.0 };
    let mut rng = SplitMix64::new(3);
    for _ in 0..20 {
        let q: SVector<f64, 4> = random_joints(&mut rng);
        let id = Isometry3::identity();
        let g = robot.floating_gravity_torque(&id, &q);
        assert_close(
            "joint rows",
            &g.as_slice()[6..],
            robot.gravity_torque(&q).as_slice(),
            1e-12,
        );
        for name in Walker::FRAME_NAMES {
            let f = Walker::frame(name).unwrap();
            let j = robot.floating_frame_jacobian(f, &id, &q);
            let jf = robot.frame_jacobian(f, &q);
            assert_close(
                "joint columns",
                j.columns(6, 4).clone_owned().as_slice(),
                jf.as_slice(),
                1e-12,
            );
            let p = robot.floating_frame_position(f, &id, &q);
            assert_close(
                "position",
                p.as_slice(),
                robot.frame_position(f, &q).as_slice(),
                1e-14,
            );
        }
        assert_close(
            "constraints",
            robot.floating_constraints(&id, &q).as_slice(),
            robot.constraints(&q).as_slice(),
            1e-14,
        );
    }
}

#[test]
fn every_function_matches_central_differences() {
    let robot = Walker { m_torso: 6.5 };
    check_floating(&robot, 99, 50);
    let mut rng = SplitMix64::new(98);
    for _ in 0..50 {
        let base = random_base(&mut rng);
        let q: SVector<f64, 4> = random_joints(&mut rng);
        // The ground contact reads the base pose: J_φ = ∂φ/∂ν, φ the foot's depth below z = 0
        // (φ is the penetration depth: below the plane is positive).
        let phi = robot.floating_constraints(&base, &q);
        let foot = robot.floating_frame_position(Walker::frame("foot_l").unwrap(), &base, &q);
        assert_close("phi", phi.as_slice(), &[-foot.z], 1e-12);
        let jphi = robot.floating_constraint_jacobian(&base, &q);
        let dphi = fd(&base, &q, |b, q| robot.floating_constraints(b, q));
        let dphi: Vec<f64> = dphi.iter().map(|c| c[0]).collect();
        assert_close("J_phi", jphi.as_slice(), &dphi, 1e-6);
        let normals = robot.floating_contact_normals(&base, &q);
        assert_close("normal", normals.as_slice(), &[0.0, 0.0, 1.0], 1e-14);
        // τ = g + Σ Jᵀw + J_φᵀλ.
        let w = [
            Wrench::exerted_by_robot(Vector3::new(1.0, -2.0, 3.0), Vector3::new(0.3, 0.2, -0.1)),
            Wrench::exerted_by_robot(Vector3::new(-4.0, 0.5, 20.0), Vector3::new(0.0, 1.0, 0.0)),
        ];
        let lambda = SVector::<f64, 1>::new(7.0);
        let jh = robot.floating_frame_jacobian(Walker::frame("hand").unwrap(), &base, &q);
        let jf = robot.floating_frame_jacobian(Walker::frame("foot_l").unwrap(), &base, &q);
        let wt = jh.transpose() * w[0].to_vector() + jf.transpose() * w[1].to_vector();
        let ours = robot.floating_wrench_torque(&base, &q, &w);
        assert_close("wrench torque", ours.as_slice(), wt.as_slice(), 1e-10);
        let g = robot.floating_gravity_torque(&base, &q);
        let tau = g + wt + jphi.transpose() * lambda;
        assert_close(
            "actuator torque",
            robot
                .floating_actuator_torque(&base, &q, &w, &lambda)
                .as_slice(),
            tau.as_slice(),
            1e-10,
        );
    }
}

#[test]
fn a_floating_joint_is_base_floating() {
    let fish = Fish;
    let mut rng = SplitMix64::new(5);
    for _ in 0..20 {
        let base = random_base(&mut rng);
        let q: SVector<f64, 1> = random_joints(&mut rng);
        let g = fish.floating_gravity_torque(&base, &q);
        let dv = fd(&base, &q, |b, q| {
            SVector::<f64, 1>::new(fish.floating_potential(b, q))
        });
        let dv: Vec<f64> = dv.iter().map(|c| c[0]).collect();
        assert_close("g", g.as_slice(), &dv, 1e-6);
        // Standing still needs the weight up, in base axes.
        let up = base.rotation.inverse() * Vector3::new(0.0, 0.0, 3.5 * 9.81);
        assert_close("force", &g.as_slice()[..3], up.as_slice(), 1e-12);
    }
}

/// Generic code over the trait.
fn weight_force<
    R: FloatingBase<N, V, K, W>,
    const N: usize,
    const V: usize,
    const K: usize,
    const W: usize,
>(
    robot: &R,
    base: &Isometry3<f64>,
    q: &SVector<f64, N>,
) -> f64 {
    let g: SVector<f64, V> = robot.floating_gravity_torque(base, q);
    let f = base.rotation * Vector3::new(g[0], g[1], g[2]);
    f.z
}

#[test]
fn the_trait_serves_generic_code() {
    let robot = Walker { m_torso: 8.0 };
    let base = Isometry3::new(Vector3::new(0.0, 0.0, 1.0), Vector3::new(0.1, 0.2, 0.3));
    let q = SVector::<f64, 4>::new(0.1, 0.2, 0.3, 0.4);
    assert_close(
        "weight",
        &[weight_force(&robot, &base, &q)],
        &[14.5 * 9.81],
        1e-12,
    );
    let _: SMatrix<f64, 6, 10> =
        robot.floating_frame_jacobian(Walker::frame("hand").unwrap(), &base, &q);
}

/// The Unitree A1 from its public URDF, the trunk floating (`base = floating`).
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/corpus/a1.urdf", base = floating)]
struct A1;

/// A URDF file that says it: a `floating` joint from a massless `world` link.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/drone_arm.urdf")]
struct DroneArm;

/// Every frame's Jacobian, `g` and the CoM Jacobian of a floating robot against central
/// differences, and the poses against the fixed-base ones composed with the base pose.
fn check_floating<R, const N: usize, const V: usize, const K: usize, const W: usize>(
    robot: &R,
    seed: u64,
    cases: usize,
) where
    R: FloatingBase<N, V, K, W>,
{
    let mut rng = SplitMix64::new(seed);
    for _ in 0..cases {
        let base = random_base(&mut rng);
        let q: SVector<f64, N> = random_joints(&mut rng);
        let g = robot.floating_gravity_torque(&base, &q);
        let dv = fd(&base, &q, |b, q| {
            SVector::<f64, 1>::new(robot.floating_potential(b, q))
        });
        let scale = g.norm().max(1.0);
        let dv: Vec<f64> = dv.iter().map(|c| c[0] / scale).collect();
        assert_close("g = dV/dnu", (g / scale).as_slice(), &dv, 1e-6);
        for name in R::FRAME_NAMES {
            let f = R::frame(name).unwrap();
            let j = robot.floating_frame_jacobian(f, &base, &q);
            let dp = fd(&base, &q, |b, q| robot.floating_frame_position(f, b, q));
            for (c, col) in dp.iter().enumerate() {
                assert_close(
                    name,
                    j.fixed_view::<3, 1>(0, c).as_slice(),
                    col.as_slice(),
                    1e-6,
                );
            }
            let p = robot.floating_frame_position(f, &base, &q);
            let expected =
                base * constrained_statics::nalgebra::Point3::from(robot.frame_position(f, &q));
            assert_close(name, p.as_slice(), expected.coords.as_slice(), 1e-12);
            // Angular rows: the axial vector of Ṙ Rᵀ.
            let rot = robot.floating_frame_rotation(f, &base, &q);
            let dr = fd(&base, &q, |b, q| {
                let m = robot.floating_frame_rotation(f, b, q);
                SVector::<f64, 9>::from_column_slice(m.as_slice())
            });
            for (c, col) in dr.iter().enumerate() {
                let d = Matrix3::from_column_slice(col.as_slice());
                let w = d * rot.transpose();
                let omega = [w[(2, 1)], w[(0, 2)], w[(1, 0)]];
                assert_close(name, j.fixed_view::<3, 1>(3, c).as_slice(), &omega, 1e-6);
            }
            let r = base.rotation.to_rotation_matrix();
            let expected = r.matrix() * robot.frame_rotation(f, &q);
            assert_close(name, rot.as_slice(), expected.as_slice(), 1e-12);
        }
        let jc = robot.floating_center_of_mass_jacobian(&base, &q);
        let dc = fd(&base, &q, |b, q| robot.floating_center_of_mass(b, q));
        for (c, col) in dc.iter().enumerate() {
            assert_close(
                "com jacobian",
                jc.column(c).as_slice(),
                col.as_slice(),
                1e-6,
            );
        }
        // Along world perturbations `exp(ε) X_b`: the same Jacobians and `g`, through the
        // world-to-base twist map.
        let dv = fd_world(&base, |b| {
            SVector::<f64, 1>::new(robot.floating_potential(b, &q))
        });
        let dc = fd_world(&base, |b| robot.floating_center_of_mass(b, &q));
        for k in 0..6 {
            let mut e = Vector6::zeros();
            e[k] = 1.0;
            let nu = world_to_base(&base, &e);
            let predicted: f64 = (0..6).map(|r| g[r] * nu[r]).sum();
            assert_close(
                "dV along the world",
                &[predicted / scale],
                &[dv[k][0] / scale],
                1e-6,
            );
            let predicted = jc.fixed_view::<3, 6>(0, 0) * nu;
            assert_close(
                "com along the world",
                predicted.as_slice(),
                dc[k].as_slice(),
                1e-6,
            );
        }
    }
}

#[test]
fn a1_from_its_urdf_floats() {
    check_floating(&A1, 11, 10);
    let base = Isometry3::new(Vector3::new(0.3, -0.2, 0.3), Vector3::new(0.05, -0.1, 0.7));
    let q = SVector::<f64, 12>::from_fn(|i, _| [0.0, 0.8, -1.6][i % 3]);
    let g = A1.floating_gravity_torque(&base, &q);
    let up = base.rotation * Vector3::new(g[0], g[1], g[2]);
    let weight = A1.total_mass::<f64>() * 9.81;
    assert_close("weight", up.as_slice(), &[0.0, 0.0, weight], 1e-12);
    assert!(
        A1::MODEL_REPORT.contains("floating"),
        "{}",
        A1::MODEL_REPORT
    );
}

#[test]
fn a_urdf_floating_joint_makes_the_base_float() {
    check_floating(&DroneArm, 12, 20);
    assert!(
        DroneArm::MODEL_REPORT.contains("the file's floating joint `free`"),
        "{}",
        DroneArm::MODEL_REPORT
    );
    // The world link above the floating joint is gone; the body is the base.
    assert_eq!(DroneArm::FRAME_NAMES, ["body", "arm"]);
    assert_close("mass", &[DroneArm.total_mass::<f64>()], &[1.5], 1e-14);
}

/// An MJCF free joint (our own file: a torso with a hinged leg and a hinge-and-slide leg).
#[derive(ConstrainedStatics)]
#[statics(mjcf = "tests/robots/mjcf/synthetic/floating_legs.xml")]
struct FloatingLegs;

#[test]
fn an_mjcf_free_joint_makes_the_base_float() {
    check_floating(&FloatingLegs, 13, 20);
    assert_eq!(
        FloatingLegs::JOINT_NAMES,
        ["hip_l", "knee_l", "hip_r", "slide_r"]
    );
    assert!(
        FloatingLegs::MODEL_REPORT.contains("the file's free joint `root`"),
        "{}",
        FloatingLegs::MODEL_REPORT
    );
    assert!(!FloatingLegs::FRAME_NAMES.contains(&"world"));
}
