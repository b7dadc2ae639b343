//! Emission of Rust code from the symbolic quantities.
//!
//! `block` turns a set of expressions into straight-line code with common subexpressions bound
//! by `let` in topological order (`plan` chooses the bindings); `api` assembles the inherent and
//! trait impls, `frames` the per-frame pose and Jacobian functions, `names` the identifiers of
//! user names, `formulas` the text and LaTeX documents, `dummy` the placeholder after errors.

pub mod api;
pub mod block;
pub mod constant;
pub mod dummy;
pub mod formulas;
pub mod frames;
pub mod names;
pub mod plan;
