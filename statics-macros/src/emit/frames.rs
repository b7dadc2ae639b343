//! The frame functions: one hidden method per frame and quantity (origin, orientation,
//! Jacobian), and the public `frame_position`, `frame_rotation` and `frame_jacobian`, which
//! dispatch on the frame.
//!
//! One function per frame keeps every function the compiler checks and optimises as large as
//! one frame's expressions: a single `match` holding all frames of an n-joint chain grows as n²
//! and, at n = 32, needs more memory to compile than a workstation has.

use super::api::{usize_lit, Ctx, Inputs};
use crate::sym::Id;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// The three dispatching bodies and the hidden per-frame methods they call.
pub struct FrameFunctions {
    pub position: TokenStream,
    pub rotation: TokenStream,
    pub jacobian: TokenStream,
    pub methods: TokenStream,
}

/// What the per-frame methods' signatures need from the caller.
pub struct Signature<'a> {
    pub method_generics: &'a TokenStream,
    pub scalar: &'a proc_macro2::Ident,
}

/// Short private names for the per-frame methods' types (items of the derive's `const _`
/// block, so invisible outside it), which keep each signature on one line.
pub fn aliases(dof: &proc_macro2::Literal) -> TokenStream {
    quote! {
        type __Q<T> = __cs::nalgebra::SVector<T, #dof>;
        type __P<T> = __cs::nalgebra::Vector3<T>;
        type __R<T> = __cs::nalgebra::Matrix3<T>;
        type __J<T> = __cs::nalgebra::SMatrix<T, 6, #dof>;
    }
}

impl Ctx<'_> {
    /// The frame functions of every frame (links, then declared frames).
    pub fn frame_functions(&mut self, sig: &Signature) -> FrameFunctions {
        let sym = self.sym;
        let frame_names = self.model.frame_names();
        let none = Inputs::NONE;
        let (generics, t) = (sig.method_generics, sig.scalar);
        let n = sym.vars.coords;
        let count = frame_names.len();
        // Origins of every frame, then orientations, then Jacobians (the order of
        // OPERATION_COUNTS).
        let mut bodies: [Vec<TokenStream>; 3] = Default::default();
        for (f, name) in frame_names.iter().enumerate() {
            let position = &sym.frames[f].position;
            bodies[0].push(self.body(
                &format!("frame_position({name})"),
                position,
                none,
                |r| quote!(__cs::math::vector([#(#r),*])),
            ));
        }
        for (f, name) in frame_names.iter().enumerate() {
            let roots: Vec<Id> = sym.frames[f].rotation.iter().flatten().copied().collect();
            bodies[1].push(
                self.body(&format!("frame_rotation({name})"), &roots, none, |r| {
                    let rows = r.chunks(3).map(|row| quote!([#(#row),*]));
                    quote!(__cs::math::matrix([#(#rows),*]))
                }),
            );
        }
        for (f, name) in frame_names.iter().enumerate() {
            let jacobian = &sym.frames[f].jacobian;
            bodies[2].push(self.matrix(&format!("frame_jacobian({name})"), jacobian, 6, n, none));
        }
        let returns = [quote!(__P<#t>), quote!(__R<#t>), quote!(__J<#t>)];
        let mut methods = TokenStream::new();
        let mut arms: [Vec<TokenStream>; 3] = Default::default();
        for (k, what) in ["position", "rotation", "jacobian"].iter().enumerate() {
            for (f, body) in bodies[k].iter().enumerate() {
                let method = format_ident!("__frame_{}_{}", what, f);
                let ret = &returns[k];
                methods.extend(quote! {
                    #[inline]
                    fn #method #generics(&self, q: &__Q<#t>) -> #ret { #body }
                });
                // The last frame is the `_` arm: there is no unreachable default.
                let pattern = if f + 1 == count {
                    quote!(_)
                } else {
                    let i = usize_lit(f);
                    quote!(#i)
                };
                arms[k].push(quote!(#pattern => self.#method(q),));
            }
        }
        let [position, rotation, jacobian] = arms.map(|a| quote!(match f.index() { #(#a)* }));
        FrameFunctions {
            position,
            rotation,
            jacobian,
            methods,
        }
    }
}
