//! The shapes every item shares: `key = value` and `item(arg, ...)` syntax, the leading name,
//! settings given at most once ([`Slot`]), unknown settings with a suggestion, names and
//! `[x, y, z]` values.

use super::expr::{self, RawExpr};
use crate::ctxt::{did_you_mean, suggestion, Ctxt};
use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{Expr, Ident, Token};

/// Three expressions, e.g. a position, with the span of the brackets.
#[derive(Clone, Debug)]
pub struct Vec3 {
    pub items: [RawExpr; 3],
    pub span: Span,
}

/// One argument inside `item(...)`.
pub enum Arg {
    /// A bare name: `base`, `revolute`.
    Flag(Ident),
    /// `key = value`.
    KeyValue(Ident, Syntax),
    /// Any other expression.
    Positional(Syntax),
}

/// An expression as syn parsed it, dropped without recursion: syn reads a chain of binary
/// operators (`a * b / c * ...`) in a loop but builds a tree as deep as the chain, and the
/// tree's derived drop recurses once per level, overflowing the stack at a few thousand.
pub struct Syntax(pub Expr);

impl std::ops::Deref for Syntax {
    type Target = Expr;
    fn deref(&self) -> &Expr {
        &self.0
    }
}

impl Syntax {
    /// Moves the expression out of `slot`, leaving an empty one.
    pub fn take(slot: &mut Expr) -> Syntax {
        Syntax(std::mem::replace(
            slot,
            Expr::Verbatim(proc_macro2::TokenStream::new()),
        ))
    }
}

impl quote::ToTokens for Syntax {
    fn to_tokens(&self, tokens: &mut proc_macro2::TokenStream) {
        self.0.to_tokens(tokens)
    }
}

impl Drop for Syntax {
    fn drop(&mut self) {
        let placeholder = || Expr::Verbatim(proc_macro2::TokenStream::new());
        let mut stack = vec![std::mem::replace(&mut self.0, placeholder())];
        while let Some(mut e) = stack.pop() {
            // Detach the operands that can nest (the rest of a node is shallow).
            let operands: Vec<&mut Box<Expr>> = match &mut e {
                Expr::Binary(b) => vec![&mut b.left, &mut b.right],
                Expr::Unary(u) => vec![&mut u.expr],
                Expr::Paren(p) => vec![&mut p.expr],
                Expr::Group(g) => vec![&mut g.expr],
                Expr::Field(f) => vec![&mut f.base],
                Expr::MethodCall(m) => vec![&mut m.receiver],
                Expr::Call(c) => vec![&mut c.func],
                _ => Vec::new(),
            };
            for o in operands {
                stack.push(std::mem::replace(&mut **o, placeholder()));
            }
            match &mut e {
                Expr::MethodCall(syn::ExprMethodCall { args, .. })
                | Expr::Call(syn::ExprCall { args, .. }) => {
                    stack.extend(std::mem::take(args));
                }
                _ => {}
            }
        }
    }
}

impl Parse for Arg {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        use syn::ext::IdentExt;
        if input.peek(Ident::peek_any) {
            // A bare name may be a Rust keyword (`loop`, `type`): names are not expressions.
            let fork = input.fork();
            fork.call(Ident::parse_any)?;
            if fork.is_empty() || fork.peek(Token![,]) {
                return Ok(Arg::Flag(input.call(Ident::parse_any)?));
            }
        }
        if input.peek(Ident::peek_any) && input.peek2(Token![=]) && !input.peek2(Token![==]) {
            let key: Ident = input.call(Ident::parse_any)?;
            input.parse::<Token![=]>()?;
            let value: Expr = input.parse()?;
            return Ok(Arg::KeyValue(key, Syntax(value)));
        }
        let e: Expr = input.parse()?;
        if let Expr::Path(p) = &e {
            if let Some(id) = p.path.get_ident() {
                return Ok(Arg::Flag(id.clone()));
            }
        }
        Ok(Arg::Positional(Syntax(e)))
    }
}

/// One item of a `#[statics(...)]` list: `key`, `key = value` or `key(args)`.
pub struct Item {
    pub key: Ident,
    pub value: Option<Syntax>,
    pub args: Option<Vec<Arg>>,
}

impl Parse for Item {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let key: Ident = input.call(syn::ext::IdentExt::parse_any)?;
        if input.peek(Token![=]) {
            input.parse::<Token![=]>()?;
            let value: Expr = input.parse()?;
            return Ok(Item {
                key,
                value: Some(Syntax(value)),
                args: None,
            });
        }
        if input.peek(syn::token::Paren) {
            let content;
            syn::parenthesized!(content in input);
            let args = Punctuated::<Arg, Token![,]>::parse_terminated(&content)?;
            return Ok(Item {
                key,
                value: None,
                args: Some(args.into_iter().collect()),
            });
        }
        Ok(Item {
            key,
            value: None,
            args: None,
        })
    }
}

/// A setting that may be given once: its value when it was read, and how often it was written
/// (after serde's `Attr<T>`). A setting written with a wrong value is reported there, and then
/// counts as given, so that it is not also reported as missing.
pub struct Slot<T> {
    value: Option<T>,
    times: usize,
}

