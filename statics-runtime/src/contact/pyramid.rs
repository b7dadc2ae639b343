//! Force distribution on linearised friction cones: one LP, no heap, `no_std`.

use super::load::{Contact, ContactProblem, Objective};
use super::point::INSCRIBED;
use super::simplex::{cells, Outcome, Sense, Simplex};
use crate::solve::{Infeasibility, SolveError};
use crate::Wrench;
use nalgebra::{SVector, Vector3};

/// Friction coefficient of the relaxed problem that tells slipping from a missing support.
const RELAXED_MU: f64 = 1e3;

/// The caller's memory for the LP: `cells` floats and `index` integers (see
/// [`Workspace::cells_needed`] and [`Workspace::index_needed`]).
///
/// ```
/// use statics_runtime::contact::Workspace;
/// let mut cells = [0.0; 4096];
/// let mut index = [0usize; 64];
/// let ws = Workspace::new(&mut cells, &mut index);
/// ```
///
/// Kept from one call of [`distribute`] to the next (a control loop's ticks), it remembers the
/// optimal basis: when the next problem has the same shape, the solve starts from it (one
/// pivot per row, then only the pivots the change needs), and falls back to a cold start
/// when that basis no longer fits ([`Distribution::warm_started`] says which happened).
pub struct Workspace<'a> {
    cells: &'a mut [f64],
    index: &'a mut [usize],
    /// `(rows, variables)` of the problem whose optimal basis `index` holds.
    warm: Option<(usize, usize)>,
}

impl<'a> Workspace<'a> {
    /// Borrows the two buffers.
    pub fn new(cells: &'a mut [f64], index: &'a mut [usize]) -> Self {
        Workspace {
            cells,
            index,
            warm: None,
        }
    }

    /// Forgets the remembered basis (the next solve starts cold).
    pub fn forget_basis(&mut self) {
        self.warm = None;
    }

    /// Floats the problem needs: `(m + 2)(n + 2m + 1) + m` for `m` rows and `n` variables.
    pub fn cells_needed(problem: &ContactProblem<'_>, objective: Objective) -> usize {
        let (m, n) = Layout::new(problem, objective, true).size();
        cells(m, n)
    }

    /// Integers the problem needs (two per row).
    pub fn index_needed(problem: &ContactProblem<'_>, objective: Objective) -> usize {
        2 * Layout::new(problem, objective, true).size().0
    }

    pub(crate) fn split(&mut self) -> (&mut [f64], &mut [usize]) {
        self.warm = None;
        (self.cells, self.index)
    }
}

/// What [`distribute`] found (the wrenches are written to its `out`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distribution {
    /// The optimum: the weighted total pressing force (N) for [`Objective::MinNormalForce`],
    /// the margin `t` (N) for [`Objective::MaxMargin`]; with `socp`, the quadratic objectives'
    /// values (N², N²·m²).
    pub objective: f64,
    /// The smallest exact slip margin `μ f_n − ‖f_t‖` over the contacts, N.
    pub slip_margin: f64,
    /// The contact that uses the largest share of its cone, and that share `‖f_t‖/(μ f_n)`.
    pub most_loaded: (usize, f64),
    /// The sole whose centre of pressure is nearest its edge, and that distance (m).
    pub cop_nearest_edge: Option<(usize, f64)>,
    /// The joint nearest its effort limit, and `|τⱼ| / limitⱼ`.
    pub joint_nearest_limit: Option<(usize, f64)>,
    /// `‖Σ wᵢ − load‖ / max(1, ‖load‖)`.
    pub residual: f64,
    /// Simplex pivots.
    pub iterations: usize,
    /// The solve started from the previous call's basis ([`Workspace`]).
    pub warm_started: bool,
}

