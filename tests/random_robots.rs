//! Random robots through the generated code (issue 17): the robots that
//! `tests/random/generate.py` writes into `tests/random/robots.rs` (regenerate with
//! `python3 tests/random/generate.py`), each a derived struct and the same robot from
//! `statics_reference`'s builder.
//!
//! Every robot goes through [`common::check_robot`] on 20 configurations (potential and its
//! parts, gravity torque, stiffness, poses, rotations and Jacobians against the reference,
//! derivatives against finite differences, `evaluate` and `actuator_torque`), and then through
//! the checks the reference cannot do alone, since it has no constraints: each row of `φ` and
//! each contact normal against the kind's formula evaluated on the REFERENCE's frame poses
//! (written here, below), `J_φ` against finite differences of those formulas, the row names,
//! unilateral flags and joint limits, and `actuator_torque` against the reference's
//! `g + Σ Jᵀw` plus `J_φᵀλ`.
//!
//! `STATICS_FIGURES=1 cargo test --test random_robots -- --nocapture` prints the robot count
//! and the worst relative error of each function family, with the robot where it occurred.

mod common;

#[rustfmt::skip] // Generated; `python3 tests/random/generate.py` writes it.
#[path = "random/robots.rs"]
mod robots;

use common::{relative_error, FD_TOLERANCE, REFERENCE_TOLERANCE, STEP};
use constrained_statics::nalgebra::{SMatrix, SVector};
use constrained_statics::{ConstrainedStatics, Wrench};
use statics_reference::{RefRobot, SplitMix64};
use std::collections::BTreeMap;
use std::marker::PhantomData;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Configurations per robot.
const CONFIGS: usize = 20;

/// What the generator knows about a robot beyond its two descriptions.
pub struct Spec {
    pub name: &'static str,
    /// Seed of the robot's configurations.
    pub seed: u64,
    /// The constraint rows' names, in `φ` order.
    pub constraint_names: &'static [&'static str],
    /// Which rows are unilateral contacts.
    pub unilateral: &'static [bool],
    /// `(lower, upper)` of each coordinate (infinite when absent).
    pub limits: &'static [(f64, f64)],
    pub wrench_frames: &'static [&'static str],
}

pub use common::rows::*;

// ---------------------------------------------------------------------------------------------
// The generated functions behind one object-safe interface, so that the comparisons below are
// compiled once rather than once per robot. Matrices are column-major `Vec`s.

/// The fused evaluation, as vectors.
struct Fused {
    potential: f64,
    gravity_torque: Vec<f64>,
    constraints: Vec<f64>,
    constraint_jacobian: Vec<f64>,
    site_jacobians: Vec<Vec<f64>>,
    actuator_torque: Vec<f64>,
}

trait Probe {
    fn dof(&self) -> usize;
    fn rows(&self) -> usize;
    fn frame_names(&self) -> &'static [&'static str];
    fn joint_names(&self) -> Vec<&'static str>;
    fn constraint_names(&self) -> Vec<&'static str>;
    fn unilateral(&self) -> Vec<bool>;
    fn limits(&self) -> Vec<(f64, f64)>;
    fn wrench_frames(&self) -> Vec<&'static str>;
    /// Weight, springs, total.
    fn potentials(&self, q: &[f64]) -> [f64; 3];
    /// Weight, springs, total (`gravity_torque`).
    fn torques(&self, q: &[f64]) -> [Vec<f64>; 3];
    /// `gravity_stiffness`, `spring_stiffness`.
    fn stiffnesses(&self, q: &[f64]) -> [Vec<f64>; 2];
    /// Position, rotation, Jacobian of frame `i` of `FRAME_NAMES`.
    fn frame(&self, i: usize, q: &[f64]) -> [Vec<f64>; 3];
    fn constraints(&self, q: &[f64]) -> Vec<f64>;
    fn normals(&self, q: &[f64]) -> Vec<f64>;
    fn constraint_jacobian(&self, q: &[f64]) -> Vec<f64>;
    fn curvature(&self, q: &[f64], lambda: &[f64]) -> Vec<f64>;
    fn wrench_torque(&self, q: &[f64], w: &[[f64; 6]]) -> Vec<f64>;
    fn wrench_stiffness(&self, q: &[f64], w: &[[f64; 6]]) -> Vec<f64>;
    /// `frame_wrench_torque` at wrench site `site`.
    fn site_wrench_torque(&self, site: usize, q: &[f64], w: &[f64; 6]) -> Vec<f64>;
    fn actuator_torque(&self, q: &[f64], w: &[[f64; 6]], lambda: &[f64]) -> Vec<f64>;
    fn evaluate(&self, q: &[f64], w: &[[f64; 6]], lambda: &[f64]) -> Fused;
}

