//! Which subexpressions get a name: the common-subexpression plan shared by the Rust emitter and
//! the formula printer.
//!
//! Every node used more than once is bound, in index order (a topological order of the DAG);
//! the sine and cosine of one argument are bound together, as one `sin_cos`.

use super::names::fresh;
use crate::sym::{Graph, Id, Node, VarId};
use std::collections::{BTreeMap, BTreeSet};

/// One named intermediate value.
pub enum Binding {
    /// `name = value of id`.
    Value { id: Id, name: String },
    /// `(sin_name, cos_name) = sin_cos(arg)`.
    SinCos {
        arg: Id,
        sin: Id,
        cos: Id,
        sin_name: String,
        cos_name: String,
    },
}

/// The bindings, in evaluation order, and the variables the expressions read.
pub struct Plan {
    pub bindings: Vec<Binding>,
    /// How many of the first bindings are the values the leading angles read (sums of joint
    /// coordinates), which read no sine or cosine.
    pub leading_values: usize,
    /// How many bindings after those are `sin_cos` of arguments that read no sine or cosine:
    /// the emitter evaluates them together, in one `sin_cos_array` call.
    pub leading_trig: usize,
    pub used_vars: BTreeSet<VarId>,
}

/// Plans the evaluation of `roots`; `short[v]` is a readable name of variable `v`, `reserved`
/// are names bindings must not take.
pub fn plan(g: &Graph, roots: &[Id], short: &[String], reserved: &BTreeSet<String>) -> Plan {
    let order = g.topological(roots);
    let mut uses = vec![0usize; g.len()];
    for &r in roots {
        uses[r.index()] += 1;
    }
    let mut used_vars = BTreeSet::new();
    let mut sines: BTreeMap<Id, Id> = BTreeMap::new();
    let mut cosines: BTreeMap<Id, Id> = BTreeMap::new();
    for &id in &order {
        for c in g.children(id) {
            uses[c.index()] += 1;
        }
        match g.node(id) {
            Node::Var(v) => {
                used_vars.insert(v);
            }
            Node::Sin(a) => {
                sines.insert(a, id);
            }
            Node::Cos(a) => {
                cosines.insert(a, id);
            }
            _ => {}
        }
    }
    // A sine and cosine of one argument read it once, through `sin_cos`.
    for (a, _) in sines.iter().filter(|(a, _)| cosines.contains_key(a)) {
        uses[a.index()] -= 1;
    }
    let mut taken: BTreeSet<String> = reserved.clone();
    let mut bound: BTreeSet<Id> = BTreeSet::new();
    let mut bindings = Vec::new();
    let mut temp = 0usize;
    // How deeply each unbound node nests when written inline (bound nodes are a name: 0).
    let mut depth = vec![0usize; g.len()];
    // How many terms (factors) an unbound sum (product) has when written flat.
    let mut width = vec![1usize; g.len()];
    for &id in &order {
        let node = g.node(id);
        let pair = match node {
            Node::Sin(a) => cosines.get(&a).map(|&c| (a, id, c)),
            Node::Cos(a) => sines.get(&a).map(|&s| (a, s, id)),
            _ => None,
        };
        if let Some((arg, sin, cos)) = pair {
            if bound.contains(&id) {
                continue;
            }
            let base = trig_name(g, short, arg);
            let sin_name = fresh(&mut taken, &format!("s{base}"));
            let cos_name = fresh(&mut taken, &format!("c{base}"));
            bound.insert(sin);
            bound.insert(cos);
            bindings.push(Binding::SinCos {
                arg,
                sin,
                cos,
                sin_name,
                cos_name,
            });
            continue;
        }
        let worth_binding = !matches!(node, Node::Const(_) | Node::Var(_));
        let nesting = inline_depth(g, id, &bound, &depth);
        let terms = inline_terms(g, id, &bound, &width);
        let too_big = nesting > MAX_INLINE_DEPTH || terms > MAX_INLINE_TERMS;
        if worth_binding && (uses[id.index()] > 1 || too_big) {
            let name = fresh(&mut taken, &format!("t{temp}"));
            temp += 1;
            bound.insert(id);
            bindings.push(Binding::Value { id, name });
        } else {
            depth[id.index()] = nesting;
            width[id.index()] = terms;
        }
    }
    let (bindings, leading_values, leading_trig) = trigonometry_first(g, &order, bindings);
    Plan {
        bindings,
        leading_values,
        leading_trig,
        used_vars,
    }
}

/// The deepest an expression is nested when written inline: a node that would nest deeper is
/// bound to a name, so the emitters (which recurse into inline operands) and the compiler
/// reading the generated code see shallow expressions, however deep the expression is.
const MAX_INLINE_DEPTH: usize = 64;

/// The most terms a sum (or factors a product) may have when written inline: a longer one is
/// written in named parts, because rustc reads `a + b + c + …` as a tree as deep as the sum
/// is long and overflows its stack at some thousands of terms.
const MAX_INLINE_TERMS: usize = 256;

/// How many terms `id` has when written flat: a sum opens its unbound sums, a product its
/// unbound products; anything else is one term.
fn inline_terms(g: &Graph, id: Id, bound: &BTreeSet<Id>, width: &[usize]) -> usize {
    let node = g.node(id);
    if !matches!(node, Node::Add(..) | Node::Mul(..)) {
        return 1;
    }
    node.children()
        .map(|c| {
            let same = std::mem::discriminant(&g.node(c)) == std::mem::discriminant(&node);
            if same && !bound.contains(&c) {
                width[c.index()]
            } else {
                1
            }
        })
        .sum()
}

