//! An interpreter for the straight-line code that `emit::block` writes: the statements are
//! parsed with syn, every `let` must bind fresh names, every name must be bound before it is
//! read, constants are `num(literal)` calls (and `Block::uses_constants` says so), and the
//! values are computed over any [`Num`] scalar.

use super::num::Num;
use crate::emit::block::Block;
use std::cell::Cell;
use std::collections::{BTreeMap, BTreeSet};

/// The name of the constant conversion, and whether it was called.
struct Cx<'a> {
    num: &'a str,
    constants: Cell<bool>,
}

/// Evaluates a block. `vars` maps the variable names of the code to their values; `reserved`
/// are names the block must not rebind.
pub fn run<T: Num>(
    block: &Block,
    vars: &BTreeMap<String, T>,
    reserved: &BTreeSet<String>,
    num: &str,
) -> Result<Vec<T>, String> {
    let mut env: BTreeMap<String, T> = vars.clone();
    let cx = Cx {
        num,
        constants: Cell::new(false),
    };
    for stmt in &block.statements {
        let s: syn::Stmt = syn::parse2(stmt.clone()).map_err(|e| format!("{e}: {stmt}"))?;
        let syn::Stmt::Local(local) = s else {
            return Err(format!("not a `let`: {stmt}"));
        };
        let init = local.init.as_ref().ok_or("`let` without a value")?;
        if init.diverge.is_some() {
            return Err(format!("`let else`: {stmt}"));
        }
        let bind = |env: &mut BTreeMap<String, T>, name: String, v: T| -> Result<(), String> {
            if env.contains_key(&name) || reserved.contains(&name) {
                return Err(format!("`{name}` is bound twice or shadows an input"));
            }
            env.insert(name, v);
            Ok(())
        };
        match &local.pat {
            syn::Pat::Ident(p) if p.by_ref.is_none() && p.mutability.is_none() => {
                let v = eval(&init.expr, &env, &cx)?;
                bind(&mut env, p.ident.to_string(), v)?;
            }
            syn::Pat::Tuple(t)
                if t.elems.len() == 2
                    && t.elems.iter().all(|p| matches!(p, syn::Pat::Slice(_))) =>
            {
                // `let ([s1, s2, …], [c1, c2, …]) = __cs::math::sin_cos_array([a1, a2, …]);`
                let names = |p: &syn::Pat| -> Result<Vec<String>, String> {
                    let syn::Pat::Slice(s) = p else {
                        unreachable!("checked by the guard")
                    };
                    s.elems
                        .iter()
                        .map(|p| match p {
                            syn::Pat::Ident(i) => Ok(i.ident.to_string()),
                            _ => Err(format!("array pattern of non-names: {stmt}")),
                        })
                        .collect()
                };
                let (sines, cosines) = (names(&t.elems[0])?, names(&t.elems[1])?);
                let args = match &*init.expr {
                    syn::Expr::Call(c)
                        if path_name(&c.func)? == "sin_cos_array" && c.args.len() == 1 =>
                    {
                        match &c.args[0] {
                            syn::Expr::Array(a) => a
                                .elems
                                .iter()
                                .map(|e| eval(e, &env, &cx))
                                .collect::<Result<Vec<T>, String>>()?,
                            _ => return Err(format!("sin_cos_array of a non-array: {stmt}")),
                        }
                    }
                    _ => return Err(format!("array patterns without sin_cos_array: {stmt}")),
                };
                if args.len() != sines.len() || args.len() != cosines.len() || args.len() < 2 {
                    return Err(format!("sin_cos_array with mismatched lengths: {stmt}"));
                }
                for ((a, s), c) in args.iter().zip(sines).zip(cosines) {
                    bind(&mut env, s, a.sin())?;
                    bind(&mut env, c, a.cos())?;
                }
            }
            syn::Pat::Tuple(t) if t.elems.len() == 2 => {
                let names: Vec<String> = t
                    .elems
                    .iter()
                    .map(|p| match p {
                        syn::Pat::Ident(i) => Ok(i.ident.to_string()),
                        _ => Err(format!("tuple pattern of non-names: {stmt}")),
                    })
                    .collect::<Result<_, _>>()?;
                let arg = match &*init.expr {
                    syn::Expr::Call(c) if path_name(&c.func)? == "sin_cos" && c.args.len() == 1 => {
                        eval(&c.args[0], &env, &cx)?
                    }
                    _ => return Err(format!("a tuple `let` that is not a sin_cos: {stmt}")),
                };
                bind(&mut env, names[0].clone(), arg.sin())?;
                bind(&mut env, names[1].clone(), arg.cos())?;
            }
            _ => return Err(format!("unexpected pattern: {stmt}")),
        }
    }
    let values = block
        .roots
        .iter()
        .map(|r| {
            let e: syn::Expr = syn::parse2(r.clone()).map_err(|e| format!("{e}: {r}"))?;
            eval(&e, &env, &cx)
        })
        .collect::<Result<Vec<T>, String>>()?;
    if cx.constants.get() != block.uses_constants {
        return Err(format!(
            "the code {} constants but `uses_constants` is {}",
            if cx.constants.get() {
                "converts"
            } else {
                "has no"
            },
            block.uses_constants
        ));
    }
    Ok(values)
}

