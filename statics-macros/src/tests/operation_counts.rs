//! Operation counts of the generated code, snapshot-tested so that an emission regression shows
//! up in review, and held to the performance targets for the Panda fixture.

use crate::emit::block::OpCount;
use std::fmt::Write;

fn counts(input: &str) -> Vec<(String, OpCount)> {
    let input: syn::DeriveInput = syn::parse_str(input).expect("test input parses");
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    match crate::generate(&input, Some(&root)) {
        Ok((g, _)) => g.ops,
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

fn get<'a>(ops: &'a [(String, OpCount)], name: &str) -> &'a OpCount {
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
