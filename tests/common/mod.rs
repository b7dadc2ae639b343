//! Shared checks: every generated function against central finite differences of the generated
//! lower-order function, and against the independent numeric reference (`statics-reference`).
#![allow(dead_code)]

use constrained_statics::nalgebra::{DMatrix, SMatrix, SVector, Vector3};
use constrained_statics::{ConstrainedStatics, Wrench};
use statics_reference::{RefRobot, SplitMix64};

pub mod pinocchio;
pub mod rows;
pub use rows::Row;

/// Central-difference step.
pub const STEP: f64 = 1e-6;
/// Agreement required with the reference implementation (relative to the size of the values).
pub const REFERENCE_TOLERANCE: f64 = 1e-10;
/// Agreement required with central differences.
pub const FD_TOLERANCE: f64 = 1e-6;

/// `|a − b| ≤ tol · max(1, |a|, |b|)` entry by entry, with a message naming the quantity.
pub fn assert_close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_within(what, a, b, tol, 1.0);
}

/// `max(floor, max|a|, max|b|)`: the scale errors are measured against.
fn scale(a: &[f64], b: &[f64], floor: f64) -> f64 {
    a.iter().chain(b).fold(floor, |m, x| m.max(x.abs()))
}

/// The largest `|a − b|` relative to `max(1, max|a|, max|b|)`.
pub fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "sizes differ");
    let s = scale(a, b, 1.0);
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / s)
        .fold(0.0, f64::max)
}

/// `|a − b| ≤ tol · max(floor, |a|, |b|)` entry by entry.
fn assert_within(what: &str, a: &[f64], b: &[f64], tol: f64, floor: f64) {
    assert_eq!(a.len(), b.len(), "{what}: sizes differ");
    let allowed = tol * scale(a, b, floor);
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            (x - y).abs() <= allowed,
            "{what}[{i}]: {x} vs {y} (difference {:e}, allowed {allowed:e})",
            (x - y).abs(),
        );
    }
}

/// The linear rows (0–2) and the angular rows (3–5) of a Jacobian each against their own
/// scale: with millimetre links the linear rows are a thousandth of the angular ones, and a
/// relative error there would hide under the angular rows' scale. A block's scale is its
/// largest entry, at least 1e-6 of the whole Jacobian's and at least [`BLOCK_FLOOR`] (so
/// rounding in a block that is zero on one side and 1e-17 on the other is not an error, even
/// when the whole Jacobian is zero, as for a frame on the base).
/// The smallest scale of a Jacobian block: with [`REFERENCE_TOLERANCE`], 1e-16 absolute (metres
/// per radian, or radians per metre), the rounding of a metre-sized lever arm.
pub const BLOCK_FLOOR: f64 = 1e-6;

pub fn assert_jacobian_blocks<const N: usize>(
    what: &str,
    ours: &SMatrix<f64, 6, N>,
    reference: &DMatrix<f64>,
) {
    let whole = ours
        .iter()
        .chain(reference.iter())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    for (block, rows) in [("linear", 0..3), ("angular", 3..6)] {
        let a: Vec<f64> = rows
            .clone()
            .flat_map(|r| (0..N).map(move |c| ours[(r, c)]))
            .collect();
        let b: Vec<f64> = rows
            .flat_map(|r| (0..N).map(move |c| reference[(r, c)]))
            .collect();
        let floor = (1e-6 * whole).max(BLOCK_FLOOR);
        let scale = a.iter().chain(&b).fold(floor, |m, x| m.max(x.abs()));
        for (i, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(
                (x - y).abs() <= REFERENCE_TOLERANCE * scale,
                "{what}, {block} rows, entry {i}: {x} vs {y} (block scale {scale:e})"
            );
        }
    }
}

/// Central differences of a vector function of `q`, as columns.
pub fn fd_columns<const N: usize, const M: usize>(
    q: &SVector<f64, N>,
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, M>,
) -> SMatrix<f64, M, N> {
    let mut out = SMatrix::<f64, M, N>::zeros();
    for j in 0..N {
        let mut qp = *q;
        let mut qm = *q;
        qp[j] += STEP;
        qm[j] -= STEP;
        out.set_column(j, &((f(&qp) - f(&qm)) / (2.0 * STEP)));
    }
    out
}

/// A random configuration of `reference`, within its joint limits.
pub fn random_q<const N: usize>(reference: &RefRobot, rng: &mut SplitMix64) -> SVector<f64, N> {
    SVector::from_column_slice(&reference.random_configuration(rng))
}

fn dm(m: &DMatrix<f64>) -> Vec<f64> {
    m.iter().copied().collect()
}

