//! Hard cases of the symbolic engine: deep nesting, long sums, exact cancellation, huge and
//! tiny constants, and divisions by expressions that vanish at the sample point.
//!
//! Where the generated code can meet a vanishing denominator: the DAG only divides where the
//! user wrote a division (and in its derivatives, `d(x/y)`), or by a `sqrt` (the derivative of
//! `√u` is `u'/(2√u)`). Norms appear in sphere and cylinder contacts (distance to the centre
//! or the axis, and the normal `v/|v|`), distance constraints (`|p_a − p_b|`), symbolic unit
//! vectors (`plane = [a, b, c]` with parameters) and general surfaces (`∇ψ/|∇ψ|`). At the
//! centre of a sphere, on a cylinder's axis, for coincident frames, for a zero normal and at
//! a critical point of `ψ`, the generated code evaluates to inf or NaN (see
//! `division_by_vanishing_expressions` for exactly which).

use super::num::{agree, eval_graph, B, E, FOLD};
use super::{bpoint, check_emission, seeded, Tally};
use crate::sym::{self, gradient, Graph, Node, VarId};
use statics_reference::SplitMix64;

fn bx(e: E) -> Box<E> {
    Box::new(e)
}

/// A random leaf: a variable or a constant in [-2, 2].
fn leaf(rng: &mut SplitMix64) -> E {
    if rng.next_f64() < 0.6 {
        E::Var((rng.next_u64() % 3) as u32)
    } else {
        E::Const((rng.uniform(-2.0, 2.0) * 8.0).round() / 8.0)
    }
}

/// A chain of `depth` operations around one spine, values kept bounded by the trigonometric
/// steps and a denominator that never vanishes (`2 + cos`).
fn spine(rng: &mut SplitMix64, depth: usize) -> E {
    let mut e = E::Var((rng.next_u64() % 3) as u32);
    for _ in 0..depth {
        let l = leaf(rng);
        e = match rng.next_u64() % 8 {
            0 => E::Add(bx(e), bx(l)),
            1 => E::Sub(bx(l), bx(e)),
            2 => E::Mul(bx(e), bx(E::Sin(bx(l)))),
            3 => E::Sin(bx(e)),
            4 => E::Cos(bx(E::Add(bx(e), bx(l)))),
            5 => E::Div(bx(e), bx(E::Add(bx(E::Const(2.0)), bx(E::Cos(bx(l)))))),
            6 => E::Neg(bx(e)),
            _ => E::Sqrt(bx(E::Add(bx(E::Powi(bx(e), 2)), bx(E::Const(1.0))))),
        };
    }
    e
}

fn points(rng: &mut SplitMix64, n: usize) -> Vec<Vec<f64>> {
    (0..n)
        .map(|_| (0..3).map(|_| rng.uniform(-3.0, 3.0)).collect())
        .collect()
}

/// Value, gradient (against duals) and emitted code of `e`.
fn check_all(e: &E, pts: &[Vec<f64>], t: &Tally) {
    let mut g = Graph::new();
    let f = e.build(&mut g);
    let grad = gradient(&mut g, f, &super::vars(3));
    for p in pts {
        let naive = e.eval(&bpoint(p));
        let graph = eval_graph(&g, &[f], &bpoint(p)).remove(0);
        if t.keep(&naive, &graph) {
            assert!(agree(&naive, &graph, 0.0), "{naive:?} {graph:?}");
        }
        for (k, &d) in grad.iter().enumerate() {
            let dual = eval_graph(&g, &[f], &seeded(p, k)).remove(0).d;
            let sym_d = eval_graph(&g, &[d], &bpoint(p)).remove(0);
            if t.keep(&dual, &sym_d) {
                assert!(agree(&dual, &sym_d, FOLD), "∂{k}: {dual:?} {sym_d:?}");
            }
        }
    }
    let mut roots = vec![f];
    roots.extend(&grad);
    if let Err(e) = check_emission(&g, &roots, pts, t) {
        panic!("emission: {e}");
    }
}

#[test]
fn deep_nesting() {
    let mut rng = SplitMix64::new(50);
    let t = Tally::default();
    for depth in (50..=200).step_by(10) {
        let e = spine(&mut rng, depth);
        assert!(e.depth() > depth);
        let pts = points(&mut rng, 3);
        check_all(&e, &pts, &t);
    }
    t.report("deep nesting (depth 50..200)");
}

