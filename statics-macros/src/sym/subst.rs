//! Substitution of variables by expressions.

use super::graph::{Graph, Id, Node, VarId};
use std::collections::BTreeMap;

/// `roots` with every variable in `map` replaced by its expression (re-simplified on the way).
pub fn substitute(g: &mut Graph, roots: &[Id], map: &BTreeMap<VarId, Id>) -> Vec<Id> {
    let reach = g.reachable(roots);
    let mut new: Vec<Id> = (0..reach.len() as Id).collect();
    for id in 0..reach.len() {
        if !reach[id] {
            continue;
        }
        let n = |k: Id| new[k as usize];
        new[id] = match g.node(id as Id) {
            Node::Const(_) => id as Id,
            Node::Var(v) => map.get(&v).copied().unwrap_or(id as Id),
            Node::Add(a, b) => g.add(n(a), n(b)),
            Node::Mul(a, b) => g.mul(n(a), n(b)),
            Node::Div(a, b) => g.div(n(a), n(b)),
            Node::Sin(a) => g.sin(n(a)),
            Node::Cos(a) => g.cos(n(a)),
            Node::Sqrt(a) => g.sqrt(n(a)),
            Node::Powi(a, k) => g.powi(n(a), k),
        };
    }
    roots.iter().map(|&r| new[r as usize]).collect()
}
