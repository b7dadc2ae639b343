//! Random robots against the numeric oracle (`statics-reference`).
//!
//! [`gen::robot`] draws kinematic trees of 1–12 joints (revolute, prismatic, fixed and mimic
//! joints, unit and non-unit axes, origins with random rotations and exact quarter turns
//! written as `1.5707963267948966`, masses, centres of mass, extra frames, branching, numbers
//! and struct parameters, a few wrench sites and plain constraints). Each is built as a
//! [`Model`] directly and as a [`RefRobot`] twice (builder, and URDF text through
//! `RefRobot::from_urdf`). `statics::build` is evaluated by the interpreter (`sym::eval_many`,
//! variables in `Vars` order: parameters, coordinates, multipliers, wrench components) at
//! random configurations and compared with the oracle: potential, gravity torque, every
//! frame's position, rotation and 6×n Jacobian, constraint rows and their Jacobian, wrench
//! torque and actuator torque. One robot in four without mimic joints also goes through the
//! attribute path (its `#[statics(...)]` text → `attr` → `check` → `statics::build`), and one
//! in sixteen through `expand`, whose output must parse.
//!
//! Errors are normwise, relative to the natural scale of each quantity (lengths: 1 + the sum
//! of all offsets; torques and potential: total mass · |g| · length; times the number of
//! times a coordinate acts, counting mimic multipliers). Worst ≤ 1e-10 is asserted and
//! printed; the gravity stiffness is compared with the oracle's central differences (≤ 1e-5).
//!
//! Environment: `STATICS_RANDOM_ROBOTS` (default 2000), `STATICS_RANDOM_CONFIGS` (default 10),
//! `STATICS_RANDOM_SEED` (default fixed).

pub(super) mod gen;

use super::env;
use super::sym_props::num::{Dual, Num};
use crate::model::{Expr, JointKind, Model};
use crate::statics::{self, Symbolic};
use crate::sym;
use statics_reference::{RefRobot, SplitMix64};
use std::collections::BTreeMap;

const TOLERANCE: f64 = 1e-10;
const STIFFNESS_TOLERANCE: f64 = 1e-5;

/// Magnitudes: every operation on absolute values, for the scale of a constraint row.
#[derive(Clone, Debug)]
struct Abs(f64);

impl Num for Abs {
    fn cst(v: f64) -> Self {
        Abs(v.abs())
    }
    fn add(&self, o: &Self) -> Self {
        Abs(self.0 + o.0)
    }
    fn mul(&self, o: &Self) -> Self {
        Abs(self.0 * o.0)
    }
    fn div(&self, o: &Self) -> Self {
        Abs(self.0 / o.0)
    }
    fn sin(&self) -> Self {
        Abs(1.0)
    }
    fn cos(&self) -> Self {
        Abs(1.0)
    }
    fn sqrt(&self) -> Self {
        Abs(self.0.sqrt())
    }
    fn powi(&self, n: i32) -> Self {
        Abs(self.0.powi(n))
    }
}

/// A constraint expression over any scalar, leaves given by `leaf`.
fn eval_expr<T: Num>(e: &Expr, leaf: &dyn Fn(&Expr) -> T) -> T {
    let r = |a: &Expr| eval_expr(a, leaf);
    match e {
        Expr::Num(v) => T::cst(*v),
        Expr::Neg(a) => r(a).neg(),
        Expr::Add(a, b) => r(a).add(&r(b)),
        Expr::Sub(a, b) => r(a).sub(&r(b)),
        Expr::Mul(a, b) => r(a).mul(&r(b)),
        Expr::Div(a, b) => r(a).div(&r(b)),
        other => leaf(other),
    }
}

/// The worst error seen for each quantity, with where it was seen.
#[derive(Default)]
struct Worst(BTreeMap<&'static str, (f64, String)>);

impl Worst {
    fn record(&mut self, kind: &'static str, err: f64, at: &dyn Fn() -> String) {
        let e = self.0.entry(kind).or_insert((0.0, String::new()));
        if err > e.0 || err.is_nan() {
            *e = (if err.is_nan() { f64::INFINITY } else { err }, at());
        }
    }
    fn max_diff(a: impl IntoIterator<Item = (f64, f64)>) -> f64 {
        a.into_iter()
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, |m, d| if d > m || d.is_nan() { d } else { m })
    }
}

