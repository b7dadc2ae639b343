//! XML-level fuzzing of the URDF reader and the checks behind it: structured mutations of the
//! real files of `tests/robots/corpus/` and of the fixtures of `tests/robots/` (an element
//! deleted, duplicated or moved; an attribute value or one of its numbers replaced; the file
//! truncated; invalid UTF-8, markup or entities inserted), then `urdf::read` and
//! `check::check` under `catch_unwind`. No case may panic, and every message must start with
//! the file's `path:line:col:`.
//!
//! `STATICS_XML_FUZZ_CASES` sets the number of cases (default 20,000; the note of the change
//! that added this reports a run of 200,000), `STATICS_XML_FUZZ_SEED` the seed. SplitMix64
//! with a fixed seed: a run is reproducible.

use super::temp_file;
use crate::tests::env;
use statics_reference::SplitMix64;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// A seed file with the byte ranges of its elements and attribute values.
pub struct Seed {
    text: String,
    elements: Vec<(usize, usize)>,
    values: Vec<(usize, usize)>,
}

impl Seed {
    /// The seed of a well-formed file with at least one element inside the root.
    pub fn new(text: String) -> Seed {
        let doc = roxmltree::Document::parse(&text).expect("seeds are well-formed");
        let mut elements = Vec::new();
        let mut values = Vec::new();
        for n in doc.descendants().filter(roxmltree::Node::is_element) {
            if n.parent().is_some_and(|p| p.is_element()) {
                elements.push((n.range().start, n.range().end));
            }
            values.extend(
                n.attributes()
                    .map(|a| (a.range_value().start, a.range_value().end)),
            );
        }
        drop(doc);
        Seed {
            text,
            elements,
            values,
        }
    }
}

fn seeds() -> Vec<Seed> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots");
    let mut files: Vec<PathBuf> = Vec::new();
    for dir in [root.join("corpus"), root.clone()] {
        for e in std::fs::read_dir(&dir).expect("robot files").flatten() {
            if e.path().extension().is_some_and(|x| x == "urdf") {
                files.push(e.path());
            }
        }
    }
    files.sort();
    files
        .iter()
        .map(|f| Seed::new(std::fs::read_to_string(f).expect("a seed")))
        .collect()
}

const VALUES: &[&str] = &[
    "", " ", "nan", "inf", "-inf", "1e400", "-1e-400", "0", "-0", "1 2", "1 2 3 4", "0,5",
    "${x}", "$(find a)", "revolute", "fixed", "floating", "planar", "continuous", "prismatic",
    "ball", "base", "world", "q1", "&amp;", "&lt;", "\u{feff}", "1e-320", "+1", ".5", "5.",
    "0x10", "1_000", "１", "\u{0}",
    "9999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999",
];

const SNIPPETS: &[&[u8]] = &[
    b"<",
    b">",
    b"&",
    b"&bogus;",
    b"&#0;",
    b"&#xD800;",
    b"]]>",
    b"<!DOCTYPE r>",
    b"<?xml?>",
    b"<!-- ",
    b" -->",
    b"<![CDATA[",
    b"\"",
    b"'",
    b"</robot>",
    b"<robot>",
    b"<link name=\"x\"/>",
    b"<joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint>",
    b"\xff",
    b"\xc0\x80",
    b"\xed\xa0\x80",
    b"\xf4\x90\x80\x80",
    b"\0",
    b"\r",
    b"\t\n",
];

fn pick(rng: &mut SplitMix64, n: usize) -> usize {
    (rng.next_u64() % n.max(1) as u64) as usize
}

