//! The frame functions: two hidden methods per frame, its pose (orientation and origin
//! together) and its Jacobian, and the public `frame_position`, `frame_rotation` and
//! `frame_jacobian`, which dispatch on the frame.
//!
//! One function per frame keeps every function the compiler checks and optimises as large as
//! one frame's expressions: a single `match` holding all frames of an n-joint chain grows as n²
//! and, at n = 32, needs more memory to compile than a workstation has. Origin and orientation
//! share one function because the origin needs the orientations of the links before it anyway
//! (the frame's own costs one more rotation product), which halves what the compiler reads for
//! a long chain; once inlined, the part a caller does not use is removed by the optimiser.

use super::codegen::{usize_lit, Codegen, Inputs};
use super::methods::FramePart;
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

impl FrameFunctions {
    /// The dispatching body of a frame method.
    pub fn body(&self, part: FramePart) -> &TokenStream {
        match part {
            FramePart::Position => &self.position,
            FramePart::Rotation => &self.rotation,
            FramePart::Jacobian => &self.jacobian,
        }
    }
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

/// Frame functions up to this many operations are always inlined into the dispatching
/// function, which then compiles to the one `match` a hand-written version would be (a call
/// per frame costs a Panda's flange Jacobian ~10%); larger ones are left to the optimiser, so
/// that a long chain's functions stay apart.
const ALWAYS_INLINE_OPERATIONS: usize = 2_000;

impl Codegen<'_> {
    /// `#[inline(always)]` for a small function, `#[inline]` otherwise.
    fn inline_hint(&self, fname: &str) -> TokenStream {
        let ops = self
            .ops
            .iter()
            .find(|(n, _)| n == fname)
            .map(|(_, o)| o.arithmetic());
        match ops {
            Some(ops) if ops <= ALWAYS_INLINE_OPERATIONS => quote!(#[inline(always)]),
            _ => quote!(#[inline]),
        }
    }

    /// The frame functions of every frame (links, then declared frames).
    pub fn frame_functions(&mut self, sig: &Signature) -> FrameFunctions {
        let sym = self.sym;
        let frame_names = self.model.frame_names();
        let none = Inputs::NONE;
        let (generics, t) = (sig.method_generics, sig.scalar);
        let n = sym.vars.coords;
        let count = frame_names.len();
        // Poses of every frame, then Jacobians (the order of OPERATION_COUNTS).
        let mut poses = Vec::with_capacity(count);
        for (f, name) in frame_names.iter().enumerate() {
            let frame = &sym.frames[f];
            let mut roots: Vec<Id> = frame.rotation.iter().flatten().copied().collect();
            roots.extend(frame.position);
            poses.push(
                self.body(&format!("frame_pose({name})"), &roots, none, |r| {
                    let rows = r[..9].chunks(3).map(|row| quote!([#(#row),*]));
                    let p = &r[9..];
                    quote!((__cs::math::matrix([#(#rows),*]), __cs::math::vector([#(#p),*])))
                }),
            );
        }
        let mut jacobians = Vec::with_capacity(count);
        for (f, name) in frame_names.iter().enumerate() {
            let jacobian = sym.frames[f].jacobian.concat();
            jacobians.push(self.matrix(&format!("frame_jacobian({name})"), jacobian, 6, n, none));
        }
        let mut methods = TokenStream::new();
        let mut arms: [Vec<TokenStream>; 3] = Default::default();
        for (f, (pose, jacobian)) in poses.iter().zip(&jacobians).enumerate() {
            let pose_fn = format_ident!("__frame_pose_{}", f);
            let jacobian_fn = format_ident!("__frame_jacobian_{}", f);
            let name = &frame_names[f];
            let pose_inline = self.inline_hint(&format!("frame_pose({name})"));
            let jacobian_inline = self.inline_hint(&format!("frame_jacobian({name})"));
            methods.extend(quote! {
                #pose_inline
                fn #pose_fn #generics(&self, q: &__Q<#t>) -> (__R<#t>, __P<#t>) { #pose }
                #jacobian_inline
                fn #jacobian_fn #generics(&self, q: &__Q<#t>) -> __J<#t> { #jacobian }
            });
            // The last frame is the `_` arm: there is no unreachable default.
            let pattern = if f + 1 == count {
                quote!(_)
            } else {
                let i = usize_lit(f);
                quote!(#i)
            };
            arms[0].push(quote!(#pattern => self.#pose_fn(q).1,));
            arms[1].push(quote!(#pattern => self.#pose_fn(q).0,));
            arms[2].push(quote!(#pattern => self.#jacobian_fn(q),));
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
