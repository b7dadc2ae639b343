//! Expressions ten thousand levels deep: the derive reads, lowers, simplifies and emits them
//! without recursing once per level, so they expand on a stack far smaller than the 8 MiB
//! rustc runs proc macros on. (`tests/deep_expressions.rs` compiles one and checks its value.)

/// A one-joint arm whose constraint is `expression`.
fn robot(expression: &str) -> String {
    format!(
        "#[statics(link(base), link(arm, mass = 1.0, com = [1.0, 0.0, 0.0]))]
         #[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
         #[statics(frame(tip, link = arm, xyz = [1.0, 0.0, 0.0]))]
         #[statics(constraint(c = {expression}))]
         struct Arm {{ a: f64 }}"
    )
}

/// Expands `expression` on a thread with a 512 KiB stack: no error, and the generated code
/// parses (syn's parser recurses per level too, so it also shows the code is shallow).
fn expands_on_a_small_stack(expression: String) {
    let source = robot(&expression);
    let worker = std::thread::Builder::new()
        .stack_size(512 << 10)
        .spawn(move || {
            let input: syn::DeriveInput = syn::parse_str(&source).expect("test input parses");
            let tokens = crate::expand(&input, None);
            assert!(
                !tokens.to_string().contains("compile_error"),
                "the deep robot is refused"
            );
            syn::parse2::<syn::File>(tokens).is_ok()
        })
        .expect("thread starts");
    let parses = worker.join().expect("no stack overflow and no panic");
    assert!(parses, "the generated code does not parse");
}

#[test]
fn a_chain_of_ten_thousand_products_and_quotients_expands() {
    // A DAG 10,000 levels deep: no two levels simplify.
    let ops: Vec<&str> = (0..10_000)
        .map(|i| if i % 2 == 0 { "* tip.x" } else { "/ tip.x" })
        .collect();
    expands_on_a_small_stack(format!("q1 {}", ops.join(" ")));
}

#[test]
fn a_sum_of_ten_thousand_terms_expands() {
    let terms: Vec<String> = (0..10_000)
        .map(|i| format!("{}.5 * tip.y", i % 7))
        .collect();
    expands_on_a_small_stack(format!("q1 - {}", terms.join(" - ")));
}
