//! The derive of [constrained-statics](https://docs.rs/constrained-statics). Use the facade
//! crate, which documents the attribute grammar and the generated API.
//!
//! Data flows one way through the stages; each is a module (or folder) that imports only from
//! the stages above it and from the shared modules (`python3 statics-macros/tools/modules.py`
//! lists the imports and checks this):
//!
//! ```text
//! syn::DeriveInput (the struct and its #[statics(...)] attributes)
//!    │
//!    ├─ parse/         ──▶ parse::RawRobot      every item as written, spans kept, nothing resolved
//!    ├─ urdf/          ──▶ urdf::Source         the file `urdf = "..."` names, read into a
//!    │                                          urdf::desc::Description (or file:line:col messages)
//!    ├─ mjcf/          ──▶ mjcf::Source         the file `mjcf = "..."` names and its includes,
//!    │                                          read into a mjcf::desc::Description
//!    ├─ check/         ──▶ model::Model         names resolved, one tree, expressions lowered;
//!    │                                          every mistake collected in ctxt::Ctxt
//!    ├─ kinematics.rs  ──▶ kinematics::Kinematics  symbolic poses, joint axes, lever arms
//!    ├─ statics.rs     ──▶ statics::Symbolic    V, g, ∂g/∂q, poses, Jacobians, φ, J_φ, ... as
//!    │                                          nodes of one sym::Graph
//!    └─ emit/          ──▶ TokenStream          the impls, rendered from emit/methods.rs
//!
//! after an error: compile_error!s (ctxt) + placeholder impls (emit/dummy.rs)
//! ```
//!
//! Shared by the stages: `ctxt` (error collection, did-you-mean), `geometry` (numeric
//! rotations), `sym` (the expression engine), `model` (the validated model's types).
//! `ARCHITECTURE.md` at the workspace root says where each kind of change goes.

mod check;
mod ctxt;
mod emit;
mod geometry;
mod kinematics;
mod mjcf;
mod model;
mod parse;
mod recursive;
mod regressor;
mod statics;
mod sym;
mod urdf;

#[cfg(test)]
mod tests;

use proc_macro2::TokenStream;
use quote::quote;

/// Derives the closed-form statics of a robot described by `#[statics(...)]` attributes.
///
/// See the `constrained-statics` crate for the grammar and the generated API.
#[proc_macro_derive(ConstrainedStatics, attributes(statics))]
pub fn derive_constrained_statics(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    if let Some(again) = derived_again(&input) {
        // The later derive writes the robot (or its errors): this one only says so, so that
        // the two do not define every item twice.
        let message = format!(
            "`ConstrainedStatics` is derived twice on `{}`: remove one of the derives",
            input.ident
        );
        return syn::Error::new_spanned(again, message)
            .to_compile_error()
            .into();
    }
    let base_dir = std::env::var_os("CARGO_MANIFEST_DIR").map(std::path::PathBuf::from);
    expand(&input, base_dir.as_deref()).into()
}

/// The generated code, or `compile_error!`s. Never panics on any input.
pub(crate) fn expand(input: &syn::DeriveInput, base_dir: Option<&std::path::Path>) -> TokenStream {
    match generate(input, base_dir) {
        Ok(Expansion {
            generated,
            krate,
            track,
        }) => {
            let tokens = generated.tokens;
            quote! {
                #track
                const _: () = {
                    #[allow(unused_imports)]
                    use #krate::__private as __cs;
                    #tokens
                };
            }
        }
        Err(errors) => {
            let dummy = emit::dummy::dummy(input);
            quote!(#errors #dummy)
        }
    }
}

/// The path of a later `#[derive(..., ConstrainedStatics)]` on the same struct: rustc passes a
/// derive the attributes after its own `#[derive(...)]` (not that one), so the first of two
/// derives in separate attributes sees the second. Two in one list, `#[derive(ConstrainedStatics,
/// ConstrainedStatics)]`, get the same input and neither can tell that the other exists (rustc
/// then reports every item twice). Checked at the entry only: the tests pass `expand` structs
/// with their own derive attribute.
fn derived_again(input: &syn::DeriveInput) -> Option<syn::Path> {
    input
        .attrs
        .iter()
        .filter(|a| a.path().is_ident("derive"))
        .filter_map(|a| {
            a.parse_args_with(
                syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated,
            )
            .ok()
        })
        .flatten()
        .find(|p| {
            p.segments
                .last()
                .is_some_and(|s| s.ident == "ConstrainedStatics")
        })
}

/// What a successful derive writes.
pub(crate) struct Expansion {
    /// The robot's items.
    pub generated: emit::robot::Generated,
    /// The path of the facade crate (`::constrained_statics` unless renamed).
    pub krate: TokenStream,
    /// The `include_bytes!`s that make Cargo track the URDF or MJCF files (empty without one).
    pub track: TokenStream,
}

/// Every stage up to the generated items, or the `compile_error!`s.
pub(crate) fn generate(
    input: &syn::DeriveInput,
    base_dir: Option<&std::path::Path>,
) -> Result<Expansion, TokenStream> {
    let mut cx = ctxt::Ctxt::new();
    let raw = parse::robot(&mut cx, input);
    let source = raw
        .urdf
        .path
        .as_ref()
        .map(|path| urdf::read(&path.value(), base_dir));
    // Makes Cargo rebuild when the URDF file changes (also after an error in it).
    let mut track = source
        .as_ref()
        .map(|s| urdf::tracking(&s.resolved))
        .unwrap_or_default();
    let mjcf_source = raw
        .mjcf
        .path
        .as_ref()
        .map(|path| mjcf::read(&path.value(), base_dir));
    // The MJCF file and every file it includes.
    if let Some(s) = &mjcf_source {
        track.extend(mjcf::tracking(&s.resolved));
    }
    let model = check::check_files(
        &mut cx,
        &raw,
        source.as_ref(),
        mjcf_source.as_ref(),
        input.ident.span(),
    );
    if let Some(errors) = cx.into_compile_errors() {
        return Err(quote!(#errors #track));
    }
    let Some(model) = model else {
        return Err(
            quote!(::core::compile_error!("constrained-statics: the robot description is invalid");),
        );
    };
    let sym = statics::build(&model);
    let generated = emit::robot::generate(&input.ident, raw.scalar.as_ref(), &model, &sym);
    let krate = match raw.krate {
        Some(path) => quote!(#path),
        None => quote!(::constrained_statics),
    };
    Ok(Expansion {
        generated,
        krate,
        track,
    })
}
