//! Operation counts of the generated code, snapshot-tested so that an emission regression shows
//! up in review, and held to the performance targets for the Panda fixture.

use crate::emit::counts::OpCount;
use std::fmt::Write;

pub fn counts(input: &str) -> Vec<(String, OpCount)> {
    let input: syn::DeriveInput = syn::parse_str(input).expect("test input parses");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    match crate::generate(&input, Some(&root)) {
        Ok(e) => e.generated.ops,
        Err(e) => panic!("derive failed: {e}"),
    }
}

fn table(ops: &[(String, OpCount)], keep: impl Fn(&str) -> bool) -> String {
    let mut out =
        String::from("function: adds muls divs negs sqrts powi sin_cos trig | arithmetic\n");
    for (name, o) in ops.iter().filter(|(n, _)| keep(n)) {
        let _ = writeln!(
            out,
            "{name}: {} {} {} {} {} {} {} {} | {}",
            o.adds,
            o.muls,
            o.divs,
            o.negs,
            o.sqrts,
            o.powi,
            o.sin_cos,
            o.trig,
            o.arithmetic()
        );
    }
    out
}

pub fn get<'a>(ops: &'a [(String, OpCount)], name: &str) -> &'a OpCount {
    &ops.iter()
        .find(|(n, _)| n == name)
        .unwrap_or_else(|| panic!("no {name}"))
        .1
}

#[test]
fn planar_2r_operation_counts() {
    let ops = counts(super::snapshots::PLANAR_2R);
    insta::assert_snapshot!(table(&ops, |_| true));
    // The seed's closed form: g needs cos q1 and cos(q1 + q2); τ_a one sin_cos per angle.
    assert_eq!(get(&ops, "gravity_torque").trig, 2);
    assert_eq!(get(&ops, "actuator_torque").sin_cos, 2);
}