/// Contact wrenches within the inscribed friction pyramids that balance the load (and keep the
/// joints within their limits), optimal for `objective`; written to `out` (one per contact).
///
/// ```
/// use statics_runtime::contact::{distribute, Contact, ContactProblem, Load, Objective,
///     PointContact, Workspace};
/// use statics_runtime::Wrench;
/// use nalgebra::Vector3;
/// // A 10 kg box on three feet.
/// let feet = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)].map(|(x, y)| {
///     Contact::Point(PointContact::new(Vector3::new(x, y, 0.0), Vector3::z(), 0.5).unwrap())
/// });
/// let com = Vector3::new(0.25, 0.25, 0.5);
/// let load = Load::gravity(10.0, com, Vector3::new(0.0, 0.0, -9.81)).unwrap();
/// let problem = ContactProblem::new(&feet, load);
/// let (mut cells, mut index) = ([0.0; 2048], [0usize; 32]);
/// let mut out = [Wrench::zero(); 3];
/// let d = distribute(&problem, Objective::MinNormalForce, &mut Workspace::new(&mut cells,
///     &mut index), &mut out).unwrap();
/// assert!(d.residual < 1e-12);
/// assert!((out[0].force.z + 49.05).abs() < 1e-9); // half the weight on the foot at the origin
/// ```
///
/// # Errors
/// [`SolveError::ContactsInfeasible`] with the cause; [`SolveError::WrongLength`] for a short
/// workspace or mismatched slices; [`SolveError::InvalidOption`] for bad weights, a
/// `socp`-only objective, or an unbounded margin (give a finite `normal_force_limit`).
///
/// # Method
///
/// Each contact's force is a non-negative combination `Σₖ βₖ eₖ` of its inscribed pyramid's
/// edges ([`Contact::edge`]: 4 for a point, 16 for a sole, the corners' edges), so the cones
/// hold by construction and the problem is the LP
///
/// ```text
/// minimise   cost(β, t)
/// subject to Σₖ βₖ eₖ (about the origin) = load             (6 rows)
///            −limitⱼ ≤ τ₀ⱼ + Σₖ βₖ (J_qᵀ eₖ)ⱼ ≤ limitⱼ         (2 rows per limited joint)
///            μ' f_n,i ± f·tᵢ,ₗ − t/√2 ≥ 0, f_n,i ≤ cap           ([`Objective::MaxMargin`] only)
///            β, t ≥ 0
/// ```
///
/// solved by a two-phase simplex (`simplex.rs`). A simplex, not an interior point: the
/// problems are small, the answer is a vertex, so the balance holds to rounding (no polishing
/// needed), and the tableau lives in the caller's [`Workspace`]. Why not a QP: the exact
/// quadratic objectives are the `socp` path's job; the `no_std` path answers the questions an
/// embedded controller asks every tick (can it stand? with which margin? with the least
/// pressing force?) and a vertex answer is what an LP gives exactly.
///
/// When the LP is infeasible the same tableau diagnoses why, with at most two more solves
/// (without the joint rows; then with friction `μ = 10³`), see [`Infeasibility`].
pub fn distribute(
    problem: &ContactProblem<'_>,
    objective: Objective,
    ws: &mut Workspace<'_>,
    out: &mut [Wrench],
) -> Result<Distribution, SolveError> {
    problem.check(out.len())?;
    if let Objective::MinForceSquared | Objective::MinTorqueSquared = objective {
        return Err(SolveError::InvalidOption {
            what: "quadratic objectives need the socp solver",
        });
    }
    if let Objective::MaxMargin { normal_force_limit } = objective {
        if normal_force_limit.is_nan() || normal_force_limit <= 0.0 {
            return Err(SolveError::InvalidOption {
                what: "normal_force_limit must be positive",
            });
        }
    }
    let layout = Layout::new(problem, objective, true);
    let size = layout.size();
    let warm = if ws.warm == Some(size) {
        let (cells_ws, index) = ws.split();
        let mut lp = layout.build(problem, None, cells_ws, index)?;
        let solved = lp.solve_warm();
        // A warm answer that fails the check falls back to a cold start.
        solved.and_then(|z| {
            Layout::wrenches(problem, &lp, out);
            verified(problem, out).then_some((z, lp.pivots, true))
        })
    } else {
        None
    };
    let (z, iterations, warm_started) = match warm {
        Some(done) => done,
        None => {
            let (cells_ws, index) = ws.split();
            let mut lp = layout.build(problem, None, cells_ws, index)?;
            match lp.solve() {
                Outcome::Optimal(z) => {
                    Layout::wrenches(problem, &lp, out);
                    if !verified(problem, out) {
                        return Err(SolveError::NotConverged {
                            iterations: lp.pivots,
                            residual: problem.balance_residual(out) / problem.load.scale(),
                        });
                    }
                    (z, lp.pivots, false)
                }
                Outcome::Unbounded => {
                    return Err(SolveError::InvalidOption {
                        what: "the margin is unbounded (internal forces): give a finite normal_force_limit",
                    })
                }
                Outcome::Infeasible(_) => {
                    let joint = layout.worst_joint(problem, &lp);
                    return Err(diagnose(problem, joint, ws));
                }
                Outcome::Budget(iterations) => {
                    return Err(SolveError::NotConverged {
                        iterations,
                        residual: f64::INFINITY,
                    })
                }
            }
        }
    };
    ws.warm = Some(size);
    let objective = match objective {
        Objective::MaxMargin { .. } => -z,
        _ => z,
    };
    let mut d = report(problem, out, objective, iterations);
    d.warm_started = warm_started;
    Ok(d)
}

