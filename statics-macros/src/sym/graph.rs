//! The arena of expression nodes and its simplifying constructors.
//!
//! Every constructor returns the canonical node for its value: constants are folded, the usual
//! identities applied (`0·x`, `1·x`, `x+0`, `x−x`, like terms `a·x + b·x`), commutative
//! arguments ordered, and structurally equal nodes shared (hash-consing). Children always have
//! smaller indices than their parents, so index order is a topological order: the one
//! traversal that substitution, differentiation, evaluation and the emission plan share is
//! [`Graph::topological`] (forwards, or backwards for reverse-mode differentiation), with
//! [`Node::children`] and [`Node::map_children`] for what a node refers to (after egg's
//! `RecExpr` and `Language`).

use std::collections::HashMap;

/// A node of the [`Graph`]: only the graph makes them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(u32);

impl Id {
    /// The node's position in the arena (children come before parents).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl std::fmt::Display for Id {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "#{}", self.0)
    }
}

/// A variable (joint coordinate, parameter, multiplier, wrench component, placeholder),
/// numbered by the caller (see `kinematics::Vars`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarId(pub u32);

impl VarId {
    /// The variable's number, as an index into per-variable tables.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// One node of the expression DAG. Subtraction is `a + (−1)·b`; negation is `(−1)·x`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Node {
    /// A constant (finite for every validated model), stored by its bits so that nodes can be
    /// hashed.
    Const(u64),
    /// A variable.
    Var(VarId),
    /// `a + b`.
    Add(Id, Id),
    /// `a · b`; a constant factor always comes first.
    Mul(Id, Id),
    /// `a / b`; `b` is a constant only when folding would not give a finite value (`x / 0`).
    Div(Id, Id),
    /// `sin a`.
    Sin(Id),
    /// `cos a`.
    Cos(Id),
    /// `√a`.
    Sqrt(Id),
    /// `aⁿ`, `n ∉ {0, 1}`.
    Powi(Id, i32),
}

impl Node {
    /// The nodes this one refers to, in order.
    pub fn children(&self) -> impl Iterator<Item = Id> {
        let (a, b) = match *self {
            Node::Const(_) | Node::Var(_) => (None, None),
            Node::Add(a, b) | Node::Mul(a, b) | Node::Div(a, b) => (Some(a), Some(b)),
            Node::Sin(a) | Node::Cos(a) | Node::Sqrt(a) | Node::Powi(a, _) => (Some(a), None),
        };
        a.into_iter().chain(b)
    }

    /// The same operation on other children.
    pub fn map_children(self, mut f: impl FnMut(Id) -> Id) -> Node {
        match self {
            Node::Const(_) | Node::Var(_) => self,
            Node::Add(a, b) => Node::Add(f(a), f(b)),
            Node::Mul(a, b) => Node::Mul(f(a), f(b)),
            Node::Div(a, b) => Node::Div(f(a), f(b)),
            Node::Sin(a) => Node::Sin(f(a)),
            Node::Cos(a) => Node::Cos(f(a)),
            Node::Sqrt(a) => Node::Sqrt(f(a)),
            Node::Powi(a, n) => Node::Powi(f(a), n),
        }
    }
}

/// Sums with more terms than this are not re-collected on every addition (the cost would be
/// quadratic in the length of the sum), only extended.
const MAX_COLLECTED_TERMS: usize = 24;

/// The arena. Node 0 is the constant 0 and node 1 the constant 1.
pub struct Graph {
    nodes: Vec<Node>,
    memo: HashMap<Node, Id>,
}

impl Default for Graph {
    fn default() -> Self {
        Self::new()
    }
}

impl Graph {
    /// The constant zero.
    pub const ZERO: Id = Id(0);
    /// The constant one.
    pub const ONE: Id = Id(1);

    /// An arena holding only the constants 0 and 1.
    pub fn new() -> Self {
        let mut g = Graph {
            nodes: Vec::new(),
            memo: HashMap::new(),
        };
        g.intern(Node::Const(0f64.to_bits()));
        g.intern(Node::Const(1f64.to_bits()));
        g
    }

