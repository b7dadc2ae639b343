//! The expression language of every value (masses, offsets, gravity, constraints), parsed
//! from Rust syntax into a small AST that keeps spans for error messages.
//!
//! Grammar: numbers, the constants of `f64::consts` (`PI`, `std::f64::consts::PI`), names
//! (parameters and joint coordinates), frame coordinates `frame.x` (`.y`, `.z`), `+ - * /`,
//! unary `-`, parentheses, `sin(e) cos(e) sqrt(e)` (or the method forms `e.sin()`), and
//! integer powers `powi(e, n)` / `e.powi(n)`.

use crate::ctxt::Ctxt;
use proc_macro2::Span;
use syn::spanned::Spanned;

/// A binary operator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
}

/// A one-argument function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Func {
    /// `sin`
    Sin,
    /// `cos`
    Cos,
    /// `sqrt`
    Sqrt,
}

/// An expression as written, with spans; names are resolved in `check`.
#[derive(Clone, Debug)]
pub enum RawExpr {
    /// A numeric literal.
    Num(f64, Span),
    /// A parameter or joint coordinate name.
    Name(syn::Ident),
    /// A coordinate (0 = x, 1 = y, 2 = z) of a frame's origin in world axes.
    Coord(syn::Ident, u8, Span),
    /// `-e`.
    Neg(Box<RawExpr>, Span),
    /// `a op b`.
    Bin(BinOp, Box<RawExpr>, Box<RawExpr>, Span),
    /// `f(e)`.
    Call(Func, Box<RawExpr>, Span),
    /// `eⁿ`.
    Powi(Box<RawExpr>, i32, Span),
}

impl RawExpr {
    /// The span of the whole expression.
    pub fn span(&self) -> Span {
        match self {
            RawExpr::Num(_, s)
            | RawExpr::Coord(_, _, s)
            | RawExpr::Neg(_, s)
            | RawExpr::Bin(_, _, _, s)
            | RawExpr::Call(_, _, s)
            | RawExpr::Powi(_, _, s) => *s,
            RawExpr::Name(i) => i.span(),
        }
    }

    /// The span of the expression's last token (`1.5` in `-1.5`, `b` in `a * b`): with
    /// [`RawExpr::span`], what [`Ctxt::error_between`] underlines.
    pub fn end_span(&self) -> Span {
        let mut e = self;
        loop {
            match e {
                RawExpr::Neg(a, _) => e = a,
                RawExpr::Bin(_, _, b, _) => e = b,
                other => return other.span(),
            }
        }
    }

    /// The operands, left to right (none for a leaf).
    fn operands(&self) -> Vec<&RawExpr> {
        match self {
            RawExpr::Num(..) | RawExpr::Name(_) | RawExpr::Coord(..) => Vec::new(),
            RawExpr::Neg(a, _) | RawExpr::Call(_, a, _) | RawExpr::Powi(a, _, _) => vec![a],
            RawExpr::Bin(_, a, b, _) => vec![a, b],
        }
    }

    /// Folds the expression bottom-up, `f(node, values of its operands)`, left to right, with
    /// an explicit stack: an expression ten thousand levels deep folds without overflowing.
    pub fn fold<T>(&self, mut f: impl FnMut(&RawExpr, Vec<T>) -> T) -> T {
        let mut work: Vec<(&RawExpr, bool)> = vec![(self, false)];
        let mut values: Vec<T> = Vec::new();
        while let Some((e, operands_done)) = work.pop() {
            let operands = e.operands();
            if operands_done || operands.is_empty() {
                let args = values.split_off(values.len() - operands.len());
                values.push(f(e, args));
            } else {
                work.push((e, true));
                work.extend(operands.into_iter().rev().map(|o| (o, false)));
            }
        }
        values.pop().unwrap_or_else(|| f(self, Vec::new()))
    }
}

/// Drops an expression without recursion (the derived drop recurses once per level).
impl Drop for RawExpr {
    fn drop(&mut self) {
        let mut stack: Vec<RawExpr> = Vec::new();
        take_operands(self, &mut stack);
        while let Some(mut e) = stack.pop() {
            take_operands(&mut e, &mut stack);
        }
    }
}

