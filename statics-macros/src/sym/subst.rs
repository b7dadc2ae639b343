//! Substitution of variables by expressions.

use super::graph::{Graph, Id, Node, VarId};
use std::collections::BTreeMap;

/// `roots` with every variable in `map` replaced by its expression (re-simplified on the way).
pub fn substitute(g: &mut Graph, roots: &[Id], map: &BTreeMap<VarId, Id>) -> Vec<Id> {
    // Indexed by the old nodes, which all exist before the first new one is made.
    let mut new = vec![Graph::ZERO; g.len()];
    for id in g.topological(roots) {
        new[id.index()] = match g.node(id) {
            Node::Var(v) => map.get(&v).copied().unwrap_or(id),
            node => {
                let node = node.map_children(|c| new[c.index()]);
                g.make(node)
            }
        };
    }
    roots.iter().map(|r| new[r.index()]).collect()
}
