//! URDF input: every malformed-file error message (with its `file:line:col`), the safety
//! limits (DTD, size cap, special files), and what a valid file turns into.

mod figures;
mod limits;
pub mod xml_fuzz;

use crate::model::Model;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A fixture of the workspace's `tests/robots/`.
pub fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("tests")
        .join("robots")
        .join(name)
}

/// Writes `bytes` to a fresh temporary file and returns its path.
pub fn temp_file(bytes: &[u8]) -> PathBuf {
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!("statics-urdf-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(format!("robot{}.urdf", N.fetch_add(1, Ordering::Relaxed)));
    std::fs::write(&path, bytes).expect("temp file");
    path
}

/// A derive input reading `path`, with extra attribute lines and struct fields.
fn input(path: &std::path::Path, extra: &str, fields: &str) -> syn::DeriveInput {
    let src = format!(
        "#[statics(urdf = {:?})] {extra} struct Robot {{ {fields} }}",
        path.display().to_string()
    );
    syn::parse_str(&src).expect("test input parses")
}

/// The `compile_error!` messages of an expansion (empty when it succeeded).
pub fn messages(tokens: proc_macro2::TokenStream) -> Vec<String> {
    let file: syn::File = syn::parse2(tokens).expect("expansion parses");
    file.items
        .iter()
        .filter_map(|item| match item {
            syn::Item::Macro(m) if m.mac.path.segments.last()?.ident == "compile_error" => {
                m.mac.parse_body::<syn::LitStr>().ok().map(|s| s.value())
            }
            _ => None,
        })
        .collect()
}

/// The error messages for URDF text given as a file.
fn errors_for(urdf: &str) -> Vec<String> {
    errors_with(urdf, "", "")
}

fn errors_with(urdf: &str, extra: &str, fields: &str) -> Vec<String> {
    let path = temp_file(urdf.as_bytes());
    let errors = messages(crate::expand(&input(&path, extra, fields), None));
    for e in &errors {
        assert!(!e.contains("panicked"), "{e}");
    }
    errors
}

/// Asserts one error containing every fragment, and that it starts with `file:line:col`.
#[track_caller]
fn assert_error(errors: &[String], line_col: &str, fragments: &[&str]) {
    let found = errors
        .iter()
        .find(|e| fragments.iter().all(|f| e.contains(f)));
    let Some(e) = found else {
        panic!("no error containing {fragments:?} in {errors:#?}");
    };
    let position = e.split(": ").next().unwrap_or("");
    assert!(
        position.ends_with(&format!(".urdf:{line_col}")),
        "expected position `:{line_col}` in `{e}`"
    );
}

/// The model of a derive input, as `expand` builds it.
pub fn model_of(input: &syn::DeriveInput, base: Option<&std::path::Path>) -> Model {
    let mut cx = crate::ctxt::Ctxt::new();
    let raw = crate::parse::robot(&mut cx, input);
    let source = raw
        .urdf
        .path
        .as_ref()
        .map(|p| crate::urdf::read(&p.value(), base));
    let model = crate::check::check(
        &mut cx,
        &raw,
        source.as_ref(),
        proc_macro2::Span::call_site(),
    );
    if let Some(e) = cx.into_compile_errors() {
        panic!("unexpected errors: {e}");
    }
    model.expect("a model")
}

const ARM_HEAD: &str = r#"<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0.1 0 0"/><mass value="1.0"/></inertial></link>
"#;

fn arm(joints: &str) -> String {
    format!("{ARM_HEAD}{joints}</robot>\n")
}

const Q1: &str = r#"  <joint name="q1" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
  </joint>
"#;

#[test]
fn a_minimal_file_expands() {
    assert_eq!(errors_for(&arm(Q1)), Vec::<String>::new());
}

#[test]
fn unclosed_tag() {
    let text = "<robot name=\"r\">\n  <link name=\"base\">\n  <link name=\"a\"/>\n</robot>\n";
    let e = errors_for(text);
    assert_error(
        &e,
        "4:1",
        &["invalid XML", "expected 'link' tag, not 'robot'", "nested"],
    );
    let e = errors_for("<robot name=\"r\">\n  <link name=\"base\"/>\n");
    assert_error(&e, "3:1", &["invalid XML", "close every <tag>"]);
}

#[test]
fn parent_link_does_not_exist() {
    let j = "  <joint name=\"q1\" type=\"revolute\">\n    <parent link=\"bse\"/><child link=\"upper\"/>\n  </joint>\n";
    let e = errors_for(&arm(j));
    assert_error(
        &e,
        "6:5",
        &[
            "joint `q1`: parent link `bse` does not exist",
            "did you mean `base`?",
        ],
    );
    let j = "  <joint name=\"q1\" type=\"revolute\">\n    <parent link=\"base\"/><child link=\"fore\"/>\n  </joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "6:26",
        &["child link `fore` does not exist"],
    );
}

