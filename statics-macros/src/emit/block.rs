//! Straight-line Rust code for a set of expressions, following a [`plan`](super::plan): every
//! binding becomes a `let` (a `sin_cos` for sine and cosine of one argument), everything else is
//! inlined with the fewest parentheses that keep the evaluation order of the DAG. The sines and
//! cosines of arguments that read no sine or cosine come first (after the sums of coordinates
//! they read), in one statement:
//! `let ([s1, s2, s23, …], [c1, c2, c23, …]) = __cs::math::sin_cos_array([q1, q2, t0, …]);`
//! (one vectorised kernel call for all the angles of a function).

use super::constant;
use super::counts::OpCount;
use super::plan::{plan, Binding};
use super::terms::{self, FACTOR, PRODUCT, SUM};
use crate::sym::{Graph, Id, Node, VarId};
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;
use std::collections::{BTreeMap, BTreeSet};

/// How variables are named in the emitted code.
pub struct VarNames {
    /// Tokens that evaluate to each variable, by variable index.
    pub tokens: Vec<TokenStream>,
    /// A short readable name per variable, used to name trigonometric bindings.
    pub short: Vec<String>,
    /// The local name of the constant conversion function.
    pub num: Ident,
}

/// The emitted statements and one expression per root.
pub struct Block {
    pub statements: Vec<TokenStream>,
    pub roots: Vec<TokenStream>,
    /// Variables the code reads.
    pub used_vars: BTreeSet<VarId>,
    pub ops: OpCount,
    /// Whether the code converts constants (and needs `num` bound).
    pub uses_constants: bool,
}

struct Emitter<'a> {
    g: &'a Graph,
    names: &'a VarNames,
    bound: BTreeMap<Id, TokenStream>,
    ops: OpCount,
    uses_constants: bool,
}

/// Emits `roots`; `reserved` are names the code must not rebind (arguments, parameters).
pub fn emit(g: &Graph, roots: &[Id], names: &VarNames, reserved: &BTreeSet<String>) -> Block {
    let plan = plan(g, roots, &names.short, reserved);
    let mut em = Emitter {
        g,
        names,
        bound: BTreeMap::new(),
        ops: OpCount::default(),
        uses_constants: false,
    };
    let mut statements = Vec::new();
    let mut names_bound: Vec<Vec<Ident>> = Vec::new();
    let (values, rest) = plan.bindings.split_at(plan.leading_values);
    let (leading, later) = rest.split_at(plan.leading_trig);
    for b in values {
        let (statement, names) = em.binding(b);
        statements.push(statement);
        names_bound.push(names);
    }
    if let Some((statement, names)) = em.trig_array(leading) {
        statements.push(statement);
        names_bound.push(names);
    }
    for b in later {
        let (statement, names) = em.binding(b);
        statements.push(statement);
        names_bound.push(names);
    }
    let roots = roots.iter().map(|&r| em.expr(r, 0)).collect();
    Block {
        statements: chunked(statements, names_bound),
        roots,
        used_vars: plan.used_vars,
        ops: em.ops,
        uses_constants: em.uses_constants,
    }
}

/// Bodies with more statements than this are written in chunks.
const MAX_FLAT_STATEMENTS: usize = 1024;
/// Statements per chunk.
const CHUNK: usize = 64;

