//! The kinematic tree's items: `link(...)`, `joint(...)`, `frame(...)` and `wrench(...)`.

use super::args::Vec3;
use super::args::{arg_span, ident_value, known_key, leading_name, unknown_key, vec3, Arg, Slot};
use super::expr::{self, RawExpr};
use super::keys;
use crate::ctxt::Ctxt;
use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{Expr, Ident};

/// A joint axis as written.
#[derive(Clone, Debug)]
pub enum AxisSpec {
    /// `x`, `-y`, ...: a unit axis and its sign.
    Named(usize, f64, Span),
    /// `[ax, ay, az]`.
    Vector(Vec3),
}

impl AxisSpec {
    /// Where the axis is written.
    pub fn span(&self) -> Span {
        match self {
            AxisSpec::Named(_, _, s) => *s,
            AxisSpec::Vector(v) => v.span,
        }
    }
}

/// `link(NAME, mass = e, com = [x, y, z])`.
#[derive(Clone, Debug)]
pub struct RawLink {
    pub name: Ident,
    pub mass: Option<RawExpr>,
    pub com: Option<Vec3>,
}

/// `limits = [lower, upper]`.
#[derive(Clone, Debug)]
pub struct RawRange {
    pub lower: RawExpr,
    pub upper: RawExpr,
    /// The brackets.
    pub span: Span,
}

/// `joint(NAME, KIND, parent = A, child = B, axis = .., xyz = [..], rpy = [..],
/// limits = [lo, hi], effort = e, velocity = v)`.
#[derive(Clone, Debug)]
pub struct RawJoint {
    pub name: Ident,
    pub kind: Option<Ident>,
    pub parent: Option<Ident>,
    pub child: Option<Ident>,
    pub axis: Option<AxisSpec>,
    pub xyz: Option<Vec3>,
    pub rpy: Option<Vec3>,
    pub limits: Option<RawRange>,
    pub effort: Option<RawExpr>,
    pub velocity: Option<RawExpr>,
}

/// `frame(NAME, link = L, xyz = [..], rpy = [..])`.
#[derive(Clone, Debug)]
pub struct RawFrame {
    pub name: Ident,
    pub link: Option<Ident>,
    pub xyz: Option<Vec3>,
    pub rpy: Option<Vec3>,
}

/// `wrench(FRAME, ...)`: one wrench site per name.
pub fn wrenches(cx: &mut Ctxt, args: Vec<Arg>) -> Vec<Ident> {
    let mut sites = Vec::new();
    for a in args {
        match a {
            Arg::Flag(f) => sites.push(f),
            other => cx.error(arg_span(&other), "expected a frame name: `wrench(ee)`"),
        }
    }
    sites
}

pub fn link(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>) -> Option<RawLink> {
    let example = "link(upper_arm, mass = m1, com = [l1 / 2.0, 0.0, 0.0])";
    let (name, rest) = leading_name(cx, item, args, example)?;
    let (mut mass, mut com) = (Slot::default(), Slot::default());
    for a in rest {
        let Some(a) = known_key(cx, "link", a, &keys::LINK) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "mass" => {
                let e = expr::parse(cx, &v);
                mass.set(cx, &k, e);
            }
            Arg::KeyValue(k, v) if k == "com" => {
                let e = vec3(cx, &v);
                com.set(cx, &k, e);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "link", &k, &keys::LINK),
            Arg::Positional(e) => {
                cx.error_spanned(&e, "expected `mass = ...` or `com = [x, y, z]`")
            }
        }
    }
    Some(RawLink {
        name,
        mass: mass.get(),
        com: com.get(),
    })
}

