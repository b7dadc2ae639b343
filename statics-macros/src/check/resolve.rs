//! Name resolution shared by the checks: what an expression may refer to, and the lowering of
//! user expressions into model expressions.

use crate::ctxt::{suggestion, Ctxt};
use crate::model::Expr;
use crate::parse::expr::{BinOp, Func, RawExpr};
use crate::parse::{keys, AxisSpec, Vec3};
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::Ident;

/// What an expression may refer to.
#[derive(Clone, Copy, PartialEq)]
pub enum Scope {
    /// Parameters and numbers (masses, offsets, gravity).
    Parameters,
    /// Also joint coordinates and frame coordinates (constraints).
    Configuration,
    /// Parameters, numbers and the point coordinates `x`, `y`, `z` (contact surfaces).
    Surface,
}

/// The names visible to expressions.
#[derive(Default)]
pub struct Names {
    pub params: BTreeMap<String, usize>,
    pub coords: BTreeMap<String, usize>,
    pub fixed_joints: Vec<String>,
    pub frames: BTreeMap<String, usize>,
}

pub fn declare(cx: &mut Ctxt, seen: &mut BTreeMap<String, Span>, name: &Ident, what: &str) {
    let s = name.to_string();
    if let std::collections::btree_map::Entry::Vacant(e) = seen.entry(s.clone()) {
        e.insert(name.span());
    } else {
        cx.error(
            name.span(),
            format!("duplicate {what} name `{s}`: {what} names must be unique; rename one of them"),
        );
    }
}

pub fn constant_axis(cx: &mut Ctxt, ax: &AxisSpec, names: &Names) -> Option<[f64; 3]> {
    match ax {
        AxisSpec::Named(k, sign, _) => {
            let mut a = [0.0; 3];
            a[*k] = *sign;
            Some(a)
        }
        AxisSpec::Vector(v) => {
            let e = vec_expr(cx, v, names, Scope::Parameters)?;
            let vals: Option<Vec<f64>> = e.iter().map(Expr::as_constant).collect();
            let Some(vals) = vals else {
                cx.error(v.span, "a joint axis must be a constant direction made of numbers, e.g. `[0.0, 1.0, 1.0]`; to tilt it by a parameter, rotate the joint's frame instead: `rpy = [0.0, tilt, 0.0], axis = z`");
                return None;
            };
            let norm = (vals[0] * vals[0] + vals[1] * vals[1] + vals[2] * vals[2]).sqrt();
            if !(norm.is_finite() && norm > 1e-12) {
                cx.error(
                    v.span,
                    "a joint axis cannot be zero: give a direction such as `[0.0, 0.0, 1.0]`",
                );
                return None;
            }
            Some([vals[0] / norm, vals[1] / norm, vals[2] / norm])
        }
    }
}

pub fn vec_expr(cx: &mut Ctxt, v: &Vec3, names: &Names, scope: Scope) -> Option<[Expr; 3]> {
    let a = expr(cx, &v.items[0], names, scope);
    let b = expr(cx, &v.items[1], names, scope);
    let c = expr(cx, &v.items[2], names, scope);
    Some([a?, b?, c?])
}

pub fn frame_ref(cx: &mut Ctxt, id: &Ident, names: &Names) -> Option<usize> {
    let s = id.to_string();
    match names.frames.get(&s) {
        Some(&f) => Some(f),
        None => {
            let all: Vec<&str> = names.frames.keys().map(String::as_str).collect();
            cx.error(id.span(), format!("unknown frame `{s}`: declare it with `frame({s}, link = ...)` or name a link{}", suggestion(&s, all)));
            None
        }
    }
}

