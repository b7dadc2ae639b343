//! Property tests of the symbolic engine (`sym`) and of block emission (`emit::block`).
//!
//! Random expressions over three variables ([`num::expr`]) are built into a [`Graph`] with the
//! smart constructors and also evaluated naively as trees. Values are compared with rigorous
//! rounding-error bounds ([`num::B`]), so that reordering by the simplifier (like terms,
//! constant folding) never makes a test flaky and no loose tolerance hides a real error.
//! Samples where a value is not finite (a division by a vanishing expression, `sqrt` of a
//! negative number, overflow) are skipped and counted; the counts are printed.
//!
//! Properties: the simplifier preserves value; grouped running sums (`add_grouped`) keep the
//! value of flattened ones with one node per step; substitution (identity, and by expressions)
//! preserves value; emitted code binds every name once and before use and evaluates to the
//! DAG's values (it is interpreted by `emitted::run`); `gradient` agrees with forward-mode dual
//! numbers and with central differences, `hessian` with duals of the gradient; sums, products,
//! quotients and chains obey the differentiation rules; hash-consing never merges expressions
//! with different values, and graph invariants (children first, no duplicate node, canonical
//! products) hold. Hard cases are plain tests at the end of the file.
//!
//! Environment: `STATICS_PROPTEST_CASES` (cases per property; default 1500 to 3000),
//! `STATICS_PROPTEST_SEED` (default fixed, so runs are reproducible).

mod emitted;
mod hard;
pub(crate) mod num;

use crate::emit::block::{emit, VarNames};
use crate::sym::{self, gradient, hessian, Graph, Id, Node, VarId};
use num::{agree, eval_graph, expr, points, Dual, Num, B, FOLD};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestCaseResult, TestRunner};
use std::cell::Cell;
use std::collections::{BTreeMap, BTreeSet};

const NVARS: u32 = 3;

/// A deterministic runner with `default_cases` cases unless the environment says otherwise.
pub fn runner(default_cases: u32) -> TestRunner {
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let cases = env("STATICS_PROPTEST_CASES").map_or(default_cases, |c| c as u32);
    let seed = env("STATICS_PROPTEST_SEED").unwrap_or(0x5eed_0007);
    TestRunner::new(Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        max_shrink_iters: 2048,
        ..Config::default()
    })
}

fn run<S: Strategy>(name: &str, cases: u32, strategy: S, test: impl Fn(S::Value) -> TestCaseResult)
where
    S::Value: std::fmt::Debug,
{
    let start = std::time::Instant::now();
    let mut r = runner(cases);
    if let Err(e) = r.run(&strategy, test) {
        panic!("{name}: {e}");
    }
    eprintln!(
        "{name}: {} cases in {:.2?}",
        r.config().cases,
        start.elapsed()
    );
}

/// Counts of compared and skipped samples.
#[derive(Default)]
struct Tally {
    compared: Cell<u64>,
    non_finite: Cell<u64>,
    unbounded: Cell<u64>,
}

impl Tally {
    /// Whether to compare `a` with `b`; counts the sample either way.
    fn keep(&self, a: &B, b: &B) -> bool {
        if !(a.v.is_finite() && b.v.is_finite()) {
            self.non_finite.set(self.non_finite.get() + 1);
            return false;
        }
        if !(a.e.is_finite() && b.e.is_finite()) {
            self.unbounded.set(self.unbounded.get() + 1);
        }
        self.compared.set(self.compared.get() + 1);
        true
    }
    fn report(&self, name: &str) {
        eprintln!(
            "{name}: largest relative difference beyond the rounding bounds so far: {:.1e} (slack {FOLD:.0e})",
            num::excess()
        );
        eprintln!(
            "{name}: {} samples compared ({} with an infinite error bound), {} skipped as non-finite",
            self.compared.get(),
            self.unbounded.get(),
            self.non_finite.get()
        );
    }
}

fn bpoint(p: &[f64]) -> Vec<B> {
    p.iter().map(|&v| B::cst(v)).collect()
}

fn vars(n: u32) -> Vec<VarId> {
    (0..n).map(VarId).collect()
}

