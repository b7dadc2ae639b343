//! The solver examples (`examples/pendulum_rail.rs`, `four_bar.rs`, `redundant_contacts.rs`,
//! `sphere_contact.rs`), each answer checked against an independent derivation: hand-derived
//! closed forms and free-body diagrams, nalgebra's own SVD and pseudo-inverse on matrices
//! assembled by hand or from the generated functions, finite differences, and the recursive
//! reference kinematics of `statics-reference`.
//!
//! The examples are compiled into this test as modules, so the numbers checked here are the
//! ones the examples print.

#[allow(dead_code)]
#[path = "../examples/pendulum_rail.rs"]
mod pendulum_rail;

#[allow(dead_code)]
#[path = "../examples/four_bar.rs"]
mod four_bar;

#[allow(dead_code)]
#[path = "../examples/redundant_contacts.rs"]
mod redundant_contacts;

#[allow(dead_code)]
#[path = "../examples/sphere_contact.rs"]
mod sphere_contact;

use constrained_statics::solve::check_unilateral;
use constrained_statics::ConstrainedStatics;
use nalgebra::{DMatrix, DVector, SMatrix, SVector, Vector2, Vector3};
use statics_reference::{pose_xyz_rpy, JointType, RefJoint, RefRobot};

/// `|a − b| ≤ tol · max(1, |a|, |b|)` entry by entry.
fn close(what: &str, a: &[f64], b: &[f64], tol: f64) {
    assert_eq!(a.len(), b.len(), "{what}: sizes differ");
    let scale = a.iter().chain(b).fold(1.0f64, |m, x| m.max(x.abs()));
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            x.is_finite() && y.is_finite() && (x - y).abs() <= tol * scale,
            "{what}[{i}]: {x} vs {y} (difference {:e}, allowed {:e})",
            (x - y).abs(),
            tol * scale
        );
    }
}

/// Copies a fixed-size matrix into a `DMatrix`.
fn dyn_of<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_fn(R, C, |i, j| m[(i, j)])
}

/// The unit nullspace vector of a square `DMatrix` of nullity 1, from nalgebra's SVD: the
/// right-singular vector of the smallest singular value. Also returns the singular values.
fn nalgebra_null_vector(m: DMatrix<f64>) -> (DVector<f64>, DVector<f64>) {
    let svd = m.svd(true, true);
    let v_t = svd.v_t.expect("V requested");
    let (j, _) = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("non-empty");
    (v_t.row(j).transpose(), svd.singular_values)
}

/// `true` when `a = ±b` for unit vectors (to `tol`).
fn parallel(a: &[f64], b: &[f64], tol: f64) -> bool {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    (dot.abs() - 1.0).abs() <= tol
}

// ---------------------------------------------------------------------------------------------
// 1. The pendulum on the rail (the lesson's Problem 4).

#[test]
fn pendulum_rail_roots_and_rail_forces_match_the_closed_form() {
    use pendulum_rail::{roots, PENDULUM, TAU_A};
    let p = &PENDULUM;
    let [upper, lower] = roots().expect("both roots converge");
    // By hand: l cos q = x0, so q = ±acos(x0/l); then τ_a − m g l cos q = −l sin q λ.
    let q_star = (p.x0 / p.l).acos();
    for (report, q_hand) in [(upper, q_star), (lower, -q_star)] {
        let lambda_hand = (p.m * p.g * p.l * q_hand.cos() - TAU_A) / (p.l * q_hand.sin());
        close("q", &[report.q[0]], &[q_hand], 1e-12);
        close("λ", &[report.lambda[0]], &[lambda_hand], 1e-11);
        assert!(report.residual_norm <= 1e-10);
        // The equation of the lesson, term by term, at the converged root.
        let (s, c) = report.q[0].sin_cos();
        close(
            "τ_a − m g l cos q = −l sin q λ",
            &[TAU_A - p.m * p.g * p.l * c],
            &[-p.l * s * report.lambda[0]],
            1e-11,
        );
    }
    // The two guesses give the two distinct roots, with opposite rail forces.
    assert!(upper.q[0] > 0.0 && lower.q[0] < 0.0);
    close("λ₊ = −λ₋", &[upper.lambda[0]], &[-lower.lambda[0]], 1e-11);
    // The printed figures: q = ±67.975687°, λ = ±3.255711 N.
    close("q°", &[upper.q[0].to_degrees()], &[67.975687], 1e-8);
    close("λ N", &[upper.lambda[0]], &[3.255711], 1e-6);
}

