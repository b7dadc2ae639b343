//! Emission of Rust code from the symbolic quantities.
//!
//! `robot` writes the impls of one robot from the table of generated methods (`methods`) and
//! their bodies (`bodies`, with `frames` for the per-frame functions); `codegen` writes a
//! function body for some expressions, naming its locals after `locals`; `block` turns the
//! expressions into straight-line code with common subexpressions bound by `let` in
//! topological order (`plan` chooses the bindings, `terms` the shape of sums and products,
//! `constant` the numbers, `counts` the operation counts); `formulas` prints the same plan as
//! text and LaTeX; `report` writes `MODEL_REPORT`; `trig` takes a robot's trigonometry from the SIMD kernel when it has a loop; `names` makes identifiers of user names; `dummy` writes the placeholder
//! impls after an error.

pub mod block;
mod bodies;
mod codegen;
pub mod constant;
pub mod counts;
pub mod dummy;
pub mod formulas;
mod frames;
mod locals;
pub mod methods;
pub mod names;
pub mod plan;
mod recursive;
mod report;
pub mod robot;
pub mod terms;
mod trig;
