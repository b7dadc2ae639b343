//! Benchmarks of constrained-statics (`cargo bench -p statics-bench`); see
//! `docs/performance.md` for the results and how to reproduce them.
//!
//! This library holds what the benchmarks, the callgrind probe and the zero-allocation test
//! share: the robots (derived once here), the competing hand-written and numeric
//! implementations, the random inputs, and the reporting of criterion's medians as ratios.
//!
//! The derive's expansion time is measured on a crate of its own, `expansion/`, that holds one
//! derive per feature and nothing else (`expansion_time.py`).

pub mod libm_copy;
pub mod panda;
pub mod planar;
pub mod report;
// SymPy's straight-line code for the Panda (`sympy/gen_panda_cse.py`, issue 16's baseline),
// written by a script and checked in as it came out: not formatted by rustfmt, and the
// lints on style (long literals, `a * -b`, parentheses SymPy's printer adds) are not ours to
// fix in generated code, whose point is to be SymPy's output unchanged.
#[rustfmt::skip]
#[allow(clippy::all, unused_parens)]
pub mod sympy_panda;
