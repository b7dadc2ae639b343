//! Compile-fail UI tests of the `ConstrainedStatics` derive: its diagnostics are a product.
//!
//! Each `tests/ui/STAGE/NAME.rs` makes one mistake a user can make in the `#[statics(...)]`
//! attributes or in a URDF file, and `tests/ui/STAGE/NAME.stderr` is what rustc prints for it:
//! the message, the span (the offending token) and the fix it suggests. `tests/ui.rs` runs them all
//! with [trybuild](https://docs.rs/trybuild); any difference fails the test. Every case shows
//! exactly one error (the derive recovers from a typo and emits placeholder items after an
//! error, so nothing cascades), except `parse/three_mistakes.rs`, which shows that
//! independent mistakes are reported together. The folders are the derive's stages that
//! find the mistake: `parse/` (attribute syntax, the struct's shape), `check/` (names, the
//! kinematic tree, expressions) and `urdf/` (robot files and the `urdf` items).
//!
//! - **Toolchain.** The `.stderr` files are rustc's exact output, and rustc's rendering changes
//!   between releases: they are written for **rustc 1.95** (the toolchain of this project's
//!   machines and CI). On another toolchain, regenerate them rather than trusting a diff.
//! - **Regenerating.** `TRYBUILD=overwrite cargo test -p statics-ui-tests`, then read every
//!   changed `.stderr` as a user would: is the span on the offending token, does the message
//!   say how to fix it, is there one error?
//! - **URDF fixtures.** trybuild builds the cases as a crate of its own under
//!   `<target>/tests/trybuild/statics-ui-tests/`, which is the `CARGO_MANIFEST_DIR` that
//!   `urdf = "..."` paths are resolved against. `tests/ui.rs` copies `tests/ui/robots/*.urdf`
//!   there, to the same relative path, so the cases write `urdf = "tests/ui/robots/x.urdf"`
//!   and the messages (which name the file as written) are the same on every machine. The
//!   missing-file case uses an absolute path that does not exist, for the same reason.
//! - **Cost.** The first run builds the facade and its dependencies once more, in trybuild's
//!   target directory (a few minutes on two cores); later runs take about a minute.
