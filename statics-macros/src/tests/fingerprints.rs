//! Fingerprints of the derive's whole output (generated code and `compile_error!` messages)
//! over a wide corpus, for refactorings that must not change a byte of it.
//!
//! `STATICS_FINGERPRINTS=<file> cargo test -p statics-macros --lib fingerprints -- --ignored`
//! writes one line per input (`label hash`) to `<file>` when it does not exist, and otherwise
//! compares against it and lists every input whose output changed. The corpus: every derive
//! input of the workspace (tests, examples, snapshots), every UI test, 400 random robots as
//! attributes and as URDF files, 3,000 URDF files mutated as the XML fuzzer does and 30,000 mutated attribute inputs
//! (the fuzzer's mutator, fixed seed; about 20,700 of them parse as a derive input). Hashes are of the token text: spans are not compared
//! (the UI tests compare those).

use super::fuzz::mutate::{stream, tree, Mutator};
use super::random_robots::gen;
use super::urdf::xml_fuzz::{mutate, Seed};
use statics_reference::SplitMix64;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

fn hash(tokens: &proc_macro2::TokenStream) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    tokens.to_string().hash(&mut h);
    h.finish()
}

#[test]
#[ignore = "run by hand around refactorings (STATICS_FINGERPRINTS=<file>)"]
fn fingerprints() {
    let Some(file) = std::env::var_os("STATICS_FINGERPRINTS") else {
        panic!("set STATICS_FINGERPRINTS=<file>");
    };
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out: Vec<(String, u64)> = Vec::new();
    let mut push = |label: String, input: &syn::DeriveInput, base: &Path| {
        out.push((label, hash(&crate::expand(input, Some(base)))));
    };
    // The workspace's inputs.
    let seeds = super::fuzz::seeds();
    for (i, s) in seeds.iter().enumerate() {
        push(format!("seed{i}"), s, &super::fuzz::base_dir());
    }
    let ui_dir = root.join("statics-ui-tests");
    // Every stage's UI tests, in the order of their file names.
    let mut files: Vec<PathBuf> = ["parse", "check", "urdf"]
        .iter()
        .flat_map(|stage| super::fuzz::rust_files(&ui_dir.join("tests/ui").join(stage)))
        .collect();
    files.sort_by_key(|p| p.file_name().map(|n| n.to_os_string()));
    let mut ui = Vec::new();
    super::fuzz::inputs_of(&files, &mut ui);
    for (i, s) in ui.iter().enumerate() {
        push(format!("ui{i}"), s, &ui_dir);
    }
    // Random robots, as attributes and as URDF files (in a fixed directory, so that messages
    // naming the file are the same on every run).
    let dir: PathBuf = root.join("target").join("fingerprints");
    std::fs::create_dir_all(&dir).expect("fingerprint directory");
    let mut rng = SplitMix64::new(0x5eed_f1a9);
    let mut urdfs = Vec::new();
    for i in 0..400 {
        let robot = gen::robot(&mut rng, 10);
        if let Some(text) = &robot.attributes {
            let input: syn::DeriveInput = syn::parse_str(text).expect("random robot parses");
            push(format!("random{i}"), &input, &dir);
        }
        urdfs.push(robot.urdf);
    }
    let urdf_input = |name: &str| -> syn::DeriveInput {
        syn::parse_str(&format!(
            "#[statics(urdf = {name:?}, wrench(l1))] struct Robot {{ m: f64 }}"
        ))
        .expect("URDF input parses")
    };
    for (i, text) in urdfs.iter().enumerate() {
        let name = format!("robot{i}.urdf");
        std::fs::write(dir.join(&name), text).expect("write URDF");
        push(format!("urdf{i}"), &urdf_input(&name), &dir);
    }
    let files: Vec<Seed> = urdfs.iter().cloned().map(Seed::new).collect();
    for i in 0..3000 {
        let text = mutate(&mut rng, &files[i % files.len()]);
        let name = format!("mutant{}.urdf", i % 10);
        std::fs::write(dir.join(&name), text).expect("write URDF");
        push(format!("urdf_mutant{i}"), &urdf_input(&name), &dir);
    }
    // Mutated attribute inputs.
    let trees: Vec<_> = seeds.iter().map(|d| tree(quote::quote!(#d))).collect();
    let mut m = Mutator {
        rng: SplitMix64::new(0xf1a9_0001),
        corpus: &trees,
    };
    for i in 0..30_000 {
        let k = (m.rng.next_u64() % trees.len() as u64) as usize;
        let mut toks = trees[k].clone();
        for _ in 0..1 + (m.rng.next_u64() % 3) {
            m.mutate(&mut toks);
        }
        if let Ok(input) = syn::parse2::<syn::DeriveInput>(stream(&toks)) {
            push(format!("mutant{i}"), &input, &super::fuzz::base_dir());
        }
    }
    let text: String = out.iter().map(|(l, h)| format!("{l} {h:016x}\n")).collect();
    let file = PathBuf::from(file);
    match std::fs::read_to_string(&file) {
        Err(_) => {
            std::fs::write(&file, &text).expect("write fingerprints");
            eprintln!("wrote {} fingerprints to {}", out.len(), file.display());
        }
        Ok(before) => {
            let changed: Vec<String> = before
                .lines()
                .zip(text.lines())
                .filter(|(a, b)| a != b)
                .map(|(a, b)| format!("{a}  ->  {b}"))
                .collect();
            let (nb, na) = (before.lines().count(), text.lines().count());
            assert!(
                changed.is_empty() && nb == na,
                "{} of {} outputs changed ({nb} inputs before, {na} now):\n{}",
                changed.len(),
                out.len(),
                changed[..changed.len().min(40)].join("\n")
            );
            eprintln!("all {} fingerprints unchanged", out.len());
        }
    }
}
