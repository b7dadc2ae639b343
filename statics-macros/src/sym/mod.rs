//! The symbolic engine: a hash-consed expression DAG in a flat arena, exact differentiation,
//! substitution, and an interpreter (the base parameters are found by evaluating the regressor).
//!
//! Expressions are never expanded into trees: every node is stored once and referred to by its
//! index, so derivatives and emitted code stay proportional to the size of the DAG.

mod diff;
mod eval;
mod graph;
mod subst;

pub use diff::{gradient, hessian};
#[cfg(test)]
pub use eval::eval;
pub use eval::eval_many;
pub use graph::{Graph, Id, Node, VarId};
pub use subst::substitute;
