//! How the robot's base meets the world:
//!
//! ```text
//! base = fixed | floating                      the root link fixed to the world (the default)
//!                                              or free: its pose is an argument at run time
//! joint(NAME, floating, child = ROOT)          the same as `base = floating`, naming the joint
//! ```
//!
//! `base = floating` applies to every source (attributes, `urdf = ...`, `mjcf = ...`); a URDF
//! `floating` joint and an MJCF `<freejoint>` say it in the file.

use super::args::Syntax;
use super::tree::RawJoint;
use crate::ctxt::Ctxt;
use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{Expr, Ident};

/// The base items of the attributes, unresolved.
#[derive(Clone, Debug, Default)]
pub struct RawBase {
    /// `base = floating` (its span) or `base = fixed` (`None` with `fixed` set).
    pub floating: Option<Span>,
    /// `base = fixed`, written out.
    pub fixed: Option<Span>,
    /// `joint(NAME, floating, ...)` items, checked in `check` (at most one, at the root).
    pub joints: Vec<RawJoint>,
}

impl RawBase {
    /// Whether a floating base was asked for in the attributes.
    pub fn is_floating(&self) -> bool {
        self.floating.is_some() || !self.joints.is_empty()
    }
}

/// Parses `base = fixed | floating`.
pub fn item(cx: &mut Ctxt, key: &Ident, value: Option<Syntax>, raw: &mut RawBase) {
    let Some(v) = value else {
        cx.error(
            key.span(),
            "write `base = floating` (the root link is free, its pose an argument) or `base = fixed` (the default)",
        );
        return;
    };
    let word = match &*v {
        Expr::Path(p) if p.path.is_ident("floating") => Some(true),
        Expr::Path(p) if p.path.is_ident("fixed") => Some(false),
        _ => None,
    };
    match word {
        Some(_) if raw.floating.is_some() || raw.fixed.is_some() => {
            cx.error_spanned(&v, "`base` is given twice")
        }
        Some(true) => raw.floating = Some(v.span()),
        Some(false) => raw.fixed = Some(v.span()),
        None => cx.error_spanned(
            &v,
            "expected `base = floating` (the root link is free: its pose is an argument of the generated functions) or `base = fixed` (the root link is fixed to the world; the default)",
        ),
    }
}
