//! Which form of code the derive writes for the functions that can be loops:
//!
//! ```text
//! form = straight | recursive      straight-line code, or loops over tables of constants
//!                                  (`gravity_torque` and the frame functions); without the
//!                                  item the derive chooses by each function's size
//! ```

use super::args::Syntax;
use crate::ctxt::Ctxt;
use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{Expr, Ident};

/// `form = ...`, unresolved: the word and its span.
#[derive(Clone, Copy, Debug)]
pub enum RawForm {
    Straight,
    Recursive(Span),
}

/// Parses `form = straight | recursive`.
pub fn item(cx: &mut Ctxt, key: &Ident, value: Option<Syntax>, raw: &mut Option<RawForm>) {
    let expected = "`form = recursive` (loops over tables of constants: small code for long chains) or `form = straight` (straight-line code); leave it out to let the derive choose by size";
    let Some(v) = value else {
        cx.error(key.span(), format!("write {expected}"));
        return;
    };
    let form = match &*v {
        Expr::Path(p) if p.path.is_ident("straight") => Some(RawForm::Straight),
        Expr::Path(p) if p.path.is_ident("recursive") => Some(RawForm::Recursive(v.span())),
        _ => None,
    };
    match form {
        Some(_) if raw.is_some() => cx.error_spanned(&v, "`form` is given twice"),
        Some(f) => *raw = Some(f),
        None => cx.error_spanned(&v, format!("expected {expected}")),
    }
}
