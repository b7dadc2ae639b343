//! Springs from `spring(...)`: names resolved against the checked tree and frames, and each
//! spring's energy written as a model expression (one term of `V`).
//!
//! ```text
//! joint spring        ½ k (θ − θ0)²            θ = a·q_i + b, the joint's own value
//! between frames      ½ k (|d| − L0)²          d = p_A − p_B;  ½ k d·d when L0 is the literal 0
//! constant force      F |d|                    F > 0 pulls A and B together
//! ```

use super::algebra::{add, b, dot, mul, norm, point, sub};
use super::resolve::{declare, expr, frame_ref, Names, Scope};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Expr, Joint, Spring};
use crate::parse::expr::RawExpr;
use crate::parse::spring::{RawSpring, RawSpringKind};
use std::collections::BTreeMap;
use syn::Ident;

/// Every declared spring, each name once.
pub fn resolve(cx: &mut Ctxt, raw: &[RawSpring], joints: &[Joint], names: &Names) -> Vec<Spring> {
    let mut seen = BTreeMap::new();
    let mut springs = Vec::new();
    for s in raw {
        declare(cx, &mut seen, &s.name, "spring");
        let (energy, description) = match &s.kind {
            RawSpringKind::Joint {
                joint,
                stiffness,
                rest,
            } => (
                joint_spring(cx, joints, names, joint, stiffness, rest),
                format!("on joint {joint}, ½ k (θ − θ0)²"),
            ),
            RawSpringKind::Frames {
                frames,
                stiffness,
                rest_length,
            } => (
                frame_spring(cx, names, frames, stiffness, rest_length),
                format!("between {} and {}, ½ k (L − L0)²", frames.0, frames.1),
            ),
            RawSpringKind::Force { frames, force } => (
                force_spring(cx, names, frames, force),
                format!("constant force between {} and {}, F·L", frames.0, frames.1),
            ),
        };
        if let Some(energy) = energy {
            springs.push(Spring {
                name: s.name.to_string(),
                description,
                energy,
            });
        }
    }
    springs
}

/// `½ k (θ − θ0)²` with `θ` the joint's value in terms of its coordinate (a mimic joint's
/// multiplier and offset included).
fn joint_spring(
    cx: &mut Ctxt,
    joints: &[Joint],
    names: &Names,
    joint: &Ident,
    stiffness: &RawExpr,
    rest: &RawExpr,
) -> Option<Expr> {
    let k = stiffness_value(cx, names, stiffness);
    let rest = expr(cx, rest, names, Scope::Parameters);
    let theta = joint_value(cx, joints, names, joint)?;
    let stretch = sub(theta, rest?);
    Some(half(mul(k?, Expr::Powi(b(stretch), 2))))
}

/// The value of joint `joint` in terms of its coordinate: `a·q_i + b` (a mimic joint's
/// multiplier and offset), or `q_i`.
fn joint_value(cx: &mut Ctxt, joints: &[Joint], names: &Names, joint: &Ident) -> Option<Expr> {
    let s = joint.to_string();
    let fixed = || {
        format!("`{s}` is a fixed joint: a spring needs a joint that moves (revolute, continuous or prismatic)")
    };
    let Some(j) = joints.iter().find(|j| j.name == s) else {
        // After an error elsewhere the tree's joints are not built: the coordinates still
        // tell a moving joint from a missing one.
        if let Some(&c) = names.coords.get(&s) {
            return Some(Expr::Coord(c));
        }
        let msg = if names.fixed_joints.contains(&s) {
            fixed()
        } else {
            let known = joints.iter().map(|j| j.name.as_str());
            let known: Vec<&str> = known
                .chain(names.coords.keys().map(String::as_str))
                .collect();
            format!(
                "unknown joint `{s}` for a joint spring{}",
                suggestion(&s, known)
            )
        };
        cx.error(joint.span(), msg);
        return None;
    };
    let Some(m) = &j.motion else {
        cx.error(joint.span(), fixed());
        return None;
    };
    let mut theta = Expr::Coord(m.coord);
    if m.multiplier != 1.0 {
        theta = mul(Expr::Num(m.multiplier), theta);
    }
    if m.offset != 0.0 {
        theta = add(theta, Expr::Num(m.offset));
    }
    Some(theta)
}

/// `½ k (|p_A − p_B| − L0)²`, or `½ k |p_A − p_B|²` for a zero-length spring (no square root,
/// so it is smooth where the frames meet).
fn frame_spring(
    cx: &mut Ctxt,
    names: &Names,
    frames: &(Ident, Ident),
    stiffness: &RawExpr,
    rest_length: &RawExpr,
) -> Option<Expr> {
    let d = separation(cx, names, frames);
    let k = stiffness_value(cx, names, stiffness);
    let l0 = expr(cx, rest_length, names, Scope::Parameters);
    let (d, k, l0) = (d?, k?, l0?);
    match l0.as_constant() {
        Some(v) if v < 0.0 => {
            cx.error_between(
                rest_length.span(),
                rest_length.end_span(),
                format!("a rest length is at least 0 (found {v} m): it is the distance between the frames at which the spring is relaxed"),
            );
            None
        }
        Some(0.0) => Some(half(mul(k, dot(&d, &d)))),
        _ => {
            let stretch = sub(norm(&d), l0);
            Some(half(mul(k, Expr::Powi(b(stretch), 2))))
        }
    }
}

/// `F |p_A − p_B|`.
fn force_spring(
    cx: &mut Ctxt,
    names: &Names,
    frames: &(Ident, Ident),
    force: &RawExpr,
) -> Option<Expr> {
    let d = separation(cx, names, frames);
    let f = expr(cx, force, names, Scope::Parameters);
    Some(mul(f?, norm(&d?)))
}

/// `p_A − p_B`, the two frames distinct.
fn separation(cx: &mut Ctxt, names: &Names, frames: &(Ident, Ident)) -> Option<[Expr; 3]> {
    let fa = frame_ref(cx, &frames.0, names);
    let fb = frame_ref(cx, &frames.1, names);
    let (fa, fb) = (fa?, fb?);
    if fa == fb {
        cx.error(
            frames.1.span(),
            format!("a spring between `{}` and itself has a constant length and stores no energy: name two different frames", frames.0),
        );
        return None;
    }
    let (pa, pb) = (point(fa), point(fb));
    Some([0, 1, 2].map(|k| sub(pa[k].clone(), pb[k].clone())))
}

/// A stiffness: a parameter or a number that is at least 0.
fn stiffness_value(cx: &mut Ctxt, names: &Names, e: &RawExpr) -> Option<Expr> {
    let k = expr(cx, e, names, Scope::Parameters)?;
    match k.as_constant() {
        Some(v) if v < 0.0 => {
            cx.error_between(
                e.span(),
                e.end_span(),
                format!("a stiffness is at least 0 (found {v}): the energy ½ k x² of a spring needs k ≥ 0; write its magnitude"),
            );
            None
        }
        _ => Some(k),
    }
}

fn half(e: Expr) -> Expr {
    mul(Expr::Num(0.5), e)
}
