//! Fixed-size singular value decomposition by one-sided (Hestenes) Jacobi rotations.
//!
//! nalgebra's SVD needs `DimMin` bounds that generic const-size code cannot state, and it is thin
//! (it omits the nullspace). [`svd()`] works for any `R × C` matrix of const size, allocates
//! nothing, and returns **full** orthogonal factors, so the trailing columns of `U` and `V` are
//! orthonormal bases of the left nullspace and the nullspace.
//!
//! # Method
//!
//! With `M × P` the taller orientation (`A` itself when `R ≥ C`, else `Aᵀ`), rotations
//! `B ← B G`, `W ← W G` are applied to pairs of columns of `B = A/s` (`s = max |aᵢⱼ|`, to avoid
//! overflow) until every pair is orthogonal to `|bᵢᵀbⱼ| ≤ M ε ‖bᵢ‖‖bⱼ‖`. Then `B = A W` has
//! orthogonal columns, `σⱼ = s‖bⱼ‖`, and the normalised `bⱼ` are the singular vectors of the other
//! side. The columns of that side that belong to zero singular values (and the extra columns of
//! the longer side) are completed by Gram–Schmidt against the standard basis (twice, for
//! orthogonality to working precision). Singular values are sorted in decreasing order.

use super::error::SolveError;
use super::num::{abs, hypot1, sqrt};
use nalgebra::{SMatrix, SVector};

/// Sweep budget of the Jacobi iteration (it converges quadratically; 6–10 sweeps are typical).
const MAX_SWEEPS: usize = 80;

/// A full singular value decomposition `A = U Σ Vᵀ` of an `R × C` matrix.
///
/// `U` (`R × R`) and `V` (`C × C`) are orthogonal. `singular_values[j]` pairs with column `j` of
/// `V`: `A vⱼ = σⱼ uⱼ` for `j < min(R, C)`, and `A vⱼ = 0` for `j ≥ R`. They are non-negative and
/// decreasing; entries `j ≥ min(R, C)` are zero. With `p` the numerical rank, columns `p..C` of
/// `V` span the nullspace of `A` and columns `p..R` of `U` its left nullspace.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Svd<const R: usize, const C: usize> {
    /// Left singular vectors (columns), `R × R`, orthogonal.
    pub u: SMatrix<f64, R, R>,
    /// Singular values `σ₀ ≥ σ₁ ≥ … ≥ 0`; entries from `min(R, C)` on are zero.
    pub singular_values: SVector<f64, C>,
    /// Right singular vectors (columns), `C × C`, orthogonal.
    pub v: SMatrix<f64, C, C>,
    /// Jacobi sweeps used.
    pub sweeps: usize,
}

impl<const R: usize, const C: usize> Svd<R, C> {
    /// Number of singular values, `min(R, C)`.
    pub const fn len(&self) -> usize {
        if R < C {
            R
        } else {
            C
        }
    }

    /// `true` when the matrix has no singular values (`R = 0` or `C = 0`).
    pub const fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The largest singular value `σ₀` (the spectral norm), 0 for an empty matrix.
    pub fn max_singular_value(&self) -> f64 {
        if self.is_empty() {
            0.0
        } else {
            self.singular_values[0]
        }
    }

    /// The default rank tolerance `max(R, C) · ε · σ₀` (LAPACK's and NumPy's convention).
    pub fn default_tolerance(&self) -> f64 {
        (R.max(C) as f64) * f64::EPSILON * self.max_singular_value()
    }

    /// Numerical rank: the number of singular values strictly above `tolerance`.
    pub fn rank(&self, tolerance: f64) -> usize {
        (0..self.len())
            .filter(|&j| self.singular_values[j] > tolerance)
            .count()
    }

    /// Minimum-norm least-squares solution of `A x = b` using the first `rank` singular
    /// triplets: `x = Σ_{j<rank} vⱼ (uⱼᵀ b) / σⱼ`. `rank` is clamped to `len()`.
    pub fn solve(&self, b: &SVector<f64, R>, rank: usize) -> SVector<f64, C> {
        let mut x = SVector::<f64, C>::zeros();
        for j in 0..rank.min(self.len()) {
            let coef = self.u.column(j).dot(b) / self.singular_values[j];
            x += self.v.column(j) * coef;
        }
        x
    }