#[test]
fn two_roots() {
    let text = format!("{ARM_HEAD}  <link name=\"loose\"/>\n{Q1}</robot>");
    let e = errors_for(&text);
    assert_error(
        &e,
        "5:3",
        &[
            "two root links, `base` (line 3) and `loose`",
            "connect `loose`",
        ],
    );
}

#[test]
fn cycles() {
    // Every link has a parent: no root at all.
    let j = "  <joint name=\"a\" type=\"fixed\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n  <joint name=\"b\" type=\"fixed\"><parent link=\"upper\"/><child link=\"base\"/></joint>\n";
    let e = errors_for(&arm(j));
    assert_error(&e, "6:3", &["the joints form a cycle", "no root link"]);
    // A cycle beside a proper root.
    let text = r#"<robot name="r">
  <link name="root"/><link name="a"/><link name="b"/>
  <joint name="q" type="revolute"><parent link="root"/><child link="a"/></joint>
  <joint name="x" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="y" type="fixed"><parent link="b"/><child link="a"/></joint>
</robot>"#;
    let e = errors_for(text);
    assert_error(
        &e,
        "5:50",
        &["link `a` is the child of two joints, `q` (line 3) and `y`"],
    );
    let text = r#"<robot name="r">
  <link name="root"/><link name="a"/><link name="b"/><link name="c"/>
  <joint name="q" type="revolute"><parent link="root"/><child link="a"/></joint>
  <joint name="x" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="y" type="fixed"><parent link="c"/><child link="b"/></joint>
</robot>"#;
    let e = errors_for(text);
    assert_error(
        &e,
        "5:3",
        &["joint `y` closes a cycle of links (link `b` is not reached from the root link `root`)"],
    );
}

#[test]
fn non_numeric_attributes() {
    let j = "  <joint name=\"q1\" type=\"revolute\">\n    <origin xyz=\"0 0 abc\"/><parent link=\"base\"/><child link=\"upper\"/>\n  </joint>\n";
    let e = errors_for(&arm(j));
    assert_error(
        &e,
        "6:22",
        &["<origin xyz=\"0 0 abc\">", "`abc` is not a finite number"],
    );
    let j = "  <joint name=\"q1\" type=\"revolute\">\n    <origin rpy=\"0 nan 0\"/><parent link=\"base\"/><child link=\"upper\"/>\n  </joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "6:20",
        &["`nan` is not a finite number"],
    );
    let j = "  <joint name=\"q1\" type=\"revolute\">\n    <origin xyz=\"0 0\"/><parent link=\"base\"/><child link=\"upper\"/>\n  </joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "6:18",
        &["expected three numbers separated by spaces"],
    );
    let text = "<robot name=\"r\">\n  <link name=\"base\"><inertial><mass value=\"${m}\"/></inertial></link>\n</robot>";
    assert_error(
        &errors_for(text),
        "2:44",
        &[
            "this file still contains xacro: the substitution `${m}` in <mass value=",
            "expand it",
        ],
    );
    let text = "<robot name=\"r\">\n  <link name=\"base\"><inertial><mass value=\"-2\"/></inertial></link>\n</robot>";
    assert_error(&errors_for(text), "2:44", &["the mass is negative (-2)"]);
}

