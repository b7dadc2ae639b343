//! Accepted fuzz mutants type-check: `tests/fuzz_mutants/mutants.rs` holds 240 mutants of the
//! workspace's derive inputs that the derive accepts (written by
//! `STATICS_WRITE_MUTANTS=1 cargo test -p statics-macros --lib write_accepted_mutants -- --ignored`),
//! so the fuzzer's "every output is valid Rust" is checked by rustc here, not only by a parser.
//! A mutant the derive refuses now fails this build with its `compile_error!`.

// The seed of `tests/hygiene.rs` names the facade `renamed_statics` (`crate = "..."`).
extern crate constrained_statics as renamed_statics;

#[allow(dead_code)] // The mutants' structs are never built: compiling them is the test.
mod mutants {
    use constrained_statics::ConstrainedStatics;
    include!("fuzz_mutants/mutants.rs");
}

/// The build of this file is the check; the count is checked when it compiles.
#[test]
fn at_least_two_hundred_accepted_mutants_compile() {
    const { assert!(mutants::MUTANTS >= 200) };
}
