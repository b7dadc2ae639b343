//! Redundant contacts: more contact rows than joints, so the contact forces are not unique.
//!
//! **Part 1.** The lesson's planar 2R arm with its tip in a corner, touching a wall, the floor
//! and a 30° ramp through the same point (`k = 3 > n = 2`). For given torques `τ_a`,
//! [`multipliers`] returns the minimum-norm forces `λ₀`, the rank of `J_φᵀ` (2), the residual and
//! a basis `N` of the internal forces (nullity `k − rank = 1`): contact forces that cancel at the
//! tip and so produce no joint torque. Every solution is `λ = λ₀ + N η`. The minimum-norm one
//! need not be physical — here it pulls on the wall, which [`check_unilateral`] flags — and
//! [`feasible_internal_force`] finds the `η` that keeps every contact pushing with the largest
//! margin.
//!
//! **Part 2.** The lesson's Problem 3 done right: a 3-DOF arm with two independent point
//! contacts (its wrist against a wall, its fingertip on the floor) has `J_cᵀ = J_φᵀ` of size
//! 3 × 2 and full column rank 2, so the nullspace of `J_φᵀ` is **empty** (nullity 0): the
//! contact forces are unique and there is no internal force to add. What is one-dimensional is
//! the nullspace of `J_φ` (2 × 3): the motions that keep both contacts, which carry no force.
//!
//! Run with `cargo run --example redundant_contacts`.

use constrained_statics::nalgebra::{SMatrix, SVector};
use constrained_statics::solve::{
    check_unilateral, feasible_internal_force, multipliers, reaction_torques, svd, InternalForce,
    MultiplierSolution,
};
use constrained_statics::{ConstrainedStatics, SolveError};

/// The lesson's 2R arm (lengths `l1`, `l2` m, masses `m1`, `m2` kg at mid-link, gravity `g`
/// along −y) with three plane contacts at its tip: the wall `x = x0` (outward normal −x), the
/// floor `y = y0` (normal +y) and a ramp inclined by `alpha` (rad) with outward normal
/// `(−sin α, cos α)` through the point at offset `d` (`n̂·p = d`). Each `λᵢ ≥ 0` is the tip's
/// push into that surface, in newtons.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]))]
#[statics(
    contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0),
    contact(floor, frame = ee, plane = [0.0, 1.0, 0.0], offset = y0),
    contact(ramp, frame = ee, plane = [-sin(alpha), cos(alpha), 0.0], offset = d)
)]
pub struct CornerArm {
    /// Upper-arm length, m.
    pub l1: f64,
    /// Forearm length, m.
    pub l2: f64,
    /// Upper-arm mass, kg.
    pub m1: f64,
    /// Forearm mass, kg.
    pub m2: f64,
    /// Gravitational acceleration, m/s².
    pub g: f64,
    /// Wall position, m.
    pub x0: f64,
    /// Floor height, m.
    pub y0: f64,
    /// Ramp inclination, rad.
    pub alpha: f64,
    /// Ramp offset `n̂·p`, m.
    pub d: f64,
}

/// The corner configuration, degrees.
pub const CORNER_Q_DEG: [f64; 2] = [-10.0, -60.0];

/// The ramp's inclination, degrees.
pub const RAMP_DEG: f64 = 30.0;

/// Contact forces (wall, floor, ramp) in N that define the example's torques: press the floor
/// with 40 N and the wall with 5 N, and just touch the ramp.
pub const PRESS: [f64; 3] = [5.0, 40.0, 0.0];

/// Bound on the internal force `‖η‖∞` searched by [`feasible_internal_force`], N.
pub const ETA_BOUND: f64 = 100.0;

/// The corner configuration in radians.
pub fn corner_q() -> SVector<f64, 2> {
    SVector::from(CORNER_Q_DEG.map(f64::to_radians))
}

/// The seed's arm, with the three planes placed through its tip at [`CORNER_Q_DEG`].
pub fn corner_arm() -> CornerArm {
    let mut arm = CornerArm {
        l1: 1.0,
        l2: 0.7,
        m1: 2.0,
        m2: 1.0,
        g: 9.81,
        x0: 0.0,
        y0: 0.0,
        alpha: RAMP_DEG.to_radians(),
        d: 0.0,
    };
    let tip = arm.frame_position(CornerArm::frame("ee").expect("declared frame"), &corner_q());
    arm.x0 = tip.x;
    arm.y0 = tip.y;
    arm.d = -arm.alpha.sin() * tip.x + arm.alpha.cos() * tip.y;
    arm
}

