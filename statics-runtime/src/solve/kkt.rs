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
/// `U₂ᵀ H U₂` is singular; [`SolveError::NonFiniteInput`] for non-finite data.
pub fn kkt_step<const N: usize, const K: usize>(
    h: &SMatrix<f64, N, N>,
    jphi: &SMatrix<f64, K, N>,
    r: &SVector<f64, N>,
    phi: &SVector<f64, K>,
    rank_tolerance: Option<f64>,
) -> Result<(SVector<f64, N>, SVector<f64, K>), SolveError> {
    if !(finite(h) && finite(jphi) && finite(r) && finite(phi)) {
        return Err(SolveError::NonFiniteInput { what: "KKT system" });
    }
    if K > N {
        return Err(SolveError::Singular {
            what: "constraint Jacobian J_phi (more constraints than coordinates)",
            smallest_singular_value: 0.0,
            tolerance: 0.0,
        });
    }
    let a = svd(&jphi.transpose())?;
    let tol = rank_tolerance.unwrap_or_else(|| a.default_tolerance());
    if K > 0 && a.rank(tol) < K {
        return Err(SolveError::Singular {
            what: "constraint Jacobian J_phi",
            smallest_singular_value: a.singular_values[K - 1],
            tolerance: tol,
        });
    }
    let mut y = SVector::<f64, N>::zeros();
    for j in 0..K {
        y[j] = -a.v.column(j).dot(phi) / a.singular_values[j];
    }
    if N > K {
        let m = a.u.transpose() * h * a.u;
        let ur = a.u.transpose() * r;
        let mut block = SMatrix::<f64, N, N>::zeros();
        let mut c = SVector::<f64, N>::zeros();
        for i in K..N {
            for j in K..N {
                block[(i, j)] = m[(i, j)];
            }
            let mut ci = ur[i];
            for j in 0..K {
                ci -= m[(i, j)] * y[j];
            }
            c[i] = ci;
        }
        let b = svd(&block)?;
        let free = N - K;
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
        for i in K..N {
            y[i] = y2[i];
        }
    }
    let dq = a.u * y;
    let dlambda = a.solve(&(r - h * dq), K);
    Ok((dq, dlambda))
}