/// Checks every generated function of `robot` on `configs` random configurations: against the
/// reference for potential, gravity torque, frame poses and Jacobians (every frame in
/// `R::FRAME_NAMES`); `φ` and the contact normals against `expected`, the constraint kinds'
/// formulas ([`rows`]) evaluated on the reference's poses, with `J_φ` against finite
/// differences of those formulas; and against finite differences for every derivative.
pub fn check_robot<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    reference: &RefRobot,
    configs: usize,
    seed: u64,
    expected: &dyn Fn(&RefRobot, &[f64]) -> Vec<Row>,
) where
    R: ConstrainedStatics<N, K, W>,
{
    assert_eq!(
        R::JOINT_NAMES.to_vec(),
        reference.coordinate_names(),
        "joint order"
    );
    let mut rng = SplitMix64::new(seed);
    for _ in 0..configs {
        let q: SVector<f64, N> = random_q(reference, &mut rng);
        let qs = q.as_slice();
        // Reference: potential, gravity, poses, Jacobians.
        // The weight and the springs part by part, and their sums.
        let parts = [
            (
                "weight_potential",
                robot.weight_potential(&q),
                reference.potential(qs),
            ),
            (
                "spring_potential",
                robot.spring_potential(&q),
                reference.spring_potential(qs),
            ),
            (
                "potential",
                robot.potential(&q),
                reference.total_potential(qs),
            ),
        ];
        for (what, ours, theirs) in parts {
            assert_close(what, &[ours], &[theirs], REFERENCE_TOLERANCE);
        }
        let g = robot.gravity_torque(&q);
        let torques = [
            (
                "weight_torque",
                robot.weight_torque(&q),
                reference.gravity_torque(qs),
            ),
            (
                "spring_torque",
                robot.spring_torque(&q),
                reference.spring_torque(qs),
            ),
            ("gravity_torque", g, reference.total_torque(qs)),
        ];
        for (what, ours, theirs) in torques {
            assert_close(
                what,
                ours.as_slice(),
                theirs.as_slice(),
                REFERENCE_TOLERANCE,
            );
        }
        assert_eq!(
            R::SPRING_NAMES.to_vec(),
            reference
                .springs()
                .iter()
                .map(|s| s.name())
                .collect::<Vec<_>>(),
            "spring names"
        );
        for name in R::FRAME_NAMES {
            let f = R::frame(name).expect("every listed frame resolves");
            let pose = reference
                .frame_pose(name, qs)
                .expect("reference knows the frame");
            let p = robot.frame_position(f, &q);
            assert_close(
                &format!("frame_position({name})"),
                p.as_slice(),
                pose.translation.vector.as_slice(),
                REFERENCE_TOLERANCE,
            );
            let rot = robot.frame_rotation(f, &q);
            let rref = pose.rotation.to_rotation_matrix();
            assert_close(
                &format!("frame_rotation({name})"),
                rot.as_slice(),
                rref.matrix().as_slice(),
                REFERENCE_TOLERANCE,
            );
            let jac = robot.frame_jacobian(f, &q);
            let jref = reference
                .frame_jacobian(name, qs)
                .expect("reference Jacobian");
            assert_close(
                &format!("frame_jacobian({name})"),
                jac.as_slice(),
                &dm(&jref),
                REFERENCE_TOLERANCE,
            );
            assert_jacobian_blocks(&format!("frame_jacobian({name})"), &jac, &jref);
            // The linear rows are the derivative of the generated position.
            let fd = fd_columns(&q, |q| robot.frame_position(f, q));
            assert_close(
                &format!("frame_jacobian({name}) vs FD"),
                jac.fixed_rows::<3>(0).clone_owned().as_slice(),
                fd.as_slice(),
                FD_TOLERANCE,
            );
        }
        // Derivatives against finite differences of the generated lower-order functions.
        let fd_g = fd_columns(&q, |q| SVector::<f64, 1>::new(robot.potential(q)));
        assert_close(
            "gravity_torque vs FD of potential",
            g.as_slice(),
            fd_g.as_slice(),
            FD_TOLERANCE,
        );
        let h = robot.gravity_stiffness(&q);
        assert_close(
            "gravity_stiffness symmetric",
            h.as_slice(),
            h.transpose().as_slice(),
            0.0,
        );
        let fd_h = fd_columns(&q, |q| robot.gravity_torque(q));
        assert_close(
            "gravity_stiffness vs FD",
            h.as_slice(),
            fd_h.as_slice(),
            FD_TOLERANCE,
        );
        let fd_springs = fd_columns(&q, |q| robot.spring_torque(q));
        assert_close(
            "spring_stiffness vs FD",
            robot.spring_stiffness(&q).as_slice(),
            fd_springs.as_slice(),
            FD_TOLERANCE,
        );
        let jphi = robot.constraint_jacobian(&q);
        check_rows(robot, reference, &q, &jphi, expected);
        let fd_jphi = fd_columns(&q, |q| robot.constraints(q));
        assert_close(
            "constraint_jacobian vs FD",
            jphi.as_slice(),
            fd_jphi.as_slice(),
            FD_TOLERANCE,
        );
        let lambda = SVector::<f64, K>::from_fn(|_, _| rng.uniform(-50.0, 50.0));
        let curv = robot.constraint_curvature(&q, &lambda);
        let fd_curv = fd_columns(&q, |q| robot.constraint_jacobian(q).transpose() * lambda);
        assert_close(
            "constraint_curvature vs FD",
            curv.as_slice(),
            fd_curv.as_slice(),
            FD_TOLERANCE,
        );
        let wrenches: [Wrench; W] = core::array::from_fn(|_| {
            let mut r = || rng.uniform(-20.0, 20.0);
            Wrench::exerted_by_robot(Vector3::new(r(), r(), r()), Vector3::new(r(), r(), r()))
        });
        let tw = robot.wrench_torque(&q, &wrenches);
        let mut tw_ref = SVector::<f64, N>::zeros();
        for (site, w) in R::WRENCH_FRAMES.iter().zip(&wrenches) {
            let jref = reference.frame_jacobian(site, qs).expect("wrench frame");
            let jref = SMatrix::<f64, 6, N>::from_column_slice(jref.as_slice());
            tw_ref += jref.transpose() * w.to_vector();
            let f = R::frame(site).expect("wrench frame resolves");
            let generic = robot.frame_wrench_torque(f, &q, w);
            assert_close(
                "frame_wrench_torque",
                generic.as_slice(),
                (jref.transpose() * w.to_vector()).as_slice(),
                REFERENCE_TOLERANCE,
            );
        }
        assert_close(
            "wrench_torque vs reference",
            tw.as_slice(),
            tw_ref.as_slice(),
            REFERENCE_TOLERANCE,
        );
        let ws = robot.wrench_stiffness(&q, &wrenches);
        let fd_ws = fd_columns(&q, |q| robot.wrench_torque(q, &wrenches));
        assert_close(
            "wrench_stiffness vs FD",
            ws.as_slice(),
            fd_ws.as_slice(),
            FD_TOLERANCE,
        );
        let tau = robot.actuator_torque(&q, &wrenches, &lambda);
        // The fused evaluation computes the same quantities.
        let ev = robot.evaluate(&q, &wrenches, &lambda);
        assert_close(
            "evaluate.potential",
            &[ev.potential],
            &[robot.potential(&q)],
            1e-13,
        );
        assert_close(
            "evaluate.gravity_torque",
            ev.gravity_torque.as_slice(),
            g.as_slice(),
            1e-13,
        );
        assert_close(
            "evaluate.constraints",
            ev.constraints.as_slice(),
            robot.constraints(&q).as_slice(),
            1e-13,
        );
        assert_close(
            "evaluate.constraint_jacobian",
            ev.constraint_jacobian.as_slice(),
            jphi.as_slice(),
            1e-13,
        );
        assert_close(
            "evaluate.actuator_torque",
            ev.actuator_torque.as_slice(),
            tau.as_slice(),
            1e-13,
        );
        for (site, jac) in R::WRENCH_FRAMES.iter().zip(&ev.site_jacobians) {
            let f = R::frame(site).expect("wrench frame resolves");
            assert_close(
                "evaluate.site_jacobians",
                jac.as_slice(),
                robot.frame_jacobian(f, &q).as_slice(),
                1e-13,
            );
        }
        let expected = g + tw + jphi.transpose() * lambda;
        assert_close(
            "actuator_torque = g + Σ Jᵀw + J_φᵀλ",
            tau.as_slice(),
            expected.as_slice(),
            1e-12,
        );
    }
}

