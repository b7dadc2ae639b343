//! Snapshots of the generated code: any change to emission shows up as a reviewed diff.

use super::expand_pretty;

pub const PLANAR_2R: &str = r#"
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(
    link(base),
    link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
    link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0])
)]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
#[statics(constraint(wall = ee.x - x0))]
struct Planar2R { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, x0: f64 }
"#;

pub const PENDULUM: &str = r#"
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
#[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
#[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
#[statics(constraint(rail = tip.x - x0))]
struct Pendulum { l: f64, m: f64, g: f64, x0: f64 }
"#;

/// One spring of each kind on a 2R arm: a torsion spring on the elbow, a zero-length spring
/// from a post to the elbow and a gas spring to the tip.
pub const SPRUNG_2R: &str = r#"
#[statics(gravity = [0.0, -g, 0.0])]
#[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]), link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
#[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
#[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
#[statics(frame(post, link = base, xyz = [0.0, h, 0.0]), frame(tip, link = fore, xyz = [l2, 0.0, 0.0]))]
#[statics(spring(elbow, joint = q2, stiffness = k2, rest = 0.0))]
#[statics(spring(balancer, between = [post, fore], stiffness = k1, rest_length = 0.0))]
#[statics(spring(gas, between = [post, tip], force = f))]
struct Sprung2R { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, h: f64, k1: f64, k2: f64, f: f64 }
"#;

#[test]
fn sprung_2r_generated_code() {
    insta::assert_snapshot!(expand_pretty(SPRUNG_2R));
}

#[test]
fn planar_2r_generated_code() {
    insta::assert_snapshot!(expand_pretty(PLANAR_2R));
}

#[test]
fn pendulum_generated_code() {
    insta::assert_snapshot!(expand_pretty(PENDULUM));
}

fn formulas(input: &str) -> (String, String) {
    let input: syn::DeriveInput = syn::parse_str(input).expect("test input parses");
    match crate::generate(&input, None) {
        Ok(e) => e.generated.formulas,
        Err(e) => panic!("derive failed: {e}"),
    }
}

#[test]
fn planar_2r_formulas() {
    let (text, latex) = formulas(PLANAR_2R);
    insta::assert_snapshot!("planar_2r_formulas_text", text);
    insta::assert_snapshot!("planar_2r_formulas_latex", latex);
}

#[test]
fn pendulum_formulas() {
    let (text, latex) = formulas(PENDULUM);
    insta::assert_snapshot!("pendulum_formulas_text", text);
    insta::assert_snapshot!("pendulum_formulas_latex", latex);
}
