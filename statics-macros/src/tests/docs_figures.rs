//! The figures the README and `docs/performance.md` state about the generated code (operation
//! counts, generated lines, expansion time) are recomputed here, in CI, and each sentence or
//! table row that states one must say what the code is now: a change to the generator that
//! moves a figure fails this test until the docs say the new number.

use super::operation_counts::{counts, get};
use crate::emit::counts::OpCount;
use std::path::Path;
use std::time::Instant;

/// A file of the workspace with every run of whitespace (line breaks included) made one space.
fn flat(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(file);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{file}: {e}"));
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn assert_states(file: &str, text: &str, sentence: &str) {
    assert!(
        text.contains(sentence),
        "{file} must state the current figure: `{sentence}`"
    );
}

/// `160 (62 add, 95 mul, 3 neg), 6 `sin_cos``, as the performance table writes a count.
fn detailed(o: &OpCount) -> String {
    format!(
        "{} ({} add, {} mul, {} neg), {} `sin_cos`",
        o.arithmetic(),
        o.adds,
        o.muls,
        o.negs,
        o.sin_cos
    )
}

fn short(o: &OpCount) -> String {
    format!("{}, {} `sin_cos`", o.arithmetic(), o.sin_cos)
}

const PANDA: &str = r#"#[statics(urdf = "tests/robots/panda.urdf")] struct Panda;"#;
const PANDA_NOMIMIC: &str = r#"#[statics(urdf = "tests/robots/panda_nomimic.urdf")] struct Panda;"#;
/// The rows "(1 wrench)": a wrench at the tool frame.
const PANDA_WRENCH: &str = r#"#[statics(urdf = "tests/robots/panda.urdf")] #[statics(wrench(panda_hand_tcp))] struct Panda;"#;
/// `PandaOnPlane` of `tests/urdf.rs` and the performance section.
const PANDA_ON_PLANE: &str = r#"#[statics(urdf = "tests/robots/panda.urdf")] #[statics(wrench(panda_hand_tcp), constraint(flange_plane = panda_link8.z - 0.3))] struct Panda;"#;
const PANDA_NOMIMIC_WRENCH: &str = r#"#[statics(urdf = "tests/robots/panda_nomimic.urdf")] #[statics(wrench(panda_hand_tcp))] struct Panda;"#;

#[test]
fn operation_counts_in_the_docs_are_current() {
    let ops = counts(PANDA);
    let nomimic = counts(PANDA_NOMIMIC);
    let g = get(&ops, "gravity_torque");
    let jac = get(&ops, "frame_jacobian(panda_link8)");
    let readme = flat("README.md");
    assert_states(
        "README.md",
        &readme,
        &format!(
            "`gravity_torque` is {} arithmetic operations and {} `sin_cos`, the flange's 6×8 Jacobian {} and {} `sin_cos`",
            g.arithmetic(),
            g.sin_cos,
            jac.arithmetic(),
            jac.sin_cos
        ),
    );
    let perf = flat("docs/performance.md");
    let row = |name: &str, ours: String, theirs: String| {
        assert_states(
            "docs/performance.md",
            &perf,
            &format!("| {name} | {ours} | {theirs} |")
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" "),
        )
    };
    row(
        "`gravity_torque`",
        detailed(g),
        short(get(&nomimic, "gravity_torque")),
    );
    row(
        "`frame_jacobian(panda_link8)`",
        detailed(jac),
        short(get(&nomimic, "frame_jacobian(panda_link8)")),
    );
    row(
        "`actuator_torque` (1 wrench)",
        short(get(&counts(PANDA_WRENCH), "actuator_torque")),
        short(get(&counts(PANDA_NOMIMIC_WRENCH), "actuator_torque")),
    );
    row(
        "`gravity_stiffness`",
        short(get(&ops, "gravity_stiffness")),
        short(get(&nomimic, "gravity_stiffness")),
    );
    row(
        "`frame_pose(panda_link8)` (rotation and origin)",
        short(get(&ops, "frame_pose(panda_link8)")),
        String::new(),
    );
    let on_plane = counts(PANDA_ON_PLANE);
    let fused = get(&on_plane, "evaluate");
    row("`evaluate` of `PandaOnPlane`", short(fused), String::new());
    let pieces = [
        "potential",
        "gravity_torque",
        "constraints",
        "constraint_jacobian",
        "frame_jacobian(panda_hand_tcp)",
        "actuator_torque",
    ]
    .map(|p| get(&on_plane, p));
    let (ops_sum, trig_sum) = pieces
        .iter()
        .fold((0, 0), |(a, t), o| (a + o.arithmetic(), t + o.sin_cos));
    row(
        "its pieces one by one (V, g, φ, J_φ, J_tcp, τ_a)",
        format!("{ops_sum}, {trig_sum} `sin_cos`"),
        String::new(),
    );
    assert_states(
        "docs/performance.md",
        &perf,
        &format!(
            "`g` **{}** + {} `sin_cos`, flange `J` **{}** + {} `sin_cos`",
            g.arithmetic(),
            g.sin_cos,
            jac.arithmetic(),
            jac.sin_cos
        ),
    );
}