/// Tells a joint limit, a slip and a missing support apart (see the module docs).
fn diagnose(
    problem: &ContactProblem<'_>,
    joint: Option<(usize, f64)>,
    ws: &mut Workspace<'_>,
) -> SolveError {
    let layout = Layout::new(problem, Objective::MinNormalForce, false);
    let (cells_ws, index) = ws.split();
    if let Some(rows) = problem
        .joints
        .filter(|r| r.limit.iter().any(|l| l.is_finite()))
    {
        let mut lp = match layout.build(problem, None, cells_ws, index) {
            Ok(lp) => lp,
            Err(e) => return e,
        };
        if let Outcome::Optimal(_) = lp.solve() {
            // Balanced without the joint rows: a limit is the cause. Phase 1 names the joint
            // when it put violation on a joint row; otherwise the joint furthest over its
            // limit at the joint-free solution.
            let (index, violation) = joint.unwrap_or_else(|| {
                let mut worst = (0, f64::NEG_INFINITY);
                for j in 0..rows.len() {
                    let tau: f64 = rows.tau0[j]
                        + (0..problem.contacts.len())
                            .map(|i| {
                                let w = Layout::wrench_of(problem, i, &lp, None).to_vector();
                                let col = &rows.columns[i * rows.len() + j];
                                (0..6).map(|a| col[a] * w[a]).sum::<f64>()
                            })
                            .sum::<f64>();
                    let excess = super::num::abs(tau) - rows.limit[j];
                    if excess > worst.1 {
                        worst = (j, excess);
                    }
                }
                worst
            });
            return SolveError::ContactsInfeasible {
                cause: Infeasibility::JointLimit,
                index,
                violation,
            };
        }
    }
    let mut lp = match layout.build(problem, Some(RELAXED_MU), cells_ws, index) {
        Ok(lp) => lp,
        Err(e) => return e,
    };
    match lp.solve() {
        Outcome::Optimal(_) => {
            // The answer at μ = 10³ may lean on any contact, so its usage says little. The least
            // friction, the same for every contact, that balances the load (bisection on the
            // LP's feasibility; pyramids, so at most √2 above what the exact cones need), and
            // the contact that uses its own μ most at that friction.
            let (mut lo, mut hi) = (0.0, RELAXED_MU);
            for _ in 0..80 {
                if hi - lo <= 1e-9 * hi {
                    break;
                }
                let mid = 0.5 * (lo + hi);
                let feasible = match layout.build(problem, Some(mid), cells_ws, index) {
                    Ok(mut lp) => matches!(lp.solve(), Outcome::Optimal(_)),
                    Err(e) => return e,
                };
                if feasible {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            let mut lp = match layout.build(problem, Some(hi), cells_ws, index) {
                Ok(lp) => lp,
                Err(e) => return e,
            };
            let mut worst = (0, 0.0);
            if let Outcome::Optimal(_) = lp.solve() {
                for (i, c) in problem.contacts.iter().enumerate() {
                    let w = Layout::wrench_of(problem, i, &lp, Some(hi));
                    let usage = c.friction_usage(&w);
                    if usage > worst.1 {
                        worst = (i, usage);
                    }
                }
            }
            SolveError::ContactsInfeasible {
                cause: Infeasibility::Slipping,
                index: worst.0,
                violation: worst.1,
            }
        }
        _ => {
            let (mut row, mut worst) = (0, 0.0);
            for r in 0..6 {
                let v = lp.violation(r);
                if v > worst {
                    (row, worst) = (r, v);
                }
            }
            SolveError::ContactsInfeasible {
                cause: Infeasibility::Unsupported,
                index: row,
                violation: worst,
            }
        }
    }
}

/// Variables and rows of the LP.
struct Layout {
    edges: usize,
    margin: bool,
    cap: f64,
    joints: bool,
    limited_joints: usize,
    contacts: usize,
}

impl Layout {
    fn new(problem: &ContactProblem<'_>, objective: Objective, joints: bool) -> Self {
        let (margin, cap) = match objective {
            Objective::MaxMargin { normal_force_limit } => (true, normal_force_limit),
            _ => (false, f64::INFINITY),
        };
        let limited_joints = match (&problem.joints, joints) {
            (Some(j), true) => j.limit.iter().filter(|l| l.is_finite()).count(),
            _ => 0,
        };
        Layout {
            edges: problem.contacts.iter().map(Contact::edge_count).sum(),
            margin,
            cap,
            joints,
            limited_joints,
            contacts: problem.contacts.len(),
        }
    }

    /// `(rows, variables)`.
    fn size(&self) -> (usize, usize) {
        let mut m = 6 + 2 * self.limited_joints;
        if self.margin {
            m += 4 * self.contacts;
            if self.cap.is_finite() {
                m += self.contacts;
            }
        }
        (m, self.edges + usize::from(self.margin))
    }

    /// Writes the LP; `relax` replaces every `μ` (the relaxed problem of the diagnosis).
    fn build<'w>(
        &self,
        problem: &ContactProblem<'_>,
        relax: Option<f64>,
        cells_ws: &'w mut [f64],
        index: &'w mut [usize],
    ) -> Result<Simplex<'w>, SolveError> {
        let (m, n) = self.size();
        let mut lp = Simplex::new(cells_ws, index, m, n)?;
        let load = problem.load.wrench();
        for r in 0..6 {
            lp.row(r, Sense::Eq, load[r]);
        }
        let mut col = 0;
        let mut face_row = 6 + 2 * self.limited_joints;
        for (i, c) in problem.contacts.iter().enumerate() {
            let c = relaxed(c, relax);
            let mu_p = c.mu() * INSCRIBED;
            for k in 0..c.edge_count() {
                let e = c.edge(k);
                let w = Wrench::from_vector(&e);
                let about = c.about_origin(&w);
                for r in 0..6 {
                    lp.set(r, col + k, about[r]);
                }
                if !self.margin {
                    lp.cost(col + k, problem.contact_weight(i));
                    continue;
                }
                let reaction = -Vector3::new(e[0], e[1], e[2]);
                let pressing = c.normal().dot(&reaction);
                let [t1, t2] = c.tangents();
                for (l, s) in [t1, -t1, t2, -t2].iter().enumerate() {
                    lp.set(
                        face_row + 4 * i + l,
                        col + k,
                        mu_p * pressing - s.dot(&reaction),
                    );
                }
                if self.cap.is_finite() {
                    lp.set(face_row + 4 * self.contacts + i, col + k, pressing);
                }
            }
            col += c.edge_count();
        }
        if self.margin {
            for r in 0..4 * self.contacts {
                lp.set(face_row + r, self.edges, -INSCRIBED);
                lp.row(face_row + r, Sense::Ge, 0.0);
            }
            face_row += 4 * self.contacts;
            if self.cap.is_finite() {
                for i in 0..self.contacts {
                    lp.row(face_row + i, Sense::Le, self.cap);
                }
            }
            lp.cost(self.edges, -1.0);
        }
        if self.joints {
            self.joint_rows(problem, &mut lp);
        }
        Ok(lp)
    }

    /// `τ₀ⱼ + Σ βₖ (J_qᵀ eₖ)ⱼ ≤ limitⱼ` and `≥ −limitⱼ` for the limited joints.
    fn joint_rows(&self, problem: &ContactProblem<'_>, lp: &mut Simplex<'_>) {
        let Some(rows) = &problem.joints else { return };
        let n = rows.len();
        let mut r = 6;
        for j in (0..n).filter(|&j| rows.limit[j].is_finite()) {
            let mut col = 0;
            for (i, c) in problem.contacts.iter().enumerate() {
                let jac = &rows.columns[i * n + j];
                for k in 0..c.edge_count() {
                    let e = c.edge(k);
                    let v: f64 = (0..6).map(|a| jac[a] * e[a]).sum();
                    lp.set(r, col + k, v);
                    lp.set(r + 1, col + k, v);
                }
                col += c.edge_count();
            }
            lp.row(r, Sense::Le, rows.limit[j] - rows.tau0[j]);
            lp.row(r + 1, Sense::Ge, -rows.limit[j] - rows.tau0[j]);
            r += 2;
        }
    }

    /// The joint whose rows carry the largest phase-1 violation.
    fn worst_joint(&self, problem: &ContactProblem<'_>, lp: &Simplex<'_>) -> Option<(usize, f64)> {
        let rows = problem.joints.as_ref()?;
        let mut r = 6;
        let mut worst: Option<(usize, f64)> = None;
        for j in (0..rows.len()).filter(|&j| rows.limit[j].is_finite()) {
            let v = lp.violation(r).max(lp.violation(r + 1));
            if v > worst.map_or(0.0, |w| w.1) {
                worst = Some((j, v));
            }
            r += 2;
        }
        worst
    }

    /// Contact `i`'s wrench at the LP's solution (`relax`: the μ the LP was built with).
    fn wrench_of(
        problem: &ContactProblem<'_>,
        i: usize,
        lp: &Simplex<'_>,
        relax: Option<f64>,
    ) -> Wrench {
        let first: usize = problem.contacts[..i].iter().map(Contact::edge_count).sum();
        let c = relaxed(&problem.contacts[i], relax);
        let mut v = SVector::<f64, 6>::zeros();
        for k in 0..c.edge_count() {
            v += c.edge(k) * lp.value(first + k);
        }
        Wrench::from_vector(&v)
    }

    fn wrenches(problem: &ContactProblem<'_>, lp: &Simplex<'_>, out: &mut [Wrench]) {
        for (i, w) in out.iter_mut().enumerate() {
            *w = Layout::wrench_of(problem, i, lp, None);
        }
    }
}

