//! Every refusal of an MJCF file: the message, and that it starts with the right
//! `file:line:col`.

use super::derive_errors;

/// Asserts one error containing every fragment, at `file:line:col` (`file` ends the path).
#[track_caller]
fn assert_error(errors: &[String], file: &str, line_col: &str, fragments: &[&str]) {
    let found = errors
        .iter()
        .find(|e| fragments.iter().all(|f| e.contains(f)));
    let Some(e) = found else {
        panic!("no error containing {fragments:?} in {errors:#?}");
    };
    let position = e.split(": ").next().unwrap_or("");
    assert!(
        position.ends_with(&format!("{file}:{line_col}")),
        "expected position `{file}:{line_col}` in `{e}`"
    );
}

/// A model of one body `b` with `inside` in it, and `after` after the worldbody.
fn model(inside: &str, after: &str) -> String {
    format!("<mujoco>\n<worldbody>\n<body name=\"b\">\n{inside}\n</body>\n</worldbody>\n{after}\n</mujoco>\n")
}

#[track_caller]
fn refused(inside: &str, after: &str, line_col: &str, fragments: &[&str]) {
    let errors = derive_errors(&model(inside, after), &[], "");
    assert_error(&errors, "robot.xml", line_col, fragments);
}

const JOINT: &str = r#"<joint name="j"/><geom size="0.1"/>"#;

