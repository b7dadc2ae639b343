//! The expression language's names: the constants of `f64::consts`, bare or with their path,
//! and what a field of the same name does to a bare one.

use super::urdf::{messages, model_of};
use crate::model::Expr;

fn robot(com: &str, fields: &str) -> syn::DeriveInput {
    let src = format!(
        "#[statics(link(base), link(arm, mass = 1.0, com = [{com}]))]
         #[statics(joint(q1, revolute, parent = base, child = arm, axis = z))]
         struct Arm {{ {fields} }}"
    );
    syn::parse_str(&src).expect("test input parses")
}

fn com(input: &syn::DeriveInput) -> Vec<Expr> {
    model_of(input, None).links[1].com.to_vec()
}

#[test]
fn constants_are_numbers_bare_or_with_their_path() {
    use std::f64::consts::{E, FRAC_PI_2, LN_2, PI, TAU};
    let cases = [
        ("PI, TAU, E", [PI, TAU, E]),
        (
            "std::f64::consts::PI, core::f64::consts::FRAC_PI_2, f64::consts::LN_2",
            [PI, FRAC_PI_2, LN_2],
        ),
        (
            "::core::f64::consts::TAU, consts::E, PI / 2.0",
            [TAU, E, FRAC_PI_2],
        ),
    ];
    for (written, values) in cases {
        let com = com(&robot(written, ""));
        let got: Vec<Option<f64>> = com.iter().map(Expr::as_constant).collect();
        assert_eq!(got, values.map(Some), "{written}");
    }
}

#[test]
fn a_field_named_like_a_constant_is_the_field() {
    let com = com(&robot("E, PI, 0.0", "E: f64"));
    assert!(matches!(com[0], Expr::Param(0)), "{:?}", com[0]);
    assert_eq!(com[1].as_constant(), Some(std::f64::consts::PI));
}

#[test]
fn misspelt_constants_are_named() {
    let errors = |com: &str| messages(crate::expand(&robot(com, ""), None));
    assert_eq!(
        errors("pi, 0.0, 0.0"),
        ["unknown name `pi`: expected a struct field (parameter); did you mean `PI`?"]
    );
    assert_eq!(
        errors("f32::consts::PI, 0.0, 0.0"),
        ["expressions are in `f64`: write `f64::consts::PI` (or `PI`)"]
    );
}

#[test]
fn the_report_names_the_base_link() {
    let input = robot("0.0, 0.0, 0.0", "");
    let tokens = match crate::generate(&input, None) {
        Ok(e) => e.generated.tokens.to_string(),
        Err(e) => panic!("{e}"),
    };
    assert!(
        tokens.contains("base link, fixed to the world: base (the first link declared)"),
        "{tokens}"
    );
}