#[test]
fn generated_lines_and_expansion_time_in_the_docs_hold() {
    let input: syn::DeriveInput = syn::parse_str(PANDA).expect("test input parses");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let tokens = crate::expand(&input, Some(&root));
    let code = prettyplease::unparse(&syn::parse2(tokens).expect("output parses"));
    let lines = code.lines().count();
    // The README rounds to the hundred, the performance table gives the count.
    let hundreds = (lines + 50) / 100 * 100;
    let readme = flat("README.md");
    assert_states(
        "README.md",
        &readme,
        &format!(
            "writes about {},{:03} lines (after prettyplease)",
            hundreds / 1000,
            hundreds % 1000
        ),
    );
    let perf = flat("docs/performance.md");
    assert_states(
        "docs/performance.md",
        &perf,
        &format!("{} {:03} after prettyplease", lines / 1000, lines % 1000),
    );
    // The bound both state (the README: under 0.3 s; the table: Panda < 0.3 s), on the median
    // of five expansions at the test profile's opt-level 3.
    let mut times: Vec<f64> = (0..5)
        .map(|_| {
            let t = Instant::now();
            crate::expand(&input, Some(&root));
            t.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let median = times[2];
    assert_states("README.md", &readme, "the derive runs in under 0.3 s");
    assert_states("docs/performance.md", &perf, "Panda < 0.3 s");
    assert!(median < 0.3, "the Panda expands in {median:.3} s");
}

/// The links of the Markdown files the repository ships resolve offline: every relative link
/// names a file of the repository, and the README links to nothing outside it.
#[test]
fn links_in_the_docs_resolve_in_the_repository() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = vec![
        root.join("README.md"),
        root.join("ARCHITECTURE.md"),
        root.join("CHANGELOG.md"),
    ];
    for dir in ["docs", "tests/robots/corpus"] {
        if let Ok(entries) = std::fs::read_dir(root.join(dir)) {
            files.extend(
                entries
                    .flatten()
                    .map(|e| e.path())
                    .filter(|p| p.extension().is_some_and(|x| x == "md")),
            );
        }
    }
    let mut checked = 0;
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{file:?}: {e}"));
        if file.ends_with("README.md") {
            assert!(
                !text.contains("<http"),
                "README.md has an autolink outside the repository"
            );
        }
        // `[text](target)`: the target up to the closing parenthesis, anchors dropped.
        for (i, _) in text.match_indices("](") {
            let rest = &text[i + 2..];
            let Some(end) = rest.find(')') else { continue };
            let target = rest[..end].split('#').next().unwrap_or("").trim();
            if target.is_empty() {
                continue;
            }
            if target.starts_with("http://") || target.starts_with("https://") {
                assert!(
                    !file.ends_with("README.md"),
                    "README.md links outside the repository: {target}"
                );
                continue;
            }
            let resolved = file.parent().expect("folder").join(target);
            assert!(
                resolved.exists(),
                "{file:?} links to {target}, which does not exist"
            );
            checked += 1;
        }
    }
    assert!(checked >= 4, "only {checked} relative links found");
}