#[test]
fn joint_types() {
    let j = "  <joint name=\"q1\" type=\"revolte\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    let e = errors_for(&arm(j));
    assert_error(
        &e,
        "5:26",
        &["unknown joint type `revolte`", "did you mean `revolute`?"],
    );
    let j = "  <joint name=\"q1\" type=\"planar\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    let e = errors_for(&arm(j));
    assert_error(&e, "5:26", &["`planar` joints are not supported yet"]);
}

/// A `floating` joint joins a massless root link (the world) to the base, once.
#[test]
fn floating_joints_at_the_root_only() {
    let free = "  <joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    let q2 = "  <link name=\"fore\"><inertial><mass value=\"1.0\"/></inertial></link>\n  <joint name=\"q2\" type=\"revolute\"><parent link=\"upper\"/><child link=\"fore\"/></joint>\n";
    assert_eq!(
        errors_for(&arm(&format!("{free}{q2}"))),
        Vec::<String>::new()
    );
    // Not at the root: its parent has a parent joint.
    let q0 = "  <link name=\"top\"/>\n  <joint name=\"q0\" type=\"revolute\"><parent link=\"top\"/><child link=\"base\"/></joint>\n";
    let e = errors_for(&arm(&format!("{q0}{free}{q2}")));
    assert_error(
        &e,
        "7:3",
        &[
            "floating joint `free` must be at the root",
            "the child of joint `q0` (line 6)",
        ],
    );
    // Another joint hangs from the world.
    let other = "  <link name=\"side\"/>\n  <joint name=\"bolt\" type=\"fixed\"><parent link=\"base\"/><child link=\"side\"/></joint>\n";
    let e = errors_for(&arm(&format!("{free}{q2}{other}")));
    assert_error(
        &e,
        "9:3",
        &[
            "joint `bolt` hangs from `base`",
            "attach it to the base `upper`",
        ],
    );
    // Two floating joints.
    let second = "  <link name=\"pod\"/>\n  <joint name=\"free2\" type=\"floating\"><parent link=\"fore\"/><child link=\"pod\"/></joint>\n";
    let e = errors_for(&arm(&format!("{free}{q2}{second}")));
    assert_error(
        &e,
        "9:3",
        &[
            "joint `free2` is a second floating joint",
            "(the first is `free`, line 5)",
        ],
    );
}

#[test]
fn missing_required_attributes() {
    let j = "  <joint name=\"q1\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "5:3",
        &["<joint> is missing the required attribute `type`"],
    );
    let j = "  <joint type=\"fixed\"><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "5:3",
        &["<joint> is missing the required attribute `name`"],
    );
    let j = "  <joint name=\"q1\" type=\"fixed\"><parent/><child link=\"upper\"/></joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "5:33",
        &["<parent> is missing the required attribute `link`"],
    );
    let j = "  <joint name=\"q1\" type=\"fixed\"><child link=\"upper\"/></joint>\n";
    assert_error(&errors_for(&arm(j)), "5:3", &["joint `q1` has no <parent>"]);
    let j = "  <joint name=\"q1\" type=\"revolute\"><axis/><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "5:36",
        &["<axis> is missing the required attribute `xyz`"],
    );
    let text =
        "<robot name=\"r\">\n  <link name=\"base\"><inertial><mass/></inertial></link>\n</robot>";
    assert_error(
        &errors_for(text),
        "2:31",
        &["<mass> is missing the required attribute `value`"],
    );
    let text = "<robot name=\"r\">\n  <link name=\"base\"><inertial><origin xyz=\"0 0 0\"/></inertial></link>\n</robot>";
    assert_error(&errors_for(text), "2:21", &["<inertial> has no <mass>"]);
    let text = "<robot name=\"r\">\n  <link/>\n</robot>";
    assert_error(
        &errors_for(text),
        "2:3",
        &["<link> is missing the required attribute `name`"],
    );
}