    /// Minimum-norm least-squares solution of `Aᵀ y = c` using the first `rank` singular
    /// triplets: `y = Σ_{j<rank} uⱼ (vⱼᵀ c) / σⱼ`. `rank` is clamped to `len()`.
    pub fn solve_transposed(&self, c: &SVector<f64, C>, rank: usize) -> SVector<f64, R> {
        let mut y = SVector::<f64, R>::zeros();
        for j in 0..rank.min(self.len()) {
            let coef = self.v.column(j).dot(c) / self.singular_values[j];
            y += self.u.column(j) * coef;
        }
        y
    }

    /// `U Σ Vᵀ`, for checking.
    pub fn recompose(&self) -> SMatrix<f64, R, C> {
        let mut a = SMatrix::<f64, R, C>::zeros();
        for j in 0..self.len() {
            a += self.u.column(j) * self.v.column(j).transpose() * self.singular_values[j];
        }
        a
    }
}

/// Full SVD `A = U Σ Vᵀ` of any const-size matrix (see the [module docs](self) for the method).
///
/// # Errors
/// [`SolveError::NonFiniteInput`] when `A` has a non-finite entry;
/// [`SolveError::NotConverged`] if the Jacobi sweeps do not converge (not observed in practice).
pub fn svd<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
) -> Result<Svd<R, C>, SolveError> {
    if !super::num::finite(a) {
        return Err(SolveError::NonFiniteInput { what: "matrix" });
    }
    let scale = a.iter().fold(0.0_f64, |m, x| m.max(abs(*x)));
    let mut out = Svd {
        u: SMatrix::<f64, R, R>::identity(),
        singular_values: SVector::<f64, C>::zeros(),
        v: SMatrix::<f64, C, C>::identity(),
        sweeps: 0,
    };
    if scale == 0.0 {
        return Ok(out);
    }
    if R >= C {
        let mut b = a / scale;
        let mut w = SMatrix::<f64, C, C>::identity();
        out.sweeps = orthogonalize_columns(&mut b, &mut w)?;
        let sigma = sorted_norms(&mut b, &mut w);
        out.v = w;
        out.u = complete_from_columns(&b, &sigma);
        for j in 0..C {
            out.singular_values[j] = sigma[j] * scale;
        }
    } else {
        let mut b = a.transpose() / scale;
        let mut w = SMatrix::<f64, R, R>::identity();
        out.sweeps = orthogonalize_columns(&mut b, &mut w)?;
        let sigma = sorted_norms(&mut b, &mut w);
        out.u = w;
        out.v = complete_from_columns(&b, &sigma);
        for j in 0..R {
            out.singular_values[j] = sigma[j] * scale;
        }
    }
    Ok(out)
}

/// One-sided Jacobi: rotates pairs of columns of `b` (and the same columns of `w`) until all
/// pairs are orthogonal. Returns the number of sweeps.
fn orthogonalize_columns<const M: usize, const P: usize>(
    b: &mut SMatrix<f64, M, P>,
    w: &mut SMatrix<f64, P, P>,
) -> Result<usize, SolveError> {
    let tol = f64::EPSILON * (M.max(1) as f64);
    let mut worst = 0.0_f64;
    for sweep in 0..MAX_SWEEPS {
        let mut rotated = false;
        worst = 0.0;
        for i in 0..P {
            for j in (i + 1)..P {
                let (mut alpha, mut beta, mut gamma) = (0.0, 0.0, 0.0);
                for k in 0..M {
                    let (x, y) = (b[(k, i)], b[(k, j)]);
                    alpha += x * x;
                    beta += y * y;
                    gamma += x * y;
                }
                if alpha == 0.0 || beta == 0.0 || gamma == 0.0 {
                    continue;
                }
                let off = abs(gamma) / (sqrt(alpha) * sqrt(beta));
                worst = worst.max(off);
                if off <= tol {
                    continue;
                }
                rotated = true;
                // Zero bᵢᵀbⱼ: tan θ is the smaller root of t² + 2ζt − 1 = 0.
                let zeta = (beta - alpha) / (2.0 * gamma);
                let sign = if zeta < 0.0 { -1.0 } else { 1.0 };
                let t = sign / (abs(zeta) + hypot1(zeta));
                let c = 1.0 / hypot1(t);
                let s = c * t;
                rotate(b, i, j, c, s);
                rotate(w, i, j, c, s);
            }
        }
        if !rotated {
            return Ok(sweep + 1);
        }
    }
    Err(SolveError::NotConverged {
        iterations: MAX_SWEEPS,
        residual: worst,
    })
}

