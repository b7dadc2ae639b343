//! The one place where numbers become tokens.
//!
//! Constants are emitted as unsuffixed literals (so they take the scalar type of the expression
//! they appear in) and negative values are never emitted bare: callers print the sign as an
//! operator, so `-1.5f64.cos()`-style precedence traps cannot arise.

use proc_macro2::{Literal, TokenStream};
use quote::ToTokens;

/// Tokens for the non-negative finite constant `v`.
pub fn magnitude(v: f64) -> TokenStream {
    debug_assert!(v.is_finite() && v >= 0.0);
    let mut text = format!("{v:?}");
    if !text.contains('.') && !text.contains('e') {
        text.push_str(".0");
    }
    match text.parse::<Literal>() {
        Ok(lit) => lit.into_token_stream(),
        Err(_) => Literal::f64_unsuffixed(v).into_token_stream(),
    }
}

/// Tokens for any finite constant, parenthesised when negative.
pub fn signed(v: f64) -> TokenStream {
    if v < 0.0 {
        let m = magnitude(-v);
        quote::quote!((-#m))
    } else {
        magnitude(v)
    }
}
