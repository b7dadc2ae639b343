//! Self-checks of the floating-base functions: Jacobian columns and the generalized gravity
//! against central differences of the poses and the potential, along base perturbations
//! `X_b · exp(ε)` (ε in base axes), world perturbations `exp(ε) · X_b` (ε in world axes,
//! mapped to `ν`) and the joints; the joint columns at `X_b = identity` against the
//! fixed-base functions; the base rows in closed form; springs' base rows zero.

use nalgebra::{
    DMatrix, DVector, Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3, Vector6,
};
use statics_reference::{load_fixture, RefRobot, SplitMix64};

const FIXTURES: [&str; 4] = [
    "panda.urdf",
    "torso_two_arms.urdf",
    "mixed_joints.urdf",
    "hand.urdf",
];
const CONFIGURATIONS: usize = 12;
const H: f64 = 1e-6;
const FD_TOL: f64 = 1e-6;

fn vee(m: &Matrix3<f64>) -> Vector3<f64> {
    Vector3::new(
        0.5 * (m[(2, 1)] - m[(1, 2)]),
        0.5 * (m[(0, 2)] - m[(2, 0)]),
        0.5 * (m[(1, 0)] - m[(0, 1)]),
    )
}

fn random_base(rng: &mut SplitMix64) -> Isometry3<f64> {
    let t = Translation3::new(
        rng.uniform(-2.0, 2.0),
        rng.uniform(-2.0, 2.0),
        rng.uniform(-1.0, 1.0),
    );
    let axis = Vector3::new(
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    );
    let r = UnitQuaternion::from_axis_angle(&Unit::new_normalize(axis), rng.uniform(-3.1, 3.1));
    Isometry3::from_parts(t, r)
}

/// `exp(ε)` for a twist with only one non-zero component `k` (0–2 translation, 3–5
/// rotation), which is exactly a translation or a rotation about an axis.
fn exp_axis(k: usize, h: f64) -> Isometry3<f64> {
    let mut e = Vector3::zeros();
    e[k % 3] = h;
    if k < 3 {
        Isometry3::from_parts(Translation3::from(e), UnitQuaternion::identity())
    } else {
        Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_scaled_axis(e),
        )
    }
}

fn names(robot: &RefRobot) -> Vec<String> {
    robot
        .links()
        .iter()
        .map(|l| l.name.clone())
        .chain(robot.frames().iter().map(|f| f.name.clone()))
        .collect()
}

fn assert_close(what: &str, a: &DMatrix<f64>, b: &DMatrix<f64>, tol: f64) {
    assert_eq!(a.shape(), b.shape(), "{what}: shapes");
    let scale = a.iter().chain(b.iter()).fold(1.0f64, |m, x| m.max(x.abs()));
    let err = (a - b).abs().max();
    assert!(err <= tol * scale, "{what}: error {err:e}\n{a}\n{b}");
}

/// Position (rows 0–2) and rotation (rows 3–5) change of a frame between two poses, per 2h.
fn pose_difference(plus: &Isometry3<f64>, minus: &Isometry3<f64>, h: f64) -> Vector6<f64> {
    let dp = (plus.translation.vector - minus.translation.vector) / (2.0 * h);
    let dr = plus.rotation.to_rotation_matrix().into_inner()
        * minus.rotation.to_rotation_matrix().into_inner().transpose();
    let dw = vee(&dr) / (2.0 * h);
    Vector6::new(dp.x, dp.y, dp.z, dw.x, dw.y, dw.z)
}

/// `ν` of the world twist `ξ = (v_w, ω_w)` (the base moves as `exp(tξ) · X_b`):
/// `ω_b = R_bᵀ ω_w`, `v_b = R_bᵀ (v_w + ω_w × p_b)`.
fn nu_of_world_twist(base: &Isometry3<f64>, k: usize, n: usize) -> DVector<f64> {
    let mut v = Vector3::zeros();
    let mut w = Vector3::zeros();
    if k < 3 {
        v[k] = 1.0;
    } else {
        w[k - 3] = 1.0;
    }
    let rt = base.rotation.inverse();
    let vb = rt * (v + w.cross(&base.translation.vector));
    let wb = rt * w;
    let mut nu = DVector::zeros(6 + n);
    nu.fixed_rows_mut::<3>(0).copy_from(&vb);
    nu.fixed_rows_mut::<3>(3).copy_from(&wb);
    nu
}