/// Lowers a user expression; a constant part that overflows `f64` (`1e300 * 1e300`) is an
/// error at that part. Bottom-up over the expression without recursion (it may be deep).
pub fn expr(cx: &mut Ctxt, e: &RawExpr, names: &Names, scope: Scope) -> Option<Expr> {
    type Lowered = Option<(Expr, Option<f64>)>;
    let lowered = e.fold(|raw, operands: Vec<Lowered>| {
        // An operand already reported its mistake: report nothing more above it.
        let operands: Vec<(Expr, Option<f64>)> = operands.into_iter().collect::<Option<_>>()?;
        let (operands, values): (Vec<Expr>, Vec<Option<f64>>) = operands.into_iter().unzip();
        let node = expr_node(cx, raw, operands, names, scope)?;
        let value = node.constant_step(&values);
        match value {
            Some(v) if !v.is_finite() => {
                cx.error_between(
                    raw.span(),
                    raw.end_span(),
                    format!("this constant expression is not a finite number in f64 (it evaluates to {v}); use smaller numbers"),
                );
                None
            }
            _ => Some((node, value)),
        }
    });
    lowered.map(|(e, _)| e)
}

/// One node of a user expression, its operands already lowered (left to right).
fn expr_node(
    cx: &mut Ctxt,
    e: &RawExpr,
    operands: Vec<Expr>,
    names: &Names,
    scope: Scope,
) -> Option<Expr> {
    let mut operands = operands.into_iter().map(Box::new);
    let mut operand = || operands.next().unwrap_or_else(|| Box::new(Expr::Num(0.0)));
    Some(match e {
        RawExpr::Num(v, _) => Expr::Num(*v),
        RawExpr::Name(id) => {
            let s = id.to_string();
            let point = ["x", "y", "z"].iter().position(|c| *c == s);
            if let (Scope::Surface, Some(k)) = (scope, point) {
                Expr::Point(k as u8)
            } else if let Some(&p) = names.params.get(&s) {
                Expr::Param(p)
            } else if let Some(&c) = names.coords.get(&s) {
                if scope != Scope::Configuration {
                    cx.error(id.span(), format!("`{s}` is a joint coordinate; masses, offsets, axes and gravity may use only parameters (struct fields) and numbers"));
                    return None;
                }
                Expr::Coord(c)
            } else if names.fixed_joints.contains(&s) {
                cx.error(
                    id.span(),
                    format!("`{s}` is a fixed joint and has no coordinate"),
                );
                return None;
            } else if names.frames.contains_key(&s) {
                cx.error(
                    id.span(),
                    format!(
                        "`{s}` is a frame; use one of its coordinates: `{s}.x`, `{s}.y` or `{s}.z`"
                    ),
                );
                return None;
            } else if let Some(v) = keys::constant(&s) {
                // `PI`, `TAU`, ... of `f64::consts`, where no field or joint has the name.
                Expr::Num(v)
            } else {
                let mut candidates: Vec<&str> = names.params.keys().map(String::as_str).collect();
                if scope == Scope::Configuration {
                    candidates.extend(names.coords.keys().map(String::as_str));
                }
                // `pi` for `PI`.
                let upper = s.to_uppercase();
                let hint = match keys::constant(&upper) {
                    Some(_) => format!("; did you mean `{upper}`?"),
                    None => suggestion(&s, candidates),
                };
                let what = if scope == Scope::Configuration {
                    "a struct field (parameter) or a joint"
                } else if scope == Scope::Surface {
                    "a struct field (parameter) or a point coordinate `x`, `y`, `z`"
                } else {
                    "a struct field (parameter)"
                };
                cx.error(
                    id.span(),
                    format!("unknown name `{s}`: expected {what}{hint}"),
                );
                return None;
            }
        }
        RawExpr::Coord(frame, axis, span) => {
            if scope != Scope::Configuration {
                cx.error(*span, "frame coordinates can only be used in constraints");
                return None;
            }
            Expr::FramePos(frame_ref(cx, frame, names)?, *axis)
        }
        RawExpr::Neg(..) => Expr::Neg(operand()),
        RawExpr::Bin(op, ..) => {
            let (a, b) = (operand(), operand());
            match op {
                BinOp::Add => Expr::Add(a, b),
                BinOp::Sub => Expr::Sub(a, b),
                BinOp::Mul => Expr::Mul(a, b),
                BinOp::Div => Expr::Div(a, b),
            }
        }
        RawExpr::Call(f, ..) => {
            let a = operand();
            match f {
                Func::Sin => Expr::Sin(a),
                Func::Cos => Expr::Cos(a),
                Func::Sqrt => Expr::Sqrt(a),
            }
        }
        RawExpr::Powi(_, n, _) => Expr::Powi(operand(), *n),
    })
}
