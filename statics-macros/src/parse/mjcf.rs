//! The MJCF item of `#[statics(...)]`:
//!
//! ```text
//! mjcf = "path/to/robot.xml"                  relative to the crate's Cargo.toml directory
//! ```

use super::args::Syntax;
use crate::ctxt::Ctxt;
use syn::{Expr, Ident, Lit};

/// The MJCF item of the attributes, unresolved.
#[derive(Clone, Debug, Default)]
pub struct RawMjcf {
    /// The file, as written (`mjcf = "..."`).
    pub path: Option<syn::LitStr>,
}

/// Parses `mjcf = "..."`.
pub fn item(cx: &mut Ctxt, key: &Ident, value: Option<Syntax>, raw: &mut RawMjcf) {
    let Some(v) = value else {
        cx.error(
            key.span(),
            "write the MJCF file as `mjcf = \"robots/arm.xml\"` (relative to the crate's Cargo.toml)",
        );
        return;
    };
    match string_literal(&v) {
        Some(lit) if raw.path.is_some() => {
            cx.error(lit.span(), "`mjcf` is given twice; a robot is read from one file")
        }
        Some(lit) => raw.path = Some(lit),
        None => cx.error_spanned(
            &v,
            "expected the path of an MJCF (MuJoCo XML) file as a string: `mjcf = \"robots/arm.xml\"` (relative to the crate's Cargo.toml)",
        ),
    }
}

fn string_literal(v: &Expr) -> Option<syn::LitStr> {
    match v {
        Expr::Lit(l) => match &l.lit {
            Lit::Str(s) => Some(s.clone()),
            _ => None,
        },
        Expr::Group(g) => string_literal(&g.expr),
        _ => None,
    }
}