/// Moves the operands of `e` that have operands of their own onto `stack`.
fn take_operands(e: &mut RawExpr, stack: &mut Vec<RawExpr>) {
    let leaf = || RawExpr::Num(0.0, Span::call_site());
    let mut take = |b: &mut Box<RawExpr>| {
        if !b.operands().is_empty() {
            stack.push(std::mem::replace(&mut **b, leaf()));
        }
    };
    match e {
        RawExpr::Num(..) | RawExpr::Name(_) | RawExpr::Coord(..) => {}
        RawExpr::Neg(a, _) | RawExpr::Call(_, a, _) | RawExpr::Powi(a, _, _) => take(a),
        RawExpr::Bin(_, a, b, _) => {
            take(a);
            take(b);
        }
    }
}

/// Parses a Rust expression as a user expression; reports what it cannot accept. An explicit
/// stack instead of recursion: an expression ten thousand levels deep parses without a stack
/// overflow. Operands are read left to right, so mistakes are reported in the order written.
pub fn parse(cx: &mut Ctxt, e: &syn::Expr) -> Option<RawExpr> {
    enum Work<'a> {
        Read(&'a syn::Expr),
        Build(Op<'a>, usize),
    }
    let mut work = vec![Work::Read(e)];
    let mut done: Vec<Option<RawExpr>> = Vec::new();
    while let Some(w) = work.pop() {
        match w {
            Work::Read(e) => match step(cx, e) {
                Step::Leaf(r) => done.push(r),
                Step::Inner(e) => work.push(Work::Read(e)),
                Step::Node(op, operands) => {
                    work.push(Work::Build(op, operands.len()));
                    work.extend(operands.into_iter().rev().map(Work::Read));
                }
            },
            Work::Build(op, n) => {
                let operands = done.split_off(done.len().saturating_sub(n));
                done.push(build(cx, op, operands));
            }
        }
    }
    done.pop().flatten()
}

/// One syntax node, read before its operands.
enum Step<'a> {
    /// A leaf, or `None` for a mistake already reported.
    Leaf(Option<RawExpr>),
    /// Parentheses or an invisible group: the expression inside.
    Inner(&'a syn::Expr),
    /// An operator and its operands, left to right.
    Node(Op<'a>, Vec<&'a syn::Expr>),
}

/// An operator waiting for its operands.
enum Op<'a> {
    Neg(Span),
    Bin(BinOp, Span),
    Call(Func, Span),
    /// `powi(base, exponent)`: the exponent is read after the base (as written).
    Powi(String, &'a syn::Expr, Span),
}

/// The node of `op` over its parsed operands (`None` where one of them was a mistake).
fn build(cx: &mut Ctxt, op: Op<'_>, operands: Vec<Option<RawExpr>>) -> Option<RawExpr> {
    if let Op::Powi(name, exponent, span) = op {
        let base = operands.into_iter().next().flatten();
        let exp = integer_exponent(cx, &name, exponent);
        return Some(RawExpr::Powi(Box::new(base?), exp?, span));
    }
    let mut operands = operands
        .into_iter()
        .collect::<Option<Vec<RawExpr>>>()?
        .into_iter()
        .map(Box::new);
    let mut operand = || operands.next();
    Some(match op {
        Op::Neg(span) => RawExpr::Neg(operand()?, span),
        Op::Bin(op, span) => RawExpr::Bin(op, operand()?, operand()?, span),
        Op::Call(func, span) => RawExpr::Call(func, operand()?, span),
        Op::Powi(..) => return None,
    })
}

/// Reads one node of `e`: a leaf, or what it applies to which operands.
fn step<'a>(cx: &mut Ctxt, e: &'a syn::Expr) -> Step<'a> {
    let span = span_of(e);
    let leaf = |r: Option<RawExpr>| Step::Leaf(r);
    match e {
        syn::Expr::Lit(lit) => match &lit.lit {
            syn::Lit::Float(f) => leaf(number(cx, f.base10_parse::<f64>(), f.suffix(), span)),
            syn::Lit::Int(i) => leaf(number(cx, i.base10_parse::<f64>(), i.suffix(), span)),
            other => {
                cx.error_spanned(
                    other,
                    "expected a number, a parameter name or an expression",
                );
                leaf(None)
            }
        },
        syn::Expr::Path(p) => match p.path.get_ident() {
            Some(id) if p.qself.is_none() => leaf(Some(RawExpr::Name(id.clone()))),
            _ => leaf(path_constant(cx, p)),
        },
        syn::Expr::Paren(p) => Step::Inner(&p.expr),
        syn::Expr::Group(g) => Step::Inner(&g.expr),
        syn::Expr::Unary(u) => match u.op {
            syn::UnOp::Neg(_) => Step::Node(Op::Neg(span), vec![&u.expr]),
            _ => {
                cx.error_spanned(&u.op, "only `-` is supported as a unary operator");
                leaf(None)
            }
        },
        syn::Expr::Binary(b) => {
            let op = match b.op {
                syn::BinOp::Add(_) => BinOp::Add,
                syn::BinOp::Sub(_) => BinOp::Sub,
                syn::BinOp::Mul(_) => BinOp::Mul,
                syn::BinOp::Div(_) => BinOp::Div,
                syn::BinOp::BitXor(_) => {
                    cx.error_spanned(&b.op, caret_message(&b.left, &b.right));
                    return leaf(None);
                }
                _ => {
                    cx.error_spanned(&b.op, "only `+ - * /` are supported in expressions");
                    return leaf(None);
                }
            };
            Step::Node(Op::Bin(op, span), vec![&b.left, &b.right])
        }
        syn::Expr::Field(f) => {
            if matches!(&*f.base, syn::Expr::Path(p) if p.path.is_ident("self")) {
                let member = match &f.member {
                    syn::Member::Named(m) => m.to_string(),
                    syn::Member::Unnamed(i) => i.index.to_string(),
                };
                cx.error_spanned(
                    f,
                    format!("write `{member}`: fields are named without `self.`"),
                );
                return leaf(None);
            }
            let frame = match &*f.base {
                syn::Expr::Path(p) if p.path.get_ident().is_some() => p
                    .path
                    .get_ident()
                    .cloned()
                    .unwrap_or_else(|| syn::Ident::new("_", span)),
                other => {
                    cx.error_spanned(other, "expected a frame name before `.x`, `.y` or `.z`");
                    return leaf(None);
                }
            };
            let axis = match &f.member {
                syn::Member::Named(m) if m == "x" => 0,
                syn::Member::Named(m) if m == "y" => 1,
                syn::Member::Named(m) if m == "z" => 2,
                m => {
                    cx.error_spanned(m, member_message(&frame, m));
                    return leaf(None);
                }
            };
            leaf(Some(RawExpr::Coord(frame, axis, span)))
        }
        syn::Expr::Call(c) => {
            let name = match &*c.func {
                syn::Expr::Path(p) => p.path.get_ident().cloned(),
                _ => None,
            };
            let Some(name) = name else {
                cx.error_spanned(&c.func, "expected a function name: sin, cos, sqrt or powi");
                return leaf(None);
            };
            let args: Vec<&syn::Expr> = c.args.iter().collect();
            call(cx, &name, args, span)
        }
        syn::Expr::MethodCall(m) => {
            let mut args: Vec<&syn::Expr> = vec![&m.receiver];
            args.extend(m.args.iter());
            call(cx, &m.method, args, span)
        }
        other => {
            cx.error_spanned(
                other,
                "unsupported expression: use numbers, names, `frame.x`, `+ - * /`, sin, cos, sqrt, powi",
            );
            leaf(None)
        }
    }
}

