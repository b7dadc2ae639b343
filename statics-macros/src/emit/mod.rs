//! Emission of Rust code from the symbolic quantities.
//!
//! `block` turns a set of expressions into straight-line code with common subexpressions bound
//! by `let` in topological order; `api` assembles the inherent and trait impls.

pub mod api;
pub mod block;
pub mod constant;
pub mod dummy;
pub mod formulas;
pub mod frames;
pub mod plan;
