//! The one place where numbers become tokens.
//!
//! Constants pass through the scalar conversion `num(v)` (bound in each function to
//! `__cs::math::num::<T>`), so generated code works for any scalar and never carries a suffixed
//! literal. Negative values are never emitted bare: callers print the sign as an operator, so
//! `-1.5f64.cos()`-style precedence traps cannot arise. Constants of type `f64` itself (joint
//! limits) are written by [`plain`], with the same literals.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

/// Tokens for the non-negative finite constant `v`, converted by the function `num`.
pub fn magnitude(num: &Ident, v: f64) -> TokenStream {
    if !v.is_finite() {
        // Unreachable from validated models (non-finite constants are not folded); kept total.
        return if v.is_nan() {
            quote!(#num(::core::f64::NAN))
        } else {
            quote!(#num(::core::f64::INFINITY))
        };
    }
    let lit = literal(v);
    quote!(#num(#lit))
}

/// The unsuffixed literal of a finite `v ≥ 0`, in the shortest text that reads back exactly.
fn literal(v: f64) -> Literal {
    let mut text = format!("{v:?}");
    if !text.contains('.') && !text.contains('e') {
        text.push_str(".0");
    }
    text.parse::<Literal>()
        .unwrap_or_else(|_| Literal::f64_unsuffixed(v))
}

/// Tokens for an `f64` value itself (constants of type `f64`, not of the scalar: joint
/// limits), infinities included: `1.5`, `-1.5`, `::core::primitive::f64::INFINITY`.
pub fn plain(v: f64) -> TokenStream {
    let f = quote!(::core::primitive::f64);
    match v {
        v if v.is_nan() => quote!(#f::NAN),
        f64::INFINITY => quote!(#f::INFINITY),
        f64::NEG_INFINITY => quote!(#f::NEG_INFINITY),
        v => {
            let lit = literal(v.abs());
            if v < 0.0 {
                quote!(-#lit)
            } else {
                quote!(#lit)
            }
        }
    }
}

/// Tokens for any finite constant; a negative one is `-num(v)`.
pub fn signed(num: &Ident, v: f64) -> TokenStream {
    let m = magnitude(num, v.abs());
    if v < 0.0 {
        quote!(-#m)
    } else {
        m
    }
}