/// The span syn gives `e` (`Spanned::span`: its first token joined to its last, or the first
/// where spans cannot be joined), found by walking down to those two tokens. `Spanned::span`
/// prints the whole expression to find them, which recurses once per level and makes reading
/// a chain of n operators cost n².
fn span_of(e: &syn::Expr) -> Span {
    let first = edge_token(e, true);
    let last = edge_token(e, false);
    first.join(last).unwrap_or(first)
}

/// The span of the first (`first`) or last token of `e`, as `quote` prints it.
fn edge_token(mut e: &syn::Expr, first: bool) -> Span {
    use quote::ToTokens;
    loop {
        match e {
            syn::Expr::Binary(b) if b.attrs.is_empty() => {
                e = if first { &b.left } else { &b.right }
            }
            syn::Expr::Unary(u) if u.attrs.is_empty() && first => return u.op.span(),
            syn::Expr::Unary(u) if u.attrs.is_empty() => e = &u.expr,
            syn::Expr::Paren(p) if p.attrs.is_empty() => return p.paren_token.span.join(),
            syn::Expr::Group(g) if g.attrs.is_empty() => return g.group_token.span,
            syn::Expr::Call(c) if c.attrs.is_empty() && first => e = &c.func,
            syn::Expr::Call(c) if c.attrs.is_empty() => return c.paren_token.span.join(),
            syn::Expr::MethodCall(m) if m.attrs.is_empty() && first => e = &m.receiver,
            syn::Expr::MethodCall(m) if m.attrs.is_empty() => return m.paren_token.span.join(),
            syn::Expr::Field(f) if f.attrs.is_empty() && first => e = &f.base,
            syn::Expr::Field(f) if f.attrs.is_empty() => return f.member.span(),
            // Leaves and rare shapes: small enough to print.
            other => {
                let mut tokens = other.to_token_stream().into_iter();
                let token = if first { tokens.next() } else { tokens.last() };
                return token.map_or_else(Span::call_site, |t| t.span());
            }
        }
    }
}

