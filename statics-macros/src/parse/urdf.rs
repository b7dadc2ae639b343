//! The URDF items of `#[statics(...)]`:
//!
//! ```text
//! urdf = "path/to/robot.urdf"                 relative to the crate's Cargo.toml directory
//! urdf_mass(LINK = e, "link-name" = e, ...)   link masses as expressions of struct fields
//! urdf_mimic = substitute | constraint        how <mimic> joints are modelled
//! ```

use super::args::{Arg, Syntax};
use super::expr::{self, RawExpr};
use crate::ctxt::Ctxt;
use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{Expr, Ident, Lit};

/// How `<mimic>` joints are modelled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum MimicMode {
    /// No coordinate; the mimic's value is substituted (the default).
    #[default]
    Substitute,
    /// A coordinate of its own, plus a coupling constraint row.
    Constraint,
}

/// A link whose mass is given by an expression of parameters instead of the file's value.
#[derive(Clone, Debug)]
pub struct RawMass {
    /// The URDF link name.
    pub link: String,
    /// Span of the link name in the attribute.
    pub span: Span,
    pub mass: RawExpr,
}

/// The URDF items of the attributes, unresolved.
#[derive(Clone, Debug, Default)]
pub struct RawUrdf {
    /// The file, as written (`urdf = "..."`).
    pub path: Option<syn::LitStr>,
    /// `urdf_mass(link = expr, ...)`.
    pub masses: Vec<RawMass>,
    /// `urdf_mimic = substitute | constraint`, with the span of the value.
    pub mimic: Option<(MimicMode, Span)>,
}

impl RawUrdf {
    /// Whether any URDF item was given (the robot is then read from the file).
    pub fn is_used(&self) -> bool {
        self.path.is_some() || !self.masses.is_empty() || self.mimic.is_some()
    }
}

const MASS_EXAMPLE: &str = "urdf_mass(panda_hand = m_hand)";

/// Parses one URDF item (`key` is `urdf`, `urdf_mass` or `urdf_mimic`).
pub fn item(
    cx: &mut Ctxt,
    key: &Ident,
    value: Option<Syntax>,
    args: Option<Vec<Arg>>,
    raw: &mut RawUrdf,
) {
    let k = key.to_string();
    match (k.as_str(), value, args) {
        ("urdf", Some(v), None) => match string_literal(&v) {
            Some(lit) => {
                if raw.path.is_some() {
                    cx.error(lit.span(), "`urdf` is given twice; a robot is read from one file");
                } else {
                    raw.path = Some(lit);
                }
            }
            None => cx.error_spanned(
                &v,
                "expected the path of a URDF file as a string: `urdf = \"robots/arm.urdf\"` (relative to the crate's Cargo.toml)",
            ),
        },
        ("urdf_mimic", Some(v), None) => {
            let mode = match &*v {
                Expr::Path(p) if p.path.is_ident("substitute") => Some(MimicMode::Substitute),
                Expr::Path(p) if p.path.is_ident("constraint") => Some(MimicMode::Constraint),
                _ => None,
            };
            match mode {
                Some(_) if raw.mimic.is_some() => cx.error_spanned(&v, "`urdf_mimic` is given twice"),
                Some(m) => raw.mimic = Some((m, v.span())),
                None => cx.error_spanned(
                    &v,
                    "expected `urdf_mimic = substitute` (mimic joints are no coordinates; the default) or `urdf_mimic = constraint` (coordinates tied by a constraint row)",
                ),
            }
        }
        ("urdf_mass", None, Some(args)) => {
            for a in args {
                parse_mass(cx, a, raw);
            }
        }
        ("urdf", _, _) => cx.error(
            key.span(),
            "write the URDF file as `urdf = \"robots/arm.urdf\"` (relative to the crate's Cargo.toml)",
        ),
        ("urdf_mimic", _, _) => cx.error(
            key.span(),
            "write `urdf_mimic = substitute` or `urdf_mimic = constraint`",
        ),
        _ => cx.error(
            key.span(),
            format!("`urdf_mass` takes `link = mass` pairs in parentheses: `{MASS_EXAMPLE}`"),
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

/// One `link = expr` (or `"link name" = expr`) of `urdf_mass(...)`.
fn parse_mass(cx: &mut Ctxt, a: Arg, raw: &mut RawUrdf) {
    let (link, span, value) = match a {
        Arg::KeyValue(k, v) => (k.to_string(), k.span(), v),
        Arg::Positional(mut e) if matches!(e.0, Expr::Assign(_)) => {
            let Expr::Assign(assign) = &mut e.0 else {
                return;
            };
            match string_literal(&assign.left) {
                Some(s) => (s.value(), s.span(), Syntax::take(&mut assign.right)),
                None => {
                    cx.error_spanned(
                        &assign.left,
                        format!("expected a link name, or a string for a name that is not a Rust identifier: `{MASS_EXAMPLE}`"),
                    );
                    return;
                }
            }
        }
        Arg::Flag(k) => {
            cx.error(
                k.span(),
                format!("give the mass of link `{k}` as an expression of struct fields: `urdf_mass({k} = m_{k})`"),
            );
            return;
        }
        Arg::Positional(e) => {
            cx.error_spanned(&e, format!("expected `link = mass`: `{MASS_EXAMPLE}`"));
            return;
        }
    };
    if raw.masses.iter().any(|m| m.link == link) {
        cx.error(span, format!("the mass of link `{link}` is given twice"));
        return;
    }
    if let Some(mass) = expr::parse(cx, &value) {
        raw.masses.push(RawMass { link, span, mass });
    }
}