/// Sums longer than the collection limit (24 terms) are extended, not re-collected.
#[test]
fn long_sums() {
    let mut rng = SplitMix64::new(24);
    let t = Tally::default();
    for n in [10, 23, 24, 25, 60, 200] {
        let mut e = E::Const(0.5);
        for i in 0..n {
            let term = E::Mul(
                bx(E::Const(rng.uniform(-2.0, 2.0))),
                bx(E::Sin(bx(E::Mul(
                    bx(E::Const(i as f64)),
                    bx(leaf(&mut rng)),
                )))),
            );
            e = E::Add(bx(e), bx(term));
        }
        let pts = points(&mut rng, 3);
        check_all(&e, &pts, &t);
        // A long sum minus itself is exactly zero in value (not structurally: see below).
        let mut g = Graph::new();
        let a = e.build(&mut g);
        let d = g.sub(a, a);
        assert!(
            pts.iter().all(|p| sym::eval(&g, d, p) == 0.0),
            "{n}-term sum minus itself"
        );
    }
    t.report("long sums");
}

/// `x − x`: its value is exactly zero at every finite point, for every shape of `x`; the node
/// is the constant zero unless `x` is a sum or a multiple of one (see [`sum_minus_itself_is_the_zero_node`]).
/// `a + a` and `2·a` agree.
#[test]
fn cancellation_is_exact() {
    let t = Tally::default();
    let structural = std::cell::Cell::new(0u64);
    super::run("cancellation", 2000, super::num::expr(3, 5, 32), |e| {
        let mut g = Graph::new();
        let a = e.build(&mut g);
        let d = g.sub(a, a);
        // A sum, or a constant multiple of one.
        let is_sum = match g.node(a) {
            Node::Add(..) => true,
            Node::Mul(c, s) => g.as_const(c).is_some() && matches!(g.node(s), Node::Add(..)),
            _ => false,
        };
        if !is_sum {
            proptest::prop_assert_eq!(d, Graph::ZERO, "{:?} minus itself", e);
            structural.set(structural.get() + 1);
        }
        for p in [[0.3, -1.1, 2.0], [-2.5, 0.0, 1.0]] {
            let (x, v) = (sym::eval(&g, a, &p), sym::eval(&g, d, &p));
            if x.is_finite() {
                proptest::prop_assert!(v == 0.0, "{:?} minus itself is {} at {:?}", e, v, p);
            }
        }
        let two = g.constant(2.0);
        let twice = g.mul(two, a);
        let doubled = g.add(a, a);
        let v = eval_graph(&g, &[twice, doubled], &bpoint(&[0.3, -1.1, 2.0]));
        if t.keep(&v[0], &v[1]) {
            proptest::prop_assert!(agree(&v[0], &v[1], FOLD));
        }
        Ok(())
    });
    eprintln!(
        "cancellation: {} non-sum expressions minus themselves were the zero node",
        structural.get()
    );
    t.report("cancellation");
}

/// Fixed finding (a regression test now): `(x + y) − (x + y)` is the node `x + y + (−1)·(x + y)`, not `0`: `neg` keeps
/// `−(a + b)` as one negated sum, and `add` collects like terms of the flattened sums only,
/// so the negated sum is a different term. Values are still exactly `0.0` at finite points
/// (`v + (−v) = 0` in IEEE arithmetic), but the zero is not structural: it survives into
/// Jacobians and emitted code, and `√((x + y) − (x + y))`-like norms keep a `0/0` derivative.
#[test]
fn sum_minus_itself_is_the_zero_node() {
    let mut g = Graph::new();
    let (x, y) = (g.var(VarId(0)), g.var(VarId(1)));
    let s = g.add(x, y);
    assert_eq!(g.sub(s, s), Graph::ZERO);
}

