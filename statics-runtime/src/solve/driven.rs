//! Torques of the driven joints of a partly actuated mechanism (a four-bar driven at one joint),
//! or, on any robot, the torques of the other joints when some joints **carry no torque**.
//!
//! # Two readings of the same question
//!
//! - **A mechanism** (closed chain, `k` loop rows): only some joints have motors. Mark them
//!   `driven`; the passive joints (pin joints of the loop) have `passive_torques` zero. The
//!   result is the motor torques that hold the mechanism, and the loop forces `λ`.
//! - **"These joints carry no torque"** (any robot, serial or closed): a free joint, a motor
//!   switched off or back-driven, a joint whose torque is known (a spring-loaded passive joint
//!   with `passive_torques[i]` its torque). Mark every *other* joint `driven`, give the
//!   torque-free joints `passive_torques[i] = 0`: the result is the torques of the driven joints
//!   and the constraint forces `λ` that make the free joints balance. The constraints must be
//!   able to hold the free joints: a serial arm with no contact cannot hold a free joint against
//!   gravity ([`SolveError::Unbalanceable`]; where it then settles is a question for
//!   [`equilibrium()`](super::equilibrium())), and a contact that meets more free joints than
//!   it has rows leaves `λ` undetermined ([`SolveError::RankDeficient`]).
//!
//! The convention is that of the crate: `τ = g + ΣJᵀw + J_φᵀλ` with the wrenches exerted by the
//! robot and `λ` the force the robot exerts on each constraint; the torques returned are those
//! the joints apply (a driven torque is what its motor supplies).
//!
//! With driven joints `D` and passive joints `P` (whose torques are given, usually zero), the
//! unknowns are `x = [τ_D; λ]` (`n_d + k` of them) and the equations `τ = g + ΣJᵀw + J_φᵀλ`
//! (`n` of them):
//!
//! ```text
//! [E_D  −J_φᵀ] [τ_D; λ] = g + ΣJᵀw − E_P τ_P.
//! ```
//!
//! The columns `E_D` (unit vectors of the driven rows) decouple: the passive rows alone say
//! `S_P J_φᵀ λ = S_P (τ_P − g − ΣJᵀw)` (`S_P` selects passive rows), and the driven rows then
//! give `τ_D = S_D (g + ΣJᵀw + J_φᵀλ)`. So the `n × (n_d + k)` system has rank `n_d + p`, with
//! `p` the rank of the passive rows of `J_φᵀ`, which is computed by the fixed-size [`svd()`] of
//! `J_φᵀ` with its driven rows zeroed. The solution is unique iff `p = k`, and exists iff the
//! passive rows are balanced: residual within `ρ · Σ_{i∈P} (|τᵢ| + |gᵢ| + |(ΣJᵀw)ᵢ|)`, `ρ` the
//! `balance_tolerance` of [`MultiplierOptions`].

use super::error::SolveError;
use super::multipliers::{solve_balance, MultiplierOptions};
use super::num::{abs, check_eval, check_input, check_wrenches};
use super::svd::svd;
use crate::{ConstrainedStatics, Wrench};
use nalgebra::SVector;

/// The driven torques and multipliers of a partly actuated mechanism.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrivenSolution<const N: usize, const K: usize> {
    /// All joint torques: solved on driven joints, the given passive torques elsewhere.
    pub torques: SVector<f64, N>,
    /// Constraint multipliers.
    pub lambda: SVector<f64, K>,
    /// Rank of the `n × (n_d + k)` system.
    pub rank: usize,
    /// Number of unknowns `n_d + k`.
    pub unknowns: usize,
    /// The singular-value tolerance that defined the rank.
    pub rank_tolerance: f64,
    /// Residual of the equations on the passive rows (zero on driven rows).
    pub residual: SVector<f64, N>,
    /// `‖residual‖`.
    pub residual_norm: f64,
}

