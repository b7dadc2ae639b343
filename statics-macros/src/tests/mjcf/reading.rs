//! What each accepted oddity of an MJCF file is read as, against hand computations.

use super::{described, read, write_files};
use crate::mjcf::desc::{JointType, MassFrom, Rot};
use crate::mjcf::orient;
use std::f64::consts::PI;

fn close(a: &Rot, b: &Rot) -> bool {
    (0..3).all(|i| (0..3).all(|j| (a[i][j] - b[i][j]).abs() < 1e-14))
}

/// Rodrigues' formula: the rotation by `angle` about the unit `axis`.
fn rodrigues(axis: [f64; 3], angle: f64) -> Rot {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let [x, y, z] = axis.map(|v| v / n);
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    [
        [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
        [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
        [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
    ]
}

const X: [f64; 3] = [1.0, 0.0, 0.0];
const Y: [f64; 3] = [0.0, 1.0, 0.0];
const Z: [f64; 3] = [0.0, 0.0, 1.0];

/// A model whose body `b` has the attributes `attrs` (and a joint, so that it is a robot).
fn body_with(compiler: &str, attrs: &str) -> String {
    format!(
        r#"<mujoco><compiler {compiler}/><worldbody><body name="b" {attrs}><joint axis="0 1 0"/><geom size="0.1"/></body></worldbody></mujoco>"#
    )
}

fn body_rot(compiler: &str, attrs: &str) -> Rot {
    described(&body_with(compiler, attrs)).bodies[1].rot
}

#[test]
fn quaternions_are_normalised_and_w_first() {
    // (2, 0, 0, 2)/√8: a quarter turn about z.
    let r = body_rot("", r#"quat="2 0 0 2""#);
    assert!(close(&r, &rodrigues(Z, PI / 2.0)), "{r:?}");
}

#[test]
fn axisangle_in_degrees_by_default_and_in_radians_on_request() {
    let deg = body_rot("", r#"axisangle="1 2 3 40""#);
    let rad = body_rot(
        r#"angle="radian""#,
        r#"axisangle="1 2 3 0.6981317007977318""#,
    );
    let hand = rodrigues([1.0, 2.0, 3.0], 40f64.to_radians());
    assert!(close(&deg, &hand) && close(&rad, &hand), "{deg:?}\n{rad:?}");
}

#[test]
fn euler_lower_case_axes_move_with_the_frame_upper_case_stay() {
    let (a, b, c) = (0.3f64, -0.5f64, 1.1f64);
    let rx = rodrigues(X, a);
    let ry = rodrigues(Y, b);
    let rz = rodrigues(Z, c);
    let intrinsic = body_rot(r#"angle="radian""#, r#"euler="0.3 -0.5 1.1""#);
    let hand = orient::mat_mul(&orient::mat_mul(&rx, &ry), &rz);
    assert!(close(&intrinsic, &hand), "xyz: Rx·Ry·Rz");
    let extrinsic = body_rot(
        r#"angle="radian" eulerseq="XYZ""#,
        r#"euler="0.3 -0.5 1.1""#,
    );
    let hand = orient::mat_mul(&orient::mat_mul(&rz, &ry), &rx);
    assert!(close(&extrinsic, &hand), "XYZ: Rz·Ry·Rx");
    // zYx: Rz first, then the fixed y pre-multiplies, then the moving x post-multiplies.
    let mixed = body_rot(
        r#"angle="radian" eulerseq="zYx""#,
        r#"euler="0.3 -0.5 1.1""#,
    );
    let (rz, ry, rx) = (rodrigues(Z, a), rodrigues(Y, b), rodrigues(X, c));
    let hand = orient::mat_mul(&orient::mat_mul(&ry, &rz), &rx);
    assert!(close(&mixed, &hand), "zYx: Ry·Rz·Rx");
}

#[test]
fn xyaxes_orthogonalise_y_and_zaxis_is_the_smallest_rotation() {
    let r = body_rot("", r#"xyaxes="0 2 0 -1 1 0""#);
    // x = (0,1,0), y = (-1,0,0) once made orthogonal, z = x × y = (0,0,1).
    let hand = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
    assert!(close(&r, &hand), "{r:?}");
    let down = body_rot("", r#"zaxis="0 0 -3""#);
    assert!(
        close(&down, &rodrigues(X, PI)),
        "a half turn about x: {down:?}"
    );
    let r = body_rot("", r#"zaxis="1 0 1""#);
    assert!(close(&r, &rodrigues(Y, PI / 4.0)), "{r:?}");
}

#[test]
fn rpy_rebuilds_the_rotation_also_at_gimbal_lock() {
    for r in [
        rodrigues(Y, PI / 2.0),
        rodrigues(Y, -PI / 2.0),
        orient::mat_mul(&rodrigues(Y, PI / 2.0), &rodrigues(X, 0.7)),
        rodrigues([0.3, -0.2, 0.9], 2.5),
    ] {
        let [a, b, c] = orient::rpy(&r);
        let back = orient::mat_mul(
            &orient::mat_mul(&rodrigues(Z, c), &rodrigues(Y, b)),
            &rodrigues(X, a),
        );
        assert!(close(&r, &back), "{r:?} vs {back:?}");
    }
}

#[test]
fn hinge_angles_follow_the_angle_unit_and_slides_do_not() {
    let joints = r#"<joint name="h" range="-90 45" ref="30"/><joint name="s" type="slide" range="-0.5 0.5" ref="0.2"/>"#;
    for (compiler, scale) in [("", PI / 180.0), (r#"angle="radian""#, 1.0)] {
        let text = format!(
            r#"<mujoco><compiler {compiler}/><worldbody><body name="b">{joints}<geom size="0.1"/></body></worldbody></mujoco>"#
        );
        let d = described(&text);
        let (h, s) = (&d.joints[0], &d.joints[1]);
        let (lo, hi, _) = h.range.expect("limited by its range (autolimits)");
        assert_eq!(
            (lo, hi, h.reference),
            (-90.0 * scale, 45.0 * scale, 30.0 * scale)
        );
        let (lo, hi, _) = s.range.expect("limited");
        assert_eq!((lo, hi, s.reference), (-0.5, 0.5, 0.2));
    }
}

#[test]
fn limited_false_drops_the_range_and_limited_true_keeps_it() {
    let text = r#"<mujoco><compiler autolimits="false"/><default><joint limited="true"/></default><worldbody><body name="b">
        <joint name="a" range="-1 1"/><joint name="b" range="-1 1" limited="false"/><geom size="0.1"/></body></worldbody></mujoco>"#;
    let d = described(text);
    assert!(d.joints[0].range.is_some() && d.joints[1].range.is_none());
}

#[test]
fn defaults_nest_and_the_nearest_class_wins() {
    let text = r#"<mujoco>
  <default>
    <joint axis="1 0 0" range="-1 1"/>
    <default class="arm">
      <joint type="slide"/>
      <default class="fine"><joint range="-0.1 0.2"/></default>
    </default>
  </default>
  <worldbody>
    <body name="a" childclass="arm">
      <joint name="inherits"/>
      <joint name="own" class="fine" axis="0 0 2"/>
      <geom size="0.1"/>
      <body name="b">
        <joint name="nested"/>
        <geom size="0.1"/>
        <body name="c" childclass="main"><joint name="main"/><geom size="0.1"/></body>
      </body>
    </body>
  </worldbody>
</mujoco>"#;
    let d = described(text);
    let j = |n: &str| d.joints.iter().find(|j| j.name == n).expect("the joint");
    let inherits = j("inherits");
    assert_eq!(inherits.kind, JointType::Slide, "from class arm");
    assert_eq!(inherits.axis, [1.0, 0.0, 0.0], "from main");
    assert_eq!(inherits.range.map(|r| (r.0, r.1)), Some((-1.0, 1.0)));
    let own = j("own");
    assert_eq!(own.axis, [0.0, 0.0, 1.0], "its own, normalised");
    assert_eq!(
        own.range.map(|r| (r.0, r.1)),
        Some((-0.1, 0.2)),
        "from fine"
    );
    assert_eq!(own.kind, JointType::Slide, "fine inherits arm");
    assert_eq!(
        j("nested").kind,
        JointType::Slide,
        "childclass reaches grandchildren"
    );
    assert_eq!(j("main").kind, JointType::Hinge, "a nearer childclass wins");
}

#[test]
fn geom_masses_are_density_times_volume_at_their_centres() {
    let geoms = r#"
      <geom type="sphere" size="0.1" pos="1 0 0"/>
      <geom type="capsule" size="0.1 0.2" density="500"/>
      <geom type="capsule" fromto="0 0 0 0 0.3 0.4" size="0.05"/>
      <geom type="cylinder" size="0.1 0.2" mass="3"/>
      <geom type="ellipsoid" size="0.1 0.2 0.3" pos="0 1 0"/>
      <geom type="box" size="0.1 0.2 0.3" pos="0 0 1"/>
      <geom type="box" fromto="0 0 0 0 0 0.4" size="0.1"/>
      <geom type="sphere" size="1" group="4"/>"#;
    let text = format!(
        r#"<mujoco><compiler inertiagrouprange="0 3"/><worldbody><body name="b"><joint/>{geoms}</body></worldbody></mujoco>"#
    );
    let b = described(&text).bodies[1].clone();
    let sphere = 1000.0 * 4.0 / 3.0 * PI * 0.001;
    let capsule = 500.0 * (4.0 / 3.0 * PI * 0.001 + PI * 0.01 * 0.4);
    let capsule_ft = 1000.0 * (4.0 / 3.0 * PI * 0.05f64.powi(3) + PI * 0.0025 * 0.5);
    let cylinder = 3.0;
    let ellipsoid = 1000.0 * 4.0 / 3.0 * PI * 0.1 * 0.2 * 0.3;
    let box_ = 1000.0 * 8.0 * 0.1 * 0.2 * 0.3;
    let box_ft = 1000.0 * 8.0 * 0.1 * 0.1 * 0.2;
    let parts = [
        (sphere, [1.0, 0.0, 0.0]),
        (capsule, [0.0; 3]),
        (capsule_ft, [0.0, 0.15, 0.2]),
        (cylinder, [0.0; 3]),
        (ellipsoid, [0.0, 1.0, 0.0]),
        (box_, [0.0, 0.0, 1.0]),
        (box_ft, [0.0, 0.0, 0.2]),
    ];
    let total: f64 = parts.iter().map(|p| p.0).sum();
    assert!(
        (b.mass - total).abs() < 1e-12 * total,
        "{} vs {total}",
        b.mass
    );
    for k in 0..3 {
        let c: f64 = parts.iter().map(|p| p.0 * p.1[k]).sum::<f64>() / total;
        assert!((b.com[k] - c).abs() < 1e-12, "com {k}: {} vs {c}", b.com[k]);
    }
    assert_eq!(
        b.mass_from,
        MassFrom::Geoms(7),
        "the group-4 sphere gives no mass"
    );
}

#[test]
fn an_inertial_wins_over_geoms_unless_inertiafromgeom_is_true() {
    let body = r#"<body name="b"><joint/><inertial pos="0.1 0 0" mass="2" diaginertia="1 1 1"/><geom size="0.1"/></body>"#;
    let text = |c: &str| format!("<mujoco><compiler {c}/><worldbody>{body}</worldbody></mujoco>");
    let b = described(&text("")).bodies[1].clone();
    assert_eq!(
        (b.mass, b.com, b.mass_from),
        (2.0, [0.1, 0.0, 0.0], MassFrom::Inertial)
    );
    let b = described(&text(r#"inertiafromgeom="true""#)).bodies[1].clone();
    assert!((b.mass - 1000.0 * 4.0 / 3.0 * PI * 0.001).abs() < 1e-12);
    let b = described(&text(r#"inertiafromgeom="false""#)).bodies[1].clone();
    assert_eq!(b.mass, 2.0);
}

#[test]
fn includes_are_spliced_where_they_stand_and_tracked() {
    let main = r#"<mujoco><include file="parts/defaults.xml"/><worldbody><include file="parts/arm.xml"/></worldbody></mujoco>"#;
    let defaults = r#"<mujoco><default><joint type="slide"/></default></mujoco>"#;
    let arm = r#"<mujoco><body name="arm"><joint name="s"/><geom size="0.1"/></body></mujoco>"#;
    let path = write_files(&[
        ("robot.xml", main),
        ("parts/defaults.xml", defaults),
        ("parts/arm.xml", arm),
    ]);
    let source = crate::mjcf::read(&path.display().to_string(), None);
    let d = source.read.expect("reads");
    assert_eq!(d.bodies[1].name, "arm");
    assert_eq!(
        d.joints[0].kind,
        JointType::Slide,
        "the included default applies"
    );
    assert_eq!(source.resolved.len(), 3, "all three files are tracked");
    let tokens = crate::mjcf::tracking(&source.resolved).to_string();
    assert_eq!(tokens.matches("include_bytes").count(), 3, "{tokens}");
}

#[test]
fn sections_read_past_are_counted() {
    let text = r#"<mujoco><asset><texture name="t" builtin="checker" width="8" height="8"/></asset>
      <worldbody><light/><body name="b"><joint name="j" stiffness="3"/><geom size="0.1"/><camera/></body></worldbody>
      <actuator><motor joint="j"/><motor joint="j"/></actuator><sensor><jointpos joint="j"/></sensor></mujoco>"#;
    let d = described(text);
    assert_eq!(d.ignored.get("<actuator> in <mujoco>"), Some(&1));
    assert_eq!(d.ignored.get("<light> in <worldbody>"), Some(&1));
    assert_eq!(d.ignored.get("<camera> in <body>"), Some(&1));
    assert_eq!(d.joints[0].stiffness, 3.0, "reported as a spring not in V");
}

#[test]
fn a_missing_main_file_names_the_resolved_path() {
    let err = read("", &[]).expect_err("an empty file is not XML");
    assert!(err[0].contains("robot.xml:1:1: invalid XML"), "{err:?}");
    let source = crate::mjcf::read("/nonexistent/dir/robot.xml", None);
    let err = source.read.expect_err("missing");
    assert!(
        err[0].contains("cannot read the MJCF file `/nonexistent/dir/robot.xml`"),
        "{err:?}"
    );
}

#[test]
fn every_worldbody_is_read_and_gravcomp_is_reported() {
    let text = r#"<mujoco>
      <worldbody><body name="a" gravcomp="1"><joint/><geom size="0.1"/></body></worldbody>
      <worldbody><body name="b" pos="1 0 0"><joint/><geom size="0.1"/></body><site name="s"/></worldbody>
    </mujoco>"#;
    let d = described(text);
    let names: Vec<&str> = d.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(
        names,
        ["world", "a", "b"],
        "MuJoCo merges them, in document order"
    );
    assert_eq!((d.sites.len(), d.sites[0].body), (1, 0));
    assert!(
        d.ignored.keys().any(|k| k.contains("gravcomp")),
        "{:?}",
        d.ignored
    );
}