#[test]
fn other_structural_errors() {
    let text = format!("{ARM_HEAD}  <link name=\"upper\"/>\n{Q1}</robot>");
    assert_error(
        &errors_for(&text),
        "5:3",
        &["link `upper` is defined twice (first at line 4, column 3)"],
    );
    let text = format!("{ARM_HEAD}{Q1}{}</robot>", Q1.replace("upper", "base"));
    let e = errors_for(&text);
    assert_error(&e, "8:3", &["joint `q1` is defined twice"]);
    let j = "  <joint name=\"q1\" type=\"revolute\"><axis xyz=\"0 0 0\"/><parent link=\"base\"/><child link=\"upper\"/></joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "5:47",
        &["joint `q1` has a zero axis"],
    );
    let j = "  <joint name=\"q1\" type=\"revolute\"><parent link=\"upper\"/><child link=\"upper\"/></joint>\n";
    assert_error(
        &errors_for(&arm(j)),
        "5:58",
        &["joint `q1` connects link `upper` to itself"],
    );
    let text = "<rob name=\"r\"><link name=\"base\"/></rob>";
    assert_error(&errors_for(text), "1:1", &["the root element is <rob>"]);
    let text = "<robot name=\"r\"></robot>";
    assert_error(&errors_for(text), "1:1", &["has no <link>"]);
    // Joint names need not be Rust identifiers: JOINT_NAMES keeps them, locals are sanitised.
    for name in ["joint-1", "type", "1st"] {
        let j = Q1.replace("\"q1\"", &format!("\"{name}\""));
        let path = temp_file(arm(&j).as_bytes());
        let tokens = crate::expand(&input(&path, "", ""), None);
        assert!(
            messages(tokens.clone()).is_empty(),
            "{name}: {:?}",
            messages(tokens.clone())
        );
        let code = tokens.to_string();
        assert!(
            code.contains(&format!("\"{name}\"")),
            "{name} is listed in JOINT_NAMES"
        );
        assert!(
            syn::parse2::<syn::File>(tokens).is_ok(),
            "{name}: the code parses"
        );
    }
    let e = errors_with(&arm(Q1), "", "q1: f64");
    assert_error(&e, "5:3", &["joint `q1` has the name of a struct field"]);
    // Only fixed joints: nothing moves.
    let e = errors_for(&arm(&Q1.replace("revolute", "fixed")));
    assert!(e.iter().any(|e| e.contains("no moving joint")), "{e:?}");
}

#[test]
fn mimic_errors() {
    let head = format!("{ARM_HEAD}  <link name=\"fore\"/>\n{Q1}");
    let mimic = |attrs: &str, kind: &str| {
        format!("{head}  <joint name=\"q2\" type=\"{kind}\"><parent link=\"upper\"/><child link=\"fore\"/><mimic {attrs}/></joint>\n</robot>")
    };
    let e = errors_for(&mimic("joint=\"q3\"", "revolute"));
    assert_error(
        &e,
        "9:78",
        &[
            "joint `q2` mimics `q3`, which is not a joint of the file",
            "did you mean `q1`?",
        ],
    );
    let e = errors_for(&mimic("joint=\"q2\"", "revolute"));
    assert_error(&e, "9:78", &["form a cycle"]);
    // On a fixed joint, <mimic> is ignored (as urdfdom and Pinocchio do): q2 stays fixed.
    let path = temp_file(mimic("joint=\"q1\"", "fixed").as_bytes());
    let model = model_of(&input(&path, "", ""), None);
    assert_eq!(model.coords, ["q1"]);
    assert!(model
        .joints
        .iter()
        .any(|j| j.name == "q2" && j.motion.is_none()));
    let e = errors_for(&mimic("joint=\"q1\" multiplier=\"two\"", "revolute"));
    assert_error(&e, "9:108", &["`two` is not a finite number"]);
    let e = errors_for(&mimic("multiplier=\"2\"", "revolute"));
    assert_error(
        &e,
        "9:78",
        &["<mimic> is missing the required attribute `joint`"],
    );
}