/// Solves for the driven joints' torques and `λ` with the passive joints' torques fixed, using
/// the default [`MultiplierOptions`] (see the [module docs](self)).
///
/// `driven[i]` marks joint `i` as driven; `passive_torques[i]` is used for undriven joints only.
/// For "joint `i` carries no torque" set `driven[i] = false` and `passive_torques[i] = 0`: a
/// four-bar driven at its crank is `[true, false, false]` with zero passive torques, and a 2R
/// arm whose shoulder is free, its tip against a wall, is `[false, true]`: the wall holds the
/// shoulder and the elbow torque is returned with the contact force.
///
/// # Errors
/// [`SolveError::RankDeficient`] when `τ_D, λ` are not unique; [`SolveError::Unbalanceable`]
/// when the passive joints cannot be held; non-finite data errors.
pub fn driven_torques<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    driven: [bool; N],
    passive_torques: &SVector<f64, N>,
) -> Result<DrivenSolution<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    driven_torques_with_options(
        robot,
        q,
        wrenches,
        driven,
        passive_torques,
        &MultiplierOptions::default(),
    )
}

/// [`driven_torques`] with explicit tolerances.
///
/// # Errors
/// As [`driven_torques`], plus [`SolveError::InvalidOption`].
pub fn driven_torques_with_options<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    wrenches: &[Wrench; W],
    driven: [bool; N],
    passive_torques: &SVector<f64, N>,
    options: &MultiplierOptions,
) -> Result<DrivenSolution<N, K>, SolveError>
where
    R: ConstrainedStatics<N, K, W>,
{
    options.validate()?;
    check_input(q, "q")?;
    check_wrenches(wrenches)?;
    let mut tau_p = *passive_torques;
    for i in (0..N).filter(|&i| driven[i]) {
        tau_p[i] = 0.0;
    }
    check_input(&tau_p, "passive_torques")?;
    let g = robot.gravity_torque(q);
    check_eval(&g, "gravity_torque")?;
    let jw = robot.wrench_torque(q, wrenches);
    check_eval(&jw, "wrench_torque")?;
    let jphi = robot.constraint_jacobian(q);
    check_eval(&jphi, "constraint_jacobian")?;
    let jt = jphi.transpose();
    let mut a = jt;
    let mut rhs = tau_p - g - jw;
    let mut scale = 0.0;
    for i in 0..N {
        if driven[i] {
            a.row_mut(i).fill(0.0);
            rhs[i] = 0.0;
        } else {
            scale += abs(tau_p[i]) + abs(g[i]) + abs(jw[i]);
        }
    }
    // The rank tolerance refers to the full J_φᵀ, so that zeroing rows cannot make a
    // negligible remainder look independent.
    let rank_tolerance = match options.rank_tolerance {
        Some(t) => t,
        None => svd(&jt)?.default_tolerance(),
    };
    let sol = solve_balance(
        &a,
        &rhs,
        scale * options.balance_tolerance,
        Some(rank_tolerance),
        R::UNILATERAL,
    )?;
    let n_d = driven.iter().filter(|&&d| d).count();
    if sol.rank < K {
        return Err(SolveError::RankDeficient {
            what: "driven-torque system [E_D, -J_phi^T]",
            rank: n_d + sol.rank,
            required: n_d + K,
            tolerance: rank_tolerance,
        });
    }
    if !sol.is_balanced() {
        return Err(SolveError::Unbalanceable {
            residual_norm: sol.residual_norm,
            tolerance: sol.balance_tolerance,
        });
    }
    let full = g + jw + jt * sol.lambda;
    let mut torques = tau_p;
    for i in (0..N).filter(|&i| driven[i]) {
        torques[i] = full[i];
    }
    Ok(DrivenSolution {
        torques,
        lambda: sol.lambda,
        rank: n_d + sol.rank,
        unknowns: n_d + K,
        rank_tolerance,
        residual: sol.residual,
        residual_norm: sol.residual_norm,
    })
}
