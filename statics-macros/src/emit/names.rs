//! Rust identifiers for the names a user writes (parameters, joints from URDF files, frames),
//! which need not be identifiers themselves.

use proc_macro2::{Ident, Span};
use std::collections::BTreeSet;

/// The identifier for a user's name: `r#type` stays raw, a name that is not an identifier
/// gets [`local_name`].
pub fn user_ident(name: &str) -> Ident {
    match name.strip_prefix("r#") {
        Some(raw) if is_identifier(&format!("r#{raw}")) => Ident::new_raw(raw, Span::call_site()),
        _ if is_identifier(name) => Ident::new(name, Span::call_site()),
        _ => Ident::new(&local_name(name), Span::call_site()),
    }
}

/// Whether `name` can be a Rust identifier as it is.
pub fn is_identifier(name: &str) -> bool {
    matches!(syn::parse_str::<Ident>(name), Ok(id) if id == name)
}

/// A readable identifier for any joint name: other characters become `_`, a leading digit gets
/// a `q_` prefix, a keyword a `_` suffix.
pub fn local_name(name: &str) -> String {
    let name = name.strip_prefix("r#").unwrap_or(name);
    let mut s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    if !s.starts_with(|c: char| c.is_alphabetic() || c == '_') {
        s.insert_str(0, "q_");
    }
    if !is_identifier(&s) {
        s.push('_');
    }
    s
}

/// `base`, or `base_2`, `base_3`, ... : the first name not yet taken.
pub fn fresh(taken: &mut BTreeSet<String>, base: &str) -> String {
    let mut name = base.to_string();
    let mut k = 2;
    while taken.contains(&name) {
        name = format!("{base}_{k}");
        k += 1;
    }
    taken.insert(name.clone());
    name
}

/// [`fresh`] as an identifier.
pub fn fresh_ident(taken: &mut BTreeSet<String>, base: &str) -> Ident {
    user_ident(&fresh(taken, base))
}
