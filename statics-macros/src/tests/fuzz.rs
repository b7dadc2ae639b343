//! The derive never panics: a mutation fuzzer of the attribute parser and everything behind it.
//!
//! Seeds are the valid derive inputs of the workspace: every `#[derive(ConstrainedStatics)]`
//! struct in the repository's `tests/*.rs` and `examples/*.rs` (read at run time, so new tests
//! become seeds) and the snapshot inputs. Each case applies 1–4 token-tree edits
//! ([`mutate::Mutator`]: deletions, duplications, swaps, huge/tiny/NaN-like/negative/suffixed
//! numbers and constant expressions such as `1e200 * 1e200`, near-miss and swapped names,
//! truncation, regrouping, splices of other inputs, random text that tokenizes), parses the
//! result as a `DeriveInput` (mutants that do not parse are counted and skipped: a case is a
//! mutant that reaches the macro), and calls
//! `crate::expand` under `catch_unwind`. Every expansion must return code or
//! `compile_error!`s, never panic, and its output must parse as a `syn::File` (outputs whose
//! token structure, string literals aside, already parsed are not parsed again: parsing costs
//! twice the expansion). Panics are reported with their input and backtrace, grouped by
//! location. Seeds are drawn with weights inversely proportional to the size of their
//! expansion.
//!
//! The RNG is SplitMix64 with a fixed seed and the weights are sizes, not times: a run is
//! reproducible.
//!
//! There is no exemption: every output that does not parse fails the run, whatever the input.
//!
//! Environment: `STATICS_FUZZ_CASES` (cases that reach the macro, split over two tests;
//! default 100,000),
//! `STATICS_FUZZ_SEED` (default fixed), `STATICS_FUZZ_STRICT=1` (the known findings listed in
//! [`KNOWN`] fail the run too).
//!
//! URDF: the `urdf = "..."` seeds of `tests/urdf.rs` are fuzzed at the attribute level (paths,
//! `urdf_mass`, `urdf_mimic`, with relative paths resolved against the repository root); the
//! XML text itself is mutated by `tests/urdf/xml_fuzz.rs`.

pub(super) mod mutate;

use super::env;
use mutate::{stream, tree, Mutator, Tok};
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::panic::{self, AssertUnwindSafe};
use std::path::Path;

/// The derive inputs in the `.rs` files of `dir`.
fn inputs_in(dir: &Path, out: &mut Vec<syn::DeriveInput>) {
    let mut files = rust_files(dir);
    files.sort();
    inputs_of(&files, out);
}

/// The `.rs` files of `dir`.
pub(super) fn rust_files(dir: &Path) -> Vec<std::path::PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    entries
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .collect()
}

