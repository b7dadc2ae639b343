//! The shape of a printed expression, shared by the Rust emitter (`block`) and the formula
//! printer (`formulas`): the terms of a sum with their signs, the factors of a product, and
//! the precedence levels that decide parentheses.

use crate::sym::{Graph, Id, Node};

/// Precedence of a sum.
pub const SUM: u8 = 1;
/// Precedence of a product or quotient.
pub const PRODUCT: u8 = 2;
/// Precedence of a factor (a call, a name, a parenthesised expression).
pub const FACTOR: u8 = 3;

/// Whether an expression of precedence `prec` needs parentheses where `ctx` is required.
pub fn needs_parens(prec: u8, ctx: u8) -> bool {
    prec < ctx
}

/// The terms of the sum `id`, each with whether it is subtracted (a negative constant, or a
/// product with a negative constant coefficient), opening nested sums that are not bound
/// (`is_bound`). A positive term is moved first, so the sum reads `a - b` rather than `-b + a`.
pub fn signed_terms(g: &Graph, id: Id, is_bound: &impl Fn(Id) -> bool) -> Vec<(bool, Id)> {
    let mut terms = Vec::new();
    collect_terms(g, id, is_bound, &mut terms);
    if let Some(k) = terms.iter().position(|(neg, _)| !neg) {
        terms[..=k].rotate_right(1);
    }
    terms
}

/// The terms of a sum left to right, with a stack rather than recursion (sums can be chains
/// thousands of terms long).
fn collect_terms(g: &Graph, id: Id, is_bound: &impl Fn(Id) -> bool, out: &mut Vec<(bool, Id)>) {
    let mut stack = vec![id];
    while let Some(id) = stack.pop() {
        match g.node(id) {
            Node::Add(a, b) if !is_bound(id) => stack.extend([b, a]),
            Node::Mul(c, _) if g.as_const(c).is_some_and(|c| c < 0.0) && !is_bound(id) => {
                out.push((true, id))
            }
            Node::Const(bits) if f64::from_bits(bits) < 0.0 => out.push((true, id)),
            _ => out.push((false, id)),
        }
    }
}

/// The factors of the product `id`, opening nested products that are not bound.
pub fn factors(g: &Graph, id: Id, is_bound: &impl Fn(Id) -> bool) -> Vec<Id> {
    let mut out = Vec::new();
    collect_factors(g, id, is_bound, &mut out);
    out
}

fn collect_factors(g: &Graph, id: Id, is_bound: &impl Fn(Id) -> bool, out: &mut Vec<Id>) {
    let mut stack = vec![id];
    while let Some(id) = stack.pop() {
        match g.node(id) {
            Node::Mul(a, b) if !is_bound(id) => stack.extend([b, a]),
            _ => out.push(id),
        }
    }
}
