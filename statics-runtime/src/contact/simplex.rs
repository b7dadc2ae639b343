//! A dense two-phase simplex on a caller's workspace: no heap, `no_std`.
//!
//! The problem is `minimise cᵀx` over `x ≥ 0` with rows `aᵣᵀx (≤ | = | ≥) bᵣ`. Each row owns one
//! slack column (unused by an equality) and one artificial column, so the tableau is
//! `(m + 2) × (n + 2m + 1)`: `m` rows, the phase-2 and phase-1 objective rows, and the
//! right-hand side. Phase 1 minimises the sum of the artificials (their optimal values say
//! which rows cannot be met: the diagnosis of an infeasible problem); phase 2 the cost. The
//! entering column is Dantzig's (the most negative reduced cost; the rows are scaled, so the
//! costs compare), or Bland's (the lowest index that improves) during a long run of
//! degenerate pivots, where Dantzig's could cycle; the leaving row is
//! the least ratio, ties to the largest pivot element (for stability: a tiny pivot on a
//! degenerate row ruins the tableau), then to the lowest index. The pivot budget bounds the
//! rare cycling that this tie rule allows; callers verify the answer (balance and cones).
//! A new cost on a solved tableau re-enters phase 2 from the optimal basis (a warm start: the
//! centre-of-mass region asks one LP per direction of the same polytope).
//!
//! Why a simplex and not an interior point here: the problems are small (tens of rows), the
//! answer is a vertex (exact active set, so balance residuals are at rounding level), and the
//! method needs nothing but the tableau.

use super::num::abs;
use crate::solve::SolveError;

/// Pivot threshold and reduced-cost tolerance (the rows are scaled to unit size).
const EPS: f64 = 1e-10;

/// Degenerate pivots in a row (the objective unchanged) after which the entering column
/// follows Bland's rule, which cannot cycle, instead of Dantzig's.
const DEGENERATE_RUN: usize = 20;

/// The sense of a row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Sense {
    /// `aᵀx ≤ b`.
    Le,
    /// `aᵀx = b`.
    Eq,
    /// `aᵀx ≥ b`.
    Ge,
}

/// How a solve ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Outcome {
    /// An optimal vertex; the objective `cᵀx`.
    Optimal(f64),
    /// No `x ≥ 0` meets the rows; the least total violation (of the scaled rows).
    Infeasible(f64),
    /// The cost decreases without bound along a feasible ray.
    Unbounded,
    /// The pivot budget ran out (Bland's rule cannot cycle, so this means a problem far larger
    /// than these solvers are for); the pivots taken.
    Budget(usize),
}

/// The tableau of one LP, borrowed from the caller's workspace.
pub(crate) struct Simplex<'a> {
    t: &'a mut [f64],
    basis: &'a mut [usize],
    spare: &'a mut [usize],
    scale: &'a mut [f64],
    m: usize,
    n: usize,
    /// Pivots of the last solve.
    pub pivots: usize,
}

/// Workspace cells for `m` rows and `n` variables: the tableau and one scale per row.
pub(crate) const fn cells(m: usize, n: usize) -> usize {
    (m + 2) * (n + 2 * m + 1) + m
}

impl<'a> Simplex<'a> {
    /// An all-zero problem with `m` rows (all `=` until [`Simplex::row`] says otherwise) and
    /// `n` variables, in `cells_ws` (≥ [`cells`]`(m, n)` entries) and `index` (≥ `2m`: the
    /// basis, and room to copy it for a warm start).
    pub(crate) fn new(
        cells_ws: &'a mut [f64],
        index: &'a mut [usize],
        m: usize,
        n: usize,
    ) -> Result<Self, SolveError> {
        let need = cells(m, n);
        if cells_ws.len() < need {
            return Err(SolveError::WrongLength {
                what: "contact workspace cells",
                expected: need,
                found: cells_ws.len(),
            });
        }
        if index.len() < 2 * m {
            return Err(SolveError::WrongLength {
                what: "contact workspace index",
                expected: 2 * m,
                found: index.len(),
            });
        }
        let (basis, spare) = index[..2 * m].split_at_mut(m);
        let t = &mut cells_ws[..need];
        t.fill(0.0);
        let (t, scale) = t.split_at_mut(need - m);
        Ok(Simplex {
            t,
            basis,
            spare,
            scale,
            m,
            n,
            pivots: 0,
        })
    }