/// How deeply `id` nests when written inline, from the depths of its operands. Sums of sums
/// and products of products are written flat (one level).
fn inline_depth(g: &Graph, id: Id, bound: &BTreeSet<Id>, depth: &[usize]) -> usize {
    let node = g.node(id);
    node.children()
        .map(|c| {
            let d = if bound.contains(&c) {
                0
            } else {
                depth[c.index()]
            };
            let flat = matches!(
                (node, g.node(c)),
                (Node::Add(..), Node::Add(..)) | (Node::Mul(..), Node::Mul(..))
            );
            if flat && !bound.contains(&c) {
                d
            } else {
                d + 1
            }
        })
        .max()
        .unwrap_or(1)
}

/// Moves to the front every `sin_cos` whose argument reads no sine or cosine (a joint
/// coordinate, or a sum of them such as `q2 + q3` for parallel axes), after the bindings their
/// arguments read (those sums), and says how many of each there are. The emitter evaluates the
/// angles in one call (SIMD lanes for `f64`): one kernel call for all of them rather than one per
/// sum; and when a call is not inlined, every floating-point register being caller-saved on
/// x86-64 and AArch64, a call in the middle of the arithmetic would spill and reload the values
/// live across it.
fn trigonometry_first(
    g: &Graph,
    order: &[Id],
    bindings: Vec<Binding>,
) -> (Vec<Binding>, usize, usize) {
    // Whether each node reads a sine or cosine (`order` puts children first).
    let mut reads_trig = vec![false; g.len()];
    for &id in order {
        let own = matches!(g.node(id), Node::Sin(_) | Node::Cos(_));
        reads_trig[id.index()] = own || g.children(id).any(|c| reads_trig[c.index()]);
    }
    let leading =
        |b: &Binding| matches!(b, Binding::SinCos { arg, .. } if !reads_trig[arg.index()]);
    // The bound values the leading arguments read, through other bound values.
    let arguments: Vec<Id> = bindings
        .iter()
        .filter_map(|b| match b {
            Binding::SinCos { arg, .. } if leading(b) => Some(*arg),
            _ => None,
        })
        .collect();
    let read = g.reachable(&arguments);
    let (mut prelude, mut array, mut rest) = (Vec::new(), Vec::new(), Vec::new());
    for b in bindings {
        match &b {
            Binding::Value { id, .. } if read[id.index()] => prelude.push(b),
            _ if leading(&b) => array.push(b),
            _ => rest.push(b),
        }
    }
    let (values, angles) = (prelude.len(), array.len());
    (
        prelude.into_iter().chain(array).chain(rest).collect(),
        values,
        angles,
    )
}

/// `1` for `q1`, `12` for `q1 + q2`, `_elbow` for `elbow`, `` for anything else.
fn trig_name(g: &Graph, short: &[String], arg: Id) -> String {
    let mut vars = Vec::new();
    let mut stack = vec![arg];
    while let Some(id) = stack.pop() {
        match g.node(id) {
            Node::Add(a, b) => {
                stack.push(b);
                stack.push(a);
            }
            Node::Var(v) => vars.push(short[v.index()].clone()),
            _ => return String::new(),
        }
    }
    let digits: Option<Vec<&str>> = vars
        .iter()
        .map(|v| {
            v.strip_prefix('q')
                .filter(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()))
        })
        .collect();
    match digits {
        Some(d) if d.iter().all(|s| s.len() == 1) => d.concat(),
        _ => format!("_{}", vars.join("_")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(b: &Binding) -> String {
        match b {
            Binding::Value { name, .. } => name.clone(),
            Binding::SinCos { sin_name, .. } => sin_name.clone(),
        }
    }

    /// Three parallel axes: `q1 + q2` is read by two angles (so it is bound), and the angles
    /// `q1`, `q1 + q2`, `q1 + q2 + q3` all go to the one array after it; the angle `x·s1`
    /// reads a sine and stays after the array.
    #[test]
    fn sums_of_coordinates_join_the_array_after_the_values_they_read() {
        let mut g = Graph::new();
        let q: Vec<Id> = (0..3).map(|i| g.var(VarId(i))).collect();
        let q12 = g.add(q[0], q[1]);
        let q123 = g.add(q12, q[2]);
        let mut roots = Vec::new();
        for a in [q[0], q12, q123] {
            let (s, c) = (g.sin(a), g.cos(a));
            roots.push(g.mul(s, c));
        }
        let s1 = g.sin(q[0]);
        let inner = g.mul(q[2], s1);
        let (s, c) = (g.sin(inner), g.cos(inner));
        roots.push(g.add(s, c));
        let short = ["q1", "q2", "q3"].map(String::from);
        let p = plan(&g, &roots, &short, &BTreeSet::new());
        let order: Vec<String> = p.bindings.iter().map(names).collect();
        assert_eq!((p.leading_values, p.leading_trig), (1, 3), "{order:?}");
        assert_eq!(order[..4], ["t0", "s1", "s12", "s123"]);
        assert!(matches!(
            p.bindings[4],
            Binding::SinCos { arg, .. } if arg == inner
        ));
    }
}