pub fn joint(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>) -> Option<RawJoint> {
    let example = "joint(q1, revolute, parent = base, child = upper_arm, axis = z)";
    let (name, rest) = leading_name(cx, item, args, example)?;
    let mut kind = None;
    let (mut parent, mut child, mut axis_slot) =
        (Slot::default(), Slot::default(), Slot::default());
    let (mut xyz, mut rpy) = (Slot::default(), Slot::default());
    let (mut limits, mut effort, mut velocity) =
        (Slot::default(), Slot::default(), Slot::default());
    for a in rest {
        let Some(a) = known_key(cx, "joint", a, &keys::JOINT) else {
            continue;
        };
        match a {
            Arg::Flag(k) if kind.is_none() => kind = Some(k),
            Arg::KeyValue(k, v) if k == "parent" || k == "child" => {
                let id = ident_value(cx, &v, "a link name");
                let slot = if k == "parent" {
                    &mut parent
                } else {
                    &mut child
                };
                slot.set(cx, &k, id);
            }
            Arg::KeyValue(k, v) if k == "axis" => {
                let ax = axis(cx, &v);
                axis_slot.set(cx, &k, ax);
            }
            Arg::KeyValue(k, v) if k == "xyz" || k == "rpy" => {
                let e = vec3(cx, &v);
                let slot = if k == "xyz" { &mut xyz } else { &mut rpy };
                slot.set(cx, &k, e);
            }
            Arg::KeyValue(k, v) if k == "limits" => {
                let r = range(cx, &v);
                limits.set(cx, &k, r);
            }
            Arg::KeyValue(k, v) if k == "effort" || k == "velocity" => {
                let e = expr::parse(cx, &v);
                let slot = if k == "effort" {
                    &mut effort
                } else {
                    &mut velocity
                };
                slot.set(cx, &k, e);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "joint", &k, &keys::JOINT),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; a joint reads `{example}`"))
            }
        }
    }
    Some(RawJoint {
        name,
        kind,
        parent: parent.get(),
        child: child.get(),
        axis: axis_slot.get(),
        xyz: xyz.get(),
        rpy: rpy.get(),
        limits: limits.get(),
        effort: effort.get(),
        velocity: velocity.get(),
    })
}

/// `[lower, upper]`.
fn range(cx: &mut Ctxt, v: &Expr) -> Option<RawRange> {
    match v {
        Expr::Array(arr) if arr.elems.len() == 2 => {
            let lower = expr::parse(cx, &arr.elems[0]);
            let upper = expr::parse(cx, &arr.elems[1]);
            Some(RawRange {
                lower: lower?,
                upper: upper?,
                span: arr.span(),
            })
        }
        _ => {
            cx.error_spanned(
                v,
                "expected the lower and upper limit in brackets: `limits = [-2.9, 2.9]`",
            );
            None
        }
    }
}

pub fn frame(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>) -> Option<RawFrame> {
    let example = "frame(tool, link = forearm, xyz = [l2, 0.0, 0.0])";
    let (name, rest) = leading_name(cx, item, args, example)?;
    let (mut link, mut xyz, mut rpy) = (Slot::default(), Slot::default(), Slot::default());
    for a in rest {
        let Some(a) = known_key(cx, "frame", a, &keys::FRAME) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "link" => {
                let id = ident_value(cx, &v, "a link name");
                link.set(cx, &k, id);
            }
            Arg::KeyValue(k, v) if k == "xyz" || k == "rpy" => {
                let e = vec3(cx, &v);
                let slot = if k == "xyz" { &mut xyz } else { &mut rpy };
                slot.set(cx, &k, e);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "frame", &k, &keys::FRAME),
            Arg::Positional(e) => {
                cx.error_spanned(&e, "expected `link = ...`, `xyz = [...]` or `rpy = [...]`")
            }
        }
    }
    Some(RawFrame {
        name,
        link: link.get(),
        xyz: xyz.get(),
        rpy: rpy.get(),
    })
}

/// `x`, `-y`, ... or `[ax, ay, az]`.
fn axis(cx: &mut Ctxt, v: &Expr) -> Option<AxisSpec> {
    let named = |e: &Expr| -> Option<(usize, Span)> {
        if let Expr::Path(p) = e {
            let id = p.path.get_ident()?;
            let k = keys::AXES.iter().position(|n| id == n)?;
            return Some((k, id.span()));
        }
        None
    };
    if let Some((k, span)) = named(v) {
        return Some(AxisSpec::Named(k, 1.0, span));
    }
    if let Expr::Unary(u) = v {
        if matches!(u.op, syn::UnOp::Neg(_)) {
            if let Some((k, _)) = named(&u.expr) {
                return Some(AxisSpec::Named(k, -1.0, u.span()));
            }
        }
    }
    if let Expr::Array(_) = v {
        return vec3(cx, v).map(AxisSpec::Vector);
    }
    cx.error_spanned(
        v,
        "expected an axis: `x`, `y`, `z`, `-x`, `-y`, `-z` or `[ax, ay, az]`",
    );
    None
}
