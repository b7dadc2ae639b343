//! Numbers for the property tests: a scalar trait over `f64`, values with a rigorous
//! (first-order-free) bound on their rounding error, and forward-mode dual numbers; a small
//! expression AST with a naive tree evaluator, its proptest strategy, and an evaluator of the
//! graph generic over the scalar.

use crate::sym::{Graph, Id, Node, VarId};
use proptest::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};

/// The scalar operations the graph and the AST use.
pub trait Num: Clone + std::fmt::Debug {
    fn cst(v: f64) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn div(&self, o: &Self) -> Self;
    fn sin(&self) -> Self;
    fn cos(&self) -> Self;
    fn sqrt(&self) -> Self;
    fn powi(&self, n: i32) -> Self;
    /// A constant of the graph, which may have been rounded when the constructors folded it.
    fn folded(v: f64) -> Self {
        Self::cst(v)
    }
    fn neg(&self) -> Self {
        self.mul(&Self::cst(-1.0))
    }
    fn sub(&self, o: &Self) -> Self {
        self.add(&o.neg())
    }
}

impl Num for f64 {
    fn cst(v: f64) -> Self {
        v
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn div(&self, o: &Self) -> Self {
        self / o
    }
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    fn sqrt(&self) -> Self {
        f64::sqrt(*self)
    }
    fn powi(&self, n: i32) -> Self {
        f64::powi(*self, n)
    }
}

const EPS: f64 = f64::EPSILON;

/// A computed value `v` and a bound `e` on `|v − exact|`, the exact value being the result of
/// the same formula in real arithmetic on the exact inputs. Every operation adds its own
/// rounding (two ulps for the transcendental functions) to the propagated input errors.
#[derive(Clone, Copy, Debug)]
pub struct B {
    pub v: f64,
    pub e: f64,
}

impl B {
    fn new(v: f64, propagated: f64, ulps: f64) -> B {
        let e = propagated + ulps * EPS * v.abs();
        B {
            v,
            e: if e.is_nan() { f64::INFINITY } else { e },
        }
    }
}

impl Num for B {
    fn cst(v: f64) -> Self {
        B { v, e: 0.0 }
    }
    fn folded(v: f64) -> Self {
        B {
            v,
            e: EPS * v.abs(),
        }
    }
    fn add(&self, o: &Self) -> Self {
        B::new(self.v + o.v, self.e + o.e, 1.0)
    }
    fn mul(&self, o: &Self) -> Self {
        let p = self.v.abs() * o.e + o.v.abs() * self.e + self.e * o.e;
        B::new(self.v * o.v, p, 1.0)
    }
    fn div(&self, o: &Self) -> Self {
        let v = self.v / o.v;
        let room = o.v.abs() - o.e;
        let p = if room > 0.0 {
            (self.e + v.abs() * o.e) / room
        } else {
            f64::INFINITY
        };
        B::new(v, p, 1.0)
    }
    fn sin(&self) -> Self {
        B::new(self.v.sin(), self.e.min(2.0), 2.0)
    }
    fn cos(&self) -> Self {
        B::new(self.v.cos(), self.e.min(2.0), 2.0)
    }
    fn sqrt(&self) -> Self {
        let v = self.v.sqrt();
        // |√x − √y| ≤ √|x − y| and ≤ |x − y| / √x.
        let p = if v > 0.0 {
            (self.e / v).min(self.e.sqrt())
        } else {
            self.e.sqrt()
        };
        B::new(v, p, 1.0)
    }
    fn powi(&self, n: i32) -> Self {
        let v = self.v.powi(n);
        let a = self.v.abs();
        // Over |x − a| ≤ e, |xⁿ − aⁿ| is largest at the end of the interval farthest from 0
        // (n > 0) or nearest to 0 (n < 0).
        let p = if self.e == 0.0 {
            0.0
        } else if n > 0 {
            (a + self.e).powi(n) - a.powi(n)
        } else if a > self.e {
            (a - self.e).powi(n) - a.powi(n)
        } else {
            f64::INFINITY
        };
        // powi multiplies by repeated squaring: about 2·log2|n| roundings.
        B::new(
            v,
            p.abs() * (1.0 + 4.0 * EPS),
            2.0 * f64::from(n.unsigned_abs()),
        )
    }
}

/// A forward-mode dual number `v + d·ε`.
#[derive(Clone, Debug)]
pub struct Dual<T> {
    pub v: T,
    pub d: T,
}

impl<T: Num> Num for Dual<T> {
    fn cst(v: f64) -> Self {
        Dual {
            v: T::cst(v),
            d: T::cst(0.0),
        }
    }
    fn folded(v: f64) -> Self {
        Dual {
            v: T::folded(v),
            d: T::cst(0.0),
        }
    }
    fn add(&self, o: &Self) -> Self {
        Dual {
            v: self.v.add(&o.v),
            d: self.d.add(&o.d),
        }
    }
    fn mul(&self, o: &Self) -> Self {
        Dual {
            v: self.v.mul(&o.v),
            d: self.d.mul(&o.v).add(&self.v.mul(&o.d)),
        }
    }
    fn div(&self, o: &Self) -> Self {
        let v = self.v.div(&o.v);
        let d = self.d.sub(&v.mul(&o.d)).div(&o.v);
        Dual { v, d }
    }
    fn sin(&self) -> Self {
        Dual {
            v: self.v.sin(),
            d: self.v.cos().mul(&self.d),
        }
    }
    fn cos(&self) -> Self {
        Dual {
            v: self.v.cos(),
            d: self.v.sin().mul(&self.d).neg(),
        }
    }
    fn sqrt(&self) -> Self {
        let v = self.v.sqrt();
        let d = self.d.div(&v.mul(&T::cst(2.0)));
        Dual { v, d }
    }
    fn powi(&self, n: i32) -> Self {
        match n {
            0 => Dual::cst(1.0),
            _ => Dual {
                v: self.v.powi(n),
                d: T::cst(f64::from(n)).mul(&self.v.powi(n - 1)).mul(&self.d),
            },
        }
    }
}

/// Values of `ids` in the graph over any scalar, `vars[k]` being variable `k`.
pub fn eval_graph<T: Num>(g: &Graph, ids: &[Id], vars: &[T]) -> Vec<T> {
    let mut val: Vec<Option<T>> = vec![None; g.len()];
    for id in g.topological(ids) {
        let v = |k: Id| val[k.index()].clone().expect("children come first");
        val[id.index()] = Some(match g.node(id) {
            Node::Const(bits) => T::folded(f64::from_bits(bits)),
            Node::Var(k) => vars[k.index()].clone(),
            Node::Add(a, b) => v(a).add(&v(b)),
            Node::Mul(a, b) => v(a).mul(&v(b)),
            Node::Div(a, b) => v(a).div(&v(b)),
            Node::Sin(a) => v(a).sin(),
            Node::Cos(a) => v(a).cos(),
            Node::Sqrt(a) => v(a).sqrt(),
            Node::Powi(a, n) => v(a).powi(n),
        });
    }
    ids.iter()
        .map(|&i| val[i.index()].clone().expect("evaluated"))
        .collect()
}

/// A small expression, built into the graph with the smart constructors and evaluated
/// naively as a tree.
#[derive(Clone, Debug)]
pub enum E {
    Var(u32),
    Const(f64),
    Add(Box<E>, Box<E>),
    Sub(Box<E>, Box<E>),
    Mul(Box<E>, Box<E>),
    Div(Box<E>, Box<E>),
    Neg(Box<E>),
    Sin(Box<E>),
    Cos(Box<E>),
    Sqrt(Box<E>),
    Powi(Box<E>, i32),
}

impl E {
    /// The naive value, every operation in the order written.
    pub fn eval<T: Num>(&self, x: &[T]) -> T {
        match self {
            E::Var(k) => x[*k as usize].clone(),
            E::Const(c) => T::cst(*c),
            E::Add(a, b) => a.eval(x).add(&b.eval(x)),
            E::Sub(a, b) => a.eval(x).sub(&b.eval(x)),
            E::Mul(a, b) => a.eval(x).mul(&b.eval(x)),
            E::Div(a, b) => a.eval(x).div(&b.eval(x)),
            E::Neg(a) => a.eval(x).neg(),
            E::Sin(a) => a.eval(x).sin(),
            E::Cos(a) => a.eval(x).cos(),
            E::Sqrt(a) => a.eval(x).sqrt(),
            E::Powi(a, n) => a.eval(x).powi(*n),
        }
    }

