//! Compile-fail UI tests of the derive's diagnostics: every `tests/ui/<stage>/*.rs` must fail
//! to compile with exactly the neighbouring `.stderr`. The stages are those of the derive:
//! `parse/` (the attribute syntax and the struct), `check/` (names, the tree, expressions),
//! `urdf/` (URDF files and their items) and `mjcf/` (MuJoCo XML files). See the crate documentation (`src/lib.rs`).
//!
//! Regenerate after an intended change of a message: `TRYBUILD=overwrite cargo test -p
//! statics-ui-tests`, then read every changed `.stderr` as a user would.

use std::path::{Path, PathBuf};
use std::process::Command;

#[test]
fn ui() {
    copy_fixtures();
    let t = trybuild::TestCases::new();
    for stage in ["parse", "check", "urdf", "mjcf"] {
        t.compile_fail(format!("tests/ui/{stage}/*.rs"));
    }
}

/// trybuild compiles the test files as binaries of a crate it writes to
/// `<target>/tests/trybuild/statics-ui-tests/`, which is then the `CARGO_MANIFEST_DIR` that
/// `urdf = "..."` and `mjcf = "..."` paths are resolved against. The robot file fixtures
/// (`.urdf`, `.xml`) are copied there, to the same
/// relative path they have here, so `urdf = "tests/ui/robots/x.urdf"` finds them.
fn copy_fixtures() {
    let manifest_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let project = target_directory()
        .join("tests")
        .join("trybuild")
        .join(env!("CARGO_PKG_NAME"));
    let from = manifest_dir.join("tests/ui/robots");
    let to = project.join("tests/ui/robots");
    std::fs::create_dir_all(&to).expect("create the trybuild fixture directory");
    for entry in std::fs::read_dir(&from).expect("tests/ui/robots") {
        let path = entry.expect("a fixture").path();
        if path.extension().is_some_and(|e| e == "urdf" || e == "xml") {
            let dest = to.join(path.file_name().expect("a file name"));
            std::fs::copy(&path, &dest).expect("copy a robot file fixture");
        }
    }
}

/// Cargo's target directory, as trybuild finds it (`cargo metadata`).
fn target_directory() -> PathBuf {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version=1", "--no-deps", "--offline"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run `cargo metadata`");
    assert!(out.status.success(), "cargo metadata failed");
    let json = String::from_utf8(out.stdout).expect("UTF-8 metadata");
    json_string(&json, "target_directory")
        .map(PathBuf::from)
        .expect("`target_directory` in the output of `cargo metadata`")
}

/// The string value of the first `"key":"..."` in `json` (enough for a path; no dependency).
fn json_string(json: &str, key: &str) -> Option<String> {
    let start = json.find(&format!("\"{key}\":\""))? + key.len() + 4;
    let mut out = String::new();
    let mut chars = json[start..].chars();
    while let Some(c) = chars.next() {
        match c {
            '"' => return Some(out),
            '\\' => match chars.next()? {
                'n' => out.push('\n'),
                't' => out.push('\t'),
                'u' => {
                    let hex: String = chars.by_ref().take(4).collect();
                    out.push(char::from_u32(u32::from_str_radix(&hex, 16).ok()?)?);
                }
                other => out.push(other),
            },
            c => out.push(c),
        }
    }
    None
}