/// xacro's output keeps the namespace declaration and mentions xacro in comments: plain URDF.
#[test]
fn xacro_namespace_and_comments_are_plain_urdf() {
    let text = arm(Q1)
        .replace(
            "<robot name=\"arm\">",
            "<!-- generated by xacro from arm.urdf.xacro: ${prefix} $(find arm) -->\n<robot name=\"arm\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">",
        )
        .replace(
            "  <link name=\"base\"/>",
            "  <link name=\"base\"/>\n  <!-- <xacro:property name=\"l\" value=\"${2 * a}\"/> -->",
        );
    assert_eq!(errors_for(&text), Vec::<String>::new());
}

/// What xacro still has to expand is refused, at its element or value.
#[test]
fn xacro_leftovers_are_refused_where_they_are() {
    let ns = "<robot name=\"arm\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">";
    let with = |line: &str| {
        arm(Q1).replace("<robot name=\"arm\">", ns).replace(
            "  <link name=\"base\"/>\n",
            &format!("  <link name=\"base\"/>\n{line}\n"),
        )
    };
    let e = errors_for(&with("  <xacro:property name=\"l\" value=\"0.3\"/>"));
    assert_error(
        &e,
        "4:3",
        &[
            "this file still contains xacro: the element <xacro:property>",
            "xacro robot.urdf.xacro > robot.urdf",
        ],
    );
    let e = errors_for(&with("  <link name=\"tool\" xacro:if=\"1\"/>"));
    assert_error(&e, "4:21", &["the attribute `xacro:if` of <link>"]);
    let e = errors_for(&with(
        "  <link name=\"tool\"><visual><geometry><mesh filename=\"$(find arm)/m.stl\"/></geometry></visual></link>",
    ));
    assert_error(
        &e,
        "4:55",
        &["the substitution `$(find arm)/m.stl` in <mesh filename="],
    );
}

