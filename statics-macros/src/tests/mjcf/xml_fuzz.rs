//! XML-level fuzzing of the MJCF reader and the check behind it, with the URDF fuzzer's
//! mutator (an element deleted, duplicated or moved; an attribute value or one of its
//! numbers replaced; the file truncated; invalid UTF-8, markup or entities inserted) plus
//! values of MJCF's own vocabulary, on the models of `tests/robots/mjcf/`. The mutated main
//! file sits beside copies of the files it includes. Then `mjcf::read` and
//! `check::check_files` under `catch_unwind`: no case may panic, and every message must
//! start with one of the files' `path:line:col:`.
//!
//! `STATICS_MJCF_FUZZ_CASES` sets the number of cases (default 20,000),
//! `STATICS_MJCF_FUZZ_SEED` the seed. SplitMix64 with a fixed seed: a run is reproducible.

use super::super::urdf::messages;
use super::super::urdf::xml_fuzz::{mutate, Seed};
use crate::tests::env;
use statics_reference::SplitMix64;
use std::panic::{self, AssertUnwindSafe};
use std::path::{Path, PathBuf};

/// The main models (seeds) and the files they include (copied beside every case).
fn corpus() -> (Vec<String>, Vec<(String, String)>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots/mjcf");
    let mut mains: Vec<PathBuf> = Vec::new();
    for dir in ["gymnasium", "dm_control", "synthetic"] {
        for e in std::fs::read_dir(root.join(dir))
            .expect("robot files")
            .flatten()
        {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "xml") && !p.ends_with("part.xml") {
                mains.push(p);
            }
        }
    }
    mains.sort();
    let read = |p: &Path| std::fs::read_to_string(p).expect("a model");
    let mut included = vec![(
        "part.xml".to_string(),
        read(&root.join("synthetic/part.xml")),
    )];
    for name in ["materials", "skybox", "visual"] {
        let p = root.join(format!("dm_control/common/{name}.xml"));
        included.push((format!("common/{name}.xml"), read(&p)));
    }
    (mains.iter().map(|p| read(p)).collect(), included)
}

/// MJCF words and values the URDF mutator does not know.
const VALUES: &[&str] = &[
    "hinge",
    "slide",
    "ball",
    "free",
    "true",
    "false",
    "auto",
    "degree",
    "radian",
    "mesh",
    "box",
    "capsule",
    "ellipsoid",
    "cylinder",
    "plane",
    "sphere",
    "0 0 0",
    "0 0 0 0",
    "1 0 0 90",
    "0 0 1 0 0 0",
    "1 0 0 0 1 0",
    "xyz",
    "XYZ",
    "zyx",
    "main",
    "nope",
    "-1",
    "1e308",
    "world",
    "part.xml",
    "common/visual.xml",
    "robot.xml",
    "disable",
];

/// An attribute value of `text` replaced by one of [`VALUES`].
fn mjcf_value(rng: &mut SplitMix64, text: &str) -> Vec<u8> {
    let doc = roxmltree::Document::parse(text).expect("seeds are well-formed");
    let ranges: Vec<std::ops::Range<usize>> = doc
        .descendants()
        .flat_map(|n| n.attributes().map(|a| a.range_value()).collect::<Vec<_>>())
        .collect();
    let pick = |rng: &mut SplitMix64, n: usize| (rng.next_u64() % n.max(1) as u64) as usize;
    let r = ranges[pick(rng, ranges.len())].clone();
    let v = VALUES[pick(rng, VALUES.len())];
    [
        &text.as_bytes()[..r.start],
        v.as_bytes(),
        &text.as_bytes()[r.end..],
    ]
    .concat()
}

/// Whether `m` starts with `file:line:col: ` for one of `files`.
fn positioned(m: &str, files: &[String]) -> bool {
    files.iter().any(|f| {
        let Some(rest) = m.strip_prefix(f.as_str()).and_then(|r| r.strip_prefix(':')) else {
            return false;
        };
        let mut parts = rest.splitn(3, ':');
        let number = |p: Option<&str>| p.is_some_and(|v| v.parse::<u32>().is_ok_and(|v| v > 0));
        number(parts.next())
            && number(parts.next())
            && parts.next().is_some_and(|r| r.starts_with(' '))
    })
}

#[test]
fn mutated_models_never_panic_and_every_error_has_a_position() {
    let cases = env("STATICS_MJCF_FUZZ_CASES", 20_000);
    let mut rng = SplitMix64::new(env("STATICS_MJCF_FUZZ_SEED", 0x0f22_0012_3c1f));
    let (mains, included) = corpus();
    assert!(mains.len() >= 9, "found {} seed models", mains.len());
    let seeds: Vec<Seed> = mains.iter().map(|t| Seed::new(t.clone())).collect();
    let mut files: Vec<(&str, &str)> = vec![("robot.xml", "")];
    files.extend(included.iter().map(|(n, t)| (n.as_str(), t.as_str())));
    let path = super::write_files(&files);
    let dir = path.parent().expect("a directory").to_path_buf();
    let written = path.display().to_string();
    let mut shown: Vec<String> = vec![written.clone()];
    shown.extend(
        included
            .iter()
            .map(|(n, _)| dir.join(n).display().to_string()),
    );
    let input: syn::DeriveInput =
        syn::parse_str(&format!("#[statics(mjcf = {written:?})] struct R {{}}"))
            .expect("the input parses");
    let (mut accepted, mut refused, mut panics) = (0u64, 0u64, Vec::new());
    let mut unpositioned: Vec<String> = Vec::new();
    let start = std::time::Instant::now();
    for case in 0..cases {
        let k = (rng.next_u64() % seeds.len() as u64) as usize;
        let bytes = if rng.next_u64() % 4 == 0 {
            mjcf_value(&mut rng, &mains[k])
        } else {
            mutate(&mut rng, &seeds[k])
        };
        std::fs::write(&path, &bytes).expect("write the case");
        let run = panic::catch_unwind(AssertUnwindSafe(|| {
            let mut cx = crate::ctxt::Ctxt::new();
            let raw = crate::parse::robot(&mut cx, &input);
            let source = crate::mjcf::read(&written, None);
            let model =
                crate::check::check_files(&mut cx, &raw, None, Some(&source), input.ident.span());
            let errors = cx.into_compile_errors().map(messages).unwrap_or_default();
            (model.is_some(), errors)
        }));
        match run {
            Ok((ok, errors)) => {
                if ok {
                    accepted += 1;
                } else {
                    refused += 1;
                }
                for m in errors.into_iter().filter(|m| !positioned(m, &shown)) {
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
        "MJCF XML fuzz: {cases} cases in {:.2?}: {accepted} accepted, {refused} refused",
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
