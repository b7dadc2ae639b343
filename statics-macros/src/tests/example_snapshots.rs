//! The emitted code of every robot in `examples/`, snapshot-tested: any change of the generator
//! shows up as a reviewed diff (CI runs with `CI=true`, where insta fails on a change).
//!
//! The robots are found by parsing each example and taking every item that derives
//! `ConstrainedStatics`, so a new example is covered without editing this file (its snapshot is
//! then missing, which fails until it is reviewed and committed).

use std::path::{Path, PathBuf};

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn derives_statics(attrs: &[syn::Attribute]) -> bool {
    attrs.iter().any(|a| {
        a.path().is_ident("derive")
            && a.parse_args_with(
                syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated,
            )
            .is_ok_and(|paths| {
                paths.iter().any(|p| {
                    p.segments
                        .last()
                        .is_some_and(|s| s.ident == "ConstrainedStatics")
                })
            })
    })
}

/// `(example, struct, pretty-printed expansion)` for every derived robot of the examples.
fn robots() -> Vec<(String, String, String)> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(repo_root().join("examples"))
        .expect("examples/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect();
    files.sort();
    let mut out = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).expect("example readable");
        let file = syn::parse_file(&text).expect("example parses");
        let example = path
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("example")
            .to_string();
        for item in file.items {
            let syn::Item::Struct(s) = item else { continue };
            if !derives_statics(&s.attrs) {
                continue;
            }
            let input: syn::DeriveInput =
                syn::parse2(quote::quote!(#s)).expect("struct is a derive input");
            let tokens = crate::expand(&input, Some(&repo_root()));
            let pretty = match syn::parse2::<syn::File>(tokens.clone()) {
                Ok(f) => prettyplease::unparse(&f),
                Err(e) => panic!("{example}::{}: generated code does not parse: {e}", s.ident),
            };
            assert!(
                !pretty.contains("compile_error"),
                "{example}::{} does not expand:\n{pretty}",
                s.ident
            );
            out.push((example.clone(), s.ident.to_string(), pretty));
        }
    }
    out
}

#[test]
fn every_example_robot_generated_code() {
    let robots = robots();
    assert!(
        robots.len() >= 7,
        "found {} robots in examples/",
        robots.len()
    );
    for (example, name, code) in robots {
        // The include_bytes! path of URDF robots is absolute; keep snapshots machine-independent.
        let root = repo_root()
            .canonicalize()
            .map(|p| p.display().to_string())
            .unwrap_or_default();
        let code = if root.is_empty() {
            code
        } else {
            code.replace(&root, "<repo>")
        };
        insta::assert_snapshot!(format!("example_{example}_{name}"), code);
    }
}