// ---------------------------------------------------------------------------------------------
// 2. The four-bar driven at its crank.

/// The closed-form position analysis of the four-bar (the branch with the coupler's end above
/// the line from the crank pin to the rocker pivot): `(q2, q3)` for crank angle `q1`.
fn four_bar_closed_form(fb: &four_bar::FourBar, q1: f64) -> (f64, f64) {
    let pa = Vector2::new(fb.a * q1.cos(), fb.a * q1.sin());
    let ad = Vector2::new(fb.d, 0.0) - pa;
    let e = ad.norm();
    // Law of cosines in triangle A–B–D: |AB| = b, |DB| = c, |AD| = e.
    let at_a = ((fb.b * fb.b + e * e - fb.c * fb.c) / (2.0 * fb.b * e)).acos();
    let theta2 = ad.y.atan2(ad.x) + at_a;
    let pb = pa + fb.b * Vector2::new(theta2.cos(), theta2.sin());
    let q3 = (pb.y).atan2(pb.x - fb.d);
    (theta2 - q1, q3)
}

/// Hand-derived total potential (links and payload) of the four-bar, J.
fn four_bar_potential(fb: &four_bar::FourBar, q1: f64, q2: f64, q3: f64) -> f64 {
    let g = 9.81;
    let th2 = q1 + q2;
    let ya = fb.a * q1.sin();
    let y_crank = fb.a / 2.0 * q1.sin();
    let y_coupler = ya + fb.b / 2.0 * th2.sin();
    let y_rocker = fb.c / 2.0 * q3.sin();
    let y_load = ya + fb.u * th2.sin() + fb.v * th2.cos();
    g * (fb.m1 * y_crank + fb.m2 * y_coupler + fb.m3 * y_rocker + four_bar::PAYLOAD_KG * y_load)
}

#[test]
fn four_bar_projection_closes_the_loop_on_the_closed_form_branch() {
    use four_bar::{solve, FOUR_BAR, GUESS_DEG};
    let (closed, _) = solve().expect("four-bar solves");
    let q = closed.q;
    assert!(closed.residual_norm <= 1e-12 && closed.rank == 2);
    let (q2, q3) = four_bar_closed_form(&FOUR_BAR, q[0]);
    close("q2, q3 (closed form)", &[q[1], q[2]], &[q2, q3], 1e-10);
    // Projection is minimum-norm in all angles: the crank moved away from the guessed 60°.
    assert!((q[0].to_degrees() - GUESS_DEG[0]).abs() > 1.0);
    close(
        "printed q°",
        q.map(f64::to_degrees).as_slice(),
        &[56.070842, -23.012782, 96.778966],
        1e-8,
    );
}

