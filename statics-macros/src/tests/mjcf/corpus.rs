//! The corpus models of `tests/robots/mjcf/` through the whole derive: each expands without
//! error, its `MODEL_REPORT` says what was read and read past, and the time of each
//! expansion is printed (`--nocapture`).

use std::path::Path;

const MODELS: [&str; 9] = [
    "gymnasium/reacher.xml",
    "gymnasium/inverted_double_pendulum.xml",
    "gymnasium/walker2d.xml",
    "gymnasium/hopper.xml",
    "dm_control/acrobot.xml",
    "dm_control/cartpole.xml",
    "dm_control/finger.xml",
    "synthetic/oddities.xml",
    "synthetic/radians.xml",
];

#[test]
fn corpus_models_expand_and_report_what_was_read() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots/mjcf");
    for model in MODELS {
        let path = root.join(model).display().to_string();
        let input: syn::DeriveInput =
            syn::parse_str(&format!("#[statics(mjcf = {path:?})] struct R {{}}")).expect("parses");
        let start = std::time::Instant::now();
        let tokens = crate::expand(&input, None);
        let elapsed = start.elapsed();
        let errors = super::super::urdf::messages(tokens.clone());
        assert!(errors.is_empty(), "{model}: {errors:#?}");
        let text = tokens.to_string();
        assert!(
            text.contains("MJCF file"),
            "{model}: the report names the source"
        );
        let tracked = text.matches("include_bytes").count();
        let expected = if model.starts_with("dm_control") {
            4
        } else if model.ends_with("oddities.xml") {
            2
        } else {
            1
        };
        assert_eq!(
            tracked, expected,
            "{model}: the file and its includes are tracked"
        );
        println!("{model}: expanded in {elapsed:.2?}");
    }
}

#[test]
fn the_report_lists_the_sections_read_past() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots/mjcf");
    let path = root.join("dm_control/cartpole.xml").display().to_string();
    let input = format!("#[statics(mjcf = {path:?})] struct R {{}}");
    let pretty = super::super::expand_pretty(&input);
    for fragment in [
        "<actuator> in <mujoco>",
        "<asset> in <mujoco>",
        "<light> in <worldbody>",
        "slide",
        "hinge",
        "base link, fixed to the world: world (the world body)",
    ] {
        assert!(
            pretty.contains(fragment),
            "`{fragment}` in the report:\n{pretty}"
        );
    }
}