    /// Number of nodes stored.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// The node at `id`.
    pub fn node(&self, id: Id) -> Node {
        self.nodes[id.index()]
    }

    fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.memo.get(&node) {
            return id;
        }
        let id = Id(self.nodes.len() as u32);
        debug_assert!(
            node.children().all(|c| c < id),
            "children are interned before their parent"
        );
        self.nodes.push(node);
        self.memo.insert(node, id);
        id
    }

    /// The value of `id` if it is a constant.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// A constant; `-0.0` is stored as `0.0`.
    pub fn constant(&mut self, v: f64) -> Id {
        // The constructors never fold into a non-finite value, and `check` rejects non-finite
        // input; a non-finite constant is still stored (and emitted) rather than panicking.
        let v = if v == 0.0 { 0.0 } else { v };
        self.intern(Node::Const(v.to_bits()))
    }

    /// A variable.
    pub fn var(&mut self, v: VarId) -> Id {
        self.intern(Node::Var(v))
    }

    /// Splits `id` into a constant coefficient and the rest: `c·t ↦ (c, t)`, `t ↦ (1, t)`.
    fn split_coefficient(&self, id: Id) -> (f64, Id) {
        if let Node::Mul(a, b) = self.node(id) {
            if let Some(c) = self.as_const(a) {
                return (c, b);
            }
        }
        (1.0, id)
    }

    /// The terms of a sum, each as (coefficient, term), appended to `out`. A scaled sum
    /// `c·(a + b)` is one term: opening it would lose the sharing of `a + b`.
    fn collect_terms(&self, id: Id, out: &mut Vec<(f64, Id)>) {
        match self.node(id) {
            Node::Add(a, b) => {
                self.collect_terms(a, out);
                self.collect_terms(b, out);
            }
            _ => out.push(self.split_coefficient(id)),
        }
    }

    /// The number of terms of a sum, counted up to `limit` (a longer sum counts as `limit`).
    /// A loop, not recursion: an unsimplified sum can be a chain thousands of terms long.
    fn count_terms(&self, id: Id, limit: usize) -> usize {
        let mut n = 0;
        let mut stack = vec![id];
        while let Some(id) = stack.pop() {
            if n >= limit {
                break;
            }
            match self.node(id) {
                Node::Add(a, b) => stack.extend([b, a]),
                _ => n += 1,
            }
        }
        n
    }

    /// `a + b`, with like terms collected and constants summed.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        if a == Self::ZERO {
            return b;
        }
        if b == Self::ZERO {
            return a;
        }
        let plain = |g: &mut Self| {
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            g.intern(Node::Add(a, b))
        };
        if let (Some(x), Some(y)) = (self.as_const(a), self.as_const(b)) {
            // A sum that overflows is kept unfolded (it is reported to the user in `check`).
            return if (x + y).is_finite() {
                self.constant(x + y)
            } else {
                plain(self)
            };
        }
        // Multiples of one expression (a sum included): `(x + y) − (x + y)` is 0.
        let ((ca, ta), (cb, tb)) = (self.split_coefficient(a), self.split_coefficient(b));
        if ta == tb && (ca + cb).is_finite() {
            return self.scale(ca + cb, ta);
        }
        let limit = MAX_COLLECTED_TERMS;
        if self.count_terms(a, limit) + self.count_terms(b, limit) > limit {
            return plain(self);
        }
        let mut terms = Vec::new();
        self.collect_terms(a, &mut terms);
        self.collect_terms(b, &mut terms);
        // Collect like terms.
        let mut merged: Vec<(Id, f64)> = Vec::with_capacity(terms.len());
        for (c, t) in terms {
            self.collect_like(&mut merged, c, t);
        }
        if merged.iter().any(|&(_, c)| !c.is_finite()) {
            return plain(self);
        }
        merged.retain(|&(_, c)| c != 0.0);
        self.pythagoras(&mut merged);
        // Canonical order: by term index, the constant (index 1) first.
        merged.sort_by_key(|&(t, _)| t);
        let mut acc = Self::ZERO;
        for (t, c) in merged {
            let term = if t == Self::ONE {
                self.constant(c)
            } else {
                self.scale(c, t)
            };
            acc = if acc == Self::ZERO {
                term
            } else {
                self.intern(Node::Add(acc, term))
            };
        }
        acc
    }

    /// Adds `c·t` to the collected terms `merged` (term, coefficient): to the entry of a like
    /// term if there is one. A coefficient inside `t` (which `mul` puts in front) joins `c`, and
    /// a constant is the term `1` with its value as coefficient.
    fn collect_like(&self, merged: &mut Vec<(Id, f64)>, c: f64, t: Id) {
        let (k, t) = self.split_coefficient(t);
        let (c, t) = match self.as_const(t) {
            Some(v) => (c * k * v, Self::ONE),
            None => (c * k, t),
        };
        match merged.iter_mut().find(|(u, _)| *u == t) {
            Some(entry) => entry.1 += c,
            None => merged.push((t, c)),
        }
    }

    /// `k·sin²θ·R + k·cos²θ·R = k·R` among the collected terms of a sum, until no such pair
    /// is left. A chain's rotation products leave these pairs (an A1 foot's Jacobian had
    /// `−0.2 c₁(c₁c₂₃) − 0.2 s₁(s₁c₂₃)`, which is `−0.2 c₂₃`).
    fn pythagoras(&mut self, merged: &mut Vec<(Id, f64)>) {
        while let Some((i, j, rest)) = self.pythagorean_pair(merged) {
            let c = merged[i].1;
            // j > i: remove the later one first.
            merged.remove(j);
            merged.remove(i);
            let t = rest.into_iter().fold(Self::ONE, |acc, f| self.mul(acc, f));
            self.collect_like(merged, c, t);
            merged.retain(|&(_, c)| c != 0.0);
        }
    }

    /// Two terms `k·X·a·a` and `k·X·b·b` with `{a, b} = {sin θ, cos θ}`: their positions and
    /// the common factors `X`.
    fn pythagorean_pair(&self, merged: &[(Id, f64)]) -> Option<(usize, usize, Vec<Id>)> {
        let factored: Vec<(usize, Vec<Id>)> = merged
            .iter()
            .enumerate()
            .filter_map(|(i, &(t, _))| self.squared_trig_factors(t).map(|f| (i, f)))
            .collect();
        for (x, (i, fi)) in factored.iter().enumerate() {
            for (j, fj) in &factored[x + 1..] {
                if merged[*i].1 != merged[*j].1 {
                    continue;
                }
                let (only_i, only_j, common) = multiset_split(fi, fj);
                if self.sin_cos_squares(&only_i, &only_j) || self.sin_cos_squares(&only_j, &only_i)
                {
                    return Some((*i, *j, common));
                }
            }
        }
        None
    }

    /// The factors of a product (sorted), when there are at most eight and one of them is a
    /// sine or cosine that appears twice; `None` otherwise (the test is cheap for the sums
    /// that have no such term, which are nearly all).
    fn squared_trig_factors(&self, t: Id) -> Option<Vec<Id>> {
        if !matches!(self.node(t), Node::Mul(..) | Node::Powi(_, 2)) {
            return None;
        }
        let mut factors = Vec::new();
        let mut stack = vec![t];
        while let Some(id) = stack.pop() {
            match self.node(id) {
                Node::Mul(a, b) => stack.extend([a, b]),
                Node::Powi(a, 2) => stack.extend([a, a]),
                _ => factors.push(id),
            }
            if factors.len() + stack.len() > 8 {
                return None;
            }
        }
        factors.sort();
        let squared = factors
            .windows(2)
            .any(|w| w[0] == w[1] && matches!(self.node(w[0]), Node::Sin(_) | Node::Cos(_)));
        squared.then_some(factors)
    }

    /// Whether `a` is `[sin θ, sin θ]` and `b` is `[cos θ, cos θ]` for one θ.
    fn sin_cos_squares(&self, a: &[Id], b: &[Id]) -> bool {
        match (a, b) {
            ([s1, s2], [c1, c2]) if s1 == s2 && c1 == c2 => matches!(
                (self.node(*s1), self.node(*c1)),
                (Node::Sin(x), Node::Cos(y)) if x == y
            ),
            _ => false,
        }
    }

    /// `a + b` without opening either sum (zeros and constants still folded): for running sums
    /// whose partial sums are themselves used, such as the lever arms of a Jacobian, which
    /// grow by terms that sort before the existing ones and would otherwise be rebuilt term by
    /// term at every step.
    pub fn add_grouped(&mut self, a: Id, b: Id) -> Id {
        if a == Self::ZERO {
            return b;
        }
        if b == Self::ZERO {
            return a;
        }
        if self.as_const(a).is_some() && self.as_const(b).is_some() {
            return self.add(a, b);
        }
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.intern(Node::Add(a, b))
    }

    /// `c · t` for a constant `c` and a non-constant `t` that carries no coefficient.
    fn scale(&mut self, c: f64, t: Id) -> Id {
        if c == 0.0 {
            Self::ZERO
        } else if c == 1.0 {
            t
        } else {
            let c = self.constant(c);
            self.intern(Node::Mul(c, t))
        }
    }

    /// `a − b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        let nb = self.neg(b);
        self.add(a, nb)
    }

    /// `−a`.
    pub fn neg(&mut self, a: Id) -> Id {
        let m1 = self.constant(-1.0);
        self.mul(m1, a)
    }

    /// `a · b`, with constants folded and pulled to the front.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        if a == Self::ZERO || b == Self::ZERO {
            return Self::ZERO;
        }
        if a == Self::ONE {
            return b;
        }
        if b == Self::ONE {
            return a;
        }
        let (ca, ta) = self.split_coefficient(a);
        let (cb, tb) = self.split_coefficient(b);
        let (ca, ta) = match self.as_const(ta) {
            Some(v) => (ca * v, Self::ONE),
            None => (ca, ta),
        };
        let (cb, tb) = match self.as_const(tb) {
            Some(v) => (cb * v, Self::ONE),
            None => (cb, tb),
        };
        let c = ca * cb;
        if !c.is_finite() {
            // An overflowing product of constants is kept unfolded (reported in `check`).
            let (a, b) = if a <= b { (a, b) } else { (b, a) };
            return self.intern(Node::Mul(a, b));
        }
        let t = match (ta, tb) {
            (Self::ONE, t) | (t, Self::ONE) => t,
            (x, y) => {
                let (x, y) = if x <= y { (x, y) } else { (y, x) };
                self.intern(Node::Mul(x, y))
            }
        };
        if t == Self::ONE {
            return self.constant(c);
        }
        // A coefficient inside a sum is distributed only when the sum is a single term, so
        // `−(a + b)` stays one negation rather than two.
        self.scale(c, t)
    }

    /// `a / b`. Division by a constant becomes multiplication by its reciprocal.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        if a == Self::ZERO {
            return Self::ZERO;
        }
        if a == b {
            return Self::ONE;
        }
        if let Some(y) = self.as_const(b) {
            let r = 1.0 / y;
            if r.is_finite() && y != 0.0 {
                let r = self.constant(r);
                return self.mul(r, a);
            }
        }
        let (ca, ta) = self.split_coefficient(a);
        let (cb, tb) = self.split_coefficient(b);
        let (ca, ta) = match self.as_const(ta) {
            Some(v) => (ca * v, Self::ONE),
            None => (ca, ta),
        };
        let q = if ta == tb {
            Self::ONE
        } else {
            self.intern(Node::Div(ta, tb))
        };
        if !(ca / cb).is_finite() {
            return self.intern(Node::Div(a, b));
        }
        let c = self.constant(ca / cb);
        self.mul(c, q)
    }

    /// `sin a`.
    pub fn sin(&mut self, a: Id) -> Id {
        if let Some(x) = self.as_const(a) {
            return self.constant(x.sin());
        }
        let (c, t) = self.split_coefficient(a);
        if c < 0.0 {
            let pos = self.scale(-c, t);
            let s = self.intern(Node::Sin(pos));
            return self.neg(s);
        }
        self.intern(Node::Sin(a))
    }

    /// `cos a`.
    pub fn cos(&mut self, a: Id) -> Id {
        if let Some(x) = self.as_const(a) {
            return self.constant(x.cos());
        }
        let (c, t) = self.split_coefficient(a);
        if c < 0.0 {
            let pos = self.scale(-c, t);
            return self.intern(Node::Cos(pos));
        }
        self.intern(Node::Cos(a))
    }

    /// `√a`.
    pub fn sqrt(&mut self, a: Id) -> Id {
        if let Some(x) = self.as_const(a) {
            if x >= 0.0 {
                return self.constant(x.sqrt());
            }
        }
        self.intern(Node::Sqrt(a))
    }

    /// `aⁿ`.
    pub fn powi(&mut self, a: Id, n: i32) -> Id {
        match n {
            0 => Self::ONE,
            1 => a,
            _ => {
                if let Some(x) = self.as_const(a) {
                    let v = x.powi(n);
                    if v.is_finite() {
                        return self.constant(v);
                    }
                }
                if let Node::Powi(b, m) = self.node(a) {
                    if let Some(k) = m.checked_mul(n) {
                        return self.powi(b, k);
                    }
                }
                self.intern(Node::Powi(a, n))
            }
        }
    }

    /// The node `node` through the simplifying constructors (what substitution rebuilds).
    pub fn make(&mut self, node: Node) -> Id {
        match node {
            Node::Const(_) | Node::Var(_) => self.intern(node),
            Node::Add(a, b) => self.add(a, b),
            Node::Mul(a, b) => self.mul(a, b),
            Node::Div(a, b) => self.div(a, b),
            Node::Sin(a) => self.sin(a),
            Node::Cos(a) => self.cos(a),
            Node::Sqrt(a) => self.sqrt(a),
            Node::Powi(a, n) => self.powi(a, n),
        }
    }

    /// The children of a node.
    pub fn children(&self, id: Id) -> impl Iterator<Item = Id> {
        self.node(id).children()
    }

    /// Every node of the arena, in index order.
    #[cfg(test)]
    pub fn ids(&self) -> impl Iterator<Item = Id> {
        (0..self.nodes.len() as u32).map(Id)
    }

    /// Every node reachable from `roots`, children before parents (increasing index).
    pub fn topological(&self, roots: &[Id]) -> Vec<Id> {
        let seen = self.reachable(roots);
        (0..seen.len())
            .filter(|&i| seen[i])
            .map(|i| Id(i as u32))
            .collect()
    }

    /// Marks every node reachable from `roots` (indexable by [`Id::index`]).
    pub fn reachable(&self, roots: &[Id]) -> Vec<bool> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            stack.extend(self.children(id));
        }
        seen
    }
}

/// `(a − b, b − a, a ∩ b)` of two sorted multisets.
fn multiset_split(a: &[Id], b: &[Id]) -> (Vec<Id>, Vec<Id>, Vec<Id>) {
    let (mut only_a, mut only_b, mut common) = (Vec::new(), Vec::new(), Vec::new());
    let (mut i, mut j) = (0, 0);
    loop {
        match (a.get(i), b.get(j)) {
            (Some(x), Some(y)) if x == y => {
                common.push(*x);
                (i, j) = (i + 1, j + 1);
            }
            (Some(x), y) if y.is_none_or(|y| x < y) => {
                only_a.push(*x);
                i += 1;
            }
            (_, Some(y)) => {
                only_b.push(*y);
                j += 1;
            }
            _ => return (only_a, only_b, common),
        }
    }
}