#[test]
fn four_bar_crank_torque_and_loop_reactions_by_free_body_diagrams() {
    use four_bar::{solve, FOUR_BAR, PAYLOAD_KG};
    let fb = &FOUR_BAR;
    let (closed, driven) = solve().expect("four-bar solves");
    let q = closed.q;
    let g = 9.81;
    let (q1, th2, q3) = (q[0], q[0] + q[1], q[2]);
    let (s2, c2) = th2.sin_cos();
    let pa = Vector2::new(fb.a * q1.cos(), fb.a * q1.sin());
    let x_load = pa.x + fb.u * c2 - fb.v * s2;
    // λ is the force of the coupler on the rocker at the pin. Moments about the rocker pivot
    // (rocker alone) and about the crank pin A (coupler and payload, which receive −λ):
    //   c (cos q3 λy − sin q3 λx) − m3 g (c/2) cos q3 = 0
    //   −b (cos θ2 λy − sin θ2 λx) − m2 g (b/2) cos θ2 − m_p g (x_load − x_A) = 0
    let m = nalgebra::Matrix2::new(-fb.c * q3.sin(), fb.c * q3.cos(), fb.b * s2, -fb.b * c2);
    let rhs = Vector2::new(
        fb.m3 * g * fb.c / 2.0 * q3.cos(),
        fb.m2 * g * fb.b / 2.0 * c2 + PAYLOAD_KG * g * (x_load - pa.x),
    );
    let lambda = m.lu().solve(&rhs).expect("regular");
    close(
        "λ (free body)",
        driven.lambda.as_slice(),
        lambda.as_slice(),
        1e-11,
    );
    // The crank receives −F_A at A, F_A = λ + (m2 + m_p) g ŷ being what the crank gives the
    // coupler; moments about the origin: τ1 = m1 g (a/2) cos q1 + (A × F_A)_z.
    let fa = lambda + Vector2::new(0.0, (fb.m2 + PAYLOAD_KG) * g);
    let tau1 = fb.m1 * g * fb.a / 2.0 * q1.cos() + (pa.x * fa.y - pa.y * fa.x);
    close("τ1 (free body)", &[driven.torques[0]], &[tau1], 1e-11);
    assert_eq!((driven.torques[1], driven.torques[2]), (0.0, 0.0));
    assert_eq!((driven.rank, driven.unknowns), (3, 3));
    close(
        "printed",
        &[driven.torques[0], driven.lambda[0], driven.lambda[1]],
        &[6.197682, 4.436835, -29.967458],
        1e-6,
    );
}

#[test]
fn four_bar_crank_torque_by_virtual_work() {
    use four_bar::{payload, solve, FourBar, FOUR_BAR};
    let fb = &FOUR_BAR;
    let (closed, driven) = solve().expect("four-bar solves");
    let q = closed.q;
    // The 1-DOF motion direction v: nullspace of J_φ (2 × 3), from nalgebra's SVD of J_φ padded
    // with a zero row; it is also the cross product of J_φ's rows.
    let jphi = fb.constraint_jacobian(&q);
    let mut padded = DMatrix::zeros(3, 3);
    padded.rows_mut(0, 2).copy_from(&dyn_of(&jphi));
    let (v, sv) = nalgebra_null_vector(padded);
    assert!(sv.min() <= 1e-12 && sv.max() > 0.1);
    let cross = jphi
        .row(0)
        .transpose()
        .cross(&jphi.row(1).transpose())
        .normalize();
    assert!(parallel(v.as_slice(), cross.as_slice(), 1e-12));
    assert!((jphi * SVector::<f64, 3>::from_column_slice(v.as_slice())).norm() < 1e-12);
    // τ_crank v_crank = (g + Jᵀw)·v, passive torques being zero.
    let ee = FourBar::frame("load").unwrap();
    let gw = fb.gravity_torque(&q) + fb.frame_wrench_torque(ee, &q, &payload());
    let work: f64 = (0..3).map(|i| gw[i] * v[i]).sum();
    close(
        "τ_crank (virtual work, SVD)",
        &[driven.torques[0]],
        &[work / v[0]],
        1e-11,
    );
    // And fully by hand: τ_crank = dV_total/dq1 along the closed-form loop, by central
    // differences of the hand-derived potential.
    let total = |q1: f64| {
        let (q2, q3) = four_bar_closed_form(fb, q1);
        four_bar_potential(fb, q1, q2, q3)
    };
    let h = 1e-5;
    let dv = (total(q[0] + h) - total(q[0] - h)) / (2.0 * h);
    close(
        "τ_crank (dV/dq1 along the loop)",
        &[driven.torques[0]],
        &[dv],
        1e-8,
    );
    // The loop reactions from nalgebra's pseudo-inverse of J_φᵀ (3 × 2, full column rank).
    let tau = SVector::<f64, 3>::new(driven.torques[0], 0.0, 0.0);
    let b = dyn_of(&(tau - gw));
    let pinv = dyn_of(&jphi.transpose())
        .pseudo_inverse(1e-14)
        .expect("pseudo-inverse");
    close(
        "λ (pseudo-inverse)",
        driven.lambda.as_slice(),
        (pinv * b).as_slice(),
        1e-11,
    );
}

