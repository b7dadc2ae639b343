//! What the derive writes after an error besides the `compile_error!`s: the robot's items with
//! placeholder types, so that code using the robot does not add a cascade of "no method named
//! ..." errors to the one that matters (after thiserror's and clap's dummies). It never runs:
//! the crate does not compile while the `compile_error!` stands.

use proc_macro2::TokenStream;
use quote::quote;

/// Placeholder inherent items for `input`.
pub fn dummy(input: &syn::DeriveInput) -> TokenStream {
    let name = &input.ident;
    let (impl_generics, ty_generics, where_clause) = input.generics.split_for_impl();
    let unreachable = quote!(::core::unreachable!(
        "constrained-statics: the robot description has errors"
    ));
    let methods = [
        "potential",
        "gravity_torque",
        "gravity_stiffness",
        "constraints",
        "contact_normals",
        "constraint_jacobian",
    ]
    .map(|m| syn::Ident::new(m, proc_macro2::Span::call_site()));
    let frame_methods = ["frame_position", "frame_rotation", "frame_jacobian"]
        .map(|m| syn::Ident::new(m, proc_macro2::Span::call_site()));
    quote! {
        #[allow(dead_code, unused_variables, clippy::all)]
        const _: () = {
            impl #impl_generics #name #ty_generics #where_clause {
                pub const DOF: usize = 0;
                pub const CONSTRAINTS: usize = 0;
                pub const JOINT_NAMES: &'static [&'static str] = &[];
                pub const FRAME_NAMES: &'static [&'static str] = &[];
                pub const CONSTRAINT_NAMES: &'static [&'static str] = &[];
                pub const FORMULAS_TEXT: &'static str = "";
                pub const FORMULAS_LATEX: &'static str = "";
                pub fn frame<F>(name: &str) -> ::core::option::Option<F> { #unreachable }
                #(pub fn #methods<Q, R>(&self, q: Q) -> R { #unreachable })*
                #(pub fn #frame_methods<F, Q, R>(&self, f: F, q: Q) -> R { #unreachable })*
                pub fn constraint_curvature<Q, L, R>(&self, q: Q, lambda: L) -> R { #unreachable }
                pub fn wrench_torque<Q, W, R>(&self, q: Q, wrenches: W) -> R { #unreachable }
                pub fn wrench_stiffness<Q, W, R>(&self, q: Q, wrenches: W) -> R { #unreachable }
                pub fn actuator_torque<Q, W, L, R>(&self, q: Q, wrenches: W, lambda: L) -> R { #unreachable }
                pub fn evaluate<Q, W, L, R>(&self, q: Q, wrenches: W, lambda: L) -> R { #unreachable }
            }
        };
    }
}
