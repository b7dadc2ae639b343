//! Constraint kinds: contacts with planes, spheres, cylinders and general surfaces, loop
//! closures (position and orientation), distances and joint couplings, each against a hand
//! derivation, finite differences, and the contact relation `J_φ = −n̂ᵀ J_x`.

mod common;

use common::{assert_close, fd_columns, FD_TOLERANCE};
use constrained_statics::nalgebra::{SVector, Vector1, Vector2, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};
use statics_reference::SplitMix64;

/// The seed's wall, written as a contact: the wall's outward normal points to the robot (−x).
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]), link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0))]
struct WallContact2R {
    l1: f64,
    l2: f64,
    m1: f64,
    m2: f64,
    g: f64,
    x0: f64,
}

#[test]
fn plane_contact_is_the_seed_wall_and_lambda_is_the_push_in_newtons() {
    let arm = WallContact2R {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0: 1.0,
    };
    let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
    let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0));
    let tau = arm.actuator_torque(&q, &[push], &Vector1::new(50.0));
    assert_close(
        "τ",
        tau.as_slice(),
        &[-68.93367494466963, -36.50319757195747],
        1e-14,
    );
    assert_eq!(WallContact2R::UNILATERAL, [true]);
    assert_eq!(arm.contact_normals(&q).as_slice(), &[-1.0, 0.0, 0.0]);
    // J_φᵀ λ is the torque of the robot pushing into the wall (along −n̂) with λ newtons.
    let ee = WallContact2R::frame("ee").unwrap();
    let jx = arm.frame_jacobian(ee, &q).fixed_rows::<3>(0).clone_owned();
    let n = arm.contact_normals(&q).column(0).clone_owned();
    assert_close(
        "J_φ = −n̂ᵀJ_x",
        arm.constraint_jacobian(&q).as_slice(),
        (-(n.transpose() * jx)).as_slice(),
        1e-15,
    );
}

/// A spatial 3-DOF arm touching a sphere, a cylinder and a general surface (the same sphere
/// written as ψ), with closures, a distance and a coupling on the side.
#[derive(ConstrainedStatics)]
#[statics(link(base), link(turret, mass = 4.0, com = [0.0, 0.0, 0.1]), link(arm, mass = 2.5, com = [0.2, 0.0, 0.0]))]
#[statics(link(fore, mass = 1.5, com = [0.15, 0.0, 0.0]))]
#[statics(joint(yaw, revolute, parent = base, child = turret, axis = z, xyz = [0.0, 0.0, 0.4]))]
#[statics(joint(shoulder, revolute, parent = turret, child = arm, axis = y, xyz = [0.0, 0.0, 0.1]))]
#[statics(joint(elbow, revolute, parent = arm, child = fore, axis = y, xyz = [0.4, 0.0, 0.0]))]
#[statics(frame(tip, link = fore, xyz = [0.3, 0.0, 0.0]), wrench(tip))]
#[statics(contact(ball, frame = tip, sphere = [cx, 0.1, 0.2], radius = r))]
#[statics(contact(bowl, frame = tip, sphere = [cx, 0.1, 0.2], radius = r, inside))]
#[statics(contact(pipe, frame = tip, cylinder = [0.0, 1.0, 1.0], through = [0.5, 0.0, 0.3], radius = 0.1))]
#[statics(contact(blob, frame = tip, surface = (x - cx) * (x - cx) + (y - 0.1) * (y - 0.1) + (z - 0.2) * (z - 0.2) - r * r, bilateral))]
#[statics(closure(weld, frames = [tip, arm], axes = [x, z], align = [y, z]))]
#[statics(distance(rod, frames = [tip, turret], length = 0.5), coupling(gear, joint = elbow, source = shoulder, ratio = -2.0, offset = 0.1))]
struct Toucher {
    cx: f64,
    r: f64,
}

fn random_q(rng: &mut SplitMix64) -> SVector<f64, 3> {
    SVector::<f64, 3>::from_fn(|_, _| rng.uniform(-3.0, 3.0))
}