/// The derive inputs in `files`, in order.
pub(super) fn inputs_of(files: &[std::path::PathBuf], out: &mut Vec<syn::DeriveInput>) {
    for path in files {
        let Ok(text) = std::fs::read_to_string(path) else {
            continue;
        };
        let Ok(file) = syn::parse_file(&text) else {
            continue;
        };
        for item in file.items {
            let syn::Item::Struct(s) = item else { continue };
            let derives = s.attrs.iter().any(|a| {
                a.path().is_ident("derive")
                    && quote::quote!(#a).to_string().contains("ConstrainedStatics")
            });
            if derives {
                // Only the `statics` attributes matter to the derive (and docs are many tokens
                // where edits make inputs that do not parse).
                let mut s = s;
                s.attrs.retain(|a| a.path().is_ident("statics"));
                out.push(syn::parse2(quote::quote!(#s)).expect("a struct is a derive input"));
            }
        }
    }
}

pub(super) fn seeds() -> Vec<syn::DeriveInput> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out = Vec::new();
    inputs_in(&root.join("tests"), &mut out);
    inputs_in(&root.join("examples"), &mut out);
    for s in [super::snapshots::PLANAR_2R, super::snapshots::PENDULUM] {
        out.push(syn::parse_str(s).expect("snapshot input"));
    }
    // The same robot appears in several files.
    let mut seen = std::collections::BTreeSet::new();
    out.retain(|d| seen.insert(quote::quote!(#d).to_string()));
    out
}

/// The directory relative URDF paths are resolved against (as `CARGO_MANIFEST_DIR` of the
/// facade crate, where the seeds come from).
pub(super) fn base_dir() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// Cumulative weights for drawing seeds: inversely proportional to the size of the seed's
/// expansion (its tokens, at least 1 000), so that large robots (the URDF arms take 10–20 ms
/// to expand) are drawn less often and the run stays short, while every seed is still drawn.
/// A size, not a time: the weights were once the measured expansion times, so a run under load
/// drew other seeds than a quiet one, and a finding could come and go.
fn weights(seeds: &[syn::DeriveInput]) -> Vec<f64> {
    let mut acc = 0.0;
    seeds
        .iter()
        .map(|d| {
            let out = crate::expand(d, Some(&base_dir()));
            acc += 1.0 / (tokens(out) as f64).max(1e3);
            acc
        })
        .collect()
}

/// The number of token trees in `ts`, counting inside groups.
fn tokens(ts: proc_macro2::TokenStream) -> usize {
    ts.into_iter()
        .map(|t| match t {
            proc_macro2::TokenTree::Group(g) => 1 + tokens(g.stream()),
            _ => 1,
        })
        .sum()
}

/// A panic caught during a case: message, location and (for the first few) a backtrace.
struct Caught {
    message: String,
    location: String,
    backtrace: Option<String>,
}

thread_local! {
    static FUZZING: RefCell<Option<Vec<Caught>>> = const { RefCell::new(None) };
}

/// Installs (once) a panic hook that records panics on fuzzing threads instead of printing
/// them, and leaves every other thread's panics to the previous hook.
fn install_hook() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let previous = panic::take_hook();
        panic::set_hook(Box::new(move |info| {
            let recorded = FUZZING.with(|f| {
                let mut f = f.borrow_mut();
                let Some(list) = f.as_mut() else { return false };
                let message = info
                    .payload()
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| info.payload().downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                let location = info
                    .location()
                    .map(|l| format!("{}:{}", l.file(), l.line()))
                    .unwrap_or_default();
                let backtrace = (list.len() < 4)
                    .then(|| trim(&std::backtrace::Backtrace::force_capture().to_string()));
                list.push(Caught {
                    message,
                    location,
                    backtrace,
                });
                true
            });
            if !recorded {
                previous(info);
            }
        }));
    });
}

/// The frames of a backtrace inside the derive, from the panic to the fuzzer.
fn trim(backtrace: &str) -> String {
    let lines: Vec<&str> = backtrace.lines().collect();
    let mut out = Vec::new();
    let mut inside = false;
    for line in &lines {
        let frame = line
            .trim_start()
            .split_once(": ")
            .map(|(n, f)| (n.parse::<u32>().is_ok(), f));
        if let Some((true, f)) = frame {
            if f.starts_with("statics_macros::tests::fuzz::fuzz") {
                break;
            }
            inside = f.starts_with("statics_macros::") && !f.contains("tests::fuzz::install_hook");
        }
        if inside {
            out.push(*line);
        }
    }
    out.join("\n")
}

/// Panics found by this fuzzer and reported, not yet fixed: (file, message prefix, what).
/// They are counted and printed, but fail only with `STATICS_FUZZ_STRICT=1`. Each found so far
/// is fixed and has a reproducer below (constant folding overflow, raw identifiers, keyword
/// joint names); add an entry here only while a new finding is being fixed.
const KNOWN: &[(&str, &str, &str)] = &[];

/// A hash of the token structure of `ts`, with the text of string literals left out (error
/// messages and docs vary between cases; any string literal can stand where another does, so
/// two outputs with one structure either both parse or both do not).
fn structure(ts: &proc_macro2::TokenStream, h: &mut impl std::hash::Hasher) {
    use std::hash::Hash;
    for t in ts.clone() {
        match t {
            proc_macro2::TokenTree::Group(g) => {
                format!("{:?}", g.delimiter()).hash(h);
                structure(&g.stream(), h);
                ')'.hash(h);
            }
            proc_macro2::TokenTree::Ident(i) => i.to_string().hash(h),
            proc_macro2::TokenTree::Punct(p) => {
                (p.as_char(), p.spacing() == proc_macro2::Spacing::Joint).hash(h)
            }
            proc_macro2::TokenTree::Literal(l) => {
                let text = l.to_string();
                match text.find('"') {
                    Some(q) => text[..=q].hash(h),
                    None => text.hash(h),
                }
            }
        }
    }
}

/// Whether the output contains a `compile_error!`.
fn has_compile_error(ts: proc_macro2::TokenStream) -> bool {
    ts.into_iter().any(|t| match t {
        proc_macro2::TokenTree::Ident(i) => i == "compile_error",
        proc_macro2::TokenTree::Group(g) => has_compile_error(g.stream()),
        _ => false,
    })
}

fn known(location: &str, message: &str) -> Option<&'static str> {
    KNOWN
        .iter()
        .find(|(f, m, _)| location.contains(f) && message.starts_with(m))
        .map(|k| k.2)
}

#[derive(Default)]
struct Stats {
    /// Mutants made.
    attempts: u64,
    /// Mutants that parse as a derive input, so reach the macro (what `cases` counts).
    cases: u64,
    unparseable: u64,
    code: u64,
    errors: u64,
    /// By panic location: count, message, first input, backtrace.
    panics: BTreeMap<String, (u64, String, String, String)>,
    bad_output: Vec<String>,
    /// Outputs whose token structure had parsed before (not parsed again).
    parse_cached: u64,
    /// The slowest expansion and its input.
    slowest: (std::time::Duration, String),
}

/// Mutants from `seed` until `cases` of them reach the macro (at most 20 attempts per case).
fn fuzz(cases: u64, seed: u64) -> Stats {
    install_hook();
    let inputs = seeds();
    let weights = weights(&inputs);
    let seeds: Vec<Vec<Tok>> = inputs.iter().map(|d| tree(quote::quote!(#d))).collect();
    assert!(seeds.len() >= 5, "found only {} seed inputs", seeds.len());
    let base = base_dir();
    let mut m = Mutator {
        rng: statics_reference::SplitMix64::new(seed),
        corpus: &seeds,
    };
    let mut stats = Stats::default();
    let mut parsed = std::collections::HashSet::new();
    FUZZING.with(|f| *f.borrow_mut() = Some(Vec::new()));
    while stats.cases < cases && stats.attempts < 20 * cases {
        stats.attempts += 1;
        let w = m.rng.next_f64() * weights[weights.len() - 1];
        let mut toks = seeds[weights.iter().position(|&c| c > w).unwrap_or(0)].clone();
        m.edit(&mut toks);
        let ts = stream(&toks);
        let Ok(input) = syn::parse2::<syn::DeriveInput>(ts.clone()) else {
            stats.unparseable += 1;
            continue;
        };
        stats.cases += 1;
        let t0 = std::time::Instant::now();
        let result = panic::catch_unwind(AssertUnwindSafe(|| crate::expand(&input, Some(&base))));
        if t0.elapsed() > stats.slowest.0 {
            stats.slowest = (t0.elapsed(), ts.to_string());
        }
        let caught = FUZZING.with(|f| std::mem::take(f.borrow_mut().as_mut().expect("fuzzing")));
        match result {
            Ok(out) => {
                if has_compile_error(out.clone()) {
                    stats.errors += 1;
                } else {
                    stats.code += 1;
                }
                let mut h = std::collections::hash_map::DefaultHasher::new();
                structure(&out, &mut h);
                let shape = std::hash::Hasher::finish(&h);
                if parsed.contains(&shape) {
                    stats.parse_cached += 1;
                } else if let Err(e) = syn::parse2::<syn::File>(out.clone()) {
                    stats
                        .bad_output
                        .push(format!("{e}\ninput: {ts}\noutput: {out}"));
                } else {
                    parsed.insert(shape);
                }
            }
            Err(_) => {
                for c in caught {
                    let e = stats
                        .panics
                        .entry(c.location.clone())
                        .or_insert_with(|| (0, c.message.clone(), ts.to_string(), String::new()));
                    e.0 += 1;
                    if e.3.is_empty() {
                        e.3 = c.backtrace.unwrap_or_default();
                    }
                }
            }
        }
    }
    FUZZING.with(|f| *f.borrow_mut() = None);
    stats
}

fn run(part: u64) {
    let total = env("STATICS_FUZZ_CASES", 100_000);
    let cases = total / 2 + if part == 0 { total % 2 } else { 0 };
    let seed = env("STATICS_FUZZ_SEED", 0xf022_0007) ^ part.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    let start = std::time::Instant::now();
    let s = fuzz(cases, seed);
    let panics: u64 = s.panics.values().map(|p| p.0).sum();
    eprintln!(
        "fuzz part {part}: {} cases reached the macro in {:.2?} ({} mutants, {} did not parse as a derive input): {} expanded to code, {} to compile errors, {panics} panicked, {} gave output that does not parse",
        s.cases,
        start.elapsed(),
        s.attempts,
        s.unparseable,
        s.code,
        s.errors,
        s.bad_output.len(),
    );
    eprintln!(
        "fuzz part {part}: {} outputs had the token structure of an output that parsed before",
        s.parse_cached
    );
    eprintln!(
        "fuzz part {part}: slowest expansion {:.2?}: {}",
        s.slowest.0, s.slowest.1
    );
    let strict = env("STATICS_FUZZ_STRICT", 0) != 0;
    let mut report = String::new();
    for (location, (count, message, input, backtrace)) in &s.panics {
        let text = format!(
            "\n{count} panics at {location}: {message}\nfirst input: {input}\n{backtrace}\n"
        );
        match known(location, message) {
            Some(what) if !strict => eprintln!("KNOWN FINDING ({what}):{text}"),
            _ => report += &text,
        }
    }
    for b in s.bad_output.iter().take(3) {
        report += &format!("\noutput does not parse: {b}\n");
    }
    assert!(
        report.is_empty(),
        "the derive panicked or wrote invalid code:{report}"
    );
    assert_eq!(s.cases, cases, "too few mutants parse as a derive input");
    assert_eq!(
        s.code + s.errors,
        s.cases,
        "every case that reached the macro returned"
    );
}

#[test]
fn fuzz_attributes_part_0() {
    run(0);
}

#[test]
fn fuzz_attributes_part_1() {
    run(1);
}

fn expand_str(text: &str) -> String {
    let input: syn::DeriveInput = syn::parse_str(text).expect("a derive input");
    crate::expand(&input, None).to_string()
}

/// Fixed finding (a regression test now): constant folding overflows. Panics in `Graph::constant` (debug assertion); in a
/// release build the inf constant reaches `emit::constant::magnitude`, whose fallback
/// `Literal::f64_unsuffixed(inf)` panics too. Should be a compile error at the expression.
#[test]
fn finding_constant_overflow_is_a_compile_error() {
    let out = expand_str(
        "#[statics(link(base), link(arm, mass = 1e300 * 1e300))]
         #[statics(joint(q, revolute, parent = base, child = arm, axis = z))]
         struct R {}",
    );
    assert!(out.contains("compile_error"), "{out}");
}

/// Fixed finding (a regression test now): raw identifiers (valid Rust: `struct R { r#type: f64 }`) reach `Ident::new` in
/// `emit::api::generate`, which panics on `"r#type"`. Either emit them with `Ident::new_raw`
/// (or `syn::parse_str`) or reject them in `check` with a compile error.
#[test]
fn finding_raw_identifiers_do_not_panic() {
    let out = expand_str(
        "#[statics(link(base), link(arm, mass = r#type))]
         #[statics(joint(r#loop, revolute, parent = base, child = arm, axis = z))]
         struct R { r#type: f64 }",
    );
    assert!(syn::parse_str::<syn::File>(&out).is_ok(), "{out}");
}

/// Fixed finding (a regression test now): a keyword as a joint name is accepted and bound by `let` in the generated code,
/// which then does not parse (`let [[struct]] = q.data.0;`). `check` should reject it (or
/// the emitter use raw identifiers).
#[test]
fn finding_keyword_joint_names_are_rejected() {
    let out = expand_str(
        "#[statics(link(base), link(arm, mass = 1.0))]
         #[statics(joint(struct, revolute, parent = base, child = arm, axis = z))]
         struct R {}",
    );
    assert!(
        out.contains("compile_error") || syn::parse_str::<syn::File>(&out).is_ok(),
        "{out}"
    );
}

/// Accepted mutants in the order a fixed stream makes them: mutants (seeds drawn uniformly, so
/// the stream does not depend on timing) that parse, expand without a `compile_error!`, are
/// valid Rust on their own side (no `derive` but ours, which the file adds), and differ from
/// every seed and from each other.
fn accepted_mutants(count: usize, seed: u64) -> Vec<String> {
    let inputs = seeds();
    let seeds: Vec<Vec<Tok>> = inputs.iter().map(|d| tree(quote::quote!(#d))).collect();
    let originals: std::collections::BTreeSet<String> = inputs
        .iter()
        .map(|d| quote::quote!(#d).to_string())
        .collect();
    let base = base_dir();
    let mut m = Mutator {
        rng: statics_reference::SplitMix64::new(seed),
        corpus: &seeds,
    };
    let mut out: Vec<String> = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    let mut attempts = 0;
    while out.len() < count && attempts < 200 * count {
        attempts += 1;
        let pick = (m.rng.next_u64() % seeds.len() as u64) as usize;
        let mut toks = seeds[pick].clone();
        m.edit(&mut toks);
        let Ok(mut input) = syn::parse2::<syn::DeriveInput>(stream(&toks)) else {
            continue;
        };
        let out_tokens = crate::expand(&input, Some(&base));
        if has_compile_error(out_tokens) {
            continue;
        }
        input.attrs.retain(|a| !a.path().is_ident("derive"));
        if !plain_attributes(&input) {
            // rustc refuses the struct itself (an unknown attribute, a `doc` that is not a
            // string): not a question about the generated code.
            continue;
        }
        input.ident = quote::format_ident!("Mutant");
        let text = quote::quote!(#input).to_string();
        if originals.contains(&text) || !seen.insert(text.clone()) {
            continue;
        }
        out.push(text);
    }
    out
}

/// Whether every attribute of the struct and its fields is one rustc accepts as written:
/// `#[statics(...)]` on the struct, `#[doc = "..."]` anywhere.
fn plain_attributes(input: &syn::DeriveInput) -> bool {
    let doc = |a: &syn::Attribute| match &a.meta {
        syn::Meta::NameValue(nv) if nv.path.is_ident("doc") => matches!(
            &nv.value,
            syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) if s.suffix().is_empty()
        ),
        _ => false,
    };
    let fields_ok = match &input.data {
        syn::Data::Struct(s) => s.fields.iter().all(|f| f.attrs.iter().all(doc)),
        _ => true,
    };
    fields_ok
        && input
            .attrs
            .iter()
            .all(|a| doc(a) || matches!(&a.meta, syn::Meta::List(l) if l.path.is_ident("statics")))
}

/// The text of `tests/fuzz_mutants/mutants.rs`: the accepted mutants that the root crate's test
/// `tests/fuzz_mutants.rs` compiles (so "the output is valid Rust" means it type-checks, not
/// only that it parses).
fn accepted_mutants_file() -> String {
    const COUNT: usize = 240;
    let mutants = accepted_mutants(COUNT, 0x5eed_0017);
    assert_eq!(mutants.len(), COUNT, "not enough accepted mutants");
    let mut text = format!(
        "// Written by `STATICS_WRITE_MUTANTS=1 cargo test -p statics-macros --lib write_accepted_mutants -- --ignored`\n\
         // (statics-macros/src/tests/fuzz.rs): {COUNT} mutants of the workspace's derive inputs that the\n\
         // derive accepts, each in its own module. Do not edit.\n\n"
    );
    for (i, m) in mutants.iter().enumerate() {
        text.push_str(&format!(
            "pub mod m{i} {{\n    #[allow(unused_imports)]\n    use super::*;\n    #[derive(ConstrainedStatics)]\n    {m}\n}}\n\n"
        ));
    }
    text.push_str(&format!(
        "/// Mutants in this file.\npub const MUTANTS: usize = {COUNT};\n"
    ));
    text
}

fn mutants_path() -> std::path::PathBuf {
    base_dir().join("tests/fuzz_mutants/mutants.rs")
}

/// Rewrites `tests/fuzz_mutants/mutants.rs`:
/// `STATICS_WRITE_MUTANTS=1 cargo test -p statics-macros --lib write_accepted_mutants -- --ignored`.
/// Ignored because it writes into the repository; `checked_in_mutants_are_current` fails when
/// the file is stale (new derive inputs or a changed grammar change the mutants).
#[test]
#[ignore = "writes tests/fuzz_mutants/mutants.rs (STATICS_WRITE_MUTANTS=1)"]
fn write_accepted_mutants() {
    if std::env::var_os("STATICS_WRITE_MUTANTS").is_none() {
        panic!("set STATICS_WRITE_MUTANTS=1");
    }
    let path = mutants_path();
    std::fs::create_dir_all(path.parent().expect("folder")).expect("folder");
    std::fs::write(&path, accepted_mutants_file()).expect("write mutants");
}

/// The checked-in mutants are what `write_accepted_mutants` would write now.
#[test]
fn checked_in_mutants_are_current() {
    let checked_in =
        std::fs::read_to_string(mutants_path()).expect("tests/fuzz_mutants/mutants.rs");
    assert!(
        checked_in == accepted_mutants_file(),
        "tests/fuzz_mutants/mutants.rs is stale: run `STATICS_WRITE_MUTANTS=1 cargo test -p statics-macros --lib write_accepted_mutants -- --ignored`"
    );
}