// ---------------------------------------------------------------------------------------------
// 3. Redundant contacts.

/// Hand-derived gravity torque and tip Jacobian (x, y rows) of the lesson's 2R arm.
fn arm2r_by_hand(
    a: &redundant_contacts::CornerArm,
    q: &SVector<f64, 2>,
) -> (Vector2<f64>, nalgebra::Matrix2<f64>) {
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let g1 = (a.m1 * a.l1 / 2.0 + a.m2 * a.l1) * a.g * c1 + a.m2 * a.l2 / 2.0 * a.g * c12;
    let g2 = a.m2 * a.l2 / 2.0 * a.g * c12;
    let jxy = nalgebra::Matrix2::new(
        -a.l1 * s1 - a.l2 * s12,
        -a.l2 * s12,
        a.l1 * c1 + a.l2 * c12,
        a.l2 * c12,
    );
    (Vector2::new(g1, g2), jxy)
}

#[test]
fn redundant_contacts_minimum_norm_forces_rank_and_nullspace() {
    use redundant_contacts::{corner, corner_arm, corner_q, corner_torques, PRESS};
    let arm = corner_arm();
    let q = corner_q();
    let tau = corner_torques();
    let (sol, _) = corner().expect("solves");
    // J_φ by hand: rows −n̂ᵢᵀ J_xy with n̂ = (−1, 0), (0, 1), (−sin α, cos α).
    let (g, jxy) = arm2r_by_hand(&arm, &q);
    let (sa, ca) = arm.alpha.sin_cos();
    let normals = SMatrix::<f64, 3, 2>::new(-1.0, 0.0, 0.0, 1.0, -sa, ca);
    let jphi = -normals * jxy;
    close(
        "J_φ (hand)",
        arm.constraint_jacobian(&q).as_slice(),
        jphi.as_slice(),
        1e-13,
    );
    // The tip is on all three planes.
    close("φ = 0", arm.constraints(&q).as_slice(), &[0.0; 3], 1e-14);
    // The given torques by hand: τ_a = g + J_φᵀ λ_press.
    close(
        "τ_a (hand)",
        tau.as_slice(),
        (g + jphi.transpose() * SVector::from(PRESS)).as_slice(),
        1e-13,
    );
    // λ₀ and rank from nalgebra's pseudo-inverse and SVD of the hand-assembled J_φᵀ.
    let jt = dyn_of(&jphi.transpose());
    let b = dyn_of(&(tau - g));
    let lambda0 = jt.clone().pseudo_inverse(1e-12).expect("pinv") * &b;
    close("λ₀", sol.lambda.as_slice(), lambda0.as_slice(), 1e-11);
    assert_eq!(jt.rank(1e-12), 2);
    assert_eq!((sol.rank, sol.nullity), (2, 1));
    assert!(sol.residual_norm <= 1e-12 && sol.is_balanced());
    // The nullspace basis against nalgebra's SVD of J_φᵀ padded to 3 × 3, and against the
    // hand derivation: Σ n̂ᵢ λᵢ = 0 ⇔ λ ∝ (−sin α, −cos α, 1).
    let mut padded = DMatrix::zeros(3, 3);
    padded.rows_mut(0, 2).copy_from(&jt);
    let (v, _) = nalgebra_null_vector(padded);
    let n = sol.nullspace.column(0).clone_owned();
    assert!(parallel(n.as_slice(), v.as_slice(), 1e-12));
    let hand = Vector3::new(-sa, -ca, 1.0).normalize();
    assert!(parallel(n.as_slice(), hand.as_slice(), 1e-12));
    assert!((jphi.transpose() * n).norm() < 1e-13);
    assert_eq!(
        sol.nullspace.column(1).norm() + sol.nullspace.column(2).norm(),
        0.0
    );
    // Every solution is λ₀ + N η: λ_press is one of them.
    let eta = n.dot(&(SVector::from(PRESS) - sol.lambda));
    close(
        "λ_press = λ₀ + N η",
        sol.lambda_with(&[eta])
            .expect("one internal force")
            .as_slice(),
        &PRESS,
        1e-11,
    );
    close(
        "printed λ₀",
        sol.lambda.as_slice(),
        &[-4.285254, 23.917468, 18.570508],
        1e-6,
    );
}