/// What real files carry besides links and joints is read past, and numbers are read as
/// written: the model of a file with every such element equals the model of the plain file.
#[test]
fn elements_of_real_files_are_ignored_and_numbers_read_as_written() {
    let plain = r#"<robot name="arm">
  <link name="world"/>
  <link name="base"/>
  <link name="upper"><inertial><origin xyz="0.1 0 0.25"/><mass value="1.5"/></inertial></link>
  <link name="fore"><inertial><origin xyz="0.2 0 0"/><mass value="0"/></inertial></link>
  <joint name="fix" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0 0 0.5"/></joint>
  <joint name="q1" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="87" velocity="2.175"/></joint>
  <joint name="q2" type="prismatic"><parent link="upper"/><child link="fore"/><origin xyz="0.3 0 0"/><axis xyz="0.6 0 0.8"/></joint>
</robot>
"#;
    let odd = r#"<?xml version="1.0" encoding="utf-8"?>
<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <material name="grey"><color rgba="0.5 0.5 0.5 1"/></material>
  <link name="world"/>
  <link name="base">
    <visual><geometry><mesh filename="package://arm/meshes/base.dae"/></geometry><material name="grey"/></visual>
    <collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision>
  </link>
  <link name="upper">
    <inertial>
      <origin xyz="  1e-1
         +0   2.5E-1 " rpy="0 0 0"/>
      <mass value=" 15e-1 "/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="1 1 1"/></geometry></visual>
  </link>
  <link name="fore"><inertial><origin xyz="0.2 0 0"/><mass value="0.0"/></inertial></link>
  <joint name="fix" type="fixed"><parent link="world"/><child link="base"/><origin xyz="0 0 .5"/></joint>
  <joint name="q1" type="revolute">
    <parent link="base"/><child link="upper"/><axis xyz="0 0 2"/>
    <limit lower="-2.9" upper="2.9" effort="87" velocity="2.175"/>
    <safety_controller k_position="100" k_velocity="40" soft_lower_limit="-2.8" soft_upper_limit="2.8"/>
    <calibration rising="0.0"/>
    <dynamics damping="0.1" friction="0.0"/>
  </joint>
  <joint name="q2" type="prismatic"><parent link="upper"/><child link="fore"/><origin xyz="3e-1 0 0"/><axis xyz="3 0 4"/></joint>
  <transmission name="t1"><type>transmission_interface/SimpleTransmission</type>
    <joint name="q1"><hardwareInterface>EffortJointInterface</hardwareInterface></joint>
    <actuator name="m1"><mechanicalReduction>1</mechanicalReduction></actuator></transmission>
  <gazebo reference="upper"><material>Gazebo/Grey</material></gazebo>
  <gazebo><plugin name="ros_control" filename="libgazebo_ros_control.so"/></gazebo>
</robot>
"#;
    let model = |text: &str| {
        let path = temp_file(text.as_bytes());
        model_of(&input(&path, "", ""), None)
    };
    let (mut odd, mut plain) = (model(odd), model(plain));
    // What was read past is reported (`MODEL_REPORT`), by element and count.
    let ignored: Vec<(&str, usize)> = odd
        .report
        .ignored
        .iter()
        .map(|(w, n)| (w.as_str(), *n))
        .collect();
    assert_eq!(
        ignored,
        [
            ("<calibration> in <joint>", 1),
            ("<collision> in <link>", 1),
            ("<dynamics> in <joint>", 1),
            ("<gazebo> in <robot>", 2),
            ("<inertia> in <inertial>", 1),
            ("<material> in <robot>", 1),
            ("<safety_controller> in <joint>", 1),
            ("<transmission> in <robot>", 1),
            ("<visual> in <link>", 2),
        ]
    );
    assert!(plain.report.ignored.is_empty());
    (odd.report, plain.report) = Default::default();
    assert_eq!(format!("{odd:?}"), format!("{plain:?}"));
}

/// `MODEL_REPORT` of a file: coordinates with types, axes and limits, fixed joints, merged
/// masses, mimic joints (substituted, or coupled under `urdf_mimic = constraint`).
#[test]
fn model_report_says_what_was_read() {
    let text = r#"<robot name="gripper">
  <link name="base"><inertial><origin xyz="0 0 0"/><mass value="1"/></inertial></link>
  <link name="palm"><inertial><origin xyz="0 0 0.1"/><mass value="0.5"/></inertial></link>
  <link name="left"/><link name="right"/>
  <joint name="mount" type="fixed"><parent link="base"/><child link="palm"/></joint>
  <joint name="grip" type="prismatic"><parent link="palm"/><child link="left"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.1"/></joint>
  <joint name="mirror" type="prismatic"><parent link="palm"/><child link="right"/><axis xyz="0 -1 0"/>
    <mimic joint="grip" multiplier="1" offset="0"/></joint>
  <transmission name="t"/>
</robot>
"#;
    let path = temp_file(text.as_bytes());
    let report = |extra: &str| {
        let input = input(&path, extra, "");
        match crate::generate(&input, None) {
            Ok(e) => e.generated.tokens.to_string(),
            Err(e) => panic!("{e}"),
        }
    };
    let substituted = report("");
    for line in [
        "1 coordinates, 4 frames, 0 constraint rows",
        "0 grip  prismatic  axis [0, 1, 0]           limits [0, 0.04], effort 20, velocity 0.1",
        "fixed joints (1): mount",
        "base carries 1.5 kg, its own and that of palm",
        "mirror = 1 · grip + 0: substituted (no coordinate)",
        "1 × <transmission> in <robot>",
    ] {
        assert!(substituted.contains(line), "`{line}` in {substituted}");
    }
    let coupled = report("#[statics(urdf_mimic = constraint)]");
    for line in [
        "1 mirror  prismatic  axis [0, -1, 0]",
        "mirror = 1 · grip + 0: a coordinate of its own, tied by the row `mirror_mimic`",
        "mirror_mimic (bilateral)",
    ] {
        assert!(coupled.contains(line), "`{line}` in {coupled}");
    }
}