impl<T> Default for Slot<T> {
    fn default() -> Self {
        Slot {
            value: None,
            times: 0,
        }
    }
}

impl<T> Slot<T> {
    /// Records the setting `key` with its value (`None` when the value was wrong and reported);
    /// a second value is an error at `key`.
    pub fn set(&mut self, cx: &mut Ctxt, key: &Ident, value: Option<T>) {
        self.times += 1;
        if self.value.is_some() {
            cx.error(key.span(), format!("`{key}` is given twice"));
        }
        if value.is_some() {
            self.value = value;
        }
    }

    /// Whether the setting was written at all (with a right or a wrong value).
    pub fn given(&self) -> bool {
        self.times > 0
    }

    /// How many times the setting was written.
    pub fn times(&self) -> usize {
        self.times
    }

    /// The value, when one was read.
    pub fn get(self) -> Option<T> {
        self.value
    }
}

/// The span of an argument's first token.
pub fn arg_span(a: &Arg) -> Span {
    match a {
        Arg::Flag(i) => i.span(),
        Arg::KeyValue(k, _) => k.span(),
        Arg::Positional(e) => e.span(),
    }
}

/// Splits `item(NAME, ...)` into its name and the remaining arguments.
pub fn leading_name(
    cx: &mut Ctxt,
    item: &Ident,
    args: Vec<Arg>,
    example: &str,
) -> Option<(Ident, Vec<Arg>)> {
    let mut it = args.into_iter();
    match it.next() {
        Some(Arg::Flag(name)) => Some((name, it.collect())),
        Some(other) => {
            cx.error(
                arg_span(&other),
                format!("the first setting of `{item}` is its name: `{example}`"),
            );
            None
        }
        None => {
            cx.error(item.span(), format!("`{item}` needs a name: `{example}`"));
            None
        }
    }
}

/// "unknown setting `k` for `item`: expected one of ...", with a suggestion.
pub fn unknown_key(cx: &mut Ctxt, item: &str, key: &Ident, allowed: &[&str]) {
    let k = key.to_string();
    cx.error(
        key.span(),
        format!(
            "unknown setting `{k}` for `{item}`: expected one of {}{}",
            allowed.join(", "),
            suggestion(&k, allowed.iter().copied())
        ),
    );
}

/// `arg`, or for a `key = value` whose key is not in `allowed` the error and, when the key is a
/// likely typo of an allowed one, the argument under that key (so the item is read as meant and
/// does not also report the setting as missing).
pub fn known_key(cx: &mut Ctxt, item: &str, arg: Arg, allowed: &[&str]) -> Option<Arg> {
    match arg {
        Arg::KeyValue(k, v) if !allowed.iter().any(|a| k == a) => {
            unknown_key(cx, item, &k, allowed);
            let meant = did_you_mean(&k.to_string(), allowed.iter().copied())?;
            Some(Arg::KeyValue(Ident::new(meant, k.span()), v))
        }
        arg => Some(arg),
    }
}

/// A plain name given as a value (`parent = base`); `what` names what is expected.
pub fn ident_value(cx: &mut Ctxt, v: &Expr, what: &str) -> Option<Ident> {
    if let Expr::Path(p) = v {
        if let Some(id) = p.path.get_ident() {
            return Some(id.clone());
        }
    }
    cx.error_spanned(v, format!("expected {what}"));
    None
}

/// `[a, b, c]`.
pub fn vec3(cx: &mut Ctxt, v: &Expr) -> Option<Vec3> {
    let Expr::Array(arr) = v else {
        cx.error_spanned(v, "expected three values in brackets: `[x, y, z]`");
        return None;
    };
    if arr.elems.len() != 3 {
        cx.error_spanned(
            arr,
            format!(
                "expected three values `[x, y, z]`, found {}",
                arr.elems.len()
            ),
        );
        return None;
    }
    let parsed: Vec<Option<RawExpr>> = arr.elems.iter().map(|e| expr::parse(cx, e)).collect();
    let mut it = parsed.into_iter();
    let (a, b, c) = (it.next()??, it.next()??, it.next()??);
    Some(Vec3 {
        items: [a, b, c],
        span: arr.span(),
    })
}

/// `[a, b]`: two frame or link names, the value of `key` (`frames`, `between`).
pub fn frame_pair(cx: &mut Ctxt, v: &Expr, key: &str) -> Option<(Ident, Ident)> {
    if let Expr::Array(arr) = v {
        if arr.elems.len() == 2 {
            let a = ident_value(cx, &arr.elems[0], "a frame or link name");
            let b = ident_value(cx, &arr.elems[1], "a frame or link name");
            return Some((a?, b?));
        }
        let n = arr.elems.len();
        let first = match arr.elems.first() {
            Some(Expr::Path(p)) => p.path.get_ident().map(|i| i.to_string()),
            _ => None,
        };
        let fix = match (n, first) {
            (1, Some(f)) => format!("`{key} = [{f}, <frame or link>]`"),
            _ => format!("`{key} = [a, b]`"),
        };
        cx.error_spanned(
            v,
            format!("expected two frames or links, found {n}: write {fix}"),
        );
        return None;
    }
    cx.error_spanned(v, "expected two frames: `[a, b]`");
    None
}
