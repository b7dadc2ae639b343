//! The one place where numbers become tokens.
//!
//! Constants pass through the scalar conversion `num(v)` (bound in each function to
//! `__cs::math::num::<T>`), so generated code works for any scalar and never carries a suffixed
//! literal. Negative values are never emitted bare: callers print the sign as an operator, so
//! `-1.5f64.cos()`-style precedence traps cannot arise.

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
    let mut text = format!("{v:?}");
    if !text.contains('.') && !text.contains('e') {
        text.push_str(".0");
    }
    let lit = text
        .parse::<Literal>()
        .unwrap_or_else(|_| Literal::f64_unsuffixed(v));
    quote!(#num(#lit))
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
