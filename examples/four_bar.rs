//! A planar four-bar linkage — crank `a`, coupler `b`, rocker `c`, ground `d` — carrying a
//! payload on its coupler, driven at the crank only.
//!
//! The mechanism is modelled as an open tree (crank → coupler, and the rocker on the ground)
//! closed by the loop closure `p_coupler_end = p_rocker_end` in x and y. Two steps:
//!
//! 1. [`project`] closes the loop from a rough guess of the three angles (minimum-norm
//!    Gauss–Newton: all three angles move, the crank included);
//! 2. [`driven_torques`] solves `τ = g + Jᵀw + J_φᵀλ` with the coupler and rocker joints
//!    passive (`τ₂ = τ₃ = 0`) for the crank torque `τ₁` and the loop reactions `λ = (λ_x, λ_y)`:
//!    the force the coupler's end exerts on the rocker's end at the closing pin.
//!
//! Run with `cargo run --example four_bar`.

use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::solve::{
    driven_torques, project, DrivenSolution, ProjectionOptions, ProjectionReport,
};
use constrained_statics::{ConstrainedStatics, SolveError, Wrench};

/// Link lengths `a`, `b`, `c`, `d` (m) and masses `m1`, `m2`, `m3` (kg, at mid-link) of crank,
/// coupler and rocker; gravity 9.81 m/s² along −y. The crank pivots at the origin, the rocker
/// at `(d, 0)`. `load` is a coupler point (`u` along the coupler, `v` across it) where the
/// payload hangs.
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -9.81, 0.0])]
#[statics(
    link(ground),
    link(crank, mass = m1, com = [a / 2.0, 0.0, 0.0]),
    link(coupler, mass = m2, com = [b / 2.0, 0.0, 0.0]),
    link(rocker, mass = m3, com = [c / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = ground, child = crank, axis = z))]
#[statics(joint(q2, revolute, parent = crank, child = coupler, axis = z, xyz = [a, 0.0, 0.0]))]
#[statics(joint(q3, revolute, parent = ground, child = rocker, axis = z, xyz = [d, 0.0, 0.0]))]
#[statics(
    frame(coupler_end, link = coupler, xyz = [b, 0.0, 0.0]),
    frame(rocker_end, link = rocker, xyz = [c, 0.0, 0.0]),
    frame(load, link = coupler, xyz = [u, v, 0.0]),
    wrench(load)
)]
#[statics(closure(loop, frames = [coupler_end, rocker_end], axes = [x, y]))]
pub struct FourBar {
    /// Crank length, m.
    pub a: f64,
    /// Coupler length, m.
    pub b: f64,
    /// Rocker length, m.
    pub c: f64,
    /// Ground length (distance between the fixed pivots), m.
    pub d: f64,
    /// Crank mass, kg.
    pub m1: f64,
    /// Coupler mass, kg.
    pub m2: f64,
    /// Rocker mass, kg.
    pub m3: f64,
    /// Payload point along the coupler, m.
    pub u: f64,
    /// Payload point across the coupler, m.
    pub v: f64,
}

/// The linkage of the example (a Grashof crank-rocker: `a + d ≤ b + c`).
pub const FOUR_BAR: FourBar = FourBar {
    a: 0.3,
    b: 1.0,
    c: 0.8,
    d: 1.1,
    m1: 1.0,
    m2: 2.0,
    m3: 1.5,
    u: 0.6,
    v: 0.2,
};

/// The payload's mass, kg: its weight is a load applied *to* the robot.
pub const PAYLOAD_KG: f64 = 5.0;

/// A rough guess of `(q1, q2, q3)`, degrees: crank at 60°, coupler and rocker eyeballed.
pub const GUESS_DEG: [f64; 3] = [60.0, -20.0, 95.0];

/// Which joints are driven: the crank only.
pub const DRIVEN: [bool; 3] = [true, false, false];

/// The payload as a wrench at the `load` frame: its weight `(0, −m g, 0)` acts on the robot,
/// so it is built with [`Wrench::applied_to_robot`] (which stores the opposite, robot-exerted
/// wrench of the library's convention).
pub fn payload() -> Wrench {
    Wrench::applied_to_robot(Vector3::new(0.0, -PAYLOAD_KG * 9.81, 0.0), Vector3::zeros())
}

/// The closed configuration, and the crank torque with the loop reactions there.
///
/// # Errors
/// Whatever [`project`] or [`driven_torques`] reports (neither fails for this linkage).
pub fn solve() -> Result<(ProjectionReport<3>, DrivenSolution<3, 2>), SolveError> {
    let guess = SVector::<f64, 3>::from(GUESS_DEG.map(f64::to_radians));
    let closed = project(&FOUR_BAR, &guess, &ProjectionOptions::default())?;
    let passive = SVector::<f64, 3>::zeros();
    let driven = driven_torques(&FOUR_BAR, &closed.q, &[payload()], DRIVEN, &passive)?;
    Ok((closed, driven))
}

fn main() -> Result<(), SolveError> {
    let fb = &FOUR_BAR;
    println!(
        "four-bar: crank a = {} m, coupler b = {} m, rocker c = {} m, ground d = {} m; \
         masses {} / {} / {} kg; {} kg payload at coupler point ({}, {}) m",
        fb.a, fb.b, fb.c, fb.d, fb.m1, fb.m2, fb.m3, PAYLOAD_KG, fb.u, fb.v
    );
    let (closed, driven) = solve()?;
    let deg = |q: &SVector<f64, 3>| q.map(f64::to_degrees);
    let (g0, q) = (GUESS_DEG, deg(&closed.q));
    println!(
        "rough guess q = ({:.1}°, {:.1}°, {:.1}°), loop gap |φ| = {:.4} m",
        g0[0],
        g0[1],
        g0[2],
        fb.constraints(&SVector::from(g0.map(f64::to_radians)))
            .norm()
    );
    println!(
        "project → q = ({:.6}°, {:.6}°, {:.6}°) in {} iterations, |φ| = {:.1e} m, rank J_φ = {} \
         (the crank moved too: projection is minimum-norm in all three angles)",
        q[0], q[1], q[2], closed.iterations, closed.residual_norm, closed.rank
    );
    println!(
        "crank torque τ₁ = {:.6} N·m (coupler and rocker joints passive: τ₂ = τ₃ = 0)",
        driven.torques[0]
    );
    println!(
        "loop reactions λ = (λ_x, λ_y) = ({:.6}, {:.6}) N: the force the coupler's end exerts \
         on the rocker's end at the closing pin",
        driven.lambda[0], driven.lambda[1]
    );
    println!(
        "system rank {} of {} unknowns [τ₁, λ_x, λ_y], passive-row residual {:.1e} N·m",
        driven.rank, driven.unknowns, driven.residual_norm
    );
    Ok(())
}
