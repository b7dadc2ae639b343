//! Force distribution with exact friction cones: a second-order cone program on Clarabel
//! (feature `socp`, needs `std`).
//!
//! The variables are the robot's point forces: one per point contact, four per sole (its
//! corners: a rectangle's contact wrench cone is exactly the sum of its corners' cones), and
//! the margin `t` for [`Objective::MaxMargin`]. Each point force `f` at a surface of outward
//! normal `n` lies in the cone `‖(f·t₁, f·t₂)‖ ≤ −μ n·f`; the balance, joint-limit and cap rows
//! are those of the pyramid LP ([`distribute`](super::distribute)), and a sole's margin is on
//! its resultant. Clarabel, a maintained interior-point conic solver, solves it to its
//! tolerances (its defaults, `1e-8`); the answer is then **polished**: the balance rows are
//! restored by the least-norm correction of the forces (a change of the order of Clarabel's
//! tolerance), so the balance residual is at rounding level, and the cones are checked again.
//!
//! Why Clarabel rather than a hand-written solver: exact second-order cones need an
//! interior-point (or conic active-set) method with certified infeasibility and robust step
//! control, which is a project of its own; Clarabel is pure Rust and has them.

use super::load::{Contact, ContactProblem, Objective};
use super::pyramid::{report, Distribution};
use crate::solve::{Infeasibility, SolveError};
use crate::Wrench;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, DefaultSolver, IPSolver, SolverStatus, SupportedConeT};
use nalgebra::{DMatrix, DVector, Vector3};

/// The relaxed friction of the diagnosis (as in the pyramid solver).
const RELAXED_MU: f64 = 1e3;

/// What [`distribute`] found, with Clarabel's figures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SocpDistribution {
    /// The same figures as the pyramid solver's (its `iterations` are Clarabel's).
    pub distribution: Distribution,
    /// `‖Σ wᵢ − load‖ / max(1, ‖load‖)` before polishing.
    pub residual_before_polish: f64,
    /// The largest cone violation after polishing (N; ≤ 0 when every cone holds).
    pub cone_violation: f64,
    /// Clarabel's solve time, s.
    pub solve_time: f64,
}

/// Contact wrenches within the exact friction cones that balance the load (and keep the joints
/// within their limits), optimal for `objective`; written to `out`.
///
/// ```
/// use statics_runtime::contact::socp::distribute;
/// use statics_runtime::contact::{Contact, ContactProblem, Load, Objective, PointContact};
/// use statics_runtime::Wrench;
/// use nalgebra::Vector3;
/// // A box on a 0.3 rad slope with μ = 0.5: margin μ W cos θ − W sin θ.
/// let n = Vector3::new(-(0.3f64).sin(), 0.0, (0.3f64).cos());
/// let contacts = [Contact::Point(PointContact::new(Vector3::zeros(), n, 0.5).unwrap())];
/// let load = Load::gravity(1.0, Vector3::zeros(), Vector3::new(0.0, 0.0, -9.81)).unwrap();
/// let mut out = [Wrench::zero()];
/// let objective = Objective::MaxMargin { normal_force_limit: f64::INFINITY };
/// let s = distribute(&ContactProblem::new(&contacts, load), objective, &mut out).unwrap();
/// let expected = 9.81 * (0.5 * (0.3f64).cos() - (0.3f64).sin());
/// assert!((s.distribution.objective - expected).abs() < 1e-7);
/// assert!(s.distribution.residual < 1e-12);
/// ```
///
/// # Errors
/// As the pyramid solver's; [`SolveError::NotConverged`] when Clarabel stops without an
/// answer.
pub fn distribute(
    problem: &ContactProblem<'_>,
    objective: Objective,
    out: &mut [Wrench],
) -> Result<SocpDistribution, SolveError> {
    problem.check(out.len())?;
    if let Objective::MaxMargin { normal_force_limit } = objective {
        if normal_force_limit.is_nan() || normal_force_limit <= 0.0 {
            return Err(SolveError::InvalidOption {
                what: "normal_force_limit must be positive",
            });
        }
    }
    if objective == Objective::MinTorqueSquared && problem.joints.is_none() {
        return Err(SolveError::InvalidOption {
            what: "MinTorqueSquared needs joint rows",
        });
    }
    let program = Program::new(problem, objective, true, None);
    let solved = program.solve()?;
    match solved.status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let before = program.write(&solved.x, out, problem);
            let residual_before_polish = before / problem.load.scale();
            let x = program.polish(&solved.x);
            program.write(&x, out, problem);
            let objective_value = program.objective_value(&x);
            let mut distribution = report(problem, out, objective_value, solved.iterations);
            distribution.objective = objective_value;
            Ok(SocpDistribution {
                distribution,
                residual_before_polish,
                cone_violation: program.cone_violation(&x),
                solve_time: solved.time,
            })
        }
        SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
            Err(diagnose(problem))
        }
        SolverStatus::DualInfeasible | SolverStatus::AlmostDualInfeasible => {
            Err(SolveError::InvalidOption {
                what: "the margin is unbounded (internal forces): give a finite normal_force_limit",
            })
        }
        _ => Err(SolveError::NotConverged {
            iterations: solved.iterations,
            residual: solved.residual,
        }),
    }
}