/// Builds `e` and evaluates it at `x`, or reports the panic message of the constructors.
fn try_build(e: &E, x: &[f64]) -> Result<f64, String> {
    let e = e.clone();
    let x = x.to_vec();
    std::panic::catch_unwind(move || {
        let mut g = Graph::new();
        let id = e.build(&mut g);
        sym::eval(&g, id, &x)
    })
    .map_err(|p| {
        p.downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

fn c(v: f64) -> Box<E> {
    bx(E::Const(v))
}
fn x() -> Box<E> {
    bx(E::Var(0))
}

/// Constants of magnitude 1e±200 whose folded coefficients stay finite: the values are
/// preserved (often more exactly than the naive order: `(x + 1e200) − 1e200` is `x`).
#[test]
fn huge_and_tiny_constants() {
    let cases = [
        E::Mul(bx(E::Mul(c(1e200), x())), c(1e-200)),
        E::Sub(bx(E::Add(x(), c(1e200))), c(1e200)),
        E::Mul(c(1e-200), bx(E::Mul(c(1e-200), x()))),
        E::Mul(c(1e-200), bx(E::Mul(c(1e-200), bx(E::Mul(c(1e300), x()))))),
        E::Div(x(), c(1e-200)),
        E::Div(x(), c(1e-320)),
        E::Div(c(1e200), bx(E::Add(x(), c(1e200)))),
        E::Sin(bx(E::Mul(c(1e200), x()))),
        E::Powi(c(1e200), 2),
        E::Powi(bx(E::Mul(c(1e-200), x())), -2),
        E::Add(bx(E::Mul(c(1e200), x())), bx(E::Mul(c(-1e200), x()))),
    ];
    for e in &cases {
        for p in [[0.7, 0.0, 0.0], [-3.0, 0.0, 0.0]] {
            let naive = e.eval(&bpoint(&p));
            let got =
                try_build(e, &p).unwrap_or_else(|m| panic!("{e:?}: constructors panicked: {m}"));
            let got = B { v: got, e: 0.0 };
            if naive.v.is_finite() && got.v.is_finite() {
                assert!(
                    agree(&naive, &got, 0.0),
                    "{e:?} at {p:?}: {naive:?} vs {got:?}"
                );
            } else {
                assert_eq!(
                    naive.v.is_nan(),
                    got.v.is_nan(),
                    "{e:?} at {p:?}: {naive:?} vs {got:?}"
                );
            }
        }
    }
}

/// Fixed finding (a regression test now): folding two finite constants into a non-finite one (`1e200 · (1e200 · x)`,
/// `1e300 + 1e300`, `1e200 / (1e-200 · x)`) reaches `Graph::constant` with inf: a
/// `debug_assert!` panic in debug builds, and in release an inf constant that
/// `emit::constant::magnitude` cannot print (`Literal::f64_unsuffixed(inf)` panics).
/// Reachable from attributes: see the fuzz report (`mass = 1e200 * 1e200`).
#[test]
fn folding_overflow_does_not_panic() {
    let cases = [
        E::Mul(c(1e200), bx(E::Mul(c(1e200), x()))),
        E::Add(c(1e300), bx(E::Add(c(1e308), x()))),
        E::Div(c(1e200), bx(E::Mul(c(1e-200), x()))),
    ];
    for e in &cases {
        if let Err(m) = try_build(e, &[0.5, 0.0, 0.0]) {
            panic!("{e:?}: {m}");
        }
    }
}

/// Divisions by expressions that vanish: what the DAG does (documented behaviour).
#[test]
fn division_by_vanishing_expressions() {
    let mut g = Graph::new();
    let (x, y) = (g.var(VarId(0)), g.var(VarId(1)));
    let one = Graph::ONE;
    let xm1 = g.sub(x, one);
    // x/(x − x): the denominator folds to the constant 0, and a `Div` by the zero node is
    // kept (the only way a constant denominator gets into the graph): ±inf, NaN at x = 0.
    let zero = g.sub(x, x);
    let q = g.div(x, zero);
    assert!(matches!(g.node(q), Node::Div(_, z) if z == Graph::ZERO));
    assert_eq!(sym::eval(&g, q, &[2.0, 0.0]), f64::INFINITY);
    assert!(sym::eval(&g, q, &[0.0, 0.0]).is_nan());
    // (x − 1)/(x − 1) is 1 everywhere, also at x = 1 where the naive value is NaN; 0/(x − 1)
    // is 0.
    assert_eq!(g.div(xm1, xm1), Graph::ONE);
    assert_eq!(g.div(Graph::ZERO, xm1), Graph::ZERO);
    // y/(x − 1) at x = 1: inf, its gradient inf and NaN.
    let r = g.div(y, xm1);
    let dr = gradient(&mut g, r, &super::vars(2));
    assert_eq!(sym::eval(&g, r, &[1.0, 1.0]), f64::INFINITY);
    assert!(sym::eval_many(&g, &dr, &[1.0, 1.0])
        .iter()
        .all(|v| !v.is_finite()));
    // |(x, y)| at the origin (a sphere contact at its centre, a distance between coincident
    // frames): the value is 0, the gradient and the normal v/|v| are NaN.
    let (xx, yy) = (g.mul(x, x), g.mul(y, y));
    let n2 = g.add(xx, yy);
    let norm = g.sqrt(n2);
    let grad = gradient(&mut g, norm, &super::vars(2));
    let normal = g.div(x, norm);
    assert_eq!(sym::eval(&g, norm, &[0.0, 0.0]), 0.0);
    assert!(sym::eval_many(&g, &grad, &[0.0, 0.0])
        .iter()
        .all(|v| v.is_nan()));
    assert!(sym::eval(&g, normal, &[0.0, 0.0]).is_nan());
    // Away from the singularity all is finite.
    assert!(sym::eval_many(&g, &grad, &[1e-150, 0.0])
        .iter()
        .all(|v| v.is_finite()));
}

/// `k·sin²θ·R + k·cos²θ·R` is `k·R` (the pair an A1 foot's Jacobian had: `−0.2 c₁(c₁c₂₃) −
/// 0.2 s₁(s₁c₂₃)`), whatever the grouping of the products and with the rest of the sum kept;
/// pairs with different coefficients, angles or remaining factors are left alone.
#[test]
fn sine_squared_plus_cosine_squared_is_one() {
    let mut g = Graph::new();
    let (q1, q2, q3) = (g.var(VarId(0)), g.var(VarId(1)), g.var(VarId(2)));
    let (s1, c1) = (g.sin(q1), g.cos(q1));
    let q23 = g.add(q2, q3);
    let c23 = g.cos(q23);
    let k = g.constant(-0.2);
    // −0.2 c₁(c₁c₂₃) − 0.2 s₁(s₁c₂₃) + q₂ = −0.2 c₂₃ + q₂
    let cc = g.mul(c1, c23);
    let cc = g.mul(c1, cc);
    let ss = g.mul(s1, c23);
    let ss = g.mul(s1, ss);
    let (kcc, kss) = (g.mul(k, cc), g.mul(k, ss));
    let sum = g.add(kcc, q2);
    let sum = g.add(sum, kss);
    let kc23 = g.mul(k, c23);
    assert_eq!(sum, g.add(kc23, q2));
    // s² + c² = 1, also as powers.
    let (s2, c2) = (g.powi(s1, 2), g.powi(c1, 2));
    assert_eq!(g.add(s2, c2), Graph::ONE);
    let three = g.constant(3.0);
    let (s2x3, c2x3) = (g.mul(three, s2), g.mul(three, c2));
    assert_eq!(g.add(s2x3, c2x3), three);
    // Different coefficients: 2 s² + 3 c² stays a sum of two terms.
    let two = g.constant(2.0);
    let s2x2 = g.mul(two, s2);
    let mixed = g.add(s2x2, c2x3);
    assert!(matches!(g.node(mixed), Node::Add(..)));
    // Different angles: sin²q₁ + cos²q₂ stays.
    let c2b = g.cos(q2);
    let c2b = g.powi(c2b, 2);
    let other = g.add(s2, c2b);
    assert!(matches!(g.node(other), Node::Add(..)));
    // Different remaining factors: s₁²c₂₃ + c₁²q₂ stays.
    let cq = g.mul(c1, q2);
    let cq = g.mul(c1, cq);
    let other = g.add(ss, cq);
    assert!(matches!(g.node(other), Node::Add(..)));
    // The value is kept where the identity applies.
    let at = [0.7_f64, -1.3, 0.4];
    let value = eval_graph(&g, &[sum], &at)[0];
    let expected = -0.2 * (at[1] + at[2]).cos() + at[1];
    assert!((value - expected).abs() < 1e-15, "{value} vs {expected}");
}
