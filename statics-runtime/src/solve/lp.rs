//! A tiny dense simplex for the max-margin internal-force problem, on nested fixed arrays.
//!
//! The problem, in `m ≤ k` variables `η` and the margin `t`:
//!
//! ```text
//! maximise t   subject to   λ₀ᵢ + (N η)ᵢ ≥ t  (unilateral rows i),   |ηⱼ| ≤ B.
//! ```
//!
//! Shifting `z = η + B·1 ∈ [0, 2B]` and `s = t + T ≥ 0`, with
//! `T = max(0, maxᵢ (B Σⱼ Nᵢⱼ − λ₀ᵢ))`, turns it into the standard form
//!
//! ```text
//! maximise s   subject to   −Σⱼ Nᵢⱼ zⱼ + s ≤ λ₀ᵢ − B Σⱼ Nᵢⱼ + T,   zⱼ ≤ 2B,   z, s ≥ 0,
//! ```
//!
//! whose right-hand sides are non-negative, so the origin is a feasible basis and no phase 1 is
//! needed. The problem is bounded (the box bounds `z`, and each row bounds `s`). Pivoting uses
//! Bland's rule, which cannot cycle, so the method finds the exact optimum (up to rounding) in a
//! finite number of pivots. The tableau has `u + m + 1 ≤ 2k + 1` rows and `2m + u + 2 ≤ 3k + 2`
//! columns; const generics cannot size it by `k` on stable Rust, so it lives in a nested array of
//! `3k × 5k` cells indexed block-wise (`120 k²` bytes on the stack: 3 KB for `k = 5`).

use super::error::SolveError;
use super::num::abs;
use nalgebra::{SMatrix, SVector};

/// Pivot and optimality threshold (the basis `N` is orthonormal, so entries are O(1)).
const EPS: f64 = 1e-11;

/// Dense `3K × 5K` cells in nested fixed arrays (`K ≥ 1`).
struct Tableau<const K: usize> {
    cells: [[[[f64; K]; 5]; K]; 3],
}

impl<const K: usize> Tableau<K> {
    fn new() -> Self {
        Tableau {
            cells: [[[[0.0; K]; 5]; K]; 3],
        }
    }
    fn get(&self, r: usize, c: usize) -> f64 {
        self.cells[r / K][r % K][c / K][c % K]
    }
    fn set(&mut self, r: usize, c: usize, v: f64) {
        self.cells[r / K][r % K][c / K][c % K] = v;
    }
}

/// Result of [`max_margin`].
pub(crate) struct MarginSolution<const K: usize> {
    /// Optimal `η` (first `m` entries).
    pub eta: SVector<f64, K>,
    /// Pivots used.
    pub pivots: usize,
}

/// Maximises `min_{i: rows[i]} (λ₀ + N η)ᵢ` over `|ηⱼ| ≤ bound`, `j < m` (see the module docs).
pub(crate) fn max_margin<const K: usize>(
    lambda0: &SVector<f64, K>,
    basis: &SMatrix<f64, K, K>,
    m: usize,
    rows: &[bool; K],
    bound: f64,
) -> Result<MarginSolution<K>, SolveError> {
    let mut eta = SVector::<f64, K>::zeros();
    let u = rows.iter().filter(|&&r| r).count();
    if K == 0 || m == 0 || u == 0 {
        return Ok(MarginSolution { eta, pivots: 0 });
    }
    let mut idx = [0usize; K];
    for (slot, i) in (0..K).filter(|&i| rows[i]).enumerate() {
        idx[slot] = i;
    }
    // Column layout: z (0..m), s (m), slacks w (m+1..m+1+u), slacks v (m+1+u..2m+1+u), rhs.
    let s_col = m;
    let rhs_col = 2 * m + u + 1;
    let n_rows = u + m;
    let obj = n_rows;
    let mut t = 0.0_f64;
    for &i in idx.iter().take(u) {
        let row_sum: f64 = (0..m).map(|j| basis[(i, j)]).sum();
        t = t.max(bound * row_sum - lambda0[i]);
    }
    let mut tab = Tableau::<K>::new();
    for (r, &i) in idx.iter().take(u).enumerate() {
        let mut row_sum = 0.0;
        for j in 0..m {
            tab.set(r, j, -basis[(i, j)]);
            row_sum += basis[(i, j)];
        }
        tab.set(r, s_col, 1.0);
        tab.set(r, m + 1 + r, 1.0);
        tab.set(r, rhs_col, (lambda0[i] - bound * row_sum + t).max(0.0));
    }
    for j in 0..m {
        let r = u + j;
        tab.set(r, j, 1.0);
        tab.set(r, m + 1 + u + j, 1.0);
        tab.set(r, rhs_col, 2.0 * bound);
    }
    tab.set(obj, s_col, -1.0);
    // basic[r]: the variable (column) basic in row r; stored block-wise like the tableau.
    let mut basic = [[0usize; K]; 2];
    for r in 0..n_rows {
        basic[r / K][r % K] = m + 1 + r;
    }
    let rhs_scale = 1.0 + (0..n_rows).fold(0.0_f64, |a, r| a.max(tab.get(r, rhs_col)));
    let max_pivots = 50 * (n_rows + rhs_col + 1);
    let mut pivots = 0;
    // Bland: the lowest-index column with a negative reduced cost enters.
    while let Some(enter) = (0..rhs_col).find(|&c| tab.get(obj, c) < -EPS) {
        // Ratio test; ties go to the lowest-index basic variable (Bland).
        let mut leave: Option<(usize, f64)> = None;
        for r in 0..n_rows {
            let a = tab.get(r, enter);
            if a > EPS {
                let ratio = tab.get(r, rhs_col) / a;
                leave = match leave {
                    None => Some((r, ratio)),
                    Some((lr, lratio)) => {
                        let tie = abs(ratio - lratio) <= EPS * rhs_scale;
                        let lower_index = basic[r / K][r % K] < basic[lr / K][lr % K];
                        if (tie && lower_index) || (!tie && ratio < lratio) {
                            Some((r, ratio))
                        } else {
                            Some((lr, lratio))
                        }
                    }
                };
            }
        }
        let Some((pr, _)) = leave else {
            // Cannot happen: the problem is bounded. Report rather than loop.
            return Err(SolveError::NotConverged {
                iterations: pivots,
                residual: f64::INFINITY,
            });
        };
        pivot(&mut tab, pr, enter, n_rows + 1, rhs_col + 1);
        basic[pr / K][pr % K] = enter;
        pivots += 1;
        if pivots >= max_pivots {
            return Err(SolveError::NotConverged {
                iterations: pivots,
                residual: tab.get(obj, rhs_col),
            });
        }
    }
    for r in 0..n_rows {
        let var = basic[r / K][r % K];
        if var < m {
            eta[var] = tab.get(r, rhs_col);
        }
    }
    for j in 0..m {
        eta[j] = (eta[j] - bound).clamp(-bound, bound);
    }
    Ok(MarginSolution { eta, pivots })
}

/// Gauss–Jordan pivot on `(pr, pc)` over `rows × cols` cells.
fn pivot<const K: usize>(tab: &mut Tableau<K>, pr: usize, pc: usize, rows: usize, cols: usize) {
    let p = tab.get(pr, pc);
    for c in 0..cols {
        tab.set(pr, c, tab.get(pr, c) / p);
    }
    for r in 0..rows {
        if r == pr {
            continue;
        }
        let f = tab.get(r, pc);
        if f != 0.0 {
            for c in 0..cols {
                tab.set(r, c, tab.get(r, c) - f * tab.get(pr, c));
            }
            tab.set(r, pc, 0.0);
        }
    }
}
