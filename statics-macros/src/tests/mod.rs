//! Unit tests of the macro's internals (they can call `expand` and the symbolic engine).

mod deep;
mod docs_figures;
mod expressions;
mod mjcf;
mod snapshots;
mod urdf;

/// The number in the environment variable `key`, or `default`.
pub fn env(key: &str, default: u64) -> u64 {
    std::env::var(key)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Expands a derive input and formats the result like `cargo expand` would.
pub fn expand_pretty(input: &str) -> String {
    let input: syn::DeriveInput = syn::parse_str(input).expect("test input parses");
    let tokens = crate::expand(&input, None);
    match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(file) => prettyplease::unparse(&file),
        Err(e) => panic!("generated code does not parse: {e}\n{tokens}"),
    }
}
mod example_snapshots;
mod fingerprints;
mod frame_selection;
mod fuzz;
mod operation_counts;
mod random_robots;
mod recursive_form;
mod sym_props;