/// `φ`, the contact normals and `J_φ` of `robot` at `q` against the rows `expected` computes
/// from the reference's poses (and central differences of them for `J_φ`).
fn check_rows<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    reference: &RefRobot,
    q: &SVector<f64, N>,
    jphi: &SMatrix<f64, K, N>,
    expected: &dyn Fn(&RefRobot, &[f64]) -> Vec<Row>,
) where
    R: ConstrainedStatics<N, K, W>,
{
    let rows = expected(reference, q.as_slice());
    assert_eq!(rows.len(), K, "expected rows for every constraint row");
    let phi: Vec<f64> = rows.iter().map(|r| r.0).collect();
    let normals: Vec<f64> = rows.iter().flat_map(|r| r.1).collect();
    assert_close(
        "constraints vs the kinds' formulas",
        robot.constraints(q).as_slice(),
        &phi,
        REFERENCE_TOLERANCE,
    );
    assert_close(
        "contact_normals vs the kinds' formulas",
        robot.contact_normals(q).as_slice(),
        &normals,
        REFERENCE_TOLERANCE,
    );
    let fd = fd_columns(q, |q| {
        let rows = expected(reference, q.as_slice());
        SVector::<f64, K>::from_iterator(rows.iter().map(|r| r.0))
    });
    assert_close(
        "constraint_jacobian vs FD of the formulas",
        jphi.as_slice(),
        fd.as_slice(),
        FD_TOLERANCE,
    );
}