struct Generated<'a, R, const N: usize, const K: usize, const W: usize>(
    &'a R,
    PhantomData<([(); N], [(); K], [(); W])>,
);

fn wrenches<const W: usize>(w: &[[f64; 6]]) -> [Wrench; W] {
    core::array::from_fn(|i| Wrench::from_vector(&SVector::from(w[i])))
}

fn v<const M: usize, const C: usize>(m: SMatrix<f64, M, C>) -> Vec<f64> {
    m.as_slice().to_vec()
}

impl<R, const N: usize, const K: usize, const W: usize> Probe for Generated<'_, R, N, K, W>
where
    R: ConstrainedStatics<N, K, W>,
{
    fn dof(&self) -> usize {
        N
    }
    fn rows(&self) -> usize {
        K
    }
    fn frame_names(&self) -> &'static [&'static str] {
        R::FRAME_NAMES
    }
    fn joint_names(&self) -> Vec<&'static str> {
        R::JOINT_NAMES.to_vec()
    }
    fn constraint_names(&self) -> Vec<&'static str> {
        R::CONSTRAINT_NAMES.to_vec()
    }
    fn unilateral(&self) -> Vec<bool> {
        R::UNILATERAL.to_vec()
    }
    fn limits(&self) -> Vec<(f64, f64)> {
        R::JOINT_LIMITS.iter().map(|l| (l.lower, l.upper)).collect()
    }
    fn wrench_frames(&self) -> Vec<&'static str> {
        R::WRENCH_FRAMES.to_vec()
    }
    fn potentials(&self, q: &[f64]) -> [f64; 3] {
        let q = SVector::<f64, N>::from_column_slice(q);
        let r = self.0;
        [
            r.weight_potential(&q),
            r.spring_potential(&q),
            r.potential(&q),
        ]
    }
    fn torques(&self, q: &[f64]) -> [Vec<f64>; 3] {
        let q = SVector::<f64, N>::from_column_slice(q);
        let r = self.0;
        [
            v(r.weight_torque(&q)),
            v(r.spring_torque(&q)),
            v(r.gravity_torque(&q)),
        ]
    }
    fn stiffnesses(&self, q: &[f64]) -> [Vec<f64>; 2] {
        let q = SVector::<f64, N>::from_column_slice(q);
        [
            v(self.0.gravity_stiffness(&q)),
            v(self.0.spring_stiffness(&q)),
        ]
    }
    fn frame(&self, i: usize, q: &[f64]) -> [Vec<f64>; 3] {
        let q = SVector::<f64, N>::from_column_slice(q);
        let f = R::frame(R::FRAME_NAMES[i]).expect("listed frame");
        [
            v(self.0.frame_position(f, &q)),
            v(self.0.frame_rotation(f, &q)),
            v(self.0.frame_jacobian(f, &q)),
        ]
    }
    fn constraints(&self, q: &[f64]) -> Vec<f64> {
        v(self.0.constraints(&SVector::from_column_slice(q)))
    }
    fn normals(&self, q: &[f64]) -> Vec<f64> {
        v(self.0.contact_normals(&SVector::from_column_slice(q)))
    }
    fn constraint_jacobian(&self, q: &[f64]) -> Vec<f64> {
        v(self.0.constraint_jacobian(&SVector::from_column_slice(q)))
    }
    fn curvature(&self, q: &[f64], lambda: &[f64]) -> Vec<f64> {
        v(self.0.constraint_curvature(
            &SVector::from_column_slice(q),
            &SVector::from_column_slice(lambda),
        ))
    }
    fn wrench_torque(&self, q: &[f64], w: &[[f64; 6]]) -> Vec<f64> {
        v(self
            .0
            .wrench_torque(&SVector::from_column_slice(q), &wrenches(w)))
    }
    fn wrench_stiffness(&self, q: &[f64], w: &[[f64; 6]]) -> Vec<f64> {
        v(self
            .0
            .wrench_stiffness(&SVector::from_column_slice(q), &wrenches(w)))
    }
    fn site_wrench_torque(&self, site: usize, q: &[f64], w: &[f64; 6]) -> Vec<f64> {
        let f = R::frame(R::WRENCH_FRAMES[site]).expect("wrench frame");
        let w = Wrench::from_vector(&SVector::from(*w));
        v(self
            .0
            .frame_wrench_torque(f, &SVector::from_column_slice(q), &w))
    }
    fn actuator_torque(&self, q: &[f64], w: &[[f64; 6]], lambda: &[f64]) -> Vec<f64> {
        v(self.0.actuator_torque(
            &SVector::from_column_slice(q),
            &wrenches(w),
            &SVector::from_column_slice(lambda),
        ))
    }
    fn evaluate(&self, q: &[f64], w: &[[f64; 6]], lambda: &[f64]) -> Fused {
        let e = self.0.evaluate(
            &SVector::from_column_slice(q),
            &wrenches(w),
            &SVector::from_column_slice(lambda),
        );
        Fused {
            potential: e.potential,
            gravity_torque: v(e.gravity_torque),
            constraints: v(e.constraints),
            constraint_jacobian: v(e.constraint_jacobian),
            site_jacobians: e.site_jacobians.iter().map(|j| v(*j)).collect(),
            actuator_torque: v(e.actuator_torque),
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Worst errors per function family.

/// The worst relative error seen in each family, with the robot it was seen on.
#[derive(Default)]
pub struct Stats {
    worst: BTreeMap<&'static str, (f64, &'static str)>,
    robots: usize,
    configurations: usize,
    rows: usize,
    failures: Vec<String>,
}

/// Each family's tolerance (the comparisons of `check_robot`, and those of this file).
const FAMILIES: &[(&str, f64)] = &[
    (
        "potential (weight, springs, total) vs reference",
        REFERENCE_TOLERANCE,
    ),
    (
        "torque g (weight, springs, total) vs reference",
        REFERENCE_TOLERANCE,
    ),
    ("frame_position vs reference", REFERENCE_TOLERANCE),
    ("frame_rotation vs reference", REFERENCE_TOLERANCE),
    (
        "frame_jacobian vs reference (per block)",
        REFERENCE_TOLERANCE,
    ),
    ("frame_jacobian linear rows vs FD of position", FD_TOLERANCE),
    ("gravity_torque vs FD of potential", FD_TOLERANCE),
    ("gravity_stiffness vs FD of gravity_torque", FD_TOLERANCE),
    ("spring_stiffness vs FD of spring_torque", FD_TOLERANCE),
    ("wrench_torque vs reference Σ Jᵀw", REFERENCE_TOLERANCE),
    ("frame_wrench_torque vs reference Jᵀw", REFERENCE_TOLERANCE),
    ("wrench_stiffness vs FD of wrench_torque", FD_TOLERANCE),
    (
        "constraints φ vs formulas on reference poses",
        REFERENCE_TOLERANCE,
    ),
    (
        "contact_normals vs formulas on reference poses",
        REFERENCE_TOLERANCE,
    ),
    ("constraint_jacobian vs FD of constraints", FD_TOLERANCE),
    (
        "constraint_jacobian vs FD of reference formulas",
        FD_TOLERANCE,
    ),
    ("constraint_curvature vs FD of J_φᵀλ", FD_TOLERANCE),
    ("evaluate vs separate functions", 1e-13),
    ("actuator_torque vs g + ΣJᵀw + J_φᵀλ (generated)", 1e-12),
    ("actuator_torque vs reference g + ΣJᵀw, J_φᵀλ", FD_TOLERANCE),
];

impl Stats {
    /// Records the error of `family` on `robot` and fails when it exceeds the tolerance (`run`
    /// adds the robot's name to the message).
    fn record(&mut self, family: &'static str, robot: &'static str, what: &str, error: f64) {
        let tolerance = FAMILIES
            .iter()
            .find(|(f, _)| *f == family)
            .map(|(_, t)| *t)
            .expect("a listed family");
        let entry = self.worst.entry(family).or_insert((0.0, robot));
        if error > entry.0 || error.is_nan() {
            *entry = (error, robot);
        }
        assert!(
            error <= tolerance,
            "{family}: {what}: relative error {error:e} above {tolerance:e}"
        );
    }

    /// Records `relative_error(a, b)` (see [`Stats::record`]).
    fn compare(
        &mut self,
        robot: &'static str,
        family: &'static str,
        what: &str,
        a: &[f64],
        b: &[f64],
    ) {
        self.record(family, robot, what, relative_error(a, b));
    }

    fn report(&self) -> String {
        let mut s = format!(
            "{} random robots, {} configurations, {} constraint rows\n",
            self.robots, self.configurations, self.rows
        );
        for (family, tolerance) in FAMILIES {
            match self.worst.get(family) {
                Some((e, robot)) => {
                    s += &format!(
                        "  {family:<52} worst {e:9.2e} ({robot}), tolerance {tolerance:.0e}\n"
                    )
                }
                None => s += &format!("  {family:<52} not exercised\n"),
            }
        }
        s
    }
}

/// `relative_error` with Jacobian blocks measured as `assert_jacobian_blocks` does: rows
/// 0–2 and 3–5 each against their own scale (at least 1e-6 of the whole matrix).
fn block_error(n: usize, ours: &[f64], theirs: &[f64]) -> f64 {
    let whole = ours
        .iter()
        .chain(theirs)
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let mut worst = 0.0f64;
    for rows in [0..3, 3..6] {
        let pick = |m: &[f64]| -> Vec<f64> {
            rows.clone()
                .flat_map(|r| (0..n).map(move |c| m[c * 6 + r]))
                .collect()
        };
        let (a, b) = (pick(ours), pick(theirs));
        let scale = a.iter().chain(&b).fold(1e-6 * whole, |m, x| m.max(x.abs()));
        for (x, y) in a.iter().zip(&b) {
            worst = worst.max((x - y).abs() / scale);
        }
    }
    worst
}

/// Central differences of `f` at `q`, as a column-major `len × n` matrix.
fn fd(q: &[f64], f: &dyn Fn(&[f64]) -> Vec<f64>) -> Vec<f64> {
    let mut out = Vec::new();
    for j in 0..q.len() {
        let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
        qp[j] += STEP;
        qm[j] -= STEP;
        let (fp, fm) = (f(&qp), f(&qm));
        out.extend(fp.iter().zip(&fm).map(|(a, b)| (a - b) / (2.0 * STEP)));
    }
    out
}

/// `Aᵀ x` for a column-major `rows × cols` matrix `a`.
fn transpose_times(a: &[f64], rows: usize, cols: usize, x: &[f64]) -> Vec<f64> {
    (0..cols)
        .map(|c| (0..rows).map(|r| a[c * rows + r] * x[r]).sum())
        .collect()
}

fn add(a: &[f64], b: &[f64]) -> Vec<f64> {
    a.iter().zip(b).map(|(x, y)| x + y).collect()
}

/// `φ` and normals (3 per row, column-major) of the expected rows.
fn split(rows: &[Row]) -> (Vec<f64>, Vec<f64>) {
    let phi = rows.iter().map(|r| r.0).collect();
    let normals = rows.iter().flat_map(|r| r.1).collect();
    (phi, normals)
}

/// The checks of this file on one robot (after `check_robot`).
fn measure(
    p: &dyn Probe,
    reference: &RefRobot,
    spec: &Spec,
    expected: &dyn Fn(&RefRobot, &[f64]) -> Vec<Row>,
    stats: &mut Stats,
) {
    let name = spec.name;
    let (n, k) = (p.dof(), p.rows());
    assert_eq!(
        p.joint_names(),
        reference.coordinate_names(),
        "{name}: joints"
    );
    assert_eq!(p.constraint_names(), spec.constraint_names, "{name}: rows");
    assert_eq!(p.unilateral(), spec.unilateral, "{name}: unilateral rows");
    assert_eq!(p.limits(), spec.limits, "{name}: joint limits");
    assert_eq!(
        p.wrench_frames(),
        spec.wrench_frames,
        "{name}: wrench sites"
    );
    stats.robots += 1;
    stats.rows += k;
    // Other draws than check_robot's (which uses `spec.seed` itself).
    let mut rng = SplitMix64::new(spec.seed ^ 0xA5A5_A5A5);
    for _ in 0..CONFIGS {
        stats.configurations += 1;
        let q = reference.random_configuration(&mut rng);
        let lambda: Vec<f64> = (0..k).map(|_| rng.uniform(-50.0, 50.0)).collect();
        let w: Vec<[f64; 6]> = spec
            .wrench_frames
            .iter()
            .map(|_| core::array::from_fn(|_| rng.uniform(-20.0, 20.0)))
            .collect();
        // Potential and torques against the reference.
        let [vw, vs, v] = p.potentials(&q);
        let family = "potential (weight, springs, total) vs reference";
        stats.compare(name, family, "weight", &[vw], &[reference.potential(&q)]);
        stats.compare(
            name,
            family,
            "springs",
            &[vs],
            &[reference.spring_potential(&q)],
        );
        stats.compare(
            name,
            family,
            "total",
            &[v],
            &[reference.total_potential(&q)],
        );
        let [tw, ts, g] = p.torques(&q);
        let family = "torque g (weight, springs, total) vs reference";
        stats.compare(
            name,
            family,
            "weight",
            &tw,
            reference.gravity_torque(&q).as_slice(),
        );
        stats.compare(
            name,
            family,
            "springs",
            &ts,
            reference.spring_torque(&q).as_slice(),
        );
        stats.compare(
            name,
            family,
            "total",
            &g,
            reference.total_torque(&q).as_slice(),
        );

        // Frames.
        for (i, frame) in p.frame_names().iter().enumerate() {
            let [x, r, j] = p.frame(i, &q);
            let pose = reference.frame_pose(frame, &q).expect("reference frame");
            stats.compare(
                name,
                "frame_position vs reference",
                frame,
                &x,
                pose.translation.vector.as_slice(),
            );
            let rref = pose.rotation.to_rotation_matrix();
            stats.compare(
                name,
                "frame_rotation vs reference",
                frame,
                &r,
                rref.matrix().as_slice(),
            );
            let jref = reference.frame_jacobian(frame, &q).expect("reference");
            stats.record(
                "frame_jacobian vs reference (per block)",
                name,
                frame,
                block_error(n, &j, jref.as_slice()),
            );
            let fd_x = fd(&q, &|q| p.frame(i, q)[0].clone());
            let linear: Vec<f64> = (0..n).flat_map(|c| j[c * 6..c * 6 + 3].to_vec()).collect();
            stats.record(
                "frame_jacobian linear rows vs FD of position",
                name,
                frame,
                relative_error(&linear, &fd_x),
            );
        }

        // Derivatives of the potential.
        let [h, hs] = p.stiffnesses(&q);
        let fd_v = fd(&q, &|q| vec![p.potentials(q)[2]]);
        stats.compare(name, "gravity_torque vs FD of potential", "g", &g, &fd_v);
        let fd_g = fd(&q, &|q| p.torques(q)[2].clone());
        stats.compare(
            name,
            "gravity_stiffness vs FD of gravity_torque",
            "∇²V",
            &h,
            &fd_g,
        );
        let fd_s = fd(&q, &|q| p.torques(q)[1].clone());
        stats.compare(
            name,
            "spring_stiffness vs FD of spring_torque",
            "∇²V_s",
            &hs,
            &fd_s,
        );

        // Wrenches.
        let wt = p.wrench_torque(&q, &w);
        let mut wt_ref = vec![0.0; n];
        for (site, (frame, ws)) in spec.wrench_frames.iter().zip(&w).enumerate() {
            let jref = reference.frame_jacobian(frame, &q).expect("reference");
            let one = transpose_times(jref.as_slice(), 6, n, ws);
            stats.compare(
                name,
                "frame_wrench_torque vs reference Jᵀw",
                frame,
                &p.site_wrench_torque(site, &q, ws),
                &one,
            );
            wt_ref = add(&wt_ref, &one);
        }
        stats.compare(
            name,
            "wrench_torque vs reference Σ Jᵀw",
            "Σ Jᵀw",
            &wt,
            &wt_ref,
        );
        let fd_w = fd(&q, &|q| p.wrench_torque(q, &w));
        stats.compare(
            name,
            "wrench_stiffness vs FD of wrench_torque",
            "∂ΣJᵀw/∂q",
            &p.wrench_stiffness(&q, &w),
            &fd_w,
        );

        // Constraints against the kinds' formulas on the reference's poses.
        let phi = p.constraints(&q);
        let rows = expected(reference, &q);
        assert_eq!(rows.len(), k, "{name}: expected rows");
        let (phi_ref, normals_ref) = split(&rows);
        let normals = p.normals(&q);
        for r in 0..k {
            let row = spec.constraint_names[r];
            stats.compare(
                name,
                "constraints φ vs formulas on reference poses",
                row,
                &phi[r..r + 1],
                &phi_ref[r..r + 1],
            );
            stats.compare(
                name,
                "contact_normals vs formulas on reference poses",
                row,
                &normals[3 * r..3 * r + 3],
                &normals_ref[3 * r..3 * r + 3],
            );
        }
        let jphi = p.constraint_jacobian(&q);
        let fd_phi = fd(&q, &|q| p.constraints(q));
        stats.compare(
            name,
            "constraint_jacobian vs FD of constraints",
            "J_φ",
            &jphi,
            &fd_phi,
        );
        let fd_phi_ref = fd(&q, &|q| split(&expected(reference, q)).0);
        stats.compare(
            name,
            "constraint_jacobian vs FD of reference formulas",
            "J_φ",
            &jphi,
            &fd_phi_ref,
        );
        let fd_curv = fd(&q, &|q| {
            transpose_times(&p.constraint_jacobian(q), k, n, &lambda)
        });
        stats.compare(
            name,
            "constraint_curvature vs FD of J_φᵀλ",
            "Σλ∇²φ",
            &p.curvature(&q, &lambda),
            &fd_curv,
        );

        // The fused evaluation and the actuator torque.
        let tau = p.actuator_torque(&q, &w, &lambda);
        let e = p.evaluate(&q, &w, &lambda);
        let family = "evaluate vs separate functions";
        stats.compare(name, family, "potential", &[e.potential], &[v]);
        stats.compare(name, family, "gravity_torque", &e.gravity_torque, &g);
        stats.compare(name, family, "constraints", &e.constraints, &phi);
        stats.compare(
            name,
            family,
            "constraint_jacobian",
            &e.constraint_jacobian,
            &jphi,
        );
        stats.compare(name, family, "actuator_torque", &e.actuator_torque, &tau);
        for (site, jac) in spec.wrench_frames.iter().zip(&e.site_jacobians) {
            let i = p
                .frame_names()
                .iter()
                .position(|f| f == site)
                .expect("site frame");
            stats.compare(name, family, site, jac, &p.frame(i, &q)[2]);
        }
        let jt_lambda = transpose_times(&jphi, k, n, &lambda);
        stats.compare(
            name,
            "actuator_torque vs g + ΣJᵀw + J_φᵀλ (generated)",
            "τ",
            &tau,
            &add(&add(&g, &wt), &jt_lambda),
        );
        let reference_tau = add(
            &add(reference.total_torque(&q).as_slice(), &wt_ref),
            &transpose_times(&fd_phi_ref, k, n, &lambda),
        );
        stats.compare(
            name,
            "actuator_torque vs reference g + ΣJᵀw, J_φᵀλ",
            "τ",
            &tau,
            &reference_tau,
        );
    }
}

/// Checks one generated robot: `check_robot`, then the checks of this file; a failure is
/// recorded with the robot's name and the remaining robots still run.
pub fn run<R, const N: usize, const K: usize, const W: usize>(
    robot: &R,
    reference: &RefRobot,
    spec: &Spec,
    expected: &dyn Fn(&RefRobot, &[f64]) -> Vec<Row>,
    stats: &mut Stats,
) where
    R: ConstrainedStatics<N, K, W>,
{
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        common::check_robot(robot, reference, CONFIGS, spec.seed, expected);
        measure(
            &Generated::<R, N, K, W>(robot, PhantomData),
            reference,
            spec,
            expected,
            stats,
        );
    }));
    if let Err(e) = outcome {
        let message = e
            .downcast_ref::<String>()
            .cloned()
            .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default();
        stats.failures.push(format!("{}: {message}", spec.name));
    }
}

#[test]
fn random_robots_through_generated_code() {
    // Two halves on two threads (the robots are independent).
    let half = robots::ROBOTS / 2;
    let (a, b) = std::thread::scope(|s| {
        let first = s.spawn(|| {
            let mut stats = Stats::default();
            robots::check_all(&mut stats, 0, half);
            stats
        });
        let mut second = Stats::default();
        robots::check_all(&mut second, half, robots::ROBOTS);
        (first.join().expect("first half"), second)
    });
    let mut stats = a;
    stats.robots += b.robots;
    stats.configurations += b.configurations;
    stats.rows += b.rows;
    stats.failures.extend(b.failures);
    for (family, (e, robot)) in b.worst {
        let entry = stats.worst.entry(family).or_insert((e, robot));
        if e > entry.0 {
            *entry = (e, robot);
        }
    }
    if std::env::var_os("STATICS_FIGURES").is_some() {
        println!("{}", stats.report());
    }
    assert!(
        stats.failures.is_empty(),
        "{} of {} robots failed:\n{}",
        stats.failures.len(),
        robots::ROBOTS,
        stats.failures.join("\n")
    );
    assert_eq!(stats.robots, robots::ROBOTS, "every robot was checked");
}