    /// The node of the expression, through the simplifying constructors.
    pub fn build(&self, g: &mut Graph) -> Id {
        match self {
            E::Var(k) => g.var(VarId(*k)),
            E::Const(c) => g.constant(*c),
            E::Add(a, b) | E::Sub(a, b) | E::Mul(a, b) | E::Div(a, b) => {
                let (x, y) = (a.build(g), b.build(g));
                match self {
                    E::Add(..) => g.add(x, y),
                    E::Sub(..) => g.sub(x, y),
                    E::Mul(..) => g.mul(x, y),
                    _ => g.div(x, y),
                }
            }
            E::Neg(a) => {
                let x = a.build(g);
                g.neg(x)
            }
            E::Sin(a) => {
                let x = a.build(g);
                g.sin(x)
            }
            E::Cos(a) => {
                let x = a.build(g);
                g.cos(x)
            }
            E::Sqrt(a) => {
                let x = a.build(g);
                g.sqrt(x)
            }
            E::Powi(a, n) => {
                let x = a.build(g);
                g.powi(x, *n)
            }
        }
    }

    /// Nesting depth.
    pub fn depth(&self) -> usize {
        match self {
            E::Var(_) | E::Const(_) => 1,
            E::Add(a, b) | E::Sub(a, b) | E::Mul(a, b) | E::Div(a, b) => {
                1 + a.depth().max(b.depth())
            }
            E::Neg(a) | E::Sin(a) | E::Cos(a) | E::Sqrt(a) | E::Powi(a, _) => 1 + a.depth(),
        }
    }
}

/// Constants that exercise folding: small integers, their reciprocals, signs, and a few
/// "ugly" values. Magnitudes stay moderate so that folding cannot overflow (the hard cases
/// with 1e±200 are separate tests).
fn constant() -> impl Strategy<Value = f64> {
    prop_oneof![
        prop::sample::select(vec![0.0, 1.0, -1.0, 2.0, -2.0, 0.5, 3.0, -0.25, 1e-3, 1e3]),
        -10.0..10.0f64,
    ]
}

/// Random expressions over `nvars` variables, up to about `size` nodes.
pub fn expr(nvars: u32, depth: u32, size: u32) -> impl Strategy<Value = E> {
    let leaf = prop_oneof![
        3 => (0..nvars).prop_map(E::Var),
        2 => constant().prop_map(E::Const),
    ];
    leaf.prop_recursive(depth, size, 2, |inner| {
        let b = |f: fn(Box<E>, Box<E>) -> E, i: BoxedStrategy<E>| {
            (i.clone(), i).prop_map(move |(a, b)| f(Box::new(a), Box::new(b)))
        };
        let u = |f: fn(Box<E>) -> E, i: BoxedStrategy<E>| i.prop_map(move |a| f(Box::new(a)));
        let i = inner.boxed();
        prop_oneof![
            4 => b(E::Add, i.clone()),
            3 => b(E::Sub, i.clone()),
            4 => b(E::Mul, i.clone()),
            1 => b(E::Div, i.clone()),
            1 => u(E::Neg, i.clone()),
            2 => u(E::Sin, i.clone()),
            2 => u(E::Cos, i.clone()),
            1 => u(E::Sqrt, i.clone()),
            1 => (i, -3..=4i32).prop_map(|(a, n)| E::Powi(Box::new(a), n)),
        ]
    })
}

/// Random points: `count` points of `nvars` coordinates in `[-3, 3]`.
pub fn points(nvars: usize, count: usize) -> impl Strategy<Value = Vec<Vec<f64>>> {
    prop::collection::vec(prop::collection::vec(-3.0..3.0f64, nvars), count)
}

/// Relative slack for comparisons with the graph. The constructors fold constants at build
/// time (`3·(2·x)` is `6·x`, `0.001 + (z + 2)` is `z + 2.001`, derivatives multiply
/// coefficients) and graph constants carry one rounding in their bound ([`Num::folded`]), but
/// folding can also cancel: the Hessian of `(3.39·x0 − x1)·(1000·x1 − (1000.001·x1 − x2))`
/// folds `1000·3.39 − 1000.001·3.39` rather than `(1000 − 1000.001)·3.39` (the negated sum is
/// not distributed, see `hard::sum_minus_itself_is_the_zero_node`), a relative error of about
/// 1e6 ulps ≈ 2e-10 with this file's constants (1e3 and 1e-3). Real mistakes (a wrong rule, a
/// wrong merge) are O(1) relative errors. The largest use of the slack is printed.
pub const FOLD: f64 = 1e-9;

/// The largest relative difference seen beyond the rounding bounds (bits of an f64).
static EXCESS: AtomicU64 = AtomicU64::new(0);

/// The largest relative difference that [`agree`] accepted only thanks to its `rel` slack.
pub fn excess() -> f64 {
    f64::from_bits(EXCESS.load(Ordering::Relaxed))
}

/// Whether two bounded values agree: their distance is within the sum of their error bounds
/// (with a safety factor for the libm functions' accuracy) or within `rel` of their size.
pub fn agree(a: &B, b: &B, rel: f64) -> bool {
    let d = (a.v - b.v).abs();
    if d <= 4.0 * (a.e + b.e) + 1e-300 {
        return true;
    }
    let r = d / a.v.abs().max(b.v.abs());
    if r <= rel {
        EXCESS.fetch_max(r.to_bits(), Ordering::Relaxed);
        return true;
    }
    false
}