#[test]
fn panda_operation_counts_meet_the_targets() {
    let ops = counts(r#"#[statics(urdf = "tests/robots/panda.urdf")] struct Panda;"#);
    insta::assert_snapshot!(table(&ops, |n| !n.starts_with("frame_")
        || n.contains("panda_link8")
        || n.contains("panda_hand_tcp")));
    let g = get(&ops, "gravity_torque");
    assert!(
        g.arithmetic() <= 200,
        "g(q) takes {} operations",
        g.arithmetic()
    );
    // The base joint does not affect gravity: one sin_cos for each of the six others.
    assert_eq!((g.sin_cos, g.trig), (6, 0));
    let j = get(&ops, "frame_jacobian(panda_link8)");
    assert!(
        j.arithmetic() <= 300,
        "the flange Jacobian takes {} operations",
        j.arithmetic()
    );
    assert!(j.sin_cos + j.trig <= 7);
    // Fused evaluation is cheaper than its parts one by one.
    let parts = [
        "potential",
        "gravity_torque",
        "constraints",
        "constraint_jacobian",
        "actuator_torque",
    ];
    let separate: usize = parts.iter().map(|p| get(&ops, p).arithmetic()).sum();
    assert!(get(&ops, "evaluate").arithmetic() <= separate);
}

/// The statements of a generated function's body: those of the closure it hands to
/// `Real::in_widest_registers` (the function's one expression).
fn method_statements(f: &syn::ImplItemFn) -> &[syn::Stmt] {
    let [syn::Stmt::Expr(syn::Expr::Call(call), None)] = f.block.stmts.as_slice() else {
        panic!("{} is not one call", f.sig.ident);
    };
    let syn::Expr::Path(callee) = &*call.func else {
        panic!("{} calls no path", f.sig.ident);
    };
    let last = callee.path.segments.last().map(|s| s.ident.to_string());
    assert_eq!(
        last.as_deref(),
        Some("in_widest_registers"),
        "{}",
        f.sig.ident
    );
    let Some(syn::Expr::Closure(closure)) = call.args.first() else {
        panic!("{} passes no closure", f.sig.ident);
    };
    let syn::Expr::Block(body) = &*closure.body else {
        panic!("{}'s closure has no block", f.sig.ident);
    };
    &body.block.stmts
}

/// The functions of every `fn` in the generated impls, by name (`const _: () = { … }` opened).
fn generated_functions(input: &str) -> Vec<syn::ImplItemFn> {
    let input: syn::DeriveInput = syn::parse_str(input).expect("test input parses");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let file: syn::File = syn::parse2(crate::expand(&input, Some(&root))).expect("output parses");
    let mut fns = Vec::new();
    for item in file.items {
        let syn::Item::Const(c) = item else { continue };
        let syn::Expr::Block(block) = *c.expr else {
            continue;
        };
        for stmt in block.block.stmts {
            if let syn::Stmt::Item(syn::Item::Impl(imp)) = stmt {
                for it in imp.items {
                    if let syn::ImplItem::Fn(f) = it {
                        fns.push(f);
                    }
                }
            }
        }
    }
    fns
}

/// Each frame's pose and Jacobian is a function of its own, and the public frame functions
/// only dispatch: no function grows with the number of frames (a 32-joint chain's single
/// `match` did not compile in 17 GB).
#[test]
fn frame_functions_are_one_per_frame() {
    let fns = generated_functions(
        r#"#[statics(urdf = "statics-bench/robots/chain_16.urdf")] struct Chain16;"#,
    );
    let find = |name: &str| fns.iter().find(|f| f.sig.ident == name);
    for k in 0..=16 {
        for kind in ["pose", "jacobian"] {
            let name = format!("__frame_{kind}_{k}");
            assert!(find(&name).is_some(), "no {name}");
        }
    }
    for public in ["frame_position", "frame_rotation", "frame_jacobian"] {
        let f = find(public).unwrap_or_else(|| panic!("no {public}"));
        let [syn::Stmt::Expr(syn::Expr::Match(m), None)] = f.block.stmts.as_slice() else {
            panic!("{public} is not a single match");
        };
        assert_eq!(m.arms.len(), 17, "{public}: one arm per link");
        for arm in &m.arms {
            assert!(
                matches!(&*arm.body, syn::Expr::MethodCall(_) | syn::Expr::Field(_)),
                "{public}: an arm does more than call its frame's function"
            );
        }
    }
    // The last link's Jacobian is the largest frame function and stays O(n): a few thousand
    // statements at most, against the ~19 000 operations of all links' Jacobians together.
    let ops = counts(r#"#[statics(urdf = "statics-bench/robots/chain_16.urdf")] struct Chain16;"#);
    let last = get(&ops, "frame_jacobian(link_16)").arithmetic();
    let all: usize = ops
        .iter()
        .filter(|(n, _)| n.starts_with("frame_jacobian("))
        .map(|(_, o)| o.arithmetic())
        .sum();
    assert!(all > 5 * last, "all {all}, last {last}");
    let statements = find("__frame_jacobian_16").map_or(0, |f| method_statements(f).len());
    assert!(
        statements < last,
        "{statements} statements for {last} operations"
    );
}

/// The emitted `[..; 8]` of every count reaches the runtime's fields of the same names.
#[test]
fn emitted_counts_reach_the_runtime_fields_by_name() {
    let o = OpCount {
        adds: 1,
        muls: 2,
        divs: 3,
        negs: 4,
        sqrts: 5,
        powi: 6,
        sin_cos: 7,
        trig: 8,
    };
    let r = statics_runtime::OperationCount::from_array(o.as_array().map(|x| x as u32));
    let runtime = [
        r.adds, r.muls, r.divs, r.negs, r.sqrts, r.powi, r.sin_cos, r.trig,
    ];
    let ours = [
        o.adds, o.muls, o.divs, o.negs, o.sqrts, o.powi, o.sin_cos, o.trig,
    ];
    assert_eq!(runtime, ours.map(|x| x as u32));
    assert_eq!(r.arithmetic() as usize, o.arithmetic());
}

/// A floating base's `g` and foot Jacobian on issue 13's benchmark robots. The weight's rows
/// of the floating `g` come from one pass down the tree and one up (`statics/floating.rs`), so
/// the G1's costs fewer operations than its fixed-base `g` (the gradient of the potential,
/// vertical gravity only), not the 3595 of the gradient of the world potential; one `sin_cos`
/// per joint. A foot's Jacobian is the fixed-base one turned by `R_b`, plus the base columns.
#[test]
fn floating_operation_counts() {
    let a1 =
        counts(r#"#[statics(urdf = "tests/robots/corpus/a1.urdf", base = floating)] struct A1;"#);
    let g = get(&a1, "floating_gravity_torque");
    assert_eq!(g.sin_cos, 12);
    assert!(g.arithmetic() <= 200, "A1 floating g: {}", g.arithmetic());
    let j = get(&a1, "floating_frame_jacobian(FL_foot)");
    assert_eq!(j.sin_cos, 3);
    assert!(
        j.arithmetic() <= 125,
        "A1 foot Jacobian: {}",
        j.arithmetic()
    );
    let g1 = counts(
        r#"#[statics(urdf = "tests/robots/corpus/g1_29dof_rev_1_0.urdf", base = floating)] struct G1;"#,
    );
    let g = get(&g1, "floating_gravity_torque");
    assert_eq!(g.sin_cos, 29);
    let fixed = get(&g1, "gravity_torque").arithmetic();
    assert!(
        g.arithmetic() <= fixed,
        "G1 floating g: {} operations, fixed-base g {fixed}",
        g.arithmetic()
    );
}