#[test]
fn redundant_contacts_unilateral_check_and_the_squeezing_internal_force() {
    use redundant_contacts::{corner, corner_arm, PRESS};
    let arm = corner_arm();
    let (sol, squeeze) = corner().expect("solves");
    // The minimum-norm forces pull on the wall only.
    assert!(sol.lambda[0] < 0.0 && sol.lambda[1] > 0.0 && sol.lambda[2] > 0.0);
    assert_eq!(check_unilateral(&sol), [true, false, false]);
    // By hand, the solutions are λ_press + t (−sin α, −cos α, 1); the smallest of
    // (5 − t sin α, 40 − t cos α, t) is largest where the wall and ramp forces are equal:
    // t* = 5/(1 + sin α) (the floor's 40 − t* cos α is larger).
    let (sa, ca) = arm.alpha.sin_cos();
    let t = PRESS[0] / (1.0 + sa);
    let best = [PRESS[0] - t * sa, PRESS[1] - t * ca, t];
    close("λ (max margin)", squeeze.lambda.as_slice(), &best, 1e-10);
    close("margin", &[squeeze.margin], &[t], 1e-10);
    assert_eq!(
        squeeze.lambda,
        sol.lambda_with(squeeze.eta()).expect("nullity coordinates"),
        "λ = λ₀ + N η"
    );
    assert!(squeeze.eta[0].abs() <= redundant_contacts::ETA_BOUND);
    assert_eq!(
        constrained_statics::solve::unilateral_violations(&sol.unilateral, &squeeze.lambda, 0.0),
        [false; 3]
    );
    close("printed margin", &[squeeze.margin], &[3.333333], 1e-6);
}

