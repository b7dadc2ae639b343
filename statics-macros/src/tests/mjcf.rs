//! MJCF input: what each accepted oddity is read as (orientation forms against hand
//! rotations, angle units, default classes, geom masses against hand formulas, limits), every
//! refusal's message with its `file:line:col`, and XML-level fuzzing.

mod corpus;
mod errors;
mod reading;
mod xml_fuzz;

use crate::mjcf::Description;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A fresh directory holding `files` (name, text); returns the path of the first.
pub fn write_files(files: &[(&str, &str)]) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "statics-mjcf-tests-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    ));
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::create_dir_all(path.parent().expect("a directory")).expect("temp dir");
        std::fs::write(&path, text).expect("temp file");
    }
    dir.join(files[0].0)
}

/// The description of `text` (with included `others`), or its messages.
pub fn read(text: &str, others: &[(&str, &str)]) -> Result<Description, Vec<String>> {
    let mut files = vec![("robot.xml", text)];
    files.extend_from_slice(others);
    let path = write_files(&files);
    crate::mjcf::read(&path.display().to_string(), None).read
}

/// The description of a file that must read without errors.
#[track_caller]
pub fn described(text: &str) -> Description {
    read(text, &[]).unwrap_or_else(|e| panic!("unexpected errors: {e:#?}"))
}

/// Every message of the derive for `text` (the reader's and the check's).
pub fn derive_errors(text: &str, others: &[(&str, &str)], fields: &str) -> Vec<String> {
    let mut files = vec![("robot.xml", text)];
    files.extend_from_slice(others);
    let path = write_files(&files);
    let src = format!(
        "#[statics(mjcf = {:?})] struct Robot {{ {fields} }}",
        path.display().to_string()
    );
    let input: syn::DeriveInput = syn::parse_str(&src).expect("test input parses");
    let errors = super::urdf::messages(crate::expand(&input, None));
    for e in &errors {
        assert!(!e.contains("panicked"), "{e}");
    }
    errors
}
