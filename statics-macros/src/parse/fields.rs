//! The struct itself: its named fields are the robot's parameters, all `f64` or all of one
//! scalar type parameter (`struct Arm<T> { l1: T }`).

use crate::ctxt::Ctxt;
use syn::Ident;

/// A struct field used as a parameter.
#[derive(Clone, Debug)]
pub struct RawParam {
    pub name: Ident,
}

/// The struct's scalar type parameter (if it is generic) and its parameters.
#[derive(Default)]
pub struct Fields {
    pub scalar: Option<Ident>,
    pub params: Vec<RawParam>,
}

/// Reads the generics and the fields of `input`.
pub fn fields(cx: &mut Ctxt, input: &syn::DeriveInput) -> Fields {
    let mut raw = Fields::default();
    // Either `f64` fields, or one scalar type parameter `T` that every field has.
    let params = &input.generics.params;
    let mut generics_ok = true;
    match params.iter().collect::<Vec<_>>().as_slice() {
        [] => {}
        [syn::GenericParam::Type(t)] if t.bounds.is_empty() && t.default.is_none() => {
            raw.scalar = Some(t.ident.clone());
        }
        [syn::GenericParam::Type(t)] if t.default.is_none() => {
            generics_ok = false;
            let (name, ty) = (&input.ident, &t.ident);
            cx.error_spanned(
                &t.bounds,
                format!("remove the bounds on `{ty}`: write `struct {name}<{ty}>`; the derive adds `{ty}: Real` itself"),
            );
        }
        _ => {
            generics_ok = false;
            cx.error_spanned(
            params,
            "a robot struct has either `f64` fields, or one scalar type parameter that all its fields share (`struct Arm<T> { l1: T }`), with no bounds: the derive adds `T: Real`",
            )
        }
    }
    if let Some(w) = &input.generics.where_clause {
        cx.error_spanned(
            w,
            "a robot struct takes no `where` clause: the derive adds `T: Real` itself",
        );
    }
    let fields = match &input.data {
        syn::Data::Struct(s) => &s.fields,
        syn::Data::Enum(e) => {
            cx.error(e.enum_token.span, "`ConstrainedStatics` is derived on a struct whose named `f64` fields are the robot's parameters, not on an enum");
            return raw;
        }
        syn::Data::Union(u) => {
            cx.error(
                u.union_token.span,
                "`ConstrainedStatics` is derived on a struct, not on a union",
            );
            return raw;
        }
    };
    match fields {
        syn::Fields::Named(named) => {
            for f in &named.named {
                let Some(name) = f.ident.clone() else { continue };
                // A helper attribute is accepted by rustc on a field too, where the derive
                // would not read it.
                for attr in f.attrs.iter().filter(|a| a.path().is_ident("statics")) {
                    cx.error_spanned(
                        attr,
                        format!(
                            "`#[statics]` belongs on the struct, not on a field: move it above `struct {}`",
                            input.ident
                        ),
                    );
                }
                let ok = match &raw.scalar {
                    Some(t) => matches!(&f.ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident(t)),
                    None => is_f64(&f.ty),
                };
                if !ok && generics_ok {
                    let message = match &raw.scalar {
                        Some(t) => format!("parameter `{name}` must be of the scalar type `{t}` (every field of a robot struct is a parameter)"),
                        None => format!("parameter `{name}` must be an `f64` (every field of a robot struct is a parameter): write `{name}: f64`, or make the struct generic over its scalar, `struct {}<T> {{ {name}: T, .. }}`", input.ident),
                    };
                    cx.error_spanned(&f.ty, message);
                }
                raw.params.push(RawParam { name });
            }
        }
        syn::Fields::Unit => {}
        syn::Fields::Unnamed(u) => cx.error_spanned(
            u,
            "parameters must be named fields (`struct Arm { l1: f64 }`), so expressions can refer to them",
        ),
    }
    raw
}

fn is_f64(ty: &syn::Type) -> bool {
    matches!(ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident("f64"))
}