#[test]
fn problem_3_two_independent_contacts_have_no_internal_force() {
    use redundant_contacts::{arm3, arm3_q, arm3_torques, problem_3, problem_3_motion, ARM3_PRESS};
    let a = arm3();
    let q = arm3_q();
    let sol = problem_3().expect("solves");
    // J_φ by hand: the wall row is +∂x_wrist/∂q, the floor row −∂y_tip/∂q.
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let c123 = (q[0] + q[1] + q[2]).cos();
    let jphi = SMatrix::<f64, 2, 3>::new(
        -a.l1 * s1 - a.l2 * s12,
        -a.l2 * s12,
        0.0,
        -(a.l1 * c1 + a.l2 * c12 + a.l3 * c123),
        -(a.l2 * c12 + a.l3 * c123),
        -a.l3 * c123,
    );
    close(
        "J_φ (hand)",
        a.constraint_jacobian(&q).as_slice(),
        jphi.as_slice(),
        1e-13,
    );
    close("φ = 0", a.constraints(&q).as_slice(), &[0.0; 2], 1e-14);
    // nalgebra: J_cᵀ = J_φᵀ (3 × 2) has two clearly non-zero singular values, so rank 2 = k
    // and its nullspace is empty.
    let jt = dyn_of(&jphi.transpose());
    let sv = jt.clone().svd(false, false).singular_values;
    let mut sv_sorted: Vec<f64> = sv.iter().copied().collect();
    sv_sorted.sort_by(|x, y| y.total_cmp(x));
    assert!(sv_sorted[1] > 0.1, "σ_min(J_φᵀ) = {}", sv_sorted[1]);
    close(
        "singular values",
        sol.singular_values.as_slice(),
        &sv_sorted,
        1e-12,
    );
    assert_eq!((sol.rank, sol.nullity), (2, 0));
    assert_eq!(sol.nullspace, SMatrix::<f64, 2, 2>::zeros());
    // Hence λ is unique: the pseudo-inverse (here the left inverse) gives back the forces.
    let g = {
        let gm = a.g;
        let x1 = a.l1 * c1;
        let x2 = a.l2 * c12;
        let x3 = a.l3 * c123;
        // ∂V/∂q of V = g Σ mᵢ y_com,i, by hand.
        SVector::<f64, 3>::new(
            gm * (a.m1 * x1 / 2.0 + a.m2 * (x1 + x2 / 2.0) + a.m3 * (x1 + x2 + x3 / 2.0)),
            gm * (a.m2 * x2 / 2.0 + a.m3 * (x2 + x3 / 2.0)),
            gm * a.m3 * x3 / 2.0,
        )
    };
    close(
        "g (hand)",
        a.gravity_torque(&q).as_slice(),
        g.as_slice(),
        1e-13,
    );
    let lambda = jt.pseudo_inverse(1e-12).expect("pinv") * dyn_of(&(arm3_torques() - g));
    close(
        "λ (left inverse)",
        sol.lambda.as_slice(),
        lambda.as_slice(),
        1e-11,
    );
    close(
        "λ = the pressing forces",
        sol.lambda.as_slice(),
        &ARM3_PRESS,
        1e-11,
    );
    // The one-dimensional nullspace is J_φ's: the motion that keeps both contacts.
    let motion = problem_3_motion().expect("svd");
    let cross = jphi
        .row(0)
        .transpose()
        .cross(&jphi.row(1).transpose())
        .normalize();
    assert!(parallel(motion.as_slice(), cross.as_slice(), 1e-12));
}

// ---------------------------------------------------------------------------------------------
// 4. The sphere contact.

/// The same arm, built independently with the recursive reference implementation.
fn sphere_arm_reference() -> RefRobot {
    let z = Vector3::z();
    let y = Vector3::y();
    let at = |x: f64, z: f64| pose_xyz_rpy([x, 0.0, z], [0.0; 3]);
    RefRobot::builder("sphere_arm")
        .link("base", 0.0, [0.0; 3])
        .link("turret", 4.0, [0.0, 0.0, 0.1])
        .link("upper", 2.5, [0.2, 0.0, 0.0])
        .link("fore", 1.5, [0.15, 0.0, 0.0])
        .joint(RefJoint::new(
            "yaw",
            JointType::Revolute,
            "base",
            "turret",
            at(0.0, 0.4),
            z,
        ))
        .joint(RefJoint::new(
            "shoulder",
            JointType::Revolute,
            "turret",
            "upper",
            at(0.0, 0.1),
            y,
        ))
        .joint(RefJoint::new(
            "elbow",
            JointType::Revolute,
            "upper",
            "fore",
            at(0.4, 0.0),
            y,
        ))
        .frame("tip", "fore", [0.3, 0.0, 0.0], [0.0; 3])
        .gravity([0.0, 0.0, -9.81])
        .build()
        .expect("valid reference robot")
}