/// `sin` for `__cs::math::sin`; the path must be exactly that.
fn path_name(e: &syn::Expr) -> Result<String, String> {
    let syn::Expr::Path(p) = e else {
        return Err("a call of something that is not a path".into());
    };
    let segs: Vec<String> = p
        .path
        .segments
        .iter()
        .map(|s| s.ident.to_string())
        .collect();
    match segs.as_slice() {
        [a, b, f] if a == "__cs" && b == "math" && p.path.leading_colon.is_none() => Ok(f.clone()),
        _ => Err(format!("unexpected function path {segs:?}")),
    }
}

fn eval<T: Num>(e: &syn::Expr, env: &BTreeMap<String, T>, cx: &Cx) -> Result<T, String> {
    use syn::{BinOp, Expr, Lit, UnOp};
    Ok(match e {
        Expr::Lit(l) => {
            let l = &l.lit;
            return Err(format!(
                "a bare literal (constants go through `num`): {}",
                quote::quote!(#l)
            ));
        }
        Expr::Path(p) => {
            let name = p
                .path
                .get_ident()
                .ok_or("a path that is not a name")?
                .to_string();
            env.get(&name)
                .cloned()
                .ok_or_else(|| format!("`{name}` is read before it is bound"))?
        }
        Expr::Paren(p) => eval(&p.expr, env, cx)?,
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => eval(&u.expr, env, cx)?.neg(),
        Expr::Binary(b) => {
            let x = eval(&b.left, env, cx)?;
            let y = eval(&b.right, env, cx)?;
            match b.op {
                BinOp::Add(_) => x.add(&y),
                BinOp::Sub(_) => x.sub(&y),
                BinOp::Mul(_) => x.mul(&y),
                BinOp::Div(_) => x.div(&y),
                _ => return Err(format!("unexpected operator {}", quote::quote!(#b))),
            }
        }
        Expr::Call(c) if matches!(&*c.func, Expr::Path(p) if p.path.is_ident(cx.num)) => {
            cx.constants.set(true);
            match c.args.iter().collect::<Vec<_>>().as_slice() {
                [Expr::Lit(syn::ExprLit {
                    lit: Lit::Float(f), ..
                })] if f.suffix().is_empty() => {
                    T::cst(f.base10_parse().map_err(|e| e.to_string())?)
                }
                _ => {
                    return Err(format!(
                        "a constant that is not one float literal: {}",
                        quote::quote!(#c)
                    ))
                }
            }
        }
        Expr::Call(c) => {
            let f = path_name(&c.func)?;
            let args: Vec<&Expr> = c.args.iter().collect();
            match (f.as_str(), args.as_slice()) {
                ("sin", [a]) => eval(a, env, cx)?.sin(),
                ("cos", [a]) => eval(a, env, cx)?.cos(),
                ("sqrt", [a]) => eval(a, env, cx)?.sqrt(),
                ("powi", [a, n]) => eval(a, env, cx)?.powi(int(n)?),
                _ => return Err(format!("unexpected call {}", quote::quote!(#c))),
            }
        }
        other => return Err(format!("unexpected expression {}", quote::quote!(#other))),
    })
}

/// An integer literal, possibly negated (`-2` is one literal token when quoted, and a unary
/// minus when parsed from text).
fn int(e: &syn::Expr) -> Result<i32, String> {
    match e {
        syn::Expr::Lit(syn::ExprLit {
            lit: syn::Lit::Int(n),
            ..
        }) if n.suffix().is_empty() => n.base10_parse().map_err(|e| e.to_string()),
        syn::Expr::Unary(u) if matches!(u.op, syn::UnOp::Neg(_)) => int(&u.expr).map(|n| -n),
        _ => Err(format!(
            "powi exponent {} is not an integer literal",
            quote::quote!(#e)
        )),
    }
}

/// One `sin_cos` per angle: no argument is passed to both `sin` and `cos`, and no two
/// `sin_cos` share an argument (arguments compared as token text).
pub fn trig_paired(block: &Block) -> Result<(), String> {
    fn walk(ts: &proc_macro2::TokenStream, calls: &mut Vec<(String, String)>) {
        let toks: Vec<proc_macro2::TokenTree> = ts.clone().into_iter().collect();
        for (k, t) in toks.iter().enumerate() {
            match t {
                proc_macro2::TokenTree::Ident(f)
                    if k >= 3
                        && matches!(&toks[k - 3], proc_macro2::TokenTree::Ident(m) if m == "math") =>
                {
                    if let Some(proc_macro2::TokenTree::Group(g)) = toks.get(k + 1) {
                        calls.push((f.to_string(), g.stream().to_string()));
                    }
                }
                proc_macro2::TokenTree::Group(g) => walk(&g.stream(), calls),
                _ => {}
            }
        }
    }
    let mut calls = Vec::new();
    for ts in block.statements.iter().chain(&block.roots) {
        walk(ts, &mut calls);
    }
    let args =
        |f: &str| -> Vec<&String> { calls.iter().filter(|c| c.0 == f).map(|c| &c.1).collect() };
    let (sin, cos, both) = (args("sin"), args("cos"), args("sin_cos"));
    if let Some(a) = sin.iter().find(|a| cos.contains(a)) {
        return Err(format!("`sin({a})` and `cos({a})` are not one `sin_cos`"));
    }
    let mut seen = BTreeSet::new();
    if let Some(a) = both.iter().find(|a| !seen.insert(**a)) {
        return Err(format!("two `sin_cos({a})`"));
    }
    Ok(())
}