/// The given torques: `τ_a = g(q) + J_φᵀ λ` for the forces [`PRESS`], N·m.
pub fn corner_torques() -> SVector<f64, 2> {
    corner_arm().actuator_torque(&corner_q(), &[], &SVector::from(PRESS))
}

/// Part 1: the multipliers of [`corner_torques`], and the internal force that keeps every
/// contact pushing.
///
/// # Errors
/// Whatever [`multipliers`] or [`feasible_internal_force`] reports (neither fails here).
pub fn corner() -> Result<(MultiplierSolution<2, 3>, InternalForce<3>), SolveError> {
    let arm = corner_arm();
    let sol = multipliers(&arm, &corner_q(), &corner_torques(), &[])?;
    let squeeze = feasible_internal_force(&sol, ETA_BOUND)?;
    Ok((sol, squeeze))
}

/// A planar 3R arm (lengths `l1`, `l2`, `l3` m, masses at mid-link, gravity `g` along −y) whose
/// wrist (the end of link 2) leans on the wall `x = xw` and whose fingertip stands on the floor
/// `y = yf`: two independent point contacts on different links.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(l1_link, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(l2_link, mass = m2, com = [l2 / 2.0, 0.0, 0.0]),
    link(l3_link, mass = m3, com = [l3 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = l1_link, axis = z))]
#[statics(joint(q2, revolute, parent = l1_link, child = l2_link, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(joint(q3, revolute, parent = l2_link, child = l3_link, axis = z, xyz = [l2, 0.0, 0.0]))]
#[statics(frame(tip, link = l3_link, xyz = [l3, 0.0, 0.0]))]
#[statics(
    contact(wrist_on_wall, frame = l3_link, plane = [-1.0, 0.0, 0.0], offset = -xw),
    contact(tip_on_floor, frame = tip, plane = [0.0, 1.0, 0.0], offset = yf)
)]
pub struct Arm3R {
    /// Link 1 length, m.
    pub l1: f64,
    /// Link 2 length, m.
    pub l2: f64,
    /// Link 3 length, m.
    pub l3: f64,
    /// Link 1 mass, kg.
    pub m1: f64,
    /// Link 2 mass, kg.
    pub m2: f64,
    /// Link 3 mass, kg.
    pub m3: f64,
    /// Gravitational acceleration, m/s².
    pub g: f64,
    /// Wall position, m.
    pub xw: f64,
    /// Floor height, m.
    pub yf: f64,
}

/// Problem 3's configuration, degrees.
pub const ARM3_Q_DEG: [f64; 3] = [-20.0, 50.0, -130.0];

/// Contact forces (wall, floor) in N that define Problem 3's torques.
pub const ARM3_PRESS: [f64; 2] = [15.0, 10.0];

/// Problem 3's configuration in radians.
pub fn arm3_q() -> SVector<f64, 3> {
    SVector::from(ARM3_Q_DEG.map(f64::to_radians))
}

/// The 3R arm with the wall through its wrist and the floor through its fingertip.
pub fn arm3() -> Arm3R {
    let mut arm = Arm3R {
        l1: 0.6,
        l2: 0.5,
        l3: 0.3,
        m1: 1.2,
        m2: 1.0,
        m3: 0.4,
        g: 9.81,
        xw: 0.0,
        yf: 0.0,
    };
    let q = arm3_q();
    arm.xw = arm
        .frame_position(Arm3R::frame("l3_link").expect("link frame"), &q)
        .x;
    arm.yf = arm
        .frame_position(Arm3R::frame("tip").expect("declared frame"), &q)
        .y;
    arm
}

/// The torques of Problem 3: `τ_a = g(q) + J_φᵀ λ` for the forces [`ARM3_PRESS`], N·m.
pub fn arm3_torques() -> SVector<f64, 3> {
    arm3().actuator_torque(&arm3_q(), &[], &SVector::from(ARM3_PRESS))
}

/// Part 2: the multipliers of [`arm3_torques`] (unique: nullity 0).
///
/// # Errors
/// Whatever [`multipliers`] reports (it does not fail here).
pub fn problem_3() -> Result<MultiplierSolution<3, 2>, SolveError> {
    multipliers(&arm3(), &arm3_q(), &arm3_torques(), &[])
}