#[test]
fn sphere_contact_projection_normal_torques_and_recovered_force() {
    use sphere_contact::{solve, SphereArm, ARM, PAYLOAD_KG, PUSH};
    let ans = solve().expect("solves");
    let q = ans.projected.q;
    let reference = sphere_arm_reference();
    let qs = q.as_slice();
    // On the sphere, by the reference kinematics.
    let c = Vector3::new(ARM.cx, ARM.cy, ARM.cz);
    let p = reference
        .frame_pose("tip", qs)
        .expect("tip")
        .translation
        .vector;
    close("|p − c| = r", &[(p - c).norm()], &[ARM.r], 1e-12);
    close("tip", ans.tip.as_slice(), p.as_slice(), 1e-12);
    // The outward normal by hand, and J_φ = −n̂ᵀ J_x with the reference Jacobian.
    let n = (p - c) / (p - c).norm();
    close("n̂", ans.normal.as_slice(), n.as_slice(), 1e-12);
    let jref = reference.frame_jacobian("tip", qs).expect("tip");
    let jx = jref.rows(0, 3).clone_owned();
    let nd = DVector::from_column_slice(n.as_slice());
    let jphi_hand = -(jx.transpose() * &nd);
    let jphi = ARM.constraint_jacobian(&q);
    close(
        "J_φᵀ = −J_xᵀ n̂",
        jphi.as_slice(),
        jphi_hand.as_slice(),
        1e-12,
    );
    // J_φ by central differences of φ.
    let step = 1e-6;
    let fd: Vec<f64> = (0..3)
        .map(|j| {
            let mut qp = q;
            let mut qm = q;
            qp[j] += step;
            qm[j] -= step;
            (ARM.constraints(&qp)[0] - ARM.constraints(&qm)[0]) / (2.0 * step)
        })
        .collect();
    close("J_φ vs FD", jphi.as_slice(), &fd, 1e-8);
    // τ_a = g + J_tipᵀ (0, 0, +m_p g) + J_φᵀ λ, every term from the reference: the payload's
    // weight (0, 0, −m_p g) acts on the robot, so the robot exerts (0, 0, +m_p g).
    let mut w = DVector::zeros(6);
    w[2] = PAYLOAD_KG * 9.81;
    let tau_ref = reference.gravity_torque(qs) + jref.transpose() * w + &jphi_hand * PUSH;
    close("τ_a", ans.tau.as_slice(), tau_ref.as_slice(), 1e-11);
    // The payload torque is also the gravity torque of a point mass m_p at the tip: FD of
    // m_p g z_tip.
    let tip = SphereArm::frame("tip").unwrap();
    let payload_fd: Vec<f64> = (0..3)
        .map(|j| {
            let mut qp = q;
            let mut qm = q;
            qp[j] += step;
            qm[j] -= step;
            let z = |q: &SVector<f64, 3>| ARM.frame_position(tip, q).z;
            PAYLOAD_KG * 9.81 * (z(&qp) - z(&qm)) / (2.0 * step)
        })
        .collect();
    close(
        "payload torque = ∂(m_p g z_tip)/∂q",
        ARM.wrench_torque(&q, &[sphere_contact::payload()])
            .as_slice(),
        &payload_fd,
        1e-7,
    );
    // Back: the recovered multiplier, and by hand λ = J_φ (τ − g − Jᵀw)/‖J_φ‖².
    let b = ans.tau - ARM.gravity_torque(&q) - ARM.wrench_torque(&q, &[sphere_contact::payload()]);
    let lambda_hand = jphi.dot(&b.transpose()) / jphi.norm_squared();
    close("λ recovered", &[ans.recovered.lambda[0]], &[PUSH], 1e-11);
    close("λ (hand)", &[lambda_hand], &[PUSH], 1e-11);
    assert_eq!((ans.recovered.rank, ans.recovered.nullity), (1, 0));
    assert_eq!(SphereArm::UNILATERAL, [true]);
    assert_eq!(check_unilateral(&ans.recovered), [false]);
    close(
        "printed τ_a",
        ans.tau.as_slice(),
        &[-0.560870, -13.119521, -2.496855],
        1e-6,
    );
}