/// The quantities of `sym` as one list of roots, and where each part starts.
struct Layout {
    roots: Vec<sym::Id>,
}

impl Layout {
    fn new(s: &Symbolic) -> Layout {
        let mut roots = vec![s.potential];
        roots.extend(&s.gravity_torque);
        for f in &s.frames {
            roots.extend(f.position);
            roots.extend(f.rotation.iter().flatten());
            roots.extend(f.jacobian.iter().flatten());
        }
        roots.extend(&s.constraints);
        roots.extend(s.constraint_jacobian.iter().flatten());
        roots.extend(&s.wrench_torque);
        roots.extend(&s.actuator_torque);
        Layout { roots }
    }
}

struct Scales {
    length: f64,
    multiplicity: f64,
}

/// Compares `model` (with symbolic quantities `s`) against each reference at `configs` random
/// configurations.
#[allow(clippy::too_many_arguments)]
fn compare(
    model: &Model,
    params: &[f64],
    s: &Symbolic,
    refs: &[&RefRobot],
    sc: &Scales,
    rng: &mut SplitMix64,
    configs: usize,
    worst: &mut Worst,
    label: &dyn Fn() -> String,
) {
    let n = model.coords.len();
    let layout = Layout::new(s);
    let names = model.frame_names();
    let v3 = |e: &[Expr; 3]| e.clone().map(|x| gen::value(&x, params));
    let g = v3(&model.gravity);
    let gnorm = g.iter().map(|x| x * x).sum::<f64>().sqrt().max(1.0);
    let mass: f64 = 1.0
        + model
            .links
            .iter()
            .map(|l| gen::value(&l.mass, params))
            .sum::<f64>();
    let (len, mult) = (sc.length, sc.multiplicity);
    let torque_scale = mass * gnorm * len * mult;
    let kind_of: Vec<JointKind> = model
        .coords
        .iter()
        .map(|c| {
            model
                .joints
                .iter()
                .find(|j| &j.name == c)
                .expect("coordinate joint")
                .kind
        })
        .collect();
    for cfg in 0..configs {
        let wide = cfg % 5 == 4;
        let q: Vec<f64> = kind_of
            .iter()
            .map(|k| match (k, wide) {
                (JointKind::Prismatic, _) => rng.uniform(-0.5, 0.5),
                (_, true) => rng.uniform(-10.0, 10.0),
                _ => rng.uniform(-std::f64::consts::PI, std::f64::consts::PI),
            })
            .collect();
        let lambda: Vec<f64> = (0..model.constraints.len())
            .map(|_| rng.uniform(-1.0, 1.0))
            .collect();
        let wrench: Vec<f64> = (0..6 * model.wrenches.len())
            .map(|_| rng.uniform(-5.0, 5.0))
            .collect();
        let mut values = params.to_vec();
        values.extend(&q);
        values.extend(&lambda);
        values.extend(&wrench);
        assert_eq!(values.len(), s.vars.count());
        let out = sym::eval_many(&s.graph, &layout.roots, &values);
        let mut it = out.into_iter();
        let mut take = |k: usize| -> Vec<f64> { it.by_ref().take(k).collect() };
        let (pot, tau_g) = (take(1)[0], take(n));
        let frames: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = names
            .iter()
            .map(|_| (take(3), take(9), take(6 * n)))
            .collect();
        let (phi, jphi) = (
            take(model.constraints.len()),
            take(model.constraints.len() * n),
        );
        let (tau_w, tau_a) = (take(n), take(n));
        for r in refs {
            let at = || format!("{} config {cfg} q = {q:?} ({})", label(), r.name());
            let ref_names = r.coordinate_names();
            let col: Vec<usize> = (0..n)
                .map(|i| {
                    ref_names
                        .iter()
                        .position(|&c| c == model.coords[i])
                        .expect("same coordinates")
                })
                .collect();
            let mut qr = vec![0.0; n];
            for i in 0..n {
                qr[col[i]] = q[i];
            }
            worst.record(
                "potential",
                (pot - r.potential(&qr)).abs() / (mass * gnorm * len),
                &at,
            );
            let tr = r.gravity_torque(&qr);
            worst.record(
                "gravity torque",
                Worst::max_diff((0..n).map(|i| (tau_g[i], tr[col[i]]))) / torque_scale,
                &at,
            );
            let mut jac_ref = Vec::new();
            for (f, name) in names.iter().enumerate() {
                let pose = r.frame_pose(name, &qr).expect("frame");
                let jr = r.frame_jacobian(name, &qr).expect("frame");
                let (p, rot, jac) = &frames[f];
                let t = pose.translation.vector;
                worst.record(
                    "frame position",
                    Worst::max_diff((0..3).map(|k| (p[k], t[k]))) / len,
                    &at,
                );
                let m = pose.rotation.to_rotation_matrix().into_inner();
                worst.record(
                    "frame rotation",
                    Worst::max_diff((0..9).map(|k| (rot[k], m[(k / 3, k % 3)]))),
                    &at,
                );
                let lin = Worst::max_diff((0..3 * n).map(|k| (jac[k], jr[(k / n, col[k % n])])));
                let ang =
                    Worst::max_diff((3 * n..6 * n).map(|k| (jac[k], jr[(k / n, col[k % n])])));
                worst.record("frame Jacobian", (lin / (len * mult)).max(ang / mult), &at);
                // In model column order.
                jac_ref.push((
                    t,
                    (0..6)
                        .map(|row| (0..n).map(|c| jr[(row, col[c])]).collect::<Vec<f64>>())
                        .collect::<Vec<_>>(),
                ));
            }
            // Constraint rows by dual numbers over the oracle's frame positions and Jacobians.
            let mut jphi_ref = vec![vec![0.0; n]; model.constraints.len()];
            for (i, c) in model.constraints.iter().enumerate() {
                for (k, jrow) in jphi_ref[i].iter_mut().enumerate() {
                    let leaf = |e: &Expr| -> Dual<f64> {
                        match e {
                            Expr::Param(p) => Dual {
                                v: params[*p],
                                d: 0.0,
                            },
                            Expr::Coord(j) => Dual {
                                v: q[*j],
                                d: if *j == k { 1.0 } else { 0.0 },
                            },
                            Expr::FramePos(f, a) => Dual {
                                v: jac_ref[*f].0[*a as usize],
                                d: jac_ref[*f].1[*a as usize][k],
                            },
                            other => panic!("not generated: {other:?}"),
                        }
                    };
                    let d = eval_expr(&c.expr, &leaf);
                    let leaf_abs = |e: &Expr| -> Abs { Abs(leaf(e).v.abs() + len * mult) };
                    let scale = eval_expr(&c.expr, &leaf_abs).0;
                    worst.record("constraint", (d.v - phi[i]).abs() / scale, &at);
                    worst.record(
                        "constraint Jacobian",
                        (d.d - jphi[i * n + k]).abs() / scale,
                        &at,
                    );
                    *jrow = d.d;
                }
            }
            let wscale: f64 = 1.0 + wrench.iter().map(|w| w.abs()).sum::<f64>();
            for k in 0..n {
                let mut tw = 0.0;
                for (site, &f) in model.wrenches.iter().enumerate() {
                    for row in 0..6 {
                        tw += jac_ref[f].1[row][k] * wrench[6 * site + row];
                    }
                }
                let tc: f64 = (0..lambda.len()).map(|i| jphi_ref[i][k] * lambda[i]).sum();
                let cscale: f64 = (0..lambda.len())
                    .map(|i| lambda[i].abs() * (1.0 + jphi_ref[i][k].abs()))
                    .sum();
                worst.record(
                    "wrench torque",
                    (tw - tau_w[k]).abs() / (wscale * len * mult),
                    &at,
                );
                let total_scale = torque_scale + wscale * len * mult + cscale;
                worst.record(
                    "actuator torque",
                    (tr[col[k]] + tw + tc - tau_a[k]).abs() / total_scale,
                    &at,
                );
            }
            if cfg == 0 && std::ptr::eq(*r, refs[0]) {
                let stiff = sym::eval_many(&s.graph, &s.gravity_stiffness.concat(), &values);
                let fd = r.gravity_stiffness_fd(&qr);
                let d =
                    Worst::max_diff((0..n * n).map(|k| (stiff[k], fd[(col[k / n], col[k % n])])));
                worst.record(
                    "gravity stiffness vs differences",
                    d / (torque_scale * mult),
                    &at,
                );
            }
        }
    }
}