#[test]
fn simplifier_preserves_value() {
    let t = Tally::default();
    run(
        "simplifier",
        3000,
        (expr(NVARS, 6, 48), points(3, 4)),
        |(e, pts)| {
            let mut g = Graph::new();
            let id = e.build(&mut g);
            for p in &pts {
                let naive = e.eval(&bpoint(p));
                let graph = eval_graph(&g, &[id], &bpoint(p)).remove(0);
                // The crate's interpreter and this one agree bit for bit.
                let interp = sym::eval(&g, id, p);
                prop_assert!(
                    interp.to_bits() == graph.v.to_bits() || interp.is_nan() && graph.v.is_nan()
                );
                if t.keep(&naive, &graph) {
                    prop_assert!(
                        agree(&naive, &graph, FOLD),
                        "naive {naive:?} graph {graph:?} at {p:?}"
                    );
                }
            }
            Ok(())
        },
    );
    t.report("simplifier");
}

/// `add_grouped` (the lever arms of frame Jacobians): a running sum built from the last term
/// back to the first has the value of the flattened sum, and each step adds at most one node,
/// so every partial sum stays a shared node.
#[test]
fn grouped_running_sums_keep_value_and_partial_sums() {
    let t = Tally::default();
    run(
        "grouped sums",
        800,
        (
            prop::collection::vec(expr(NVARS, 4, 16), 1..10),
            points(3, 3),
        ),
        |(terms, pts)| {
            let mut g = Graph::new();
            let ids: Vec<Id> = terms.iter().map(|e| e.build(&mut g)).collect();
            let (mut grouped, mut flat) = (Graph::ZERO, Graph::ZERO);
            for &id in ids.iter().rev() {
                let before = g.len();
                grouped = g.add_grouped(id, grouped);
                prop_assert!(
                    g.len() <= before + 1,
                    "a step added {} nodes",
                    g.len() - before
                );
                flat = g.add(id, flat);
            }
            for p in &pts {
                let v = eval_graph(&g, &[grouped, flat], &bpoint(p));
                if t.keep(&v[0], &v[1]) {
                    prop_assert!(agree(&v[0], &v[1], FOLD), "{:?} vs {:?}", v[0], v[1]);
                }
            }
            Ok(())
        },
    );
    t.report("grouped sums");
}

#[test]
fn substitution_preserves_value() {
    let t = Tally::default();
    let strategy = (prop::collection::vec(expr(NVARS, 5, 32), 4), points(3, 3));
    run("substitution", 1500, strategy, |(es, pts)| {
        let mut g = Graph::new();
        let root = es[0].build(&mut g);
        let images: Vec<Id> = es[1..].iter().map(|e| e.build(&mut g)).collect();
        let identity: BTreeMap<VarId, Id> =
            vars(NVARS).into_iter().map(|v| (v, g.var(v))).collect();
        let same = sym::substitute(&mut g, &[root], &identity)[0];
        let empty = sym::substitute(&mut g, &[root], &BTreeMap::new())[0];
        let map: BTreeMap<VarId, Id> = vars(NVARS)
            .into_iter()
            .zip(images.iter().copied())
            .collect();
        let composed = sym::substitute(&mut g, &[root], &map)[0];
        for p in &pts {
            let x = bpoint(p);
            let before = eval_graph(&g, &[root], &x).remove(0);
            for other in eval_graph(&g, &[same, empty], &x) {
                if t.keep(&before, &other) {
                    prop_assert!(agree(&before, &other, FOLD), "{before:?} vs {other:?}");
                }
            }
            // x ↦ images(x), evaluated naively and plugged into the naive tree.
            let y: Vec<B> = es[1..].iter().map(|e| e.eval(&x)).collect();
            let naive = es[0].eval(&y);
            let after = eval_graph(&g, &[composed], &x).remove(0);
            if t.keep(&naive, &after) {
                prop_assert!(agree(&naive, &after, FOLD), "{naive:?} vs {after:?}");
            }
        }
        Ok(())
    });
    t.report("substitution");
}

