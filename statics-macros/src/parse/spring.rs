//! The spring items, each adding a term to the potential `V(q)`:
//!
//! ```text
//! spring(NAME, joint = J, stiffness = k, rest = θ0)                 ½ k (θ_J − θ0)²
//! spring(NAME, between = [A, B], stiffness = k, rest_length = L0)   ½ k (|p_A − p_B| − L0)²
//! spring(NAME, between = [A, B], force = F)                         F |p_A − p_B|
//! ```
//!
//! Which settings go together is decided here (a joint spring has no `rest_length`, a
//! constant-force spring no stiffness); names and signs are checked in `check`.

use super::args::{frame_pair, ident_value, known_key, leading_name, unknown_key, Arg, Slot};
use super::expr::{self, RawExpr};
use super::keys;
use crate::ctxt::Ctxt;
use syn::Ident;

/// What a spring acts on and how.
#[derive(Clone, Debug)]
pub enum RawSpringKind {
    /// A torsional (revolute) or linear (prismatic) spring on a joint's value.
    Joint {
        joint: Ident,
        stiffness: RawExpr,
        rest: RawExpr,
    },
    /// A linear spring between the origins of two frames.
    Frames {
        frames: (Ident, Ident),
        stiffness: RawExpr,
        rest_length: RawExpr,
    },
    /// A constant force along the line between two frames (a gas spring).
    Force {
        frames: (Ident, Ident),
        force: RawExpr,
    },
}

/// `spring(NAME, ...)`.
#[derive(Clone, Debug)]
pub struct RawSpring {
    pub name: Ident,
    pub kind: RawSpringKind,
}

/// The settings as written, before their combination is checked.
#[derive(Default)]
struct Settings {
    joint: Slot<Ident>,
    between: Slot<(Ident, Ident)>,
    stiffness: Slot<RawExpr>,
    rest: Slot<RawExpr>,
    rest_length: Slot<RawExpr>,
    force: Slot<RawExpr>,
    /// The key of each setting written, for messages about wrong combinations.
    written: Vec<Ident>,
}

const EXAMPLE: &str = "spring(shoulder, joint = q2, stiffness = k, rest = 0.0)";

pub fn spring(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>) -> Option<RawSpring> {
    let (name, rest) = leading_name(cx, item, args, EXAMPLE)?;
    let mut s = Settings::default();
    for a in rest {
        let Some(a) = known_key(cx, "spring", a, &keys::SPRING) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) => {
                s.written.push(k.clone());
                match k.to_string().as_str() {
                    "joint" => {
                        let id = ident_value(cx, &v, "a joint name: `joint = q2`");
                        s.joint.set(cx, &k, id);
                    }
                    "between" => {
                        let pair = frame_pair(cx, &v, "between");
                        s.between.set(cx, &k, pair);
                    }
                    key => {
                        let e = expr::parse(cx, &v);
                        let slot = match key {
                            "stiffness" => &mut s.stiffness,
                            "rest" => &mut s.rest,
                            "rest_length" => &mut s.rest_length,
                            _ => &mut s.force,
                        };
                        slot.set(cx, &k, e);
                    }
                }
            }
            Arg::Flag(k) => unknown_key(cx, "spring", &k, &keys::SPRING),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; write `{EXAMPLE}`"))
            }
        }
    }
    combine(cx, name, s)
}

/// The kind of spring the settings describe, or the error that says which setting is wrong.
fn combine(cx: &mut Ctxt, name: Ident, s: Settings) -> Option<RawSpring> {
    let misplaced = |cx: &mut Ctxt, key: &str, why: &str| {
        for k in s.written.iter().filter(|k| *k == key) {
            cx.error(k.span(), format!("spring `{name}`: {why}"));
        }
    };
    match (s.joint.given(), s.between.given()) {
        (true, true) => {
            misplaced(cx, "between", "a spring acts either on a joint (`joint = ...`) or between two frames (`between = [a, b]`), not both");
            return None;
        }
        (false, false) => {
            cx.error(
                name.span(),
                format!("spring `{name}` needs what it acts on: `joint = q2` (a joint spring) or `between = [a, b]` (a spring between two frames)"),
            );
            return None;
        }
        _ => {}
    }
    if s.joint.given() {
        misplaced(cx, "rest_length", "a joint spring is relaxed at a joint value: write `rest = θ0` (radians or metres), not `rest_length`");
        misplaced(cx, "force", "a constant force acts between two frames (`between = [a, b], force = F`); a joint spring takes `stiffness` and `rest`");
        let stiffness = required(cx, &name, s.stiffness, "stiffness = k`");
        // A `rest_length` written instead of `rest` is reported above, once.
        let rest = if s.rest_length.given() {
            s.rest.get()
        } else {
            required(
                cx,
                &name,
                s.rest,
                "rest = θ0` (the joint value where it is relaxed)",
            )
        };
        return Some(RawSpring {
            kind: RawSpringKind::Joint {
                joint: s.joint.get()?,
                stiffness: stiffness?,
                rest: rest?,
            },
            name,
        });
    }
    misplaced(cx, "rest", "a spring between frames is relaxed at a length: write `rest_length = L0` (0.0 for a zero-length spring)");
    let frames = s.between.get();
    if s.force.given() {
        misplaced(cx, "stiffness", "a constant-force spring has no stiffness: give `force = F` or `stiffness = k, rest_length = L0`, not both");
        misplaced(
            cx,
            "rest_length",
            "a constant-force spring has no rest length: its force is the same at every length",
        );
        return Some(RawSpring {
            kind: RawSpringKind::Force {
                frames: frames?,
                force: s.force.get()?,
            },
            name,
        });
    }
    if !s.stiffness.given() {
        cx.error(
            name.span(),
            format!("spring `{name}` needs `stiffness = k` (with `rest_length = L0`) or a constant `force = F`"),
        );
        return None;
    }
    let stiffness = s.stiffness.get();
    let rest_length = required(
        cx,
        &name,
        s.rest_length,
        "rest_length = L0` (0.0 for a zero-length spring)",
    );
    Some(RawSpring {
        kind: RawSpringKind::Frames {
            frames: frames?,
            stiffness: stiffness?,
            rest_length: rest_length?,
        },
        name,
    })
}

/// The value of a setting the spring cannot do without; missing is an error at the name
/// (`how` is the setting as code, closed by a backtick, and any remark after it).
fn required(cx: &mut Ctxt, name: &Ident, slot: Slot<RawExpr>, how: &str) -> Option<RawExpr> {
    if !slot.given() {
        cx.error(name.span(), format!("spring `{name}` needs `{how}"));
    }
    slot.get()
}