#[test]
fn names_rows_and_unilateral_flags() {
    assert_eq!(
        Toucher::CONSTRAINT_NAMES,
        ["ball", "bowl", "pipe", "blob", "weld_x", "weld_z", "weld_ry", "weld_rz", "rod", "gear"]
    );
    assert_eq!(
        Toucher::UNILATERAL,
        [true, true, true, false, false, false, false, false, false, false]
    );
}

#[test]
fn every_constraint_row_against_its_hand_formula() {
    let t = Toucher { cx: 0.5, r: 0.2 };
    let tip = Toucher::frame("tip").unwrap();
    let arm = Toucher::frame("arm").unwrap();
    let turret = Toucher::frame("turret").unwrap();
    let c = Vector3::new(0.5, 0.1, 0.2);
    let mut rng = SplitMix64::new(11);
    for _ in 0..300 {
        let q = random_q(&mut rng);
        let phi = t.constraints(&q);
        let n = t.contact_normals(&q);
        let p = t.frame_position(tip, &q);
        let d = (p - c).norm();
        assert_close("ball φ = r − |p − c|", &[phi[0]], &[0.2 - d], 1e-14);
        assert_close("bowl φ = |p − c| − r", &[phi[1]], &[d - 0.2], 1e-14);
        assert_close(
            "ball normal",
            n.column(0).as_slice(),
            ((p - c) / d).as_slice(),
            1e-14,
        );
        assert_close(
            "bowl normal",
            n.column(1).as_slice(),
            ((c - p) / d).as_slice(),
            1e-14,
        );
        let a = Vector3::new(0.0, 1.0, 1.0).normalize();
        let v = p - Vector3::new(0.5, 0.0, 0.3);
        let perp = v - v.dot(&a) * a;
        assert_close("pipe φ", &[phi[2]], &[0.1 - perp.norm()], 1e-14);
        assert_close(
            "pipe normal",
            n.column(2).as_slice(),
            (perp / perp.norm()).as_slice(),
            1e-13,
        );
        // ψ = |p − c|² − r², so −ψ/|∇ψ| = −(d² − r²)/(2d), with the sphere's normal.
        assert_close(
            "blob φ = −ψ/|∇ψ|",
            &[phi[3]],
            &[-(d * d - 0.04) / (2.0 * d)],
            1e-13,
        );
        assert_close(
            "blob normal",
            n.column(3).as_slice(),
            ((p - c) / d).as_slice(),
            1e-13,
        );
        let pa = t.frame_position(arm, &q);
        assert_close(
            "weld_x, weld_z",
            &[phi[4], phi[5]],
            &[p.x - pa.x, p.z - pa.z],
            1e-14,
        );
        let m = t.frame_rotation(tip, &q) * t.frame_rotation(arm, &q).transpose();
        assert_close(
            "weld_ry, weld_rz",
            &[phi[6], phi[7]],
            &[(m[(0, 2)] - m[(2, 0)]) / 2.0, (m[(1, 0)] - m[(0, 1)]) / 2.0],
            1e-14,
        );
        let pt = t.frame_position(turret, &q);
        assert_close("rod", &[phi[8]], &[(p - pt).norm() - 0.5], 1e-14);
        assert_close("gear", &[phi[9]], &[q[2] - (-2.0 * q[1] + 0.1)], 1e-14);
        // Normals of non-contact rows are zero.
        assert_eq!(n.column(4).norm(), 0.0);
        // Derivatives.
        let j = t.constraint_jacobian(&q);
        assert_close(
            "J_φ vs FD",
            j.as_slice(),
            fd_columns(&q, |q| t.constraints(q)).as_slice(),
            FD_TOLERANCE,
        );
        let lambda = SVector::<f64, 10>::from_fn(|_, _| rng.uniform(-5.0, 5.0));
        let curv = t.constraint_curvature(&q, &lambda);
        let fd = fd_columns(&q, |q| t.constraint_jacobian(q).transpose() * lambda);
        assert_close("Σλ∇²φ vs FD", curv.as_slice(), fd.as_slice(), FD_TOLERANCE);
        // Built-in contacts are normalised everywhere: J_φ = −n̂ᵀ J_x.
        let jx = t.frame_jacobian(tip, &q).fixed_rows::<3>(0).clone_owned();
        for row in 0..3 {
            let expected = -(n.column(row).transpose() * jx);
            assert_close(
                "J_φ = −n̂ᵀJ_x",
                j.row(row).clone_owned().as_slice(),
                expected.as_slice(),
                1e-12,
            );
        }
    }
}