/// Joint limit, slip or missing support (the pyramid solver's rules, with exact cones).
fn diagnose(problem: &ContactProblem<'_>) -> SolveError {
    let feasible = |joints: bool, relax: Option<f64>| -> Option<(Program, Vec<f64>)> {
        let p = Program::new(problem, Objective::MinNormalForce, joints, relax);
        let s = p.solve().ok()?;
        matches!(s.status, SolverStatus::Solved | SolverStatus::AlmostSolved).then_some((p, s.x))
    };
    let mut out = vec![Wrench::zero(); problem.contacts.len()];
    if let Some(rows) = problem.joints {
        if let Some((p, x)) = feasible(false, None) {
            p.write(&x, &mut out, problem);
            let (mut index, mut violation) = (0, f64::NEG_INFINITY);
            for j in 0..rows.len() {
                let excess = rows.torque(j, &out).abs() - rows.limit[j];
                if excess > violation {
                    (index, violation) = (j, excess);
                }
            }
            return SolveError::ContactsInfeasible {
                cause: Infeasibility::JointLimit,
                index,
                violation,
            };
        }
    }
    if let Some((p, x)) = feasible(false, Some(RELAXED_MU)) {
        p.write(&x, &mut out, problem);
        let mut worst = (0, 0.0);
        for (i, (c, w)) in problem.contacts.iter().zip(&out).enumerate() {
            let usage = c.friction_usage(w);
            if usage > worst.1 {
                worst = (i, usage);
            }
        }
        return SolveError::ContactsInfeasible {
            cause: Infeasibility::Slipping,
            index: worst.0,
            violation: worst.1,
        };
    }
    // No pushes balance the load even with μ = 10³: which balance row is missed is the
    // pyramid solver's phase 1 answer (a phase 1 is what an LP has and a conic solver lacks).
    let (index, violation) = unsupported_row(problem);
    SolveError::ContactsInfeasible {
        cause: Infeasibility::Unsupported,
        index,
        violation,
    }
}

/// The balance row the pyramid solver's phase 1 blames, and its violation.
fn unsupported_row(problem: &ContactProblem<'_>) -> (usize, f64) {
    let objective = Objective::MinNormalForce;
    let mut cells = vec![0.0; super::Workspace::cells_needed(problem, objective)];
    let mut index = vec![0; super::Workspace::index_needed(problem, objective)];
    let mut out = vec![Wrench::zero(); problem.contacts.len()];
    let plain = ContactProblem {
        joints: None,
        ..*problem
    };
    let mut ws = super::Workspace::new(&mut cells, &mut index);
    match super::distribute(&plain, objective, &mut ws, &mut out) {
        Err(SolveError::ContactsInfeasible {
            index, violation, ..
        }) => (index, violation),
        // The exact cones and the pyramids disagree only near a cone's boundary: no row to
        // blame beyond the solver's tolerance.
        _ => (0, 0.0),
    }
}

/// One force point: a point contact, or a sole's corner.
#[derive(Clone, Copy)]
struct ForcePoint {
    contact: usize,
    /// Offset from the contact's reference point, m.
    offset: Vector3<f64>,
    normal: Vector3<f64>,
    tangents: [Vector3<f64>; 2],
    mu: f64,
}

/// Clarabel's answer.
struct Solved {
    x: Vec<f64>,
    status: SolverStatus,
    iterations: usize,
    residual: f64,
    time: f64,
}