/// A constant of `f64::consts` written with its path (`std::f64::consts::PI`,
/// `core::f64::consts::PI`, `f64::consts::PI`, `consts::PI`), or the error for another path.
fn path_constant(cx: &mut Ctxt, p: &syn::ExprPath) -> Option<RawExpr> {
    let plain = p.qself.is_none()
        && p.path
            .segments
            .iter()
            .all(|s| matches!(s.arguments, syn::PathArguments::None));
    let words: Vec<String> = p
        .path
        .segments
        .iter()
        .map(|s| s.ident.to_string())
        .collect();
    let words: Vec<&str> = words.iter().map(String::as_str).collect();
    let (float, name) = match words.as_slice() {
        [root, float, "consts", name] if ["std", "core"].contains(root) => (*float, *name),
        [float, "consts", name] if p.path.leading_colon.is_none() => (*float, *name),
        ["consts", name] if p.path.leading_colon.is_none() => ("f64", *name),
        _ => ("", ""),
    };
    let span = p.span();
    match (plain, float, super::keys::constant(name)) {
        (true, "f64", Some(v)) => return Some(RawExpr::Num(v, span)),
        (true, "f64", None) => {
            let names = super::keys::CONSTANTS.iter().map(|(n, _)| *n);
            let hint = crate::ctxt::suggestion(name, names);
            cx.error_spanned(
                p,
                format!("`{name}` is not a constant of `f64::consts`{hint}"),
            );
        }
        (true, "f32", Some(_)) => cx.error_spanned(
            p,
            format!("expressions are in `f64`: write `f64::consts::{name}` (or `{name}`)"),
        ),
        _ => cx.error_spanned(
            p,
            "expected a plain name (a struct field or a joint) or a constant such as `PI`",
        ),
    }
    None
}

/// The error for `frame.member` when `member` is not `x`, `y` or `z`: an orientation is held
/// with a `closure` that aligns two frames.
fn member_message(frame: &syn::Ident, member: &syn::Member) -> String {
    let name = match member {
        syn::Member::Named(m) => m.to_string(),
        syn::Member::Unnamed(i) => i.index.to_string(),
    };
    let axis = match name.as_str() {
        "roll" | "rx" => Some("x"),
        "pitch" | "ry" => Some("y"),
        "yaw" | "rz" | "heading" => Some("z"),
        "angle" | "theta" | "rot" | "rotation" | "orientation" | "rpy" | "quat" => Some("x, y, z"),
        _ => None,
    };
    match axis {
        Some(axes) => format!(
            "a frame has no coordinate `.{name}`: frame coordinates are `.x`, `.y` and `.z` (its origin in world axes); to hold an orientation, align the frame with another one about world axes, `closure(NAME, frames = [{frame}, target], axes = [], align = [{axes}])`, with `target` a frame on the base link turned by its `rpy`"
        ),
        None => format!("a frame coordinate is `.x`, `.y` or `.z`, not `.{name}`"),
    }
}

/// The error for `a ^ b`: `^` is exclusive or in Rust and binds more loosely than `+ - * /`,
/// so the fix names the operands next to it (`rho * l ^ 3` means `powi(l, 3)`, times `rho`).
fn caret_message(left: &syn::Expr, right: &syn::Expr) -> String {
    fn simple(e: &syn::Expr) -> Option<String> {
        match e {
            syn::Expr::Path(_) | syn::Expr::Lit(_) | syn::Expr::Paren(_) | syn::Expr::Call(_) => {
                let text = quote::ToTokens::to_token_stream(e).to_string();
                (text.len() <= 40).then_some(text)
            }
            _ => None,
        }
    }
    // The operands that touch `^`: the rightmost of the left side, the leftmost of the right.
    let mut base = left;
    while let syn::Expr::Binary(b) = base {
        base = &b.right;
    }
    let mut exp = right;
    while let syn::Expr::Binary(b) = exp {
        exp = &b.left;
    }
    match (simple(base), simple(exp)) {
        (Some(x), Some(n)) => format!(
            "`^` is exclusive or in Rust syntax, not a power: write `powi({x}, {n})` or `{x}.powi({n})`"
        ),
        _ => "`^` is exclusive or in Rust syntax, not a power: write `powi(x, 2)` or `x.powi(2)`"
            .to_string(),
    }
}

