//! What a URDF robot turns into: fixed-joint merging, snapped constants, rebuild tracking, and
//! the figures of the Panda (expansion time, generated lines, operation counts).
//!
//! `STATICS_FIGURES=1 cargo test -p statics-macros --release panda_figures -- --nocapture` prints them.

use super::{fixture, model_of};
use crate::emit::block::{emit, VarNames};
use crate::emit::counts::OpCount;
use crate::model::Expr;
use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};
use std::collections::BTreeSet;
use std::time::Instant;

fn panda_input(extra: &str, fields: &str) -> syn::DeriveInput {
    let path = fixture("panda.urdf");
    let src = format!(
        "#[statics(urdf = {:?})] {extra} struct Panda {{ {fields} }}",
        path.display().to_string()
    );
    syn::parse_str(&src).expect("test input parses")
}

fn pretty(tokens: TokenStream) -> String {
    match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(file) => prettyplease::unparse(&file),
        Err(e) => panic!("generated code does not parse: {e}\n{tokens}"),
    }
}

#[test]
fn fixed_joints_merge_masses_into_one_body() {
    let model = model_of(&panda_input("", ""), None);
    let link = |name: &str| model.links.iter().find(|l| l.name == name).expect("link");
    // panda_link7 (0.735522 kg) carries panda_link8 (massless) and panda_hand (0.73 kg, at
    // z = 0.107 + 0.03 in link 7, rotated by −45° about z).
    let m7 = link("panda_link7").mass.as_constant().expect("constant");
    assert!((m7 - (0.735522 + 0.73)).abs() < 1e-12, "{m7}");
    assert_eq!(link("panda_hand").mass, Expr::Num(0.0));
    assert_eq!(link("panda_link8").mass, Expr::Num(0.0));
    let com: Vec<f64> = link("panda_link7")
        .com
        .iter()
        .map(|c| c.as_constant().unwrap())
        .collect();
    let (c, s) = (
        (-std::f64::consts::FRAC_PI_4).cos(),
        (-std::f64::consts::FRAC_PI_4).sin(),
    );
    let hand = [-0.01 * c, -0.01 * s, 0.107 + 0.03];
    let own = [1.0517e-02, -4.252e-03, 6.1597e-02];
    for k in 0..3 {
        let expected = (0.735522 * own[k] + 0.73 * hand[k]) / (0.735522 + 0.73);
        assert!((com[k] - expected).abs() < 1e-15, "{com:?}");
    }
    // The fingers are on prismatic joints: their own bodies. Every link is still a frame.
    assert_eq!(link("panda_leftfinger").mass, Expr::Num(0.015));
    assert_eq!(model.links.len(), 13);
    // The mimic finger follows the first one: 8 coordinates, no 9th.
    assert_eq!(model.coords.len(), 8);
    let j2 = model
        .joints
        .iter()
        .find(|j| j.name == "panda_finger_joint2")
        .expect("mimic");
    let m = j2.motion.as_ref().expect("moves");
    assert_eq!((m.coord, m.multiplier, m.offset), (7, 1.0, 0.0));
}

#[test]
fn symbolic_masses_stay_on_their_links() {
    let input = panda_input("#[statics(urdf_mass(panda_hand = m_hand))]", "m_hand: f64");
    let model = model_of(&input, None);
    let link = |name: &str| model.links.iter().find(|l| l.name == name).expect("link");
    assert_eq!(link("panda_hand").mass, Expr::Param(0));
    assert_eq!(link("panda_link7").mass, Expr::Num(0.735522));
}

#[test]
fn generated_code_has_no_rounding_noise_and_tracks_the_file() {
    let code = pretty(crate::expand(&panda_input("", ""), None));
    // cos(±π/2) = 6.1e-17 and friends are snapped to exact zeros and ones.
    for noise in ["e-17", "e-16", "e-18"] {
        assert!(
            !code.contains(noise),
            "rounding noise `{noise}` in the generated code"
        );
    }
    let path = fixture("panda.urdf").display().to_string();
    assert!(code.contains("const _: &[u8] = ::core::include_bytes!("));
    assert!(code.contains(&format!("{path:?}")));
}