/// The answer balances the load (to `1e-9` of it) and every wrench is inside its linearised
/// cone (to `1e-9` of the load): the check that no rounding accident is returned as a result.
fn verified(problem: &ContactProblem<'_>, out: &[Wrench]) -> bool {
    let scale = problem.load.scale();
    let inside = problem.contacts.iter().zip(out).all(|(c, w)| match c {
        Contact::Point(p) => p.contains(w, 1e-9 * scale),
        Contact::Sole(s) => s.contains(w, 1e-9),
    });
    inside && problem.balance_residual(out) <= 1e-9 * scale
}

/// The contact with friction `mu` instead of its own (the relaxed problem of the diagnosis).
fn relaxed(c: &Contact, relax: Option<f64>) -> Contact {
    let Some(mu) = relax else { return *c };
    // `with_mu` fails only for a negative or non-finite μ, which `mu` is not.
    match c {
        Contact::Point(p) => p.with_mu(mu).map_or(*c, Contact::Point),
        Contact::Sole(s) => s.with_mu(mu).map_or(*c, Contact::Sole),
    }
}

/// The figures of a solution.
pub(crate) fn report(
    problem: &ContactProblem<'_>,
    wrenches: &[Wrench],
    objective: f64,
    iterations: usize,
) -> Distribution {
    let mut slip_margin = f64::INFINITY;
    let mut most_loaded = (0, 0.0);
    let mut cop_nearest_edge: Option<(usize, f64)> = None;
    for (i, (c, w)) in problem.contacts.iter().zip(wrenches).enumerate() {
        slip_margin = slip_margin.min(c.slip_margin(w));
        let usage = c.friction_usage(w);
        if usage > most_loaded.1 {
            most_loaded = (i, usage);
        }
        if let Contact::Sole(s) = c {
            let d = s.cop_margin(w);
            if cop_nearest_edge.is_none_or(|(_, best)| d < best) {
                cop_nearest_edge = Some((i, d));
            }
        }
    }
    let joint_nearest_limit = problem.joints.and_then(|rows| {
        let mut worst: Option<(usize, f64)> = None;
        for j in 0..rows.len() {
            let ratio = super::num::abs(rows.torque(j, wrenches)) / rows.limit[j];
            if worst.is_none_or(|(_, best)| ratio > best) {
                worst = Some((j, ratio));
            }
        }
        worst
    });
    Distribution {
        objective,
        slip_margin,
        most_loaded,
        cop_nearest_edge,
        joint_nearest_limit,
        residual: problem.balance_residual(wrenches) / problem.load.scale(),
        iterations,
        warm_started: false,
    }
}