fn check_robot(robot: &RefRobot, seed: u64) {
    let mut rng = SplitMix64::new(seed);
    let n = robot.dof();
    let frames = names(robot);
    for _ in 0..CONFIGURATIONS {
        let base = random_base(&mut rng);
        let q = robot.random_configuration(&mut rng);
        let g = robot.floating_gravity_torque(&base, &q);
        let com_j = robot.floating_center_of_mass_jacobian(&base, &q);
        // Base perturbations X_b · exp(ε) and joint perturbations.
        let mut fd_g = DVector::zeros(6 + n);
        let mut fd_com = DMatrix::zeros(3, 6 + n);
        let mut fd_frames = vec![DMatrix::zeros(6, 6 + n); frames.len()];
        for k in 0..6 + n {
            let (bp, bm, qp, qm) = if k < 6 {
                (
                    base * exp_axis(k, H),
                    base * exp_axis(k, -H),
                    q.clone(),
                    q.clone(),
                )
            } else {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[k - 6] += H;
                qm[k - 6] -= H;
                (base, base, qp, qm)
            };
            fd_g[k] = (robot.floating_potential(&bp, &qp) - robot.floating_potential(&bm, &qm))
                / (2.0 * H);
            let dc = (robot.floating_center_of_mass(&bp, &qp)
                - robot.floating_center_of_mass(&bm, &qm))
                / (2.0 * H);
            fd_com.set_column(k, &dc);
            for (f, name) in frames.iter().enumerate() {
                let plus = robot.floating_frame_pose(name, &bp, &qp).unwrap();
                let minus = robot.floating_frame_pose(name, &bm, &qm).unwrap();
                fd_frames[f].set_column(k, &pose_difference(&plus, &minus, H));
            }
        }
        let g_m = DMatrix::from_column_slice(6 + n, 1, g.as_slice());
        let fd_g_m = DMatrix::from_column_slice(6 + n, 1, fd_g.as_slice());
        assert_close("g = ∂V/∂ν", &g_m, &fd_g_m, FD_TOL);
        assert_close("CoM Jacobian", &com_j, &fd_com, FD_TOL);
        for (f, name) in frames.iter().enumerate() {
            let j = robot.floating_frame_jacobian(name, &base, &q).unwrap();
            assert_close(&format!("Jacobian of {name}"), &j, &fd_frames[f], FD_TOL);
            // World perturbations exp(ε) · X_b: J ν(ε) is the frame's motion.
            for k in 0..6 {
                let plus = robot
                    .floating_frame_pose(name, &(exp_axis(k, H) * base), &q)
                    .unwrap();
                let minus = robot
                    .floating_frame_pose(name, &(exp_axis(k, -H) * base), &q)
                    .unwrap();
                let fd = pose_difference(&plus, &minus, H);
                let jnu = &j * nu_of_world_twist(&base, k, n);
                let a = DMatrix::from_column_slice(6, 1, jnu.as_slice());
                let b = DMatrix::from_column_slice(6, 1, fd.as_slice());
                assert_close(&format!("{name}: world direction {k}"), &a, &b, FD_TOL);
            }
        }
        // World perturbations of the potential: ∂V/∂ε = gᵀ ν(ε).
        for k in 0..6 {
            let fd = (robot.floating_potential(&(exp_axis(k, H) * base), &q)
                - robot.floating_potential(&(exp_axis(k, -H) * base), &q))
                / (2.0 * H);
            let dv = g.dot(&nu_of_world_twist(&base, k, n));
            assert!(
                (fd - dv).abs() <= FD_TOL * fd.abs().max(1.0),
                "world direction {k}: {fd} vs {dv}"
            );
        }
        // Base rows in closed form.
        let rt = base.rotation.inverse();
        let gravity_b = rt * robot.gravity();
        let force = -gravity_b * robot.total_mass();
        let fixed_poses = robot.link_poses(&q);
        let moment =
            robot
                .links()
                .iter()
                .zip(&fixed_poses)
                .fold(Vector3::zeros(), |m, (link, pose)| {
                    let c = pose.transform_point(&link.com.into()).coords;
                    m - c.cross(&gravity_b) * link.mass
                });
        let closed = DMatrix::from_iterator(6, 1, force.iter().chain(moment.iter()).copied());
        let rows = DMatrix::from_column_slice(6, 1, &g.as_slice()[..6]);
        assert_close("base rows of g", &rows, &closed, 1e-12);
    }
}

