//! A spatial 3-DOF arm (yaw, shoulder, elbow) whose fingertip touches a sphere and carries a
//! payload.
//!
//! 1. [`project`] moves a rough configuration onto the sphere (`φ = r − |p − c| = 0`);
//! 2. `contact_normals` gives the outward normal `n̂ = (p − c)/|p − c|` there;
//! 3. `actuator_torque` gives the torques that press the sphere with a chosen force `λ`
//!    (the tip pushes into it along `−n̂` with `λ` newtons) while holding the payload. The
//!    payload's weight is a load applied *to* the robot, so it is passed as
//!    [`Wrench::applied_to_robot`]`((0, 0, −m g), 0)`, which stores the robot-exerted wrench
//!    `(0, 0, +m g)` of the library's convention;
//! 4. back: [`multipliers`] recovers `λ` from those torques.
//!
//! The contact row's Jacobian is `J_φ = −n̂ᵀ J_x` (`J_x` the linear rows of the tip's Jacobian),
//! so `J_φᵀ λ = −J_xᵀ n̂ λ`: the torque of the force `−n̂ λ` that the tip exerts on the sphere.
//!
//! Run with `cargo run --example sphere_contact`.

use constrained_statics::nalgebra::{SVector, Vector3};
use constrained_statics::solve::{
    multipliers, project, MultiplierSolution, ProjectionOptions, ProjectionReport,
};
use constrained_statics::{ConstrainedStatics, SolveError, Wrench};

/// A yaw–shoulder–elbow arm: yaw about z at height 0.4 m, shoulder about y 0.1 m above it, a
/// 0.4 m upper arm, a 0.3 m forearm ending at `tip`; link masses 4, 2.5 and 1.5 kg; gravity
/// 9.81 m/s² along −z. The tip touches, from outside, the sphere of centre `(cx, cy, cz)` (m)
/// and radius `r` (m).
#[derive(ConstrainedStatics)]
#[statics(
    link(base),
    link(turret, mass = 4.0, com = [0.0, 0.0, 0.1]),
    link(upper, mass = 2.5, com = [0.2, 0.0, 0.0]),
    link(fore, mass = 1.5, com = [0.15, 0.0, 0.0])
)]
#[statics(joint(yaw, revolute, parent = base, child = turret, axis = z, xyz = [0.0, 0.0, 0.4]))]
#[statics(joint(shoulder, revolute, parent = turret, child = upper, axis = y, xyz = [0.0, 0.0, 0.1]))]
#[statics(joint(elbow, revolute, parent = upper, child = fore, axis = y, xyz = [0.4, 0.0, 0.0]))]
#[statics(frame(tip, link = fore, xyz = [0.3, 0.0, 0.0]), wrench(tip))]
#[statics(contact(ball, frame = tip, sphere = [cx, cy, cz], radius = r))]
pub struct SphereArm {
    /// Sphere centre x, m.
    pub cx: f64,
    /// Sphere centre y, m.
    pub cy: f64,
    /// Sphere centre z, m.
    pub cz: f64,
    /// Sphere radius, m.
    pub r: f64,
}

/// The arm and its sphere.
pub const ARM: SphereArm = SphereArm {
    cx: 0.5,
    cy: 0.12,
    cz: -0.08,
    r: 0.12,
};

/// A rough configuration near the sphere (yaw, shoulder, elbow), rad.
pub const GUESS: [f64; 3] = [0.25, 0.5, 0.6];

/// The chosen push into the sphere, N.
pub const PUSH: f64 = 20.0;

/// The payload's mass, kg.
pub const PAYLOAD_KG: f64 = 2.0;

/// The payload hanging from the tip: its weight acts on the robot.
pub fn payload() -> Wrench {
    Wrench::applied_to_robot(Vector3::new(0.0, 0.0, -PAYLOAD_KG * 9.81), Vector3::zeros())
}

