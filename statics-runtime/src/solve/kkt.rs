//! The Newton (KKT) step of the constrained equilibrium, by the nullspace method.
//!
//! Newton on `F(q, λ) = [r; φ]`, `r = τ_a − g − Σ Jᵀw − J_φᵀλ`, has the Jacobian
//! `[−H, −J_φᵀ; J_φ, 0]` with `H = ∂g/∂q + ∂(ΣJᵀw)/∂q + Σ λᵢ∇²φᵢ`, so the step `(δq, δλ)` solves
//!
//! ```text
//! H δq + J_φᵀ δλ = r,      J_φ δq = −φ.
//! ```
//!
//! An `(n+k) × (n+k)` matrix cannot be sized with const generics on stable Rust, so the system is
//! solved by block elimination with fixed-size pieces:
//!
//! 1. Full SVD `J_φᵀ = U Σ Vᵀ` ([`svd()`]); `J_φ` must have full row rank `k` (else the step is not
//!    unique and [`SolveError::Singular`] is returned with `σ_{k−1}`). Split `U = [U₁ | U₂]` at
//!    column `k`: `U₂` is an orthonormal basis of the tangent space `ker J_φ`.
//! 2. With `δq = U y`: the constraint rows give `y₁ = −Σ₁⁻¹ Vᵀ φ`.
//! 3. The tangential rows `U₂ᵀ(·)` eliminate `δλ`: `(U₂ᵀ H U₂) y₂ = U₂ᵀ r − U₂ᵀ H U₁ y₁`. The
//!    reduced matrix is the lower-right block of `M = Uᵀ H U` (an `n × n` array); it is embedded
//!    in an otherwise zero `n × n` matrix and solved with its SVD, whose leading `n − k` singular
//!    triplets are exactly those of the block. A smallest one at or below
//!    `(n − k) · ε · σ_max(block)` is reported as [`SolveError::Singular`].
//! 4. The normal rows give `δλ = (J_φᵀ)⁺ (r − H δq)`.
//!
//! # Redundant constraints: the minimum-norm step
//!
//! [`kkt_step_min_norm`] accepts a `J_φ` of any rank `p ≤ min(n, k)`, including more rows than
//! coordinates (`k > n`) and dependent rows (the same wall declared twice). The split of `U` is
//! then at column `p`: `y₁ = −Σ₁⁻¹ V₁ᵀ φ` over the `p` independent rows (the least-squares
//! correction of `φ`, exact when `φ` is consistent), the tangent block is `(n − p) × (n − p)`,
//! and `δλ = (J_φᵀ)⁺ (r − H δq)` with rank `p`, which has no component along the internal forces
//! `ker J_φᵀ`: of all steps that solve the system, the one with the smallest `‖δλ‖`. (For a
//! consistent system it is the pseudo-inverse solution of the whole KKT system.) With full row
//! rank it is [`kkt_step`].
//!
//! # Levenberg–Marquardt: the damped step
//!
//! When the tangent block is singular (a flat stiffness: the bead on a wire with `λ = 0`, a
//! mechanism in neutral balance) the Newton step does not exist. [`damped_kkt_step`] solves
//! instead the Levenberg–Marquardt system of `F = [r; φ]` with the KKT matrix
//! `A = ∂F/∂(q, λ) = [−H, −J_φᵀ; J_φ, 0]` and a damping `μ > 0`:
//!
//! ```text
//! (AᵀA + μ I) [δq; δλ] = −Aᵀ F,
//! AᵀA = [HᵀH + J_φᵀJ_φ, HᵀJ_φᵀ; J_φH, J_φJ_φᵀ],   AᵀF = [−Hᵀr + J_φᵀφ; −J_φ r],
//! ```
//!
//! always solvable (`AᵀA + μI ≥ μI`) and a descent direction of `‖F‖²` whenever `AᵀF ≠ 0`. It is
//! solved with fixed-size pieces by eliminating `δλ` through `D = J_φJ_φᵀ + μI` (`k × k`): the
//! Schur complement `S = HᵀH + J_φᵀJ_φ + μI − HᵀJ_φᵀ D⁻¹ J_φH` (`n × n`, `S ≥ μI`) gives `δq`, and
//! `δλ = D⁻¹(J_φ r − J_φH δq)`, both by [`svd()`]. As `μ → 0` it tends to the minimum-norm
//! Gauss–Newton step; a large `μ` gives a short step along `−AᵀF`, the steepest descent of
//! `½‖F‖²`.