    fn width(&self) -> usize {
        self.n + 2 * self.m + 1
    }

    fn at(&self, r: usize, c: usize) -> f64 {
        self.t[r * self.width() + c]
    }

    fn put(&mut self, r: usize, c: usize, v: f64) {
        let w = self.width();
        self.t[r * w + c] = v;
    }

    /// Sets `a[r][j]`.
    pub(crate) fn set(&mut self, r: usize, j: usize, v: f64) {
        self.put(r, j, v);
    }

    /// Sets the sense and right-hand side of row `r`.
    pub(crate) fn row(&mut self, r: usize, sense: Sense, rhs: f64) {
        let slack = self.n + r;
        let s = match sense {
            Sense::Le => 1.0,
            Sense::Eq => 0.0,
            Sense::Ge => -1.0,
        };
        self.put(r, slack, s);
        let w = self.width();
        self.put(r, w - 1, rhs);
    }

    /// Sets the cost of variable `j` (before [`Simplex::solve`], or before [`Simplex::resolve`]).
    pub(crate) fn cost(&mut self, j: usize, c: f64) {
        let m = self.m;
        self.put(m, j, c);
    }

    /// Value of variable `j` at the current basis.
    pub(crate) fn value(&self, j: usize) -> f64 {
        let w = self.width();
        (0..self.m)
            .find(|&r| self.basis[r] == j)
            .map_or(0.0, |r| self.at(r, w - 1))
    }

    /// Phase-1 violation of row `r` (in the row's units), 0 when it is met.
    pub(crate) fn violation(&self, r: usize) -> f64 {
        let art = self.n + self.m + r;
        self.value(art) * self.scale_of(r)
    }

    fn scale_of(&self, r: usize) -> f64 {
        self.scale[r]
    }

    /// Solves from scratch: phase 1 then phase 2.
    pub(crate) fn solve(&mut self) -> Outcome {
        self.pivots = 0;
        self.normalise_rows(true);
        let (m, w) = (self.m, self.width());
        // Phase-1 row: minimise the artificials of rows whose slack cannot start the basis.
        for c in 0..w {
            let sum: f64 = (0..m)
                .filter(|&r| self.basis[r] >= self.n + m)
                .map(|r| self.at(r, c))
                .sum();
            let art = c >= self.n + m && c < self.n + 2 * m;
            self.put(m + 1, c, if art { 0.0 } else { -sum });
        }
        if let Err(o) = self.run(m + 1, w - 1) {
            return o;
        }
        let violation = -self.at(m + 1, w - 1);
        if violation > 1e-9 * (1.0 + self.rhs_scale()) {
            return Outcome::Infeasible(violation);
        }
        self.drive_out_artificials();
        self.phase2()
    }

    /// Solves from the basis left in the index by the last optimal solve of a problem of the
    /// same shape (the previous control tick): one pivot per row to factorise it, then phase 2.
    /// The optimal objective, or `None` when that basis is singular or infeasible for the new
    /// data (the tableau is then spoiled: rebuild it and [`Simplex::solve`]).
    pub(crate) fn solve_warm(&mut self) -> Option<f64> {
        self.pivots = 0;
        self.normalise_rows(false);
        let (m, n, w) = (self.m, self.n, self.width());
        self.spare.copy_from_slice(self.basis);
        self.basis.fill(usize::MAX);
        for k in 0..m {
            let c = self.spare[k];
            if c >= n + m {
                return None;
            }
            // Partial pivoting among the rows not yet given a basic variable.
            let mut best: Option<(usize, f64)> = None;
            for r in (0..m).filter(|&r| self.basis[r] == usize::MAX) {
                let a = abs(self.at(r, c));
                if best.is_none_or(|(_, b)| a > b) {
                    best = Some((r, a));
                }
            }
            match best {
                Some((r, a)) if a > 1e-9 => self.pivot(r, c, false),
                _ => return None,
            }
        }
        if (0..m).any(|r| self.at(r, w - 1) < -1e-12) {
            return None;
        }
        match self.phase2() {
            Outcome::Optimal(z) => Some(z),
            _ => None,
        }
    }