/// The conic program `min ½xᵀPx + qᵀx, A x + s = b, s ∈ K`, dense (the problems are small).
struct Program {
    points: Vec<ForcePoint>,
    /// Column of `t`, when the objective is the margin.
    margin: Option<usize>,
    p: DMatrix<f64>,
    q: DVector<f64>,
    /// Constant part of the objective (`Σ wⱼ τ₀ⱼ²`).
    constant: f64,
    a: DMatrix<f64>,
    b: DVector<f64>,
    cones: Vec<SupportedConeT<f64>>,
    /// The load: the right-hand side of the balance rows (the first six of `A`).
    load: DVector<f64>,
}

impl Program {
    fn new(
        problem: &ContactProblem<'_>,
        objective: Objective,
        joints: bool,
        relax: Option<f64>,
    ) -> Self {
        let points = force_points(problem.contacts, relax);
        let n_f = 3 * points.len();
        let margin = matches!(objective, Objective::MaxMargin { .. }).then_some(n_f);
        let n = n_f + usize::from(margin.is_some());
        let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
        let mut cones = Vec::new();
        // Balance: Σ [f; (r + offset) × f] = load (zero cone).
        let load = problem.load.wrench();
        for r in 0..6 {
            let mut row = vec![0.0; n];
            for (k, fp) in points.iter().enumerate() {
                let lever = problem.contacts[fp.contact].reference() + fp.offset;
                for axis in 0..3 {
                    let e = Vector3::ith(axis, 1.0);
                    let w = if r < 3 { e[r] } else { lever.cross(&e)[r - 3] };
                    row[3 * k + axis] = w;
                }
            }
            rows.push((row, load[r]));
        }
        cones.push(SupportedConeT::ZeroConeT(6));
        let mut nonneg = 0;
        if joints {
            nonneg += joint_rows(problem, &points, n, &mut rows);
        }
        if let (Objective::MaxMargin { normal_force_limit }, Some(t)) = (objective, margin) {
            // t ≥ 0: a negative margin would be a force outside its cone.
            let mut row = vec![0.0; n];
            row[t] = -1.0;
            rows.push((row, 0.0));
            nonneg += 1;
            if normal_force_limit.is_finite() {
                for i in 0..problem.contacts.len() {
                    // cap − f_n ≥ 0 with f_n = −Σ n·f over the contact's points.
                    let mut row = vec![0.0; n];
                    for (k, fp) in points.iter().enumerate().filter(|(_, p)| p.contact == i) {
                        for axis in 0..3 {
                            row[3 * k + axis] = -fp.normal[axis];
                        }
                    }
                    rows.push((row, normal_force_limit));
                    nonneg += 1;
                }
            }
        }
        if nonneg > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(nonneg));
        }
        friction_cones(problem, &points, margin, n, &mut rows, &mut cones);
        let m = rows.len();
        let mut a = DMatrix::zeros(m, n);
        let mut b = DVector::zeros(m);
        for (r, (row, rhs)) in rows.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                a[(r, c)] = *v;
            }
            b[r] = *rhs;
        }
        let (p, q, constant) = cost(problem, objective, &points, n, margin);
        Program {
            points,
            margin,
            p,
            q,
            constant,
            a,
            b,
            cones,
            load: DVector::from_column_slice(load.as_slice()),
        }
    }

    fn solve(&self) -> Result<Solved, SolveError> {
        // Clarabel's own tolerances (1e-8) and iteration limit (200): tighter tolerances
        // (1e-10) took 15% longer, and the polish below restores the balance rows to rounding
        // either way. No equilibration and no iterative refinement: these programs are a few
        // dozen unknowns in newtons and metres, and on the 56 solves of the contact tests both
        // took the same iterations (402 against 406), the same verdicts (50 solved, 5 primal
        // and 1 dual infeasible) and the same optima (cvxpy within 1.2e-8 against 5.3e-8), in
        // 0.66–0.80 of the time (`docs/performance.md` §6).
        let settings = DefaultSettings {
            verbose: false,
            equilibrate_enable: false,
            iterative_refinement_enable: false,
            ..DefaultSettings::default()
        };
        let p = csc(&self.p, true);
        let a = csc(&self.a, false);
        let mut solver = DefaultSolver::new(
            &p,
            self.q.as_slice(),
            &a,
            self.b.as_slice(),
            &self.cones,
            settings,
        )
        .map_err(|_| SolveError::InvalidOption {
            what: "the conic program is malformed",
        })?;
        solver.solve();
        let s = &solver.solution;
        Ok(Solved {
            x: s.x.clone(),
            status: s.status,
            iterations: s.iterations as usize,
            residual: s.r_prim.max(s.r_dual),
            time: s.solve_time,
        })
    }

    /// The least-norm change of the forces that restores the balance rows exactly
    /// (`x − M⁺ (M x − load)`, with the pseudo-inverse: the six rows are dependent for fewer
    /// than three points).
    fn polish(&self, x: &[f64]) -> Vec<f64> {
        let m = self.a.rows(0, 6).clone_owned();
        let x0 = DVector::from_column_slice(x);
        let r = &m * &x0 - &self.load;
        match m.pseudo_inverse(1e-12 * (1.0 + self.load.norm())) {
            // The margin's column is zero in the balance rows, so `t` is left as it was.
            Ok(pinv) => (x0 - pinv * r).as_slice().to_vec(),
            Err(_) => x.to_vec(),
        }
    }

    /// Writes the contact wrenches; returns the balance residual norm.
    fn write(&self, x: &[f64], out: &mut [Wrench], problem: &ContactProblem<'_>) -> f64 {
        out.fill(Wrench::zero());
        for (k, fp) in self.points.iter().enumerate() {
            let f = Vector3::new(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
            out[fp.contact].force += f;
            out[fp.contact].moment += fp.offset.cross(&f);
        }
        problem.balance_residual(out)
    }

    fn objective_value(&self, x: &[f64]) -> f64 {
        let x = DVector::from_column_slice(x);
        let value = 0.5 * x.dot(&(&self.p * &x)) + self.q.dot(&x) + self.constant;
        match self.margin {
            Some(_) => -value,
            None => value,
        }
    }

    /// `max over points of ‖f_t‖ − μ f_n` (the margin `t` is in the cone rows, not here).
    fn cone_violation(&self, x: &[f64]) -> f64 {
        let mut worst = f64::NEG_INFINITY;
        for (k, fp) in self.points.iter().enumerate() {
            let f = Vector3::new(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
            let ft = (fp.tangents[0].dot(&f).powi(2) + fp.tangents[1].dot(&f).powi(2)).sqrt();
            worst = worst.max(ft + fp.mu * fp.normal.dot(&f));
        }
        worst
    }
}

fn force_points(contacts: &[Contact], relax: Option<f64>) -> Vec<ForcePoint> {
    let mut points = Vec::new();
    for (i, c) in contacts.iter().enumerate() {
        let mu = relax.unwrap_or(c.mu());
        let (normal, tangents) = (c.normal(), c.tangents());
        match c {
            Contact::Point(_) => points.push(ForcePoint {
                contact: i,
                offset: Vector3::zeros(),
                normal,
                tangents,
                mu,
            }),
            Contact::Sole(s) => {
                for corner in s.corners() {
                    points.push(ForcePoint {
                        contact: i,
                        offset: corner - s.center(),
                        normal,
                        tangents,
                        mu,
                    });
                }
            }
        }
    }
    points
}

/// `aⱼ` with `τⱼ = τ₀ⱼ + aⱼᵀ x`: a point force at offset `r` from its contact's reference point
/// contributes `col_f·f + col_m·(r × f) = (col_f + col_m × r)·f`.
fn torque_row(problem: &ContactProblem<'_>, points: &[ForcePoint], n: usize, j: usize) -> Vec<f64> {
    let rows = problem.joints.as_ref().map_or(0, |r| r.len());
    let mut a = vec![0.0; n];
    let Some(jr) = &problem.joints else { return a };
    for (k, fp) in points.iter().enumerate() {
        let col = &jr.columns[fp.contact * rows + j];
        let cf = Vector3::new(col[0], col[1], col[2]);
        let cm = Vector3::new(col[3], col[4], col[5]);
        let g = cf + cm.cross(&fp.offset);
        for axis in 0..3 {
            a[3 * k + axis] = g[axis];
        }
    }
    a
}

/// `limit ∓ (τ₀ + aᵀx) ≥ 0` for the limited joints; returns the number of rows.
fn joint_rows(
    problem: &ContactProblem<'_>,
    points: &[ForcePoint],
    n: usize,
    rows: &mut Vec<(Vec<f64>, f64)>,
) -> usize {
    let Some(jr) = &problem.joints else { return 0 };
    let mut count = 0;
    for j in (0..jr.len()).filter(|&j| jr.limit[j].is_finite()) {
        let a = torque_row(problem, points, n, j);
        rows.push((a.clone(), jr.limit[j] - jr.tau0[j]));
        rows.push((a.iter().map(|v| -v).collect(), jr.limit[j] + jr.tau0[j]));
        count += 2;
    }
    count
}

/// One second-order cone per point (`s = (−μ n·f − t, t₁·f, t₂·f)`, `t` only for points of
/// point contacts) and, with a margin, one per sole on its resultant.
fn friction_cones(
    problem: &ContactProblem<'_>,
    points: &[ForcePoint],
    margin: Option<usize>,
    n: usize,
    rows: &mut Vec<(Vec<f64>, f64)>,
    cones: &mut Vec<SupportedConeT<f64>>,
) {
    let cone = |members: &[usize], with_margin: bool, rows: &mut Vec<(Vec<f64>, f64)>| {
        let fp = points[members[0]];
        // s = b − A x: A row 0 = μ nᵀ (+1 on t), rows 1–2 = −tₖᵀ, b = 0.
        let mut r0 = vec![0.0; n];
        let mut r1 = vec![0.0; n];
        let mut r2 = vec![0.0; n];
        for &k in members {
            for axis in 0..3 {
                r0[3 * k + axis] = fp.mu * fp.normal[axis];
                r1[3 * k + axis] = -fp.tangents[0][axis];
                r2[3 * k + axis] = -fp.tangents[1][axis];
            }
        }
        if let (true, Some(t)) = (with_margin, margin) {
            r0[t] = 1.0;
        }
        rows.push((r0, 0.0));
        rows.push((r1, 0.0));
        rows.push((r2, 0.0));
    };
    for (i, c) in problem.contacts.iter().enumerate() {
        let members: Vec<usize> = (0..points.len())
            .filter(|&k| points[k].contact == i)
            .collect();
        let is_point = matches!(c, Contact::Point(_));
        for &k in &members {
            cone(&[k], is_point, rows);
            cones.push(SupportedConeT::SecondOrderConeT(3));
        }
        if !is_point && margin.is_some() {
            cone(&members, true, rows);
            cones.push(SupportedConeT::SecondOrderConeT(3));
        }
    }
}

/// `(P, q, constant)` of the objective (the margin is maximised as `min −t`).
fn cost(
    problem: &ContactProblem<'_>,
    objective: Objective,
    points: &[ForcePoint],
    n: usize,
    margin: Option<usize>,
) -> (DMatrix<f64>, DVector<f64>, f64) {
    let mut p = DMatrix::zeros(n, n);
    let mut q = DVector::zeros(n);
    let mut constant = 0.0;
    match objective {
        Objective::MinNormalForce => {
            for (k, fp) in points.iter().enumerate() {
                let w = problem.contact_weight(fp.contact);
                for axis in 0..3 {
                    q[3 * k + axis] = -w * fp.normal[axis];
                }
            }
        }
        Objective::MaxMargin { .. } => {
            if let Some(t) = margin {
                q[t] = -1.0;
            }
        }
        Objective::MinForceSquared => {
            for (k, fp) in points.iter().enumerate() {
                let w = problem.contact_weight(fp.contact);
                for axis in 0..3 {
                    p[(3 * k + axis, 3 * k + axis)] = 2.0 * w;
                }
            }
        }
        Objective::MinTorqueSquared => {
            let nj = problem.joints.map_or(0, |r| r.len());
            for j in 0..nj {
                let a = DVector::from_vec(torque_row(problem, points, n, j));
                let w = problem.joint_weight(j);
                let tau0 = problem.joints.map_or(0.0, |r| r.tau0[j]);
                p += &a * a.transpose() * (2.0 * w);
                q += &a * (2.0 * w * tau0);
                constant += w * tau0 * tau0;
            }
        }
    }
    (p, q, constant)
}

/// A dense matrix as Clarabel's CSC (the upper triangle only for `P`).
fn csc(m: &DMatrix<f64>, upper: bool) -> CscMatrix<f64> {
    let (mut rows, mut cols, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    for c in 0..m.ncols() {
        for r in 0..m.nrows() {
            if m[(r, c)] != 0.0 && (!upper || r <= c) {
                rows.push(r);
                cols.push(c);
                vals.push(m[(r, c)]);
            }
        }
    }
    CscMatrix::new_from_triplets(m.nrows(), m.ncols(), rows, cols, vals)
}