#[test]
fn general_surface_is_normalised_on_the_surface() {
    // On ψ = 0 the general-surface row has the same gradient as the exact sphere distance.
    let t = Toucher { cx: 0.5, r: 0.2 };
    let tip = Toucher::frame("tip").unwrap();
    let c = Vector3::new(0.5, 0.1, 0.2);
    // A configuration on the sphere: bisect the elbow angle along a ray of configurations.
    let mut rng = SplitMix64::new(5);
    let mut found = 0;
    for _ in 0..10_000 {
        let q0 = random_q(&mut rng);
        let f = |s: f64| (t.frame_position(tip, &(q0 * s)) - c).norm() - 0.2;
        let (mut lo, mut hi) = (0.0, 1.0);
        if f(lo) * f(hi) > 0.0 {
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if f(lo) * f(mid) <= 0.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let q = q0 * lo;
        let j = t.constraint_jacobian(&q);
        assert!(t.constraints(&q)[3].abs() < 1e-12);
        assert_close(
            "blob gradient = ball gradient on ψ = 0",
            j.row(3).clone_owned().as_slice(),
            j.row(0).clone_owned().as_slice(),
            1e-9,
        );
        found += 1;
        if found == 20 {
            break;
        }
    }
    assert_eq!(found, 20, "configurations on the sphere");
}

/// A planar four-bar: crank `a`, coupler `b`, rocker `c`, ground `d`, closed by a loop closure
/// of the coupler's end and the rocker's end in x and y.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(link(ground), link(crank, mass = 1.0, com = [a / 2.0, 0.0, 0.0]), link(coupler, mass = 2.0, com = [b / 2.0, 0.0, 0.0]))]
#[statics(link(rocker, mass = 1.5, com = [c / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = ground, child = crank, axis = z))]
#[statics(joint(q2, revolute, parent = crank, child = coupler, axis = z, xyz = [a, 0.0, 0.0]))]
#[statics(joint(q3, revolute, parent = ground, child = rocker, axis = z, xyz = [d, 0.0, 0.0]))]
#[statics(frame(coupler_end, link = coupler, xyz = [b, 0.0, 0.0]), frame(rocker_end, link = rocker, xyz = [c, 0.0, 0.0]))]
#[statics(closure(loop, frames = [coupler_end, rocker_end], axes = [x, y]))]
struct FourBar {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

#[test]
fn four_bar_closure_against_hand_derivation() {
    let fb = FourBar {
        a: 0.3,
        b: 1.0,
        c: 0.8,
        d: 1.1,
    };
    let mut rng = SplitMix64::new(3);
    for _ in 0..300 {
        let q = random_q(&mut rng);
        let (s1, c1) = q[0].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let (s3, c3) = q[2].sin_cos();
        let (a, b, c, d) = (fb.a, fb.b, fb.c, fb.d);
        let phi = [a * c1 + b * c12 - d - c * c3, a * s1 + b * s12 - c * s3];
        assert_close("φ", fb.constraints(&q).as_slice(), &phi, 1e-14);
        let j = fb.constraint_jacobian(&q);
        let jhand = [
            -a * s1 - b * s12,
            -b * s12,
            c * s3,
            a * c1 + b * c12,
            b * c12,
            -c * c3,
        ];
        assert_close("J_φ", j.transpose().as_slice(), &jhand, 1e-14);
    }
    assert_eq!(FourBar::CONSTRAINT_NAMES, ["loop_x", "loop_y"]);
}

/// A closed planar five-bar: two 2-link chains from the ground joined at their tips, driven at
/// both ground joints.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(link(ground), link(l1, mass = 1.0, com = [0.2, 0.0, 0.0]), link(l2, mass = 1.0, com = [0.25, 0.0, 0.0]))]
#[statics(link(r1, mass = 1.0, com = [0.2, 0.0, 0.0]), link(r2, mass = 1.0, com = [0.25, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = ground, child = l1, axis = z))]
#[statics(joint(q2, revolute, parent = l1, child = l2, axis = z, xyz = [0.4, 0.0, 0.0]))]
#[statics(joint(q3, revolute, parent = ground, child = r1, axis = z, xyz = [d, 0.0, 0.0]))]
#[statics(joint(q4, revolute, parent = r1, child = r2, axis = z, xyz = [0.4, 0.0, 0.0]))]
#[statics(frame(left_end, link = l2, xyz = [0.5, 0.0, 0.0]), frame(right_end, link = r2, xyz = [0.5, 0.0, 0.0]), wrench(left_end))]
#[statics(closure(tip, frames = [left_end, right_end], axes = [x, y]))]
struct FiveBar {
    d: f64,
}

#[test]
fn five_bar_closes_and_its_two_driven_joints_balance_a_load() {
    use constrained_statics::solve::{driven_torques, project, ProjectionOptions};
    let fb = FiveBar { d: 0.3 };
    let q0 = SVector::<f64, 4>::new(1.9, -1.2, 1.2, 1.2);
    let closed = project(&fb, &q0, &ProjectionOptions::default()).expect("the loop closes");
    let q = closed.q;
    assert!(fb.constraints(&q).norm() < 1e-12);
    assert_eq!(closed.rank, 2);
    // φ by hand: left tip − right tip.
    let tip = |a: f64, b: f64, x: f64| {
        [
            x + 0.4 * a.cos() + 0.5 * (a + b).cos(),
            0.4 * a.sin() + 0.5 * (a + b).sin(),
        ]
    };
    let (l, r) = (tip(q[0], q[1], 0.0), tip(q[2], q[3], 0.3));
    let q_off = q + SVector::<f64, 4>::new(0.01, 0.02, -0.03, 0.01);
    let (lo, ro) = (tip(q_off[0], q_off[1], 0.0), tip(q_off[2], q_off[3], 0.3));
    assert_close(
        "φ",
        fb.constraints(&q_off).as_slice(),
        &[lo[0] - ro[0], lo[1] - ro[1]],
        1e-14,
    );
    assert_close("closed", &[l[0] - r[0], l[1] - r[1]], &[0.0, 0.0], 1e-12);
    // A 10 N load hanging from the joined tips, carried by the two ground motors.
    let load = Wrench::applied_to_robot(Vector3::new(0.0, -10.0, 0.0), Vector3::zeros());
    let sol = driven_torques(
        &fb,
        &q,
        &[load],
        [true, false, true, false],
        &SVector::zeros(),
    )
    .expect("balanced");
    // Passive joints carry no torque, and the balance holds: τ = g + Jᵀw + J_φᵀλ.
    assert_close(
        "passive",
        &[sol.torques[1], sol.torques[3]],
        &[0.0, 0.0],
        1e-12,
    );
    let tau = fb.actuator_torque(&q, &[load], &sol.lambda);
    assert_close("balance", tau.as_slice(), sol.torques.as_slice(), 1e-10);
    // Virtual work along the mechanism's two free motions (nullspace of J_φ).
    let jphi = fb.constraint_jacobian(&q);
    let full = constrained_statics::nalgebra::DMatrix::from_fn(4, 4, |i, j| {
        if i < 2 {
            jphi[(i, j)]
        } else {
            0.0
        }
    });
    let svd = full.svd(false, true);
    let vt = svd.v_t.expect("V requested");
    let null: Vec<usize> = (0..4).filter(|&k| svd.singular_values[k] < 1e-9).collect();
    assert_eq!(
        null.len(),
        2,
        "a five-bar moves with two degrees of freedom"
    );
    for k in null {
        let v = SVector::<f64, 4>::from_fn(|i, _| vt[(k, i)]);
        assert!((jphi * v).norm() < 1e-9);
        let work = sol.torques.dot(&v);
        let load_work = (fb.gravity_torque(&q) + fb.wrench_torque(&q, &[load])).dot(&v);
        assert_close("virtual work", &[work], &[load_work], 1e-10);
    }
}
