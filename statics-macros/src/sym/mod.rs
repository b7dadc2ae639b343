//! The symbolic engine: a hash-consed expression DAG in a flat arena, exact differentiation,
//! substitution, and (for tests) an interpreter.
//!
//! Expressions are never expanded into trees: every node is stored once and referred to by its
//! index, so derivatives and emitted code stay proportional to the size of the DAG.

mod diff;
#[cfg(test)]
mod eval;
mod graph;
mod subst;

pub use diff::{gradient, hessian};
#[cfg(test)]
pub use eval::{eval, eval_many};
pub use graph::{Graph, Id, Node, VarId};
pub use subst::substitute;
