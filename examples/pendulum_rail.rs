//! The lesson's Problem 4: a pendulum of length `l` and mass `m` whose end slides on the
//! vertical rail `x = x0`. With the actuator torque `τ_a` prescribed, the constrained
//! equilibrium
//!
//! ```text
//! τ_a = m g l cos q + J_φᵀ λ,   J_φ = ∂(l cos q − x0)/∂q = −l sin q,   φ = l cos q − x0 = 0
//! ```
//!
//! has two roots, `q = ±acos(x0/l)`, one above and one below the pivot, each with its own rail
//! force `λ = (m g l cos q − τ_a)/(l sin q)`. [`equilibrium`] finds each of them from its own
//! starting guess.
//!
//! Run with `cargo run --example pendulum_rail`.

use constrained_statics::nalgebra::SVector;
use constrained_statics::solve::{equilibrium, EquilibriumOptions, EquilibriumReport};
use constrained_statics::{ConstrainedStatics, SolveError};

/// A point mass `m` (kg) at the end of a massless rod of length `l` (m), pivoting about `z` at
/// the origin; gravity `g` (m/s²) along −y; the rod's end `tip` is held on the rail `x = x0` (m).
/// The rail is bilateral (the end runs in a slot), so it is a plain constraint row: `λ` is the
/// force, in newtons, that the tip exerts on the rail along +x (`J_φᵀ λ = J_xᵀ (λ x̂)`).
#[derive(ConstrainedStatics)]
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(rail = tip.x - x0))]
pub struct Pendulum {
    /// Rod length, m.
    pub l: f64,
    /// Bob mass, kg.
    pub m: f64,
    /// Gravitational acceleration, m/s².
    pub g: f64,
    /// Rail position, m.
    pub x0: f64,
}

/// The pendulum of the example.
pub const PENDULUM: Pendulum = Pendulum {
    l: 0.8,
    m: 1.5,
    g: 9.81,
    x0: 0.3,
};

/// The prescribed actuator torque, N·m.
pub const TAU_A: f64 = 2.0;

/// Starting guesses for `q`, rad: one above the pivot, one below.
pub const GUESSES: [f64; 2] = [1.0, -1.0];

/// Both equilibria, one from each of [`GUESSES`] (with `λ₀ = 0`).
///
/// # Errors
/// Whatever [`equilibrium`] reports (it does not fail for this pendulum).
pub fn roots() -> Result<[EquilibriumReport<1, 1>; 2], SolveError> {
    let tau = SVector::<f64, 1>::new(TAU_A);
    let options = EquilibriumOptions::default();
    let solve = |guess: f64| {
        equilibrium(
            &PENDULUM,
            &tau,
            &[],
            &SVector::<f64, 1>::new(guess),
            &SVector::<f64, 1>::zeros(),
            &options,
        )
    };
    Ok([solve(GUESSES[0])?, solve(GUESSES[1])?])
}

fn main() -> Result<(), SolveError> {
    let p = &PENDULUM;
    println!(
        "pendulum l = {} m, m = {} kg, g = {} m/s², tip on the rail x = {} m, τ_a = {} N·m",
        p.l, p.m, p.g, p.x0, TAU_A
    );
    println!("equilibrium: τ_a − m g l cos q = −l sin q · λ  and  l cos q = x0");
    for (guess, root) in GUESSES.iter().zip(roots()?) {
        let q = root.q[0];
        let side = if q > 0.0 { "above" } else { "below" };
        println!(
            "from q0 = {:+.1}°: q = {:+.6}° ({side} the pivot), λ = {:+.6} N \
             (force of the tip on the rail along +x), {} Newton iterations, ‖F‖ = {:.1e}",
            guess.to_degrees(),
            q.to_degrees(),
            root.lambda[0],
            root.iterations,
            root.residual_norm
        );
    }
    println!(
        "closed form: q = ±acos(x0/l) = ±{:.6}°, λ = (m g x0 − τ_a)/(l sin q)",
        (p.x0 / p.l).acos().to_degrees()
    );
    Ok(())
}