use super::error::SolveError;
use super::num::finite;
use super::svd::svd;
use nalgebra::{SMatrix, SVector};

/// Solves `H δq + J_φᵀ δλ = r`, `J_φ δq = −φ` (see the [module docs](self)).
///
/// `rank_tolerance` overrides the default `max(n, k) · ε · σ_max` for the rank test of `J_φ`.
///
/// # Errors
/// [`SolveError::Singular`] when `J_φ` lacks full row rank or the reduced stiffness
/// `U₂ᵀ H U₂` is singular; [`SolveError::NonFiniteInput`] for non-finite data;
/// [`SolveError::InvalidOption`] for a negative or non-finite `rank_tolerance`.
pub fn kkt_step<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    jphi: &SMatrix<f64, K, N>,
    r: &SVector<f64, N>,
    phi: &SVector<f64, K>,
    rank_tolerance: Option<f64>,
) -> Result<(SVector<f64, N>, SVector<f64, K>), SolveError> {
    step(h, jphi, r, phi, rank_tolerance, false)
}

/// [`kkt_step`] for a `J_φ` of any rank (redundant constraints, `k > n`): the minimum-norm step,
/// with `δλ` free of internal forces (see the [module docs](self#redundant-constraints-the-minimum-norm-step)).
///
/// # Errors
/// [`SolveError::Singular`] when the reduced stiffness on `ker J_φ` is singular;
/// [`SolveError::NonFiniteInput`] for non-finite data; [`SolveError::InvalidOption`] for a
/// negative or non-finite `rank_tolerance`.
pub fn kkt_step_min_norm<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    jphi: &SMatrix<f64, K, N>,
    r: &SVector<f64, N>,
    phi: &SVector<f64, K>,
    rank_tolerance: Option<f64>,
) -> Result<(SVector<f64, N>, SVector<f64, K>), SolveError> {
    step(h, jphi, r, phi, rank_tolerance, true)
}

fn step<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    jphi: &SMatrix<f64, K, N>,
    r: &SVector<f64, N>,
    phi: &SVector<f64, K>,
    rank_tolerance: Option<f64>,
    min_norm: bool,
) -> Result<(SVector<f64, N>, SVector<f64, K>), SolveError> {
    if !(finite(h) && finite(jphi) && finite(r) && finite(phi)) {
        return Err(SolveError::NonFiniteInput { what: "KKT system" });
    }
    if matches!(rank_tolerance, Some(t) if !(t.is_finite() && t >= 0.0)) {
        return Err(SolveError::InvalidOption {
            what: "rank_tolerance must be finite and >= 0",
        });
    }
    if K > N && !min_norm {
        return Err(SolveError::Singular {
            what: "constraint Jacobian J_phi (more constraints than coordinates)",
            smallest_singular_value: 0.0,
            tolerance: 0.0,
        });
    }
    let a = svd(&jphi.transpose())?;
    let tol = rank_tolerance.unwrap_or_else(|| a.default_tolerance());
    let rank = a.rank(tol).min(N);
    if !min_norm && K > 0 && rank < K {
        return Err(SolveError::Singular {
            what: "constraint Jacobian J_phi",
            smallest_singular_value: a.singular_values[K - 1],
            tolerance: tol,
        });
    }
    // With full row rank, rank = K and this is the split of the module docs.
    let mut y = SVector::<f64, N>::zeros();
    for j in 0..rank {
        y[j] = -a.v.column(j).dot(phi) / a.singular_values[j];
    }
    if N > rank {
        let m = a.u.transpose() * h * a.u;
        let ur = a.u.transpose() * r;
        let mut block = SMatrix::<f64, N, N>::zeros();
        let mut c = SVector::<f64, N>::zeros();
        for i in rank..N {
            for j in rank..N {
                block[(i, j)] = m[(i, j)];
            }
            let mut ci = ur[i];
            for j in 0..rank {
                ci -= m[(i, j)] * y[j];
            }
            c[i] = ci;
        }
        let b = svd(&block)?;
        let free = N - rank;
        let smallest = b.singular_values[free - 1];
        let btol = (free as f64) * f64::EPSILON * b.max_singular_value();
        if smallest <= btol {
            return Err(SolveError::Singular {
                what: "reduced stiffness U2^T H U2 (tangent-space Hessian)",
                smallest_singular_value: smallest,
                tolerance: btol,
            });
        }
        let y2 = b.solve(&c, free);
        for i in rank..N {
            y[i] = y2[i];
        }
    }
    let dq = a.u * y;
    let dlambda = a.solve(&(r - h * dq), rank);
    Ok((dq, dlambda))
}