#[test]
fn joints() {
    refused(
        r#"<joint name="j" type="ball"/>"#,
        "",
        "4:23",
        &["`ball` joints are not supported", "three hinge joints"],
    );
    // A free joint with another joint in its body, and one inside another body.
    refused(
        r#"<freejoint/><joint name="j"/><geom size="0.1"/>"#,
        "",
        "4:13",
        &[
            "joint `j` is in body `b` with the free joint `free`",
            "child body",
        ],
    );
    refused(
        r#"<joint name="j"/><geom size="0.1"/><body name="c"><joint name="loose" type="free"/><geom size="0.1"/></body>"#,
        "",
        "4:51",
        &["free joint `loose`: a floating base must be a body directly in <worldbody>"],
    );
    refused(
        r#"<freejoint name="a"/><body name="c"><freejoint name="b"/></body>"#,
        "",
        "4:37",
        &["free joint `b` is a second floating base (`a` is the first, line 4)"],
    );
    refused(
        r#"<joint type="hinj"/>"#,
        "",
        "4:14",
        &["unknown joint type `hinj`"],
    );
    refused(
        r#"<joint axis="0 0 0"/>"#,
        "",
        "4:14",
        &["the joint axis is zero"],
    );
    refused(
        r#"<joint axis="0 0"/>"#,
        "",
        "4:14",
        &["expected 3 numbers", "found 2"],
    );
    refused(
        r#"<joint axis="0 x 1"/>"#,
        "",
        "4:14",
        &["`x` is not a finite number"],
    );
    refused(
        r#"<joint limited="true"/>"#,
        "",
        "4:1",
        &["limited=\"true\" but has no `range`"],
    );
    refused(
        r#"<joint limited="yes" range="0 1"/>"#,
        "",
        "4:17",
        &["limited=\"yes\"", "`true`, `false` or `auto`"],
    );
    refused(
        r#"<joint range="2 1"/>"#,
        "",
        "4:15",
        &["the lower limit", "swap them"],
    );
    let errors = derive_errors("<mujoco><worldbody><joint/></worldbody></mujoco>", &[], "");
    assert_error(&errors, "robot.xml", "1:20", &["directly in <worldbody>"]);
    let errors = derive_errors(&model(r#"<joint name="j"/><joint name="j"/>"#, ""), &[], "");
    assert_error(
        &errors,
        "robot.xml",
        "4:18",
        &["joint `j` is defined twice"],
    );
    let errors = derive_errors(&model(r#"<joint name="mass"/>"#, ""), &[], "mass: f64");
    assert_error(
        &errors,
        "robot.xml",
        "4:1",
        &["has the name of a struct field"],
    );
}

#[test]
fn orientations_and_compiler() {
    refused(
        &format!(r#"<body name="c" quat="1 0 0 0" euler="0 0 1">{JOINT}</body>"#),
        "",
        "4:38",
        &["orientation twice"],
    );
    refused(
        &format!(r#"<body name="c" quat="0 0 0 0">{JOINT}</body>"#),
        "",
        "4:22",
        &["a zero vector gives no orientation"],
    );
    refused(
        &format!(r#"<body name="c" xyaxes="1 0 0 2 0 0">{JOINT}</body>"#),
        "",
        "4:24",
        &["y axis is parallel"],
    );
    refused(
        JOINT,
        r#"<compiler angle="grad"/>"#,
        "7:18",
        &["`degree` or `radian`"],
    );
    let errors = derive_errors(
        &format!(
            "<mujoco><compiler eulerseq=\"xyw\"/>{}</mujoco>",
            "<worldbody/>"
        ),
        &[],
        "",
    );
    assert_error(
        &errors,
        "robot.xml",
        "1:29",
        &["<compiler eulerseq=\"xyw\">"],
    );
    refused(
        JOINT,
        r#"<compiler coordinate="global"/>"#,
        "7:23",
        &["MuJoCo 3 removed global coordinates"],
    );
    refused(
        JOINT,
        r#"<option gravity="0 -9.81"/>"#,
        "7:18",
        &["expected 3 numbers"],
    );
}

#[test]
fn masses() {
    refused(
        r#"<joint/><geom type="mesh" mesh="m"/>"#,
        "",
        "4:21",
        &["body `b` has no <inertial>", "`mesh` geom", "add <inertial"],
    );
    refused(
        r#"<joint/><geom type="plane" size="1 1 1"/>"#,
        "",
        "4:21",
        &["`plane` geom"],
    );
    refused(
        r#"<joint/><geom type="capsule" size="0.1"/>"#,
        "",
        "4:36",
        &["needs 2 `size` numbers", "found 1"],
    );
    refused(
        r#"<joint/><geom size="0.1" mass="-1"/>"#,
        "",
        "4:9",
        &["mass is negative"],
    );
    refused(
        r#"<joint/><geom fromto="0 0 0 0 0 1" size="0.1"/>"#,
        "",
        "4:23",
        &["a sphere geom cannot be placed by `fromto`"],
    );
    refused(
        r#"<joint/><inertial mass="1"/>"#,
        "",
        "4:9",
        &["missing the required attribute `pos`"],
    );
    refused(
        r#"<joint/><inertial pos="0 0 0" mass="-2"/>"#,
        "",
        "4:37",
        &["the mass is negative"],
    );
    // A mesh in a body with an <inertial> is fine: its volume is not needed.
    let ok = derive_errors(
        &model(
            r#"<joint/><inertial pos="0 0 0" mass="1"/><geom type="mesh" mesh="m"/>"#,
            "",
        ),
        &[],
        "",
    );
    assert!(ok.is_empty(), "{ok:#?}");
}

#[test]
fn sites_placed_by_fromto() {
    let site = r#"<site fromto="0 0 0 0 0 1"/>"#;
    refused(
        &format!("{JOINT}{site}"),
        "",
        "4:50",
        &["a `sphere` site cannot be placed by `fromto`"],
    );
    let site = r#"<site type="capsule" size="0.1" fromto="1 0 0 1 0 0"/>"#;
    refused(&format!("{JOINT}{site}"), "", "4:76", &["zero length"]);
}

#[test]
fn structure() {
    refused(
        &format!(r#"<body name="b">{JOINT}</body>"#),
        "",
        "4:1",
        &["body `b` is defined twice"],
    );
    refused(
        &format!(r#"<frame pos="0 0 1"><body name="c">{JOINT}</body></frame>"#),
        "",
        "4:1",
        &["<frame> is not supported"],
    );
    refused(
        &format!(r#"{JOINT}<site name="b"/>"#),
        "",
        "4:36",
        &["site `b` has the name of a body"],
    );
    refused(
        r#"<geom size="0.1"/>"#,
        "",
        "1:1",
        &["the robot has no moving joint"],
    );
    refused(
        &format!(r#"<body name="c" childclass="nope">{JOINT}</body>"#),
        "",
        "4:28",
        &["there is no default class `nope`"],
    );
    refused(
        JOINT,
        r#"<default><default><joint/></default></default>"#,
        "7:10",
        &["nested <default> needs a `class`"],
    );
    refused(
        JOINT,
        r#"<default><default class="a"/><default class="a"/></default>"#,
        "7:46",
        &["default class `a` is defined twice"],
    );
    let errors = derive_errors("<robot name=\"r\"/>", &[], "");
    assert_error(
        &errors,
        "robot.xml",
        "1:1",
        &["the root element is <robot>", "urdf = "],
    );
    let errors = derive_errors("<mujoco>\n<worldbody>\n<body>\n</mujoco>", &[], "");
    assert_error(&errors, "robot.xml", "4:1", &["invalid XML"]);
    let errors = derive_errors("<mujoco/>", &[], "");
    assert_error(&errors, "robot.xml", "1:1", &["has no <worldbody>"]);
}

#[test]
fn includes() {
    let main = model(JOINT, r#"<include file="sub/a.xml"/>"#);
    let errors = derive_errors(
        &main,
        &[(
            "sub/a.xml",
            "<mujoco>\n<include file=\"b.xml\"/>\n</mujoco>",
        )],
        "",
    );
    // The nested include's own position, in the including file.
    assert_error(
        &errors,
        "sub/a.xml",
        "2:1",
        &["<include file=\"b.xml\">: cannot read"],
    );
    // A cycle: a.xml includes itself.
    let errors = derive_errors(
        &main,
        &[(
            "sub/a.xml",
            "<mujoco>\n<include file=\"sub/a.xml\"/>\n</mujoco>",
        )],
        "",
    );
    assert_error(
        &errors,
        "sub/a.xml",
        "2:1",
        &["includes `", "again", "include cycle"],
    );
    // An error inside an included file names that file.
    let errors = derive_errors(
        &main,
        &[(
            "sub/a.xml",
            "<mujoco>\n<option gravity=\"0 0\"/>\n</mujoco>",
        )],
        "",
    );
    assert_error(&errors, "sub/a.xml", "2:18", &["expected 3 numbers"]);
    let errors = derive_errors(&model(JOINT, "<include/>"), &[], "");
    assert_error(
        &errors,
        "robot.xml",
        "7:1",
        &["missing the required attribute `file`"],
    );
}

#[test]
fn equalities() {
    let eq = |body: &str| format!("<equality>\n{body}\n</equality>");
    refused(
        JOINT,
        &eq(r#"<connect body1="b" body2="nope" anchor="0 0 0"/>"#),
        "8:27",
        &["there is no body `nope`"],
    );
    refused(
        JOINT,
        &eq(r#"<connect body1="b"/>"#),
        "8:1",
        &["missing the required attribute `anchor`"],
    );
    refused(
        JOINT,
        &eq(r#"<connect anchor="0 0 0"/>"#),
        "8:1",
        &["names no bodies"],
    );
    refused(
        JOINT,
        &eq(r#"<weld site1="s" site2="t"/>"#),
        "8:14",
        &["there is no site `s`"],
    );
    refused(
        JOINT,
        &eq(r#"<joint joint1="j" polycoef="0 1 0.5 0 0"/>"#),
        "8:29",
        &["only linear joint couplings"],
    );
    refused(
        JOINT,
        &eq(r#"<joint joint1="k"/>"#),
        "8:16",
        &["there is no hinge or slide joint `k`", "did you mean `j`?"],
    );
    refused(
        JOINT,
        &eq(r#"<joint joint1="j" joint2="j"/>"#),
        "8:16",
        &["coupled to itself"],
    );
    refused(
        JOINT,
        &eq(r#"<tendon tendon1="t"/>"#),
        "8:1",
        &["<tendon> equality constraints are not supported"],
    );
    refused(
        JOINT,
        &eq(r#"<joint name="e" joint1="j"/><joint name="e" joint1="j"/>"#),
        "8:29",
        &["two equality constraints are named `e`"],
    );
    // An inactive constraint is read past.
    let ok = derive_errors(
        &model(JOINT, &eq(r#"<tendon tendon1="t" active="false"/>"#)),
        &[],
        "",
    );
    assert!(ok.is_empty(), "{ok:#?}");
}

#[test]
fn items_that_describe_the_robot_twice() {
    let errors = derive_errors(&model(JOINT, ""), &[], "");
    assert!(errors.is_empty(), "{errors:#?}");
    let path = super::write_files(&[("robot.xml", &model(JOINT, ""))]);
    let src = format!(
        "#[statics(mjcf = {p:?}, gravity = [0.0, 0.0, -1.0])] #[statics(mjcf = {p:?})] struct R {{}}",
        p = path.display().to_string()
    );
    let input: syn::DeriveInput = syn::parse_str(&src).expect("parses");
    let errors = super::super::urdf::messages(crate::expand(&input, None));
    assert!(
        errors.iter().any(|e| e.contains("`mjcf` is given twice")),
        "{errors:#?}"
    );
    assert!(
        errors.iter().any(|e| e.contains("<option gravity")),
        "{errors:#?}"
    );
}

#[test]
fn bodies_nested_too_deep_are_refused_not_a_stack_overflow() {
    let n = 100_000;
    let text = format!(
        "<mujoco><worldbody>{}<joint/>{}</worldbody></mujoco>",
        "<body>".repeat(n),
        "</body>".repeat(n)
    );
    let errors = derive_errors(&text, &[], "");
    assert_error(
        &errors,
        "robot.xml",
        "1:3020",
        &["bodies nest more than 500 deep"],
    );
}