/// One structured mutation of `seed`, then maybe one at the byte level.
pub fn mutate(rng: &mut SplitMix64, seed: &Seed) -> Vec<u8> {
    let t = seed.text.as_bytes();
    let el = |rng: &mut SplitMix64| seed.elements[pick(rng, seed.elements.len())];
    let mut out: Vec<u8> = match pick(rng, 6) {
        0 => {
            let (s, e) = el(rng);
            [&t[..s], &t[e..]].concat()
        }
        1 => {
            let (s, e) = el(rng);
            [&t[..e], &t[s..e], &t[e..]].concat()
        }
        2 => {
            // Move an element before another one (outside itself).
            let (s, e) = el(rng);
            let (p, _) = el(rng);
            let cut = [&t[..s], &t[e..]].concat();
            let p = if p >= e {
                p - (e - s)
            } else if p > s {
                s
            } else {
                p
            };
            [&cut[..p], &t[s..e], &cut[p..]].concat()
        }
        3 | 4 => {
            let (s, e) = seed.values[pick(rng, seed.values.len())];
            let v = VALUES[pick(rng, VALUES.len())];
            let replaced = if pick(rng, 2) == 0 {
                v.to_string()
            } else {
                // Replace one whitespace-separated part of the value.
                let old = &seed.text[s..e];
                let mut parts: Vec<&str> = old.split(' ').collect();
                let k = pick(rng, parts.len());
                parts[k] = v;
                parts.join(" ")
            };
            [&t[..s], replaced.as_bytes(), &t[e..]].concat()
        }
        _ => t[..pick(rng, t.len())].to_vec(),
    };
    if pick(rng, 3) == 0 {
        let at = pick(rng, out.len() + 1);
        let snippet = SNIPPETS[pick(rng, SNIPPETS.len())];
        out.splice(at..at, snippet.iter().copied());
    }
    out
}

/// The `compile_error!` messages of `cx`.
fn messages(cx: crate::ctxt::Ctxt) -> Vec<String> {
    match cx.into_compile_errors() {
        None => Vec::new(),
        Some(tokens) => super::messages(tokens),
    }
}

/// Whether `m` starts with `file:line:col: `.
fn positioned(m: &str, file: &str) -> bool {
    let Some(rest) = m.strip_prefix(file).and_then(|r| r.strip_prefix(':')) else {
        return false;
    };
    let mut parts = rest.splitn(3, ':');
    let line = parts
        .next()
        .is_some_and(|l| l.parse::<u32>().is_ok_and(|v| v > 0));
    let col = parts
        .next()
        .is_some_and(|c| c.parse::<u32>().is_ok_and(|v| v > 0));
    line && col && parts.next().is_some_and(|r| r.starts_with(' '))
}

#[test]
fn mutated_robot_files_never_panic_and_every_error_has_a_position() {
    let cases = env("STATICS_XML_FUZZ_CASES", 20_000);
    let mut rng = SplitMix64::new(env("STATICS_XML_FUZZ_SEED", 0x0f22_0012));
    let seeds = seeds();
    assert!(seeds.len() >= 15, "found {} seed files", seeds.len());
    let path = temp_file(b"");
    let written = path.display().to_string();
    let input: syn::DeriveInput =
        syn::parse_str(&format!("#[statics(urdf = {written:?})] struct R {{}}"))
            .expect("the input parses");
    let (mut accepted, mut refused, mut panics) = (0u64, 0u64, Vec::new());
    let mut unpositioned: Vec<String> = Vec::new();
    let start = std::time::Instant::now();
    for case in 0..cases {
        let seed = &seeds[pick(&mut rng, seeds.len())];
        let bytes = mutate(&mut rng, seed);
        std::fs::write(&path, &bytes).expect("write the case");
        let run = panic::catch_unwind(AssertUnwindSafe(|| {
            let mut cx = crate::ctxt::Ctxt::new();
            let raw = crate::parse::robot(&mut cx, &input);
            let source = crate::urdf::read(&written, None);
            let model = crate::check::check(&mut cx, &raw, Some(&source), input.ident.span());
            (model.is_some(), messages(cx))
        }));
        match run {
            Ok((ok, messages)) => {
                if ok {
                    accepted += 1;
                } else {
                    refused += 1;
                }
                for m in messages.into_iter().filter(|m| !positioned(m, &written)) {
                    if unpositioned.len() < 5 {
                        unpositioned.push(format!("case {case}: {m}"));
                    }
                }
            }
            Err(_) => {
                if panics.len() < 3 {
                    panics.push(format!("case {case}:\n{}", String::from_utf8_lossy(&bytes)));
                }
            }
        }
    }
    eprintln!(
        "URDF XML fuzz: {cases} cases in {:.2?}: {accepted} accepted, {refused} refused",
        start.elapsed()
    );
    assert!(
        panics.is_empty(),
        "the reader panicked:\n{}",
        panics.join("\n\n")
    );
    assert!(
        unpositioned.is_empty(),
        "messages without file:line:col:\n{}",
        unpositioned.join("\n")
    );
    assert!(
        accepted > cases / 20 && refused > cases / 4,
        "the mutations stay near real files"
    );
}