#[test]
fn random_robots_match_the_reference() {
    let robots = env("STATICS_RANDOM_ROBOTS", 2000);
    let configs = env("STATICS_RANDOM_CONFIGS", 10) as usize;
    let mut rng = SplitMix64::new(env("STATICS_RANDOM_SEED", 0x0b07_5eed));
    let mut worst = Worst::default();
    let (mut joints, mut attribute_path, mut expanded) = (0usize, 0usize, 0usize);
    let (mut t_build, mut t_compare) = (std::time::Duration::ZERO, std::time::Duration::ZERO);
    let start = std::time::Instant::now();
    for i in 0..robots {
        let seed = rng.next_u64();
        let mut r_rng = SplitMix64::new(seed);
        let robot = gen::robot(&mut r_rng, 12);
        joints += robot.model.joints.len();
        let label = || format!("robot {i} (seed {seed:#x})");
        let mut from_urdf = RefRobot::from_urdf(&robot.urdf)
            .unwrap_or_else(|e| panic!("{}: URDF: {e}\n{}", label(), robot.urdf));
        from_urdf.set_gravity(robot.reference.gravity());
        let sc = Scales {
            length: robot.length,
            multiplicity: robot.multiplicity,
        };
        let t0 = std::time::Instant::now();
        let s = statics::build(&robot.model);
        t_build += t0.elapsed();
        let t0 = std::time::Instant::now();
        compare(
            &robot.model,
            &robot.params,
            &s,
            &[&robot.reference, &from_urdf],
            &sc,
            &mut r_rng,
            configs,
            &mut worst,
            &label,
        );
        t_compare += t0.elapsed();
        let Some(text) = robot.attributes.as_ref().filter(|_| i % 4 == 0) else {
            continue;
        };
        // The same robot through the attribute parser and the checker.
        let input: syn::DeriveInput =
            syn::parse_str(text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", label()));
        let mut cx = crate::ctxt::Ctxt::new();
        let raw = crate::parse::robot(&mut cx, &input);
        let model = crate::check::check(&mut cx, &raw, None, input.ident.span());
        if let Some(errors) = cx.into_compile_errors() {
            panic!("{}: rejected: {errors}\n{text}", label());
        }
        let model = model.expect("a model without errors");
        let s = statics::build(&model);
        compare(
            &model,
            &robot.params,
            &s,
            &[&robot.reference],
            &sc,
            &mut r_rng,
            2,
            &mut worst,
            &|| format!("{} via attributes", label()),
        );
        attribute_path += 1;
        if i % 16 == 0 {
            let out = crate::expand(&input, None);
            if let Err(e) = syn::parse2::<syn::File>(out.clone()) {
                panic!("{}: expand output does not parse: {e}\n{out}", label());
            }
            expanded += 1;
        }
    }
    eprintln!(
        "random robots: {robots} robots ({joints} joints) × {configs} configurations × 2 references in {:.2?} (build {t_build:.2?}, compare {t_compare:.2?}); {attribute_path} also through attributes, {expanded} expanded",
        start.elapsed()
    );
    let mut failed = Vec::new();
    for (kind, (err, at)) in &worst.0 {
        eprintln!("  worst {kind:<34} {err:.3e}  at {at}");
        let tol = if kind.starts_with("gravity stiffness") {
            STIFFNESS_TOLERANCE
        } else {
            TOLERANCE
        };
        if *err > tol || err.is_nan() {
            failed.push(format!("{kind}: {err:e} at {at}"));
        }
    }
    assert!(
        failed.is_empty(),
        "errors above tolerance:\n{}",
        failed.join("\n")
    );
}