/// The Levenberg–Marquardt step `(AᵀA + μI) δ = −AᵀF` of the KKT system with damping
/// `μ = damping > 0` (see the [module docs](self#levenbergmarquardt-the-damped-step)): defined
/// whatever the rank of `J_φ` and of the stiffness, and a descent direction of
/// `‖r‖² + ‖φ‖²` unless `AᵀF = 0`.
///
/// # Errors
/// [`SolveError::InvalidOption`] unless `damping` is positive and finite;
/// [`SolveError::NonFiniteInput`] for non-finite data; [`SolveError::Singular`] only if rounding
/// made the damped matrices lose their positive definiteness (a damping far below the size of
/// `AᵀA`).
pub fn damped_kkt_step<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    jphi: &SMatrix<f64, K, N>,
    r: &SVector<f64, N>,
    phi: &SVector<f64, K>,
    damping: f64,
) -> Result<(SVector<f64, N>, SVector<f64, K>), SolveError> {
    if !(damping.is_finite() && damping > 0.0) {
        return Err(SolveError::InvalidOption {
            what: "damping must be positive and finite",
        });
    }
    if !(finite(h) && finite(jphi) && finite(r) && finite(phi)) {
        return Err(SolveError::NonFiniteInput { what: "KKT system" });
    }
    let ht = h.transpose();
    let jt = jphi.transpose();
    let p = ht * h + jt * jphi + SMatrix::<f64, N, N>::identity() * damping;
    let b: SMatrix<f64, N, K> = ht * jt;
    let d = jphi * jt + SMatrix::<f64, K, K>::identity() * damping;
    let gq = jt * phi - ht * r;
    let gl = -(jphi * r);
    let dd = svd(&d)?;
    if K > 0 && dd.singular_values[K - 1] <= 0.0 {
        return Err(SolveError::Singular {
            what: "damped constraint block J_phi J_phi^T + mu I",
            smallest_singular_value: dd.singular_values[K - 1],
            tolerance: 0.0,
        });
    }
    let dinv_gl = dd.solve(&gl, K);
    let mut dinv_bt = SMatrix::<f64, K, N>::zeros();
    for j in 0..N {
        let col: SVector<f64, K> = b.row(j).transpose();
        dinv_bt.set_column(j, &dd.solve(&col, K));
    }
    let schur = p - b * dinv_bt;
    let rhs = b * dinv_gl - gq;
    let ss = svd(&schur)?;
    if N > 0 && ss.singular_values[N - 1] <= 0.0 {
        return Err(SolveError::Singular {
            what: "damped normal matrix A^T A + mu I (Schur complement)",
            smallest_singular_value: ss.singular_values[N - 1],
            tolerance: 0.0,
        });
    }
    let dq = ss.solve(&rhs, N);
    let dlambda = dd.solve(&(-gl - b.transpose() * dq), K);
    Ok((dq, dlambda))
}
