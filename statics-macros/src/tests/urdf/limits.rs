//! URDF input beyond the file's structure: DTDs and entities, the size cap, unreadable and
//! special files, the attribute items, and several errors reported at once.

use super::{arm, assert_error, errors_for, errors_with, input, messages, temp_file, ARM_HEAD, Q1};

#[test]
fn dtd_and_entities_are_rejected() {
    let laughs = r#"<?xml version="1.0"?>
<!DOCTYPE robot [
  <!ENTITY a "aaaaaaaaaa">
  <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
  <!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
  <!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
]>
<robot name="&d;"><link name="base"/></robot>"#;
    let e = errors_for(laughs);
    assert_error(
        &e,
        "2:1",
        &["XML with DTD detected", "must not contain a DTD"],
    );
    let text = "<robot name=\"&unknown;\"><link name=\"base\"/></robot>";
    let e = errors_for(text);
    assert_error(
        &e,
        "1:14",
        &["unknown entity reference", "predefined XML entities"],
    );
}

#[test]
fn file_errors() {
    let missing = std::env::temp_dir().join("statics-urdf-tests-no-such-file.urdf");
    let e = messages(crate::expand(&input(&missing, "", ""), None));
    let shown = missing.display().to_string();
    assert!(
        e.iter()
            .any(|e| e.contains("cannot read the URDF file") && e.contains(&shown)),
        "{e:?}"
    );
    // A relative path is resolved against the manifest directory and named in full.
    let rel: syn::DeriveInput =
        syn::parse_str("#[statics(urdf = \"robots/nope.urdf\")] struct R;").unwrap();
    let e = messages(crate::expand(
        &rel,
        Some(std::path::Path::new("/some/crate")),
    ));
    assert!(
        e.iter()
            .any(|e| e.contains("`/some/crate/robots/nope.urdf`") && e.contains("Cargo.toml")),
        "{e:?}"
    );
    // Over the size cap: rejected before parsing.
    let big = vec![b' '; (crate::urdf::MAX_URDF_BYTES + 1) as usize];
    let e = errors_for(std::str::from_utf8(&big).unwrap());
    assert!(e.iter().any(|e| e.contains("is too large")), "{e:?}");
    // Not UTF-8.
    let path = temp_file(b"<robot>\n  <link name=\"a\xff\"/>");
    let e = messages(crate::expand(&input(&path, "", ""), None));
    let at = format!(
        "{}:2:16: the file is not UTF-8 text (invalid byte at offset 23)",
        path.display()
    );
    assert!(e.iter().any(|e| e.starts_with(&at)), "{e:?}");
    // A directory, and a device that never ends: no read, no hang.
    let e = messages(crate::expand(&input(&std::env::temp_dir(), "", ""), None));
    assert!(
        e.iter().any(|e| e.contains("is not a regular file")),
        "{e:?}"
    );
    if std::path::Path::new("/dev/zero").exists() {
        let e = messages(crate::expand(
            &input(std::path::Path::new("/dev/zero"), "", ""),
            None,
        ));
        assert!(
            e.iter().any(|e| e.contains("is not a regular file")),
            "{e:?}"
        );
    }
}

#[test]
fn attribute_errors() {
    let e = errors_with(
        &arm(Q1),
        "#[statics(link(extra), joint(j, fixed, parent = base, child = extra))]",
        "",
    );
    assert!(
        e.iter()
            .any(|e| e.contains("`link(extra, ...)` cannot be combined with `urdf")),
        "{e:?}"
    );
    assert!(
        e.iter()
            .any(|e| e.contains("`joint(j, ...)` cannot be combined with `urdf")),
        "{e:?}"
    );
    let e = errors_with(&arm(Q1), "#[statics(urdf_mass(uper = m))]", "m: f64");
    assert!(
        e.iter()
            .any(|e| e.contains("no link `uper`; did you mean `upper`?")),
        "{e:?}"
    );
    let e = errors_with(&arm(Q1), "#[statics(urdf_mass(upper = m2))]", "m: f64");
    assert!(e.iter().any(|e| e.contains("unknown name `m2`")), "{e:?}");
    let e = errors_with(&arm(Q1), "#[statics(urdf_mass(upper = -1.0))]", "");
    assert!(e.iter().any(|e| e.contains("negative")), "{e:?}");
    let e = errors_with(&arm(Q1), "#[statics(urdf_mimic = sometimes)]", "");
    assert!(
        e.iter().any(|e| e.contains("`urdf_mimic = constraint`")),
        "{e:?}"
    );
    let e = errors_with(&arm(Q1), "#[statics(urdf = \"other.urdf\")]", "");
    assert!(
        e.iter().any(|e| e.contains("`urdf` is given twice")),
        "{e:?}"
    );
    let e = errors_with(&arm(Q1), "#[statics(frame(upper, link = base))]", "");
    assert!(
        e.iter().any(|e| e.contains("already the name of a link")),
        "{e:?}"
    );
    let lone: syn::DeriveInput =
        syn::parse_str("#[statics(urdf_mass(a = 1.0))] struct R;").unwrap();
    let e = messages(crate::expand(&lone, None));
    assert!(e.iter().any(|e| e.contains("add `urdf = ")), "{e:?}");
    let bad: syn::DeriveInput = syn::parse_str("#[statics(urdf = robot)] struct R;").unwrap();
    let e = messages(crate::expand(&bad, None));
    assert!(e.iter().any(|e| e.contains("as a string")), "{e:?}");
}