    /// Re-optimises for a new cost (set with [`Simplex::cost`] after
    /// [`Simplex::clear_cost`]) from the last feasible basis.
    pub(crate) fn resolve(&mut self) -> Outcome {
        self.pivots = 0;
        let (m, w) = (self.m, self.width());
        // Reduced costs d_j = c_j − Σ_r c_{basis r} t[r][j].
        for c in 0..(self.n + m) {
            let mut d = self.cost_of(c);
            for r in 0..m {
                d -= self.cost_of(self.basis[r]) * self.at(r, c);
            }
            self.put(m, c, d);
        }
        let mut z = 0.0;
        for r in 0..m {
            z -= self.cost_of(self.basis[r]) * self.at(r, w - 1);
        }
        self.put(m, w - 1, z);
        self.phase2()
    }

    fn cost_of(&self, j: usize) -> f64 {
        // Costs for `resolve` are kept in the phase-1 row (free after phase 1).
        if j < self.n {
            self.at(self.m + 1, j)
        } else {
            0.0
        }
    }

    /// Clears the cost for [`Simplex::resolve`]; then set it with [`Simplex::resolve_cost`].
    pub(crate) fn clear_cost(&mut self) {
        let m = self.m;
        for j in 0..self.width() {
            self.put(m + 1, j, 0.0);
        }
    }

    /// Sets the cost of variable `j` for [`Simplex::resolve`].
    pub(crate) fn resolve_cost(&mut self, j: usize, c: f64) {
        let m = self.m;
        self.put(m + 1, j, c);
    }

    fn phase2(&mut self) -> Outcome {
        let (m, w) = (self.m, self.width());
        if let Err(o) = self.run(m, self.n + m) {
            return o;
        }
        Outcome::Optimal(-self.at(m, w - 1))
    }

    fn rhs_scale(&self) -> f64 {
        let w = self.width();
        (0..self.m).fold(0.0, |a: f64, r| a.max(abs(self.at(r, w - 1))))
    }

    /// Scales each row to unit largest coefficient, makes its right-hand side non-negative and,
    /// with `pick_basis`, picks its starting basic variable (its slack when that has
    /// coefficient +1, else its artificial).
    fn normalise_rows(&mut self, pick_basis: bool) {
        let (m, n, w) = (self.m, self.n, self.width());
        for r in 0..m {
            let big = (0..n + m).fold(0.0, |a: f64, c| a.max(abs(self.at(r, c))));
            let s = if big > 0.0 { big } else { 1.0 };
            let sign = if self.at(r, w - 1) < 0.0 { -1.0 } else { 1.0 };
            for c in 0..w {
                let v = self.at(r, c);
                self.put(r, c, v * sign / s);
            }
            let art = n + m + r;
            self.put(r, art, 1.0);
            self.scale[r] = s;
            if !pick_basis {
                continue;
            }
            let slack = n + r;
            self.basis[r] = if self.at(r, slack) > 0.0 { slack } else { art };
            if self.basis[r] == slack {
                // The slack starts basic: divide the row by its coefficient so the basis column
                // is a unit vector (the scale absorbs the factor), and drop the artificial.
                let p = self.at(r, slack);
                for c in 0..w {
                    let v = self.at(r, c);
                    self.put(r, c, v / p);
                }
                self.put(r, art, 0.0);
                self.scale[r] = s * p;
            }
        }
    }