fn number(cx: &mut Ctxt, v: syn::Result<f64>, suffix: &str, span: Span) -> Option<RawExpr> {
    if !suffix.is_empty() && suffix != "f64" && suffix != "f32" {
        cx.error(
            span,
            format!("a `{suffix}` literal is not a real number; write it without the suffix"),
        );
        return None;
    }
    match v {
        Ok(v) if v.is_finite() => Some(RawExpr::Num(v, span)),
        Ok(_) => {
            cx.error(span, "this number is too large to be represented as an f64");
            None
        }
        Err(e) => {
            cx.syn_error(e);
            None
        }
    }
}

fn call<'a>(cx: &mut Ctxt, name: &syn::Ident, args: Vec<&'a syn::Expr>, span: Span) -> Step<'a> {
    let fname = name.to_string();
    let func = match fname.as_str() {
        "sin" => Some(Func::Sin),
        "cos" => Some(Func::Cos),
        "sqrt" => Some(Func::Sqrt),
        "powi" | "pow" => None,
        _ => {
            // Functions that are not there, but can be written with those that are.
            let instead = match fname.as_str() {
                "tan" => "; write `sin(x) / cos(x)` for `tan(x)`",
                "powf" => "; for an integer power write `powi(x, n)`, for a square root `sqrt(x)`",
                "abs" => "; an absolute value has no derivative at 0: write `sqrt(powi(x, 2))` if that is meant",
                "hypot" => "; write `sqrt(powi(a, 2) + powi(b, 2))` for `hypot(a, b)`",
                "atan2" | "atan" | "asin" | "acos" => "; an angle can be constrained without an inverse: `atan2(y, x) = θ` is `y * cos(θ) - x * sin(θ) = 0` (the point on the line at angle θ), and a frame's orientation is held by `closure(NAME, frames = [a, b], axes = [], align = [z])`",
                "exp" | "exp2" | "exp_m1" | "ln" | "ln_1p" | "log" | "log2" | "log10" | "sinh" | "cosh" | "tanh" => "; there are no exponentials or logarithms: compute the value of parameters outside and pass it as a struct field",
                _ => "",
            };
            let hint = if instead.is_empty() {
                crate::ctxt::suggestion(&fname, super::keys::FUNCTIONS)
            } else {
                instead.to_string()
            };
            cx.error(
                name.span(),
                format!(
                    "unknown function `{fname}`: expressions may use sin, cos, sqrt and powi{hint}"
                ),
            );
            return Step::Leaf(None);
        }
    };
    match func {
        Some(func) => {
            if args.len() != 1 {
                cx.error(span, format!("`{fname}` takes one argument"));
                return Step::Leaf(None);
            }
            Step::Node(Op::Call(func, span), vec![args[0]])
        }
        None => {
            if args.len() != 2 {
                cx.error(
                    span,
                    format!("`{fname}` takes a base and an integer exponent: `powi(x, 2)`"),
                );
                return Step::Leaf(None);
            }
            Step::Node(Op::Powi(fname, args[1], span), vec![args[0]])
        }
    }
}

/// The integer exponent of `powi(x, n)` (`n` or `-n`), or the error for what is written.
fn integer_exponent(cx: &mut Ctxt, fname: &str, exponent: &syn::Expr) -> Option<i32> {
    let exp = match exponent {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(i),
            ..
        }) => i.base10_parse::<i32>().ok(),
        syn::Expr::Unary(syn::ExprUnary {
            op: syn::UnOp::Neg(_),
            expr,
            ..
        }) => match &**expr {
            syn::Expr::Lit(syn::ExprLit {
                lit: syn::Lit::Int(i),
                ..
            }) => i.base10_parse::<i32>().ok().map(|n| -n),
            _ => None,
        },
        _ => None,
    };
    if exp.is_some() {
        return exp;
    }
    // A float literal: `2.0` is meant as `2`, `0.5` as a square root.
    let float = match exponent {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Float(f),
            ..
        }) => f.base10_parse::<f64>().ok(),
        _ => None,
    };
    let message = match float {
        Some(v) if v.fract() == 0.0 && v.abs() < 1e9 => format!(
            "the exponent of `{fname}` is an integer literal: write `{}`, not `{v:?}`",
            v as i64
        ),
        Some(0.5) => format!(
            "the exponent of `{fname}` is an integer literal; for a square root write `sqrt(x)`"
        ),
        _ => format!("the exponent of `{fname}` must be an integer literal such as `2` or `-1`"),
    };
    cx.error_spanned(exponent, message);
    None
}
