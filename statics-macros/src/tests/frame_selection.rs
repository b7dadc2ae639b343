//! `frames = [...]`: what the item saves on a long chain (the frame functions are a third of
//! the code there; the gravity stiffness and the regressors most of the rest), and its
//! mistakes.

use super::expand_pretty;

/// A dense chain of `n` revolute joints (axes alternating z, y, x) with a tip frame, with
/// `extra` items.
fn chain(n: usize, extra: &str) -> String {
    let mut items = vec!["link(l0)".to_string()];
    for i in 1..=n {
        items.push(format!("link(l{i}, mass = 1.0, com = [0.1, 0.0, 0.0])"));
        let axis = ["z", "y", "x"][i % 3];
        items.push(format!(
            "joint(q{i}, revolute, parent = l{}, child = l{i}, axis = {axis}, xyz = [0.2, 0.0, 0.0])",
            i - 1
        ));
    }
    items.push(format!("frame(tip, link = l{n}, xyz = [0.2, 0.0, 0.0])"));
    format!("#[statics({}{extra})] struct Chain;", items.join(", "))
}

#[test]
fn listing_one_frame_shrinks_a_long_chain() {
    let n = 24;
    let all = expand_pretty(&chain(n, "")).lines().count();
    let one = expand_pretty(&chain(n, ", frames = [tip]")).lines().count();
    println!("{n}-joint chain: {all} lines with every frame, {one} with frames = [tip]");
    // 24 joints: 27 643 lines with every frame, 18 532 with one.
    assert!(
        one * 4 < all * 3,
        "{one} lines with one frame against {all} with all"
    );
}

#[test]
fn mistakes() {
    let errors = |extra: &str| {
        let input: syn::DeriveInput = syn::parse_str(&chain(3, extra)).expect("parses");
        crate::expand(&input, None).to_string()
    };
    let e = errors(", frames = [tpi]");
    assert!(
        e.contains("unknown frame `tpi`") && e.contains("did you mean `tip`"),
        "{e}"
    );
    let e = errors(", frames = [tip, tip]");
    assert!(e.contains("`tip` is listed twice in `frames`"), "{e}");
    let e = errors(", frames = []");
    assert!(
        e.contains("`frames = []` leaves no frame with functions"),
        "{e}"
    );
    let e = errors(", frames = tip");
    assert!(
        e.contains("expected a list of frame names in brackets"),
        "{e}"
    );
}
