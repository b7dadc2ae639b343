//! An interpreter for the DAG: it samples the regressor for the base parameters, and tests
//! check simplification, differentiation and emission against it.

use super::graph::{Graph, Id, Node};

#[cfg(test)]
/// Value of `id` with variable `v` set to `values[v]`.
pub fn eval(g: &Graph, id: Id, values: &[f64]) -> f64 {
    eval_many(g, &[id], values)[0]
}

/// Values of several nodes, sharing the evaluation of common subexpressions.
pub fn eval_many(g: &Graph, ids: &[Id], values: &[f64]) -> Vec<f64> {
    let mut val = vec![0.0; g.len()];
    for id in g.topological(ids) {
        let v = |k: Id| val[k.index()];
        val[id.index()] = match g.node(id) {
            Node::Const(bits) => f64::from_bits(bits),
            Node::Var(k) => values[k.index()],
            Node::Add(a, b) => v(a) + v(b),
            Node::Mul(a, b) => v(a) * v(b),
            Node::Div(a, b) => v(a) / v(b),
            Node::Sin(a) => v(a).sin(),
            Node::Cos(a) => v(a).cos(),
            Node::Sqrt(a) => v(a).sqrt(),
            Node::Powi(a, n) => v(a).powi(n),
        };
    }
    ids.iter().map(|&i| val[i.index()]).collect()
}