/// The motion that keeps both of Problem 3's contacts: the last left-singular vector of
/// `J_φᵀ` (the nullspace of `J_φ`), rad per unit.
///
/// # Errors
/// Whatever [`svd`] reports (it does not fail here).
pub fn problem_3_motion() -> Result<SVector<f64, 3>, SolveError> {
    let jt: SMatrix<f64, 3, 2> = arm3().constraint_jacobian(&arm3_q()).transpose();
    Ok(svd(&jt)?.u.column(2).clone_owned())
}

fn list<const K: usize>(v: &SVector<f64, K>) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:+.6}")).collect();
    format!("({})", parts.join(", "))
}

fn main() -> Result<(), SolveError> {
    let arm = corner_arm();
    let q = corner_q();
    let tau = corner_torques();
    println!(
        "Part 1: 2R arm at q = ({}°, {}°), tip in the corner of the wall x = {:.6} m, the floor \
         y = {:.6} m and a {}° ramp (k = 3 contacts > n = 2 joints)",
        CORNER_Q_DEG[0], CORNER_Q_DEG[1], arm.x0, arm.y0, RAMP_DEG
    );
    println!(
        "given τ_a = {} N·m (it presses the floor with 40 N and the wall with 5 N)",
        list(&tau)
    );
    let (sol, squeeze) = corner()?;
    println!(
        "minimum-norm λ₀ (wall, floor, ramp) = {} N",
        list(&sol.lambda)
    );
    println!(
        "rank J_φᵀ = {} (singular values {} m), residual ‖τ_a − g − J_φᵀλ₀‖ = {:.1e} N·m",
        sol.rank,
        list(&sol.singular_values.fixed_rows::<2>(0).clone_owned()),
        sol.residual_norm
    );
    let n = sol.nullspace.column(0).clone_owned();
    println!(
        "nullity {}: internal force N = {} (unit; J_φᵀ N = {} N·m/N — wall and floor against \
         the ramp, cancelling at the tip)",
        sol.nullity,
        list(&n),
        list(&(arm.constraint_jacobian(&q).transpose() * n))
    );
    let pulls = check_unilateral(&sol);
    let names = CornerArm::CONSTRAINT_NAMES;
    let pulling: Vec<&str> = (0..3).filter(|&i| pulls[i]).map(|i| names[i]).collect();
    println!(
        "check_unilateral(λ₀): pulling rows = {:?} (λ₀ is not physical)",
        pulling
    );
    println!(
        "feasible_internal_force (|η| ≤ {} N): η = {:+.6} N, λ = λ₀ + N η = {} N, smallest push \
         {:.6} N, {} pivots",
        ETA_BOUND,
        squeeze.eta[0],
        list(&squeeze.lambda),
        squeeze.margin,
        squeeze.pivots
    );
    let per_row = reaction_torques(&arm, &q, &squeeze.lambda)?;
    for (name, t) in names.iter().zip(per_row.iter()) {
        println!("  torque of the {name} contact J_φ,ᵢᵀ λᵢ = {} N·m", list(t));
    }

    let arm3 = arm3();
    let q3 = arm3_q();
    println!();
    println!(
        "Part 2 (Problem 3 done right): 3R arm at q = ({}°, {}°, {}°), wrist on the wall x = \
         {:.6} m, fingertip on the floor y = {:.6} m",
        ARM3_Q_DEG[0], ARM3_Q_DEG[1], ARM3_Q_DEG[2], arm3.xw, arm3.yf
    );
    let tau3 = arm3_torques();
    let sol3 = problem_3()?;
    println!("given τ_a = {} N·m", list(&tau3));
    println!(
        "J_cᵀ = J_φᵀ is 3 × 2 with singular values {} m: rank {} = k, so its nullspace is EMPTY \
         (nullity {})",
        list(&sol3.singular_values),
        sol3.rank,
        sol3.nullity
    );
    println!(
        "the contact forces are unique: λ (wall, floor) = {} N, residual {:.1e} N·m",
        list(&sol3.lambda),
        sol3.residual_norm
    );
    let motion = problem_3_motion()?;
    println!(
        "what has a nullspace is J_φ (2 × 3): the motion δq ∝ {} keeps both contacts \
         (J_φ δq = {} m) and carries no contact force",
        list(&motion),
        list(&(arm3.constraint_jacobian(&q3) * motion))
    );
    Ok(())
}