/// The answers of the example.
#[derive(Clone, Copy, Debug)]
pub struct Answers {
    /// The configuration on the sphere.
    pub projected: ProjectionReport<3>,
    /// Tip position there, m.
    pub tip: Vector3<f64>,
    /// Outward contact normal there.
    pub normal: Vector3<f64>,
    /// Torques that press with [`PUSH`] and hold the payload, N·m.
    pub tau: SVector<f64, 3>,
    /// The multipliers recovered from `tau`.
    pub recovered: MultiplierSolution<3, 1>,
}

/// Projects, evaluates the torques and recovers the contact force.
///
/// # Errors
/// Whatever [`project`] or [`multipliers`] reports (neither fails here).
pub fn solve() -> Result<Answers, SolveError> {
    let projected = project(&ARM, &SVector::from(GUESS), &ProjectionOptions::default())?;
    let q = projected.q;
    let tip = ARM.frame_position(SphereArm::frame("tip").expect("declared frame"), &q);
    let normal = ARM.contact_normals(&q).column(0).clone_owned();
    let w = [payload()];
    let tau = ARM.actuator_torque(&q, &w, &SVector::<f64, 1>::new(PUSH));
    let recovered = multipliers(&ARM, &q, &tau, &w)?;
    Ok(Answers {
        projected,
        tip,
        normal,
        tau,
        recovered,
    })
}

fn v3(v: &Vector3<f64>) -> String {
    // `+ 0.0` turns a negative zero into a positive one.
    format!("({:+.6}, {:+.6}, {:+.6})", v.x + 0.0, v.y + 0.0, v.z + 0.0)
}

fn main() -> Result<(), SolveError> {
    let a = &ARM;
    println!(
        "yaw–shoulder–elbow arm, fingertip on the sphere c = ({}, {}, {}) m, r = {} m",
        a.cx, a.cy, a.cz, a.r
    );
    let ans = solve()?;
    let q = ans.projected.q;
    println!(
        "rough guess q = ({}, {}, {}) rad, φ = r − |p − c| = {:+.6} m",
        GUESS[0],
        GUESS[1],
        GUESS[2],
        a.constraints(&SVector::from(GUESS))[0]
    );
    println!(
        "project → q = ({:+.6}, {:+.6}, {:+.6}) rad = ({:+.4}°, {:+.4}°, {:+.4}°) in {} \
         iterations, |φ| = {:.1e} m",
        q[0],
        q[1],
        q[2],
        q[0].to_degrees(),
        q[1].to_degrees(),
        q[2].to_degrees(),
        ans.projected.iterations,
        ans.projected.residual_norm
    );
    println!(
        "tip p = {} m, |p − c| = {:.9} m",
        v3(&ans.tip),
        (ans.tip - Vector3::new(a.cx, a.cy, a.cz)).norm()
    );
    println!(
        "contact_normals: n̂ = {} (outward, towards the robot; |n̂| = {:.12})",
        v3(&ans.normal),
        ans.normal.norm()
    );
    println!(
        "payload {} kg as Wrench::applied_to_robot((0, 0, −{:.2}) N): stored robot-exerted \
         force {} N",
        PAYLOAD_KG,
        PAYLOAD_KG * 9.81,
        v3(&payload().force)
    );
    println!(
        "required τ_a = g + J_tipᵀ w + J_φᵀ λ for λ = {} N (the tip pushes the sphere with \
         force −n̂ λ = {} N) = ({:+.6}, {:+.6}, {:+.6}) N·m",
        PUSH,
        v3(&(-ans.normal * PUSH)),
        ans.tau[0],
        ans.tau[1],
        ans.tau[2]
    );
    let jphi = a.constraint_jacobian(&q);
    println!(
        "J_φ = ({:+.6}, {:+.6}, {:+.6}) m (= −n̂ᵀ J_x, so J_φᵀ λ = −J_xᵀ n̂ λ)",
        jphi[0], jphi[1], jphi[2]
    );
    println!(
        "back: multipliers(τ_a) → λ = {:.12} N (rank {}, nullity {}, residual {:.1e} N·m)",
        ans.recovered.lambda[0],
        ans.recovered.rank,
        ans.recovered.nullity,
        ans.recovered.residual_norm
    );
    Ok(())
}