/// Variable names for emission: `q1` and `q2` exercise the `s12`/`c12` naming, `l` the
/// `_l` naming; `t0`, `s1`, `c1` are reserved so that fresh names must avoid them.
fn names() -> (VarNames, BTreeSet<String>) {
    let short: Vec<String> = ["q1", "q2", "l"].iter().map(|s| s.to_string()).collect();
    let tokens = short
        .iter()
        .map(|s| {
            let id = proc_macro2::Ident::new(s, proc_macro2::Span::call_site());
            quote::quote!(#id)
        })
        .collect();
    let mut reserved: BTreeSet<String> = ["t0", "s1", "c1", "__cs"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    reserved.extend(short.iter().cloned());
    let num = proc_macro2::Ident::new("num", proc_macro2::Span::call_site());
    reserved.insert("num".to_string());
    (VarNames { tokens, short, num }, reserved)
}

/// Emits `roots` and checks the code against the DAG at every point.
fn check_emission(g: &Graph, roots: &[Id], pts: &[Vec<f64>], t: &Tally) -> TestCaseResult {
    let (names, reserved) = names();
    let block = emit(g, roots, &names, &reserved);
    let used: BTreeSet<VarId> = g
        .topological(roots)
        .into_iter()
        .filter_map(|i| match g.node(i) {
            Node::Var(v) => Some(v),
            _ => None,
        })
        .collect();
    prop_assert_eq!(&block.used_vars, &used);
    emitted::trig_paired(&block).map_err(TestCaseError::fail)?;
    let inputs: BTreeSet<String> = reserved
        .difference(&names.short.iter().cloned().collect())
        .cloned()
        .collect();
    for p in pts {
        let env: BTreeMap<String, B> = names.short.iter().cloned().zip(bpoint(p)).collect();
        let code = emitted::run(&block, &env, &inputs, "num").map_err(TestCaseError::fail)?;
        let dag = eval_graph(g, roots, &bpoint(p));
        for (a, b) in code.iter().zip(&dag) {
            if t.keep(a, b) {
                prop_assert!(agree(a, b, 0.0), "code {a:?} dag {b:?} at {p:?}");
            }
        }
    }
    Ok(())
}

#[test]
fn emission_binds_before_use_and_preserves_value() {
    let t = Tally::default();
    let strategy = (
        prop::collection::vec(expr(NVARS, 5, 40), 1..4),
        points(3, 3),
    );
    run("emission", 1500, strategy, |(es, pts)| {
        let mut g = Graph::new();
        let mut roots: Vec<Id> = es.iter().map(|e| e.build(&mut g)).collect();
        // Gradients share much with their functions: a good test of the `let` bindings.
        let grad = gradient(&mut g, roots[0], &vars(NVARS));
        roots.extend(grad);
        check_emission(&g, &roots, &pts, &t)
    });
    t.report("emission");
}

/// Central difference of `f` along variable `k` at `p` with step `h`.
/// Central difference of `f` along variable `k` at `p` with step about `h` (the actual steps
/// `(x + h) − x` are used), and its rounding noise: the error bounds of the two values over
/// the step.
fn central(g: &Graph, f: Id, p: &[f64], k: usize, h: f64) -> (f64, f64) {
    let (mut a, mut b) = (p.to_vec(), p.to_vec());
    a[k] += h;
    b[k] -= h;
    let step = (a[k] - p[k]) + (p[k] - b[k]);
    let v = eval_graph(g, &[f], &bpoint(&a))[0].add(&eval_graph(g, &[f], &bpoint(&b))[0].neg());
    (v.v / step, v.e / step)
}

fn seeded(p: &[f64], k: usize) -> Vec<Dual<B>> {
    p.iter()
        .enumerate()
        .map(|(i, &v)| Dual {
            v: B::cst(v),
            d: B::cst(if i == k { 1.0 } else { 0.0 }),
        })
        .collect()
}

#[test]
fn gradient_and_hessian_match_duals_and_differences() {
    let t = Tally::default();
    let fd_compared = Cell::new(0u64);
    let fd_skipped = Cell::new(0u64);
    run(
        "derivatives",
        2000,
        (expr(NVARS, 6, 40), points(3, 3)),
        |(e, pts)| {
            let mut g = Graph::new();
            let f = e.build(&mut g);
            let vs = vars(NVARS);
            let grad = gradient(&mut g, f, &vs);
            let hess = hessian(&mut g, f, &vs);
            for (i, row) in hess.iter().enumerate() {
                for (j, &h) in row.iter().enumerate() {
                    prop_assert_eq!(h, hess[j][i], "hessian not symmetric");
                }
            }
            for p in &pts {
                for k in 0..NVARS as usize {
                    let x = seeded(p, k);
                    let dual = eval_graph(&g, &[f], &x).remove(0).d;
                    let sym_d = eval_graph(&g, &[grad[k]], &bpoint(p)).remove(0);
                    if t.keep(&dual, &sym_d) {
                        prop_assert!(
                            agree(&dual, &sym_d, FOLD),
                            "∂{k}: dual {dual:?} gradient {sym_d:?} at {p:?}"
                        );
                    }
                    // Row k of the Hessian is the derivative of ∂f/∂x_k.
                    let duals = eval_graph(&g, &grad, &x);
                    for (j, d) in duals.iter().enumerate() {
                        let h = eval_graph(&g, &[hess[j][k]], &bpoint(p)).remove(0);
                        if t.keep(&d.d, &h) {
                            prop_assert!(
                                agree(&d.d, &h, FOLD),
                                "∂{j}∂{k}: dual {:?} hessian {h:?}",
                                d.d
                            );
                        }
                    }
                    // Central differences where they are trustworthy: two steps agree and the
                    // rounding noise of the values is small.
                    let step = 1e-4 * p[k].abs().max(1.0);
                    let (d1, n1) = central(&g, f, p, k, step);
                    let (d2, n2) = central(&g, f, p, k, step / 2.0);
                    let scale = 1.0_f64.max(d2.abs()).max(sym::eval(&g, f, p).abs());
                    let noise = n1 + n2 + (d1 - d2).abs();
                    if d1.is_finite()
                        && d2.is_finite()
                        && sym_d.v.is_finite()
                        && noise <= 1e-7 * scale
                    {
                        fd_compared.set(fd_compared.get() + 1);
                        prop_assert!(
                            (d2 - sym_d.v).abs() <= 1e-6 * scale + 4.0 * sym_d.e,
                            "∂{k}: difference {d2} gradient {sym_d:?} at {p:?}"
                        );
                    } else {
                        fd_skipped.set(fd_skipped.get() + 1);
                    }
                }
            }
            Ok(())
        },
    );
    t.report("derivatives (duals)");
    eprintln!(
        "derivatives: {} finite-difference comparisons, {} skipped (differences unreliable or not finite)",
        fd_compared.get(),
        fd_skipped.get()
    );
    assert!(
        fd_compared.get() > 3 * fd_skipped.get(),
        "too few trustworthy differences"
    );
}

/// `∂(f ∘ h)` by the rules, from the gradients of `f` and `h`, against the engine's gradient
/// of the combination.
#[test]
fn differentiation_rules_hold() {
    let t = Tally::default();
    let strategy = (
        expr(NVARS, 5, 32),
        expr(NVARS, 5, 32),
        -3..=4i32,
        points(3, 3),
    );
    run("rules", 1500, strategy, |(ef, eh, n, pts)| {
        let mut g = Graph::new();
        let vs = vars(NVARS);
        let f = ef.build(&mut g);
        let h = eh.build(&mut g);
        let df = gradient(&mut g, f, &vs);
        let dh = gradient(&mut g, h, &vs);
        let mut pairs: Vec<(Id, Id)> = Vec::new();
        for k in 0..NVARS as usize {
            let (a, b, ak, bk) = (f, h, df[k], dh[k]);
            let sum = g.add(a, b);
            let rule_sum = g.add(ak, bk);
            let prod = g.mul(a, b);
            let (t1, t2) = (g.mul(ak, b), g.mul(a, bk));
            let rule_prod = g.add(t1, t2);
            let quot = g.div(a, b);
            let (u, w) = (g.div(ak, b), g.mul(quot, bk));
            let w = g.div(w, b);
            let rule_quot = g.sub(u, w);
            let sin = g.sin(a);
            let cos = g.cos(a);
            let rule_sin = g.mul(cos, ak);
            let pow = g.powi(a, n);
            let pn1 = g.powi(a, n - 1);
            let kn = g.constant(f64::from(n));
            let kp = g.mul(kn, pn1);
            let rule_pow = g.mul(kp, ak);
            for (combined, rule) in [
                (sum, rule_sum),
                (prod, rule_prod),
                (quot, rule_quot),
                (sin, rule_sin),
                (pow, rule_pow),
            ] {
                let d = gradient(&mut g, combined, &vs)[k];
                pairs.push((d, rule));
            }
            // Exact structural rules: ∂x_k/∂x_j = δ_kj, ∂c = 0, and no dependence, no node.
            let xk = g.var(VarId(k as u32));
            let grad_x = gradient(&mut g, xk, &vs);
            let unit = |j: usize| if j == k { Graph::ONE } else { Graph::ZERO };
            prop_assert!(
                grad_x.iter().enumerate().all(|(j, &d)| d == unit(j)),
                "∂x_k/∂x_j is not δ_kj"
            );
            let reach = g.reachable(&[f]);
            if !reach.get(xk.index()).copied().unwrap_or(false) {
                prop_assert_eq!(df[k], Graph::ZERO);
            }
        }
        let c = g.constant(2.5);
        prop_assert!(gradient(&mut g, c, &vs).iter().all(|&d| d == Graph::ZERO));
        for p in &pts {
            for &(d, rule) in &pairs {
                let v = eval_graph(&g, &[d, rule], &bpoint(p));
                if t.keep(&v[0], &v[1]) {
                    prop_assert!(
                        agree(&v[0], &v[1], FOLD),
                        "engine {:?} rule {:?} at {p:?}",
                        v[0],
                        v[1]
                    );
                }
            }
        }
        Ok(())
    });
    t.report("rules");
}

/// Checks the arena's invariants: children before parents, no node stored twice, constants
/// finite and never `-0.0`, constant factors first, `Powi` exponents not 0 or 1.
pub fn check_invariants(g: &Graph) -> Result<(), String> {
    let mut seen = std::collections::HashSet::new();
    for id in g.ids() {
        let n = g.node(id);
        if !seen.insert(n) {
            return Err(format!("node {id} = {n:?} stored twice"));
        }
        if g.children(id).any(|c| c >= id) {
            return Err(format!("node {id} = {n:?} has a child after it"));
        }
        match n {
            Node::Const(bits)
                if !f64::from_bits(bits).is_finite() || bits == (-0.0f64).to_bits() =>
            {
                return Err(format!("constant {} at {id}", f64::from_bits(bits)))
            }
            Node::Mul(_, b) if g.as_const(b).is_some() => {
                return Err(format!("constant second factor at {id}: {n:?}"))
            }
            Node::Powi(_, 0 | 1) => return Err(format!("trivial power at {id}")),
            Node::Div(_, b) if g.as_const(b).is_some_and(|c| c != 0.0) => {
                return Err(format!("division by a nonzero constant at {id}"))
            }
            _ => {}
        }
    }
    Ok(())
}

#[test]
fn hash_consing_never_merges_different_expressions() {
    let merged = Cell::new(0u64);
    let strategy = (prop::collection::vec(expr(NVARS, 4, 16), 16), points(3, 3));
    run("hash-consing", 1500, strategy, |(es, pts)| {
        let mut g = Graph::new();
        let ids: Vec<Id> = es.iter().map(|e| e.build(&mut g)).collect();
        // Building again gives the same nodes and creates none.
        let len = g.len();
        let again: Vec<Id> = es.iter().map(|e| e.build(&mut g)).collect();
        prop_assert_eq!(&ids, &again);
        prop_assert_eq!(len, g.len());
        check_invariants(&g).map_err(TestCaseError::fail)?;
        for i in 0..es.len() {
            for j in i + 1..es.len() {
                if ids[i] != ids[j] {
                    continue;
                }
                merged.set(merged.get() + 1);
                for p in &pts {
                    let (a, b) = (es[i].eval(&bpoint(p)), es[j].eval(&bpoint(p)));
                    if a.v.is_finite() && b.v.is_finite() {
                        prop_assert!(
                            agree(&a, &b, 0.0),
                            "{:?} and {:?} share node {} but differ at {p:?}: {a:?} {b:?}",
                            es[i],
                            es[j],
                            ids[i]
                        );
                    }
                }
            }
        }
        Ok(())
    });
    eprintln!(
        "hash-consing: {} pairs of different trees shared a node (all with equal values)",
        merged.get()
    );
}