/// Operation counts of one root set, emitted on its own.
fn ops_of(sym: &crate::statics::Symbolic, roots: &[crate::sym::Id]) -> OpCount {
    let n = sym.vars.count();
    let names = VarNames {
        tokens: (0..n)
            .map(|i| {
                let v = format_ident!("v{i}");
                quote!(#v)
            })
            .collect(),
        short: (0..n).map(|i| format!("v{i}")).collect(),
        num: Ident::new("num", Span::call_site()),
    };
    emit(&sym.graph, roots, &names, &BTreeSet::new()).ops
}

fn show(o: &OpCount) -> String {
    format!(
        "{} arithmetic ({} add/sub, {} mul, {} div, {} neg), {} sin_cos, {} sin/cos",
        o.arithmetic(),
        o.adds,
        o.muls,
        o.divs,
        o.negs,
        o.sin_cos,
        o.trig
    )
}

/// Prints the Panda's expansion time, code size and operation counts. A measurement, not a
/// check: it runs only with `STATICS_FIGURES=1` (`STATICS_FIGURES=1 cargo test -p statics-macros
/// --release panda_figures -- --nocapture`).
#[test]
fn panda_figures() {
    if std::env::var_os("STATICS_FIGURES").is_none() {
        eprintln!("panda_figures: set STATICS_FIGURES=1 to print the figures");
        return;
    }
    let input = panda_input("", "");
    crate::expand(&input, None);
    let mut times = Vec::new();
    for _ in 0..5 {
        let t = Instant::now();
        let tokens = crate::expand(&input, None);
        times.push(t.elapsed().as_secs_f64());
        assert!(!tokens.is_empty());
    }
    times.sort_by(f64::total_cmp);
    let code = pretty(crate::expand(&input, None));
    let model = model_of(&input, None);
    let sym = crate::statics::build(&model);
    let f = model
        .frame_names()
        .iter()
        .position(|n| n == "panda_link8")
        .expect("flange");
    let jac: Vec<_> = sym.frames[f].jacobian.iter().flatten().copied().collect();
    let jac_ops = ops_of(&sym, &jac);
    let g_ops = ops_of(&sym, &sym.gravity_torque);
    let nonzero_cols = (0..model.coords.len())
        .filter(|&c| (0..6).any(|r| sym.frames[f].jacobian[r][c] != crate::sym::Graph::ZERO))
        .count();
    // The arm alone: fingers welded, 7 coordinates, so the flange Jacobian is 6×7.
    let text = std::fs::read_to_string(fixture("panda.urdf")).expect("fixture");
    let arm_text = text
        .replace("type=\"prismatic\"", "type=\"fixed\"")
        .replace("<mimic joint=\"panda_finger_joint1\"/>", "");
    let arm_path = super::temp_file(arm_text.as_bytes());
    let arm_src = format!(
        "#[statics(urdf = {:?})] struct Arm;",
        arm_path.display().to_string()
    );
    let arm_model = model_of(&syn::parse_str(&arm_src).expect("parses"), None);
    assert_eq!(arm_model.coords.len(), 7);
    let arm_sym = crate::statics::build(&arm_model);
    let arm_f = arm_model
        .frame_names()
        .iter()
        .position(|n| n == "panda_link8")
        .expect("flange");
    let arm_jac: Vec<_> = arm_sym.frames[arm_f]
        .jacobian
        .iter()
        .flatten()
        .copied()
        .collect();
    println!("Panda (tests/robots/panda.urdf, 8 coordinates, 13 frames):");
    println!(
        "  expand(): median {:.1} ms, min {:.1} ms over {} runs",
        times[times.len() / 2] * 1e3,
        times[0] * 1e3,
        times.len()
    );
    println!(
        "  generated code: {} lines after prettyplease, {} bytes",
        code.lines().count(),
        code.len()
    );
    println!("  gravity_torque: {}", show(&g_ops));
    println!(
        "  frame_jacobian(panda_link8), 6x8 with {nonzero_cols} non-zero columns: {}",
        show(&jac_ops)
    );
    println!("Panda arm with welded fingers (7 coordinates):");
    println!(
        "  gravity_torque: {}",
        show(&ops_of(&arm_sym, &arm_sym.gravity_torque))
    );
    println!(
        "  frame_jacobian(panda_link8), 6x7: {}",
        show(&ops_of(&arm_sym, &arm_jac))
    );
}