/// Very long bodies in chunks, `let (a, b, …) = { let a = …; let b = …; …; (a, b, …) };`: every
/// `let` opens a lexical scope nested in the previous one, and LLVM's debug information
/// recurses once per level, overflowing rustc's stack at some ten thousand `let`s in a row.
/// Chunks keep the nesting at about `n / CHUNK + CHUNK`. Shorter bodies are left as they are.
fn chunked(statements: Vec<TokenStream>, names: Vec<Vec<Ident>>) -> Vec<TokenStream> {
    if statements.len() <= MAX_FLAT_STATEMENTS {
        return statements;
    }
    let mut out = Vec::new();
    let mut pairs = statements.into_iter().zip(names).peekable();
    while pairs.peek().is_some() {
        let (body, bound): (Vec<TokenStream>, Vec<Vec<Ident>>) = pairs.by_ref().take(CHUNK).unzip();
        let bound: Vec<Ident> = bound.into_iter().flatten().collect();
        out.push(quote!(let (#(#bound,)*) = { #(#body)* (#(#bound,)*) };));
    }
    out
}

fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

impl Emitter<'_> {
    /// One binding's `let`, and the names it binds.
    fn binding(&mut self, b: &Binding) -> (TokenStream, Vec<Ident>) {
        match b {
            Binding::SinCos {
                arg,
                sin,
                cos,
                sin_name,
                cos_name,
            } => {
                let arg_tokens = self.expr(*arg, 0);
                self.ops.sin_cos += 1;
                let (si, ci) = (ident(sin_name), ident(cos_name));
                self.bound.insert(*sin, quote!(#si));
                self.bound.insert(*cos, quote!(#ci));
                let statement = quote!(let (#si, #ci) = __cs::math::sin_cos(#arg_tokens););
                (statement, vec![si, ci])
            }
            Binding::Value { id, name } => {
                let value = self.expr(*id, 0);
                let ni = ident(name);
                self.bound.insert(*id, quote!(#ni));
                (quote!(let #ni = #value;), vec![ni])
            }
        }
    }

    /// The leading `sin_cos` bindings in one `sin_cos_array` statement (with two or more; one
    /// angle is a `sin_cos` call, the same kernel), and the names it binds.
    fn trig_array(&mut self, leading: &[Binding]) -> Option<(TokenStream, Vec<Ident>)> {
        let mut args = Vec::new();
        let (mut sines, mut cosines) = (Vec::new(), Vec::new());
        for b in leading {
            if let Binding::SinCos {
                arg,
                sin,
                cos,
                sin_name,
                cos_name,
            } = b
            {
                args.push(self.expr(*arg, 0));
                self.ops.sin_cos += 1;
                let (si, ci) = (ident(sin_name), ident(cos_name));
                self.bound.insert(*sin, quote!(#si));
                self.bound.insert(*cos, quote!(#ci));
                sines.push(si);
                cosines.push(ci);
            }
        }
        let statement = match args.len() {
            0 => return None,
            1 => {
                let (a, si, ci) = (&args[0], &sines[0], &cosines[0]);
                quote!(let (#si, #ci) = __cs::math::sin_cos(#a);)
            }
            _ => {
                quote!(let ([#(#sines),*], [#(#cosines),*]) = __cs::math::sin_cos_array([#(#args),*]);)
            }
        };
        Some((statement, sines.into_iter().chain(cosines).collect()))
    }

    fn expr(&mut self, id: Id, ctx: u8) -> TokenStream {
        if let Some(t) = self.bound.get(&id) {
            return t.clone();
        }
        let g = self.g;
        match g.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                self.uses_constants = true;
                let t = constant::signed(&self.names.num, v);
                if v < 0.0 && ctx > PRODUCT {
                    quote!((#t))
                } else {
                    t
                }
            }
            Node::Var(v) => self.names.tokens[v.index()].clone(),
            Node::Add(..) => self.sum(id, ctx),
            Node::Mul(a, b) => self.product(id, a, b, ctx),
            Node::Div(a, b) => {
                self.ops.divs += 1;
                let x = self.expr(a, PRODUCT);
                let y = self.expr(b, FACTOR);
                paren(quote!(#x / #y), PRODUCT, ctx)
            }
            Node::Sin(a) => {
                self.ops.trig += 1;
                let x = self.expr(a, 0);
                quote!(__cs::math::sin(#x))
            }
            Node::Cos(a) => {
                self.ops.trig += 1;
                let x = self.expr(a, 0);
                quote!(__cs::math::cos(#x))
            }
            Node::Sqrt(a) => {
                self.ops.sqrts += 1;
                let x = self.expr(a, 0);
                quote!(__cs::math::sqrt(#x))
            }
            Node::Powi(a, n) => {
                self.ops.powi += 1;
                let x = self.expr(a, 0);
                let n = proc_macro2::Literal::i32_unsuffixed(n);
                quote!(__cs::math::powi(#x, #n))
            }
        }
    }

    /// A sum, its subtracted terms written with `-`.
    fn sum(&mut self, id: Id, ctx: u8) -> TokenStream {
        let g = self.g;
        let terms = terms::signed_terms(g, id, &|i| self.bound.contains_key(&i));
        let mut out = TokenStream::new();
        for (i, (neg, t)) in terms.iter().enumerate() {
            let tok = self.term(*t, *neg);
            if i == 0 {
                if *neg {
                    self.ops.negs += 1;
                    out.extend(quote!(-#tok));
                } else {
                    out.extend(tok);
                }
            } else {
                self.ops.adds += 1;
                if *neg {
                    out.extend(quote!(- #tok));
                } else {
                    out.extend(quote!(+ #tok));
                }
            }
        }
        paren(out, SUM, ctx)
    }

    /// A product `a · b` (flattened), a leading `−1` written as a negation.
    fn product(&mut self, id: Id, a: Id, b: Id, ctx: u8) -> TokenStream {
        let g = self.g;
        if g.as_const(a) == Some(-1.0) {
            // `-a * b` is `(-a) * b`, which has the same value as `-(a * b)`.
            let inner = if matches!(g.node(b), Node::Mul(..) | Node::Div(..)) {
                PRODUCT
            } else {
                FACTOR
            };
            let t = self.expr(b, inner);
            self.ops.negs += 1;
            return paren(quote!(-#t), PRODUCT, ctx);
        }
        let factors = terms::factors(g, id, &|i| self.bound.contains_key(&i));
        let mut out = TokenStream::new();
        let mut first = true;
        for f in factors {
            let tok = match g.as_const(f) {
                Some(c) if c < 0.0 => {
                    self.uses_constants = true;
                    let m = constant::magnitude(&self.names.num, -c);
                    if first {
                        quote!(-#m)
                    } else {
                        quote!((-#m))
                    }
                }
                _ => self.expr(f, FACTOR),
            };
            if !first {
                self.ops.muls += 1;
                out.extend(quote!(*));
            }
            out.extend(tok);
            first = false;
        }
        paren(out, PRODUCT, ctx)
    }

    /// A sum's term, with its sign removed when `negated`.
    fn term(&mut self, id: Id, negated: bool) -> TokenStream {
        if !negated {
            return self.expr(id, SUM + 1);
        }
        match self.g.node(id) {
            Node::Const(bits) => {
                self.uses_constants = true;
                constant::magnitude(&self.names.num, -f64::from_bits(bits))
            }
            Node::Mul(c, t) => {
                let c = -self.g.as_const(c).unwrap_or(-1.0);
                if c == 1.0 {
                    self.expr(t, SUM + 1)
                } else {
                    self.ops.muls += 1;
                    self.uses_constants = true;
                    let m = constant::magnitude(&self.names.num, c);
                    let rest = self.expr(t, PRODUCT);
                    quote!(#m * #rest)
                }
            }
            _ => self.expr(id, SUM + 1),
        }
    }
}

fn paren(t: TokenStream, prec: u8, ctx: u8) -> TokenStream {
    if terms::needs_parens(prec, ctx) {
        quote!((#t))
    } else {
        t
    }
}
