//! The symbolic engine: a hash-consed expression DAG in a flat arena, exact differentiation, and
//! an interpreter used by tests.
//!
//! Expressions are never expanded into trees: every node is stored once and referred to by its
//! index, so derivatives and emitted code stay proportional to the size of the DAG.

mod diff;
mod eval;
mod graph;
mod subst;

pub use diff::{gradient, hessian};
#[allow(unused_imports)]
pub use eval::{eval, eval_many};
#[allow(unused_imports)]
pub use graph::VarId;
pub use graph::{Graph, Id, Node};
pub use subst::substitute;