/// Every real file of `tests/robots/corpus/` derives without an error. With
/// `STATICS_FIGURES=1` the derive's run time on each is printed (median of 5; in release:
/// `STATICS_FIGURES=1 cargo test -p statics-macros --release --lib corpus_files_derive -- --nocapture`).
#[test]
fn corpus_files_derive() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/robots/corpus");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("the corpus")
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "urdf"))
        .collect();
    files.sort();
    assert!(files.len() >= 13, "the corpus has {} files", files.len());
    let repeats = if crate::tests::env("STATICS_FIGURES", 0) != 0 {
        5
    } else {
        1
    };
    for path in files {
        let mut times: Vec<std::time::Duration> = (0..repeats)
            .map(|_| {
                let t = std::time::Instant::now();
                let tokens = crate::expand(&input(&path, "", ""), None);
                let elapsed = t.elapsed();
                let errors = messages(tokens);
                assert!(errors.is_empty(), "{}: {errors:?}", path.display());
                elapsed
            })
            .collect();
        times.sort();
        if repeats > 1 {
            let name = path.file_name().unwrap_or_default().to_string_lossy();
            println!("{name}: {:.1?}", times[repeats / 2]);
        }
    }
}

/// `<limit>`: as written; a continuous joint's range and absent effort or velocity unbounded,
/// an absent `lower`/`upper` inside `<limit>` 0 (urdfdom); no `<limit>`: unbounded.
#[test]
fn joint_limits_are_read() {
    use crate::model::Limits;
    let text = arm(r#"  <link name="fore"/><link name="tip"/>
  <joint name="q1" type="revolute"><parent link="base"/><child link="upper"/>
    <limit lower="-1.5" upper="2.5e0" effort="87" velocity="2.175"/></joint>
  <joint name="q2" type="continuous"><parent link="upper"/><child link="fore"/>
    <limit effort="12" velocity="3" lower="-1" upper="1"/></joint>
  <joint name="q3" type="prismatic"><parent link="fore"/><child link="tip"/><limit upper="0.04"/></joint>
"#);
    let path = temp_file(text.as_bytes());
    let model = model_of(&input(&path, "", ""), None);
    let inf = f64::INFINITY;
    assert_eq!(
        model.limits,
        [
            Limits {
                lower: -1.5,
                upper: 2.5,
                effort: 87.0,
                velocity: 2.175
            },
            Limits {
                lower: -inf,
                upper: inf,
                effort: 12.0,
                velocity: 3.0
            },
            Limits {
                lower: 0.0,
                upper: 0.04,
                effort: inf,
                velocity: inf
            },
        ]
    );
    assert_eq!(
        model_of(&input(&temp_file(arm(Q1).as_bytes()), "", ""), None).limits,
        [Limits::UNBOUNDED]
    );
    let bad = |limit: &str| {
        errors_for(&arm(&Q1.replace(
            "<axis xyz=\"0 0 1\"/>",
            &format!("<axis xyz=\"0 0 1\"/>{limit}"),
        )))
    };
    let e = bad("<limit lower=\"1\" upper=\"-1\"/>");
    assert_error(
        &e,
        "6:66",
        &["joint `q1`: the lower limit 1 is above the upper limit -1"],
    );
    let e = bad("<limit effort=\"-5\"/>");
    assert_error(
        &e,
        "6:66",
        &["joint `q1`: the effort limit is negative (-5)"],
    );
    let e = bad("<limit lower=\"x\"/>");
    assert_error(&e, "6:80", &["`x` is not a finite number"]);
}