/// `(xᵢ, xⱼ) ← (c xᵢ − s xⱼ, s xᵢ + c xⱼ)` on columns `i`, `j`.
fn rotate<const M: usize, const P: usize>(
    m: &mut SMatrix<f64, M, P>,
    i: usize,
    j: usize,
    c: f64,
    s: f64,
) {
    for k in 0..M {
        let (x, y) = (m[(k, i)], m[(k, j)]);
        m[(k, i)] = c * x - s * y;
        m[(k, j)] = s * x + c * y;
    }
}

/// Column norms of `b`, sorted decreasingly, permuting the columns of `b` and `w` alike.
fn sorted_norms<const M: usize, const P: usize>(
    b: &mut SMatrix<f64, M, P>,
    w: &mut SMatrix<f64, P, P>,
) -> SVector<f64, P> {
    let mut sigma = SVector::<f64, P>::zeros();
    for j in 0..P {
        sigma[j] = b.column(j).norm();
    }
    for j in 0..P {
        let mut best = j;
        for k in (j + 1)..P {
            if sigma[k] > sigma[best] {
                best = k;
            }
        }
        if best != j {
            sigma.swap_rows(j, best);
            b.swap_columns(j, best);
            w.swap_columns(j, best);
        }
    }
    sigma
}

/// Orthogonal `M × M` matrix whose column `j` is `bⱼ / σⱼ` where that is well defined, completed
/// by Gram–Schmidt against the standard basis elsewhere.
fn complete_from_columns<const M: usize, const P: usize>(
    b: &SMatrix<f64, M, P>,
    sigma: &SVector<f64, P>,
) -> SMatrix<f64, M, M> {
    let mut q = SMatrix::<f64, M, M>::zeros();
    let mut kept = [false; M];
    for j in 0..P.min(M) {
        if sigma[j] > 0.0 {
            let x: SVector<f64, M> = b.column(j) / sigma[j];
            if let Some(y) = orthonormalize(&q, &kept, x) {
                q.set_column(j, &y);
                kept[j] = true;
            }
        }
    }
    for j in 0..M {
        if kept[j] {
            continue;
        }
        // Among the standard basis vectors, the one with the largest component outside the span
        // found so far (its residual norm is at least 1/√M, so the fill is well conditioned).
        let mut best: Option<SVector<f64, M>> = None;
        let mut best_norm = -1.0;
        for i in 0..M {
            let mut e = SVector::<f64, M>::zeros();
            e[i] = 1.0;
            let r = project_out(&q, &kept, e);
            let n = r.norm();
            if n > best_norm {
                best_norm = n;
                best = Some(r);
            }
        }
        if let Some(r) = best {
            let r = project_out(&q, &kept, r);
            let n = r.norm();
            q.set_column(j, &(r / n));
            kept[j] = true;
        }
    }
    q
}

/// Two passes of modified Gram–Schmidt of `x` against the kept columns of `q`; `None` when less
/// than half of `x`'s norm is new.
fn orthonormalize<const M: usize>(
    q: &SMatrix<f64, M, M>,
    kept: &[bool; M],
    x: SVector<f64, M>,
) -> Option<SVector<f64, M>> {
    let n0 = x.norm();
    let r = project_out(q, kept, project_out(q, kept, x));
    let n = r.norm();
    if n0 > 0.0 && n >= 0.5 * n0 {
        Some(r / n)
    } else {
        None
    }
}

/// One pass of modified Gram–Schmidt: removes from `x` its components along the kept columns.
fn project_out<const M: usize>(
    q: &SMatrix<f64, M, M>,
    kept: &[bool; M],
    mut x: SVector<f64, M>,
) -> SVector<f64, M> {
    for (k, &is_kept) in kept.iter().enumerate() {
        if is_kept {
            let c = q.column(k).dot(&x);
            x -= q.column(k) * c;
        }
    }
    x
}