#[test]
fn several_errors_at_once() {
    let text = format!(
        "{ARM_HEAD}  <joint name=\"a\" type=\"revolte\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n  <joint name=\"b\" type=\"revolute\"><origin xyz=\"1 x 0\"/><parent link=\"base\"/><child link=\"upper\"/></joint>\n</robot>"
    );
    let e = errors_for(&text);
    assert_error(&e, "5:25", &["unknown joint type `revolte`"]);
    assert_error(&e, "6:50", &["`x` is not a finite number"]);
    // Structural errors are all reported too.
    let text = format!(
        "{ARM_HEAD}  <joint name=\"a\" type=\"revolute\"><parent link=\"x\"/><child link=\"upper\"/></joint>\n  <joint name=\"b\" type=\"revolute\"><parent link=\"base\"/><child link=\"y\"/></joint>\n</robot>"
    );
    let e = errors_for(&text);
    assert_error(&e, "5:35", &["parent link `x` does not exist"]);
    assert_error(&e, "6:56", &["child link `y` does not exist"]);
}

#[test]
fn misspelt_items_are_suggested() {
    let e = errors_with(&arm(Q1), "#[statics(urdf_masses(upper = 1.0))]", "");
    assert!(
        e.iter().any(|e| e.contains("did you mean `urdf_mass`?")),
        "{e:?}"
    );
}

/// Expands `text` as a URDF file, turning a panic into a test failure that names the input.
fn expand_no_panic(text: &[u8], what: &str) -> proc_macro2::TokenStream {
    let path = temp_file(text);
    let input = input(&path, "", "");
    match std::panic::catch_unwind(|| crate::expand(&input, None)) {
        Ok(tokens) => tokens,
        Err(_) => panic!("expand panicked on {what}"),
    }
}

#[test]
fn truncated_and_corrupted_files_never_panic() {
    let panda = std::fs::read(super::fixture("panda.urdf")).expect("fixture");
    // Every truncation (on a coarse grid) is an error, never a panic.
    for cut in (0..panda.len()).step_by(53) {
        let e = messages(expand_no_panic(
            &panda[..cut],
            &format!("the first {cut} bytes"),
        ));
        assert!(
            !e.is_empty(),
            "a truncated file at {cut} bytes was accepted"
        );
    }
    // Byte substitutions that keep or break the XML (deterministic positions).
    let mut state = 0x2545_f491_4f6c_dd1du64;
    for k in 0..120 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let at = (state % panda.len() as u64) as usize;
        let mut text = panda.clone();
        text[at] = b"<>/\"= x0.-9e\n&"[k % 14];
        let tokens = expand_no_panic(&text, &format!("byte {at} replaced"));
        syn::parse2::<syn::File>(tokens).expect("the expansion parses, errors or not");
    }
}

#[test]
fn link_names_that_are_not_identifiers_are_frames() {
    let text = r#"<robot name="r">
  <link name="base link"/><link name="élan-1"><inertial><mass value="1"/></inertial></link>
  <link name="2nd"/>
  <joint name="q" type="continuous"><parent link="base link"/><child link="élan-1"/></joint>
  <joint name="weld" type="fixed"><parent link="élan-1"/><child link="2nd"/></joint>
</robot>"#;
    let tokens = expand_no_panic(text.as_bytes(), "odd link names");
    let code = prettyplease::unparse(&syn::parse2(tokens).expect("parses"));
    assert!(!code.contains("compile_error"), "{code}");
    assert!(code.contains("\"élan-1\"") && code.contains("\"2nd\""));
}
