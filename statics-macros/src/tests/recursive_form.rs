//! `form`: which functions the derive writes as loops over tables. By default it chooses per
//! function from the operations of both forms (`emit::recursive::chosen`), so on a long dense
//! chain the frames near the base keep their straight-line code and the far ones get loops.

use super::expand_pretty;

/// The expansion of one of the benchmark's random chains, with `extra` items.
fn chain(n: usize, extra: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../statics-bench/robots/chain_{n}.urdf"));
    expand_pretty(&format!(
        "#[statics(urdf = {:?}{extra})] struct Chain;",
        path.display().to_string()
    ))
}

/// The text of the generated function `name` (up to the next function).
fn function<'a>(code: &'a str, name: &str) -> &'a str {
    // `fn name<T...>(` or `fn name(`: not `fn name0`.
    let start = [format!("fn {name}<"), format!("fn {name}(")]
        .iter()
        .find_map(|p| code.find(p.as_str()))
        .unwrap_or_else(|| panic!("no function {name}"));
    let rest = &code[start + 3..];
    // The next line that begins (after its indent and attributes) with `fn `.
    let mut end = rest.len();
    let mut at = 0;
    for line in rest.split_inclusive('\n').skip(1) {
        at += line.len();
        if line.trim_start().starts_with("fn ") {
            end = at - line.len();
            break;
        }
    }
    let first = rest.find('\n').map_or(0, |e| e + 1);
    &rest[..(first + end).min(rest.len())]
}

#[test]
fn a_long_chain_gets_loops_where_its_functions_are_large() {
    let code = chain(32, "");
    let loops = |name: &str| function(&code, name).contains("recursive::");
    // 5 370 operations of straight-line g (2 024 as a loop), 4 972 for the last link's
    // Jacobian (above 4 000; 3 058 as a loop, whose columns are written once: the chain's
    // coordinates are in order).
    assert!(loops("gravity_torque"));
    assert!(loops("__frame_jacobian_32"));
    assert!(loops("__frame_pose_32"));
    // The first links' functions are small: straight-line.
    assert!(!loops("__frame_jacobian_1"));
    assert!(!loops("__frame_pose_1"));
    // Everything else stays straight-line.
    assert!(!loops("gravity_stiffness"));
    // OPERATION_COUNTS reports the loops' operations.
    assert!(code.contains("recursive::Tree<32>"));
    // The loops take their sines and cosines from the SIMD kernel on every build, and so does
    // every straight-line function of the robot (one kernel: the same bits in all of them).
    assert!(function(&code, "__frame_jacobian_3").contains("math::kernel::"));
    assert!(function(&code, "gravity_stiffness").contains("math::kernel::"));
    for plain in [
        "math::sin_cos_array(",
        "math::sin_cos(",
        "math::sin(",
        "math::cos(",
    ] {
        assert!(!code.contains(plain), "{plain} in a robot with loops");
    }
}

#[test]
fn a_robot_without_loops_of_two_angles_keeps_the_builds_trigonometry() {
    let code = chain(2, ", form = straight");
    assert!(code.contains("math::sin_cos_array("));
    assert!(!code.contains("math::kernel::"));
    // From 3 angles in one function on, the kernel (`emit::trig::KERNEL_FROM_ANGLES`).
    let code = chain(4, ", form = straight");
    assert!(function(&code, "gravity_torque").contains("math::kernel::sin_cos_array("));
    assert!(!code.contains("math::sin_cos_array("));
}

#[test]
fn form_forces_either_way() {
    let short = chain(8, ", form = recursive");
    assert!(function(&short, "gravity_torque").contains("recursive::gravity_torque"));
    assert!(function(&short, "__frame_jacobian_1").contains("recursive::frame_jacobian"));
    // By default, per function: the 8-joint chain's `g` takes 488 operations as a loop against
    // 1 227 straight (at most 0.6 of them: a loop), its last Jacobian 778 against 1 114 (more
    // than 0.6: straight-line).
    let default = chain(8, "");
    assert!(function(&default, "gravity_torque").contains("recursive::"));
    assert!(!function(&default, "__frame_jacobian_8").contains("recursive::"));
    let straight = chain(32, ", form = straight");
    assert!(!straight.contains("recursive::"));
}

#[test]
fn the_panda_keeps_straight_line_code() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/robots/panda.urdf");
    let code = expand_pretty(&format!(
        "#[statics(urdf = {:?})] struct Panda;",
        path.display().to_string()
    ));
    assert!(!code.contains("recursive::"));
}

#[test]
fn a_chain_in_order_counts_its_columns_written_once() {
    // `OPERATION_COUNTS` of the loops is what `recursive::frame_jacobian` does: a chain whose
    // coordinates are in order, without multipliers, writes each column once (no six sums per
    // joint): 3 250 − 6 · 32 for the 32-joint chain's last link, 826 − 6 · 8 for the 8-joint
    // chain's.
    for (n, expected) in [(32, 3_058), (8, 778)] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../statics-bench/robots/chain_{n}.urdf"));
        let ops = super::operation_counts::counts(&format!(
            "#[statics(urdf = {:?}, form = recursive)] struct Chain;",
            path.display().to_string()
        ));
        let jac = super::operation_counts::get(&ops, &format!("frame_jacobian(link_{n})"));
        assert_eq!(jac.arithmetic(), expected, "chain_{n}");
    }
}
