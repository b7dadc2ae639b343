//! Exact differentiation over the DAG.
//!
//! [`gradient`] is reverse mode: one sweep over the nodes reachable from the expression, in
//! decreasing index order (a reverse topological order), so the cost of the whole gradient is
//! proportional to the size of the expression, not to its size times the number of variables.

use super::graph::{Graph, Id, Node, VarId};

/// `∂f/∂v` for every variable in `vars`, by one reverse sweep.
pub fn gradient(g: &mut Graph, f: Id, vars: &[VarId]) -> Vec<Id> {
    let order = g.topological(&[f]);
    let mut adjoint: Vec<Id> = vec![Graph::ZERO; g.len()];
    adjoint[f.index()] = Graph::ONE;
    for &id in order.iter().rev() {
        let a = adjoint[id.index()];
        if a == Graph::ZERO {
            continue;
        }
        match g.node(id) {
            Node::Const(_) | Node::Var(_) => {}
            Node::Add(x, y) => {
                accumulate(g, &mut adjoint, x, a);
                accumulate(g, &mut adjoint, y, a);
            }
            Node::Mul(x, y) => {
                let dx = g.mul(a, y);
                accumulate(g, &mut adjoint, x, dx);
                let dy = g.mul(a, x);
                accumulate(g, &mut adjoint, y, dy);
            }
            Node::Div(x, y) => {
                // d(x/y) = dx / y − (x/y) dy / y
                let dx = g.div(a, y);
                accumulate(g, &mut adjoint, x, dx);
                let ratio = g.div(id, y);
                let t = g.mul(a, ratio);
                let dy = g.neg(t);
                accumulate(g, &mut adjoint, y, dy);
            }
            Node::Sin(x) => {
                let c = g.cos(x);
                let dx = g.mul(a, c);
                accumulate(g, &mut adjoint, x, dx);
            }
            Node::Cos(x) => {
                let s = g.sin(x);
                let t = g.mul(a, s);
                let dx = g.neg(t);
                accumulate(g, &mut adjoint, x, dx);
            }
            Node::Sqrt(x) => {
                // d√x = dx / (2√x)
                let half = g.constant(0.5);
                let t = g.div(a, id);
                let dx = g.mul(half, t);
                accumulate(g, &mut adjoint, x, dx);
            }
            Node::Powi(x, n) => {
                let p = g.powi(x, n - 1);
                let k = g.constant(f64::from(n));
                let t = g.mul(k, p);
                let dx = g.mul(a, t);
                accumulate(g, &mut adjoint, x, dx);
            }
        }
    }
    vars.iter()
        .map(|&v| {
            let node = g.var(v);
            adjoint.get(node.index()).copied().unwrap_or(Graph::ZERO)
        })
        .collect()
}

fn accumulate(g: &mut Graph, adjoint: &mut [Id], child: Id, contribution: Id) {
    let slot = &mut adjoint[child.index()];
    *slot = g.add(*slot, contribution);
}

/// The Hessian `∂²f/∂vᵢ∂vⱼ` as rows, computed as the gradient of each gradient entry. Only the
/// upper triangle is differentiated; the lower one is mirrored, so the result is exactly
/// symmetric.
pub fn hessian(g: &mut Graph, f: Id, vars: &[VarId]) -> Vec<Vec<Id>> {
    let grad = gradient(g, f, vars);
    let n = vars.len();
    let mut h = vec![vec![Graph::ZERO; n]; n];
    for i in 0..n {
        let row = gradient(g, grad[i], &vars[i..]);
        for (k, &d) in row.iter().enumerate() {
            h[i][i + k] = d;
            h[i + k][i] = d;
        }
    }
    h
}
