//! What the derive writes after an error besides the `compile_error!`s: the robot's items with
//! placeholder types, so that code using the robot does not add a cascade of "no method named
//! ..." errors to the one that matters (after thiserror's and clap's dummies). It never runs:
//! the crate does not compile while the `compile_error!` stands.

use super::methods::{dummy_generics, Types, METHODS};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// Placeholder inherent items for `input`, and the `ConstrainedStatics` trait for every shape.
///
/// The methods have the real signatures with the dimensions left generic, so that they are
/// inferred from the arguments (`q` gives `N`, the wrenches `W`, the multipliers `K`) and
/// `let tau = robot.gravity_torque(&q); tau[0]` type-checks as it would without the error.
pub fn dummy(input: &syn::DeriveInput) -> TokenStream {
    let name = &input.ident;
    let (impl_generics, ty_generics, where_clause) = input.generics.split_for_impl();
    let cs = facade(input);
    let p = quote!(#cs::__private);
    let unreachable = quote!(::core::unreachable!(
        "constrained-statics: the robot description has errors"
    ));
    // Types with the dimensions as const parameters, named so as not to clash with the
    // struct's.
    let types = Types {
        private: p.clone(),
        scalar: quote!(__T),
        n: quote!(__N),
        k: quote!(__K),
        w: quote!(__W),
        p: quote!(0),
        b: quote!(0),
        v: quote!(__N),
    };
    let methods = METHODS.iter().map(|m| {
        let (method, generics, sig) = (
            format_ident!("{}", m.name),
            dummy_generics(m, &p),
            types.signature(m),
        );
        quote!(pub fn #method #generics #sig { #unreachable })
    });
    let trait_methods = METHODS.iter().filter(|m| m.in_trait).map(|m| {
        let (method, sig) = (format_ident!("{}", m.name), types.signature(m));
        quote!(fn #method #sig { #unreachable })
    });
    // The trait, for code generic over robots; a struct with type parameters keeps them.
    let trait_generics = {
        let mut generics = input.generics.clone();
        generics.params.push(syn::parse_quote!(const __N: usize));
        generics.params.push(syn::parse_quote!(const __K: usize));
        generics.params.push(syn::parse_quote!(const __W: usize));
        generics.params.push(syn::parse_quote!(__T: #p::Real));
        generics
    };
    let (trait_impl_generics, _, _) = trait_generics.split_for_impl();
    quote! {
        #[allow(dead_code, unused_variables, clippy::all)]
        const _: () = {
            impl #impl_generics #name #ty_generics #where_clause {
                pub const DOF: usize = 0;
                pub const CONSTRAINTS: usize = 0;
                pub const JOINT_NAMES: &'static [&'static str] = &[];
                pub const JOINT_LIMITS: &'static [#p::JointLimits] = &[];
                pub const FRAME_NAMES: &'static [&'static str] = &[];
                pub const CONSTRAINT_NAMES: &'static [&'static str] = &[];
                pub const UNILATERAL: &'static [bool] = &[];
                pub const WRENCH_FRAMES: &'static [&'static str] = &[];
                pub const SPRING_NAMES: &'static [&'static str] = &[];
                pub const INERTIAL_PARAMETERS: &'static [&'static str] = &[];
                pub const BASE_PARAMETERS: &'static [&'static str] = &[];
                pub const FORMULAS_TEXT: &'static str = "";
                pub const FORMULAS_LATEX: &'static str = "";
                pub const MODEL_REPORT: &'static str = "";
                pub const OPERATION_COUNTS: &'static [(&'static str, #p::OperationCount)] = &[];
                pub fn formulas(notation: #p::Notation) -> &'static str { #unreachable }
                pub fn frame(name: &str) -> ::core::option::Option<#p::FrameId<Self>> { #unreachable }
                #(#methods)*
            }

            impl #trait_impl_generics #p::ConstrainedStatics<__N, __K, __W, __T> for #name #ty_generics #where_clause {
                const JOINT_NAMES: [&'static str; __N] = [""; __N];
                const JOINT_LIMITS: [#p::JointLimits; __N] = [#p::JointLimits::UNBOUNDED; __N];
                const FRAME_NAMES: &'static [&'static str] = &[];
                const CONSTRAINT_NAMES: [&'static str; __K] = [""; __K];
                const UNILATERAL: [bool; __K] = [false; __K];
                const WRENCH_FRAMES: [&'static str; __W] = [""; __W];
                fn frame(name: &str) -> ::core::option::Option<#p::FrameId<Self>> { #unreachable }
                #(#trait_methods)*
            }
        };
    }
}

/// The facade's path: `crate = "..."` when an attribute gives it (read leniently, since the
/// attributes have errors), `::constrained_statics` otherwise.
fn facade(input: &syn::DeriveInput) -> TokenStream {
    for attr in input.attrs.iter().filter(|a| a.path().is_ident("statics")) {
        let Ok(list) = attr.meta.require_list() else {
            continue;
        };
        let tokens: Vec<proc_macro2::TokenTree> = list.tokens.clone().into_iter().collect();
        for win in tokens.windows(3) {
            let [proc_macro2::TokenTree::Ident(k), proc_macro2::TokenTree::Punct(eq), proc_macro2::TokenTree::Literal(lit)] =
                win
            else {
                continue;
            };
            if k != "crate" || eq.as_char() != '=' {
                continue;
            }
            let lit = syn::Lit::new(lit.clone());
            if let syn::Lit::Str(s) = lit {
                if let Ok(path) = s.parse::<syn::Path>() {
                    return quote!(#path);
                }
            }
        }
    }
    quote!(::constrained_statics)
}