    /// Pivots on objective row `obj`, entering columns `0..enter_end`, until no reduced cost
    /// improves. The entering column is Dantzig's (the most negative reduced cost: far fewer
    /// pivots than Bland's lowest index on these LPs), except after [`DEGENERATE_RUN`]
    /// pivots in a row that left the objective where it was: then Bland's, which cannot
    /// cycle, until a pivot improves the objective (which no earlier basis can then repeat).
    fn run(&mut self, obj: usize, enter_end: usize) -> Result<(), Outcome> {
        let (m, w) = (self.m, self.width());
        let budget = 50 * (m + w) + 100;
        let mut stalled = 0;
        loop {
            let improving = (0..enter_end).filter(|&c| self.at(obj, c) < -EPS);
            let enter = if stalled < DEGENERATE_RUN {
                improving.min_by(|&a, &b| self.at(obj, a).total_cmp(&self.at(obj, b)))
            } else {
                improving.min()
            };
            let Some(enter) = enter else {
                return Ok(());
            };
            let Some(pr) = self.leaving_row(enter) else {
                return Err(Outcome::Unbounded);
            };
            let before = self.at(obj, w - 1);
            self.pivot(pr, enter, obj == m + 1);
            let after = self.at(obj, w - 1);
            // The objective row's last entry is −(objective); it grows when the objective
            // falls.
            stalled = if after > before + EPS * (1.0 + abs(before)) {
                0
            } else {
                stalled + 1
            };
            if self.pivots >= budget {
                return Err(Outcome::Budget(self.pivots));
            }
        }
    }

    /// The ratio test: among the rows within rounding of the least ratio, the one with the
    /// largest pivot element (a tiny pivot on a degenerate row amplifies rounding without
    /// bound), then the lowest basic index.
    fn leaving_row(&self, enter: usize) -> Option<usize> {
        let (m, w) = (self.m, self.width());
        let ratio = |r: usize| self.at(r, w - 1).max(0.0) / self.at(r, enter);
        let least = (0..m)
            .filter(|&r| self.at(r, enter) > EPS)
            .map(ratio)
            .fold(f64::INFINITY, f64::min);
        if least == f64::INFINITY {
            return None;
        }
        let within = least + 1e-9 * (1.0 + least);
        let mut best: Option<usize> = None;
        for r in (0..m).filter(|&r| self.at(r, enter) > EPS && ratio(r) <= within) {
            let better = match best {
                None => true,
                Some(b) => {
                    let (a, ab) = (self.at(r, enter), self.at(b, enter));
                    a > ab * (1.0 + 1e-12) || (a >= ab && self.basis[r] < self.basis[b])
                }
            };
            if better {
                best = Some(r);
            }
        }
        best
    }

    /// Pivots every artificial still basic (at zero) out on a real column, when one exists.
    fn drive_out_artificials(&mut self) {
        let (m, n) = (self.m, self.n);
        for r in 0..m {
            if self.basis[r] >= n + m {
                if let Some(c) = (0..n + m).find(|&c| abs(self.at(r, c)) > 1e-9) {
                    self.pivot(r, c, false);
                }
            }
        }
    }