#[test]
fn floating_functions_agree_with_finite_differences() {
    for (i, file) in FIXTURES.iter().enumerate() {
        check_robot(&load_fixture(file), 9100 + i as u64);
    }
}

#[test]
fn at_the_identity_the_joint_columns_are_the_fixed_base_functions() {
    let identity = Isometry3::identity();
    for (i, file) in FIXTURES.iter().enumerate() {
        let robot = load_fixture(file);
        let n = robot.dof();
        let mut rng = SplitMix64::new(9200 + i as u64);
        for _ in 0..CONFIGURATIONS {
            let q = robot.random_configuration(&mut rng);
            let g = robot.floating_gravity_torque(&identity, &q);
            let fixed = robot.gravity_torque(&q);
            let a = DMatrix::from_column_slice(n, 1, &g.as_slice()[6..]);
            let b = DMatrix::from_column_slice(n, 1, fixed.as_slice());
            assert_close(&format!("{file}: g joint rows"), &a, &b, 1e-14);
            let v = robot.floating_potential(&identity, &q);
            assert!((v - robot.potential(&q)).abs() <= 1e-12 * v.abs().max(1.0));
            for name in names(&robot) {
                let j = robot.floating_frame_jacobian(&name, &identity, &q).unwrap();
                let fixed = robot.frame_jacobian(&name, &q).unwrap();
                assert_close(&name, &j.columns(6, n).into_owned(), &fixed, 1e-14);
                let pose = robot.floating_frame_pose(&name, &identity, &q).unwrap();
                let fixed = robot.frame_pose(&name, &q).unwrap();
                assert!((pose.to_homogeneous() - fixed.to_homogeneous()).abs().max() <= 1e-14);
            }
        }
    }
}

#[test]
fn springs_are_internal() {
    let mut robot = load_fixture("torso_two_arms.urdf");
    let names = names(&robot);
    let (a, b) = (names[2].clone(), names[names.len() - 1].clone());
    let joint = robot.coordinate_names()[0].to_owned();
    robot
        .add_spring(statics_reference::RefSpring::Frames {
            name: "s1".into(),
            a: a.clone(),
            b: b.clone(),
            stiffness: 120.0,
            rest_length: 0.05,
        })
        .unwrap();
    robot
        .add_spring(statics_reference::RefSpring::Joint {
            name: "s2".into(),
            joint,
            stiffness: 7.0,
            rest: 0.3,
        })
        .unwrap();
    let n = robot.dof();
    let mut rng = SplitMix64::new(9300);
    for _ in 0..CONFIGURATIONS {
        let base = random_base(&mut rng);
        let q = robot.random_configuration(&mut rng);
        let total = robot.floating_total_torque(&base, &q);
        let gravity = robot.floating_gravity_torque(&base, &q);
        let springs = &total - &gravity;
        assert!(springs.rows(0, 6).abs().max() <= 1e-12, "{springs}");
        let fixed = robot.spring_torque(&q);
        assert!((springs.rows(6, n) - &fixed).abs().max() <= 1e-12);
        for k in 0..6 + n {
            let (bp, bm, qp, qm) = if k < 6 {
                (
                    base * exp_axis(k, H),
                    base * exp_axis(k, -H),
                    q.clone(),
                    q.clone(),
                )
            } else {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[k - 6] += H;
                qm[k - 6] -= H;
                (base, base, qp, qm)
            };
            let fd = (robot.floating_total_potential(&bp, &qp)
                - robot.floating_total_potential(&bm, &qm))
                / (2.0 * H);
            assert!(
                (fd - total[k]).abs() <= FD_TOL * fd.abs().max(1.0),
                "column {k}: {fd} vs {}",
                total[k]
            );
        }
    }
}