    /// Pivots on `(pr, pc)`. In phase 1 (`phase1`) every row and column; after it, only the
    /// rows of the constraints and the phase-2 cost, and the columns that can still enter
    /// (variables and slacks) and the right-hand side: nothing reads the artificial columns
    /// or the phase-1 row again (a row's violation is the value of its artificial, which is
    /// read from the right-hand side, and [`Simplex::resolve`] keeps its costs in that row),
    /// and they are up to half the tableau.
    fn pivot(&mut self, pr: usize, pc: usize, phase1: bool) {
        let (m, n, w) = (self.m, self.n, self.width());
        let (rows, live) = if phase1 { (m + 2, w) } else { (m + 1, n + m) };
        // Plain loops over contiguous row slices (they vectorise; a chained column iterator
        // did not, and was twice as slow), then the right-hand side.
        let (head, rest) = self.t.split_at_mut(pr * w);
        let (pivot_row, tail) = rest.split_at_mut(w);
        let p = pivot_row[pc];
        for v in &mut pivot_row[..live] {
            *v /= p;
        }
        if live < w {
            pivot_row[w - 1] /= p;
        }
        let pivot_row = &*pivot_row;
        let others = head.chunks_exact_mut(w).chain(tail.chunks_exact_mut(w));
        for row in others.take(rows - 1) {
            let f = row[pc];
            if f != 0.0 {
                for (v, a) in row[..live].iter_mut().zip(&pivot_row[..live]) {
                    *v -= f * a;
                }
                if live < w {
                    row[w - 1] -= f * pivot_row[w - 1];
                }
                row[pc] = 0.0;
            }
        }
        self.basis[pr] = pc;
        self.pivots += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `minimise cᵀx` over `x ≥ 0` with rows `a x ≤ b`; the optimum and the pivots taken.
    fn solve_le<const M: usize, const N: usize>(
        c: [f64; N],
        a: [[f64; N]; M],
        b: [f64; M],
    ) -> (Outcome, [f64; N], usize) {
        let mut cells = vec![0.0; cells(M, N)];
        let mut index = vec![0; 2 * M];
        let mut lp = Simplex::new(&mut cells, &mut index, M, N).expect("workspace");
        for (r, (row, rhs)) in a.iter().zip(b).enumerate() {
            for (j, v) in row.iter().enumerate() {
                lp.set(r, j, *v);
            }
            lp.row(r, Sense::Le, rhs);
        }
        for (j, v) in c.iter().enumerate() {
            lp.cost(j, *v);
        }
        let outcome = lp.solve();
        (outcome, core::array::from_fn(|j| lp.value(j)), lp.pivots)
    }

    /// The textbook LPs on which Dantzig's rule cycles (every pivot at the start is
    /// degenerate): the fallback to Bland's rule must reach the optimum, which HiGHS
    /// (`scipy.optimize.linprog`) gives as −5/4 at (1, 0, 1, 0) for Beale's (1955) and −2 at
    /// (2, 0, 2, 0) for Kuhn's (in Balinski and Tucker, 1969). Without the fallback
    /// (`DEGENERATE_RUN` unbounded) Kuhn's LP runs out of its pivot budget here.
    #[test]
    fn the_cycling_examples_reach_their_optimum() {
        let (beale, x, pivots) = solve_le(
            [-0.75, 20.0, -0.5, 6.0],
            [
                [0.25, -8.0, -1.0, 9.0],
                [0.5, -12.0, -0.5, 3.0],
                [0.0, 0.0, 1.0, 0.0],
            ],
            [0.0, 0.0, 1.0],
        );
        let Outcome::Optimal(z) = beale else {
            panic!("Beale's LP: {beale:?}")
        };
        assert!((z + 1.25).abs() < 1e-12, "{z}");
        assert!(x
            .iter()
            .zip([1.0, 0.0, 1.0, 0.0])
            .all(|(a, b)| (a - b).abs() < 1e-12));
        assert!(pivots < 50, "{pivots} pivots");
        let (kuhn, x, pivots) = solve_le(
            [-2.0, -3.0, 1.0, 12.0],
            [
                [-2.0, -9.0, 1.0, 9.0],
                [1.0 / 3.0, 1.0, -1.0 / 3.0, -2.0],
                [2.0, 3.0, -1.0, -12.0],
            ],
            [0.0, 0.0, 2.0],
        );
        let Outcome::Optimal(z) = kuhn else {
            panic!("Kuhn's LP: {kuhn:?}")
        };
        assert!((z + 2.0).abs() < 1e-12, "{z}");
        assert!(pivots < 50, "{pivots} pivots");
        // Kuhn's optimum is not unique; every optimal x meets the rows.
        assert!(-2.0 * x[0] - 9.0 * x[1] + x[2] + 9.0 * x[3] <= 1e-12);
    }
}
