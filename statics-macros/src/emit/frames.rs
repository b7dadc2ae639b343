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

use super::codegen::{usize_lit, Codegen, Inputs, Layout};
use super::methods::{widest, FramePart};
use super::recursive::{jacobian_body, pose_body};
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

/// Which poses the frame functions compute: the fixed base's, or a floating base's world
/// poses with `6 + n` Jacobian columns (functions named `floating_...`, reading `base`).
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Poses {
    Fixed,
    Floating,
}

/// Short private names for the per-frame methods' types (items of the derive's `const _`
/// block, so invisible outside it), which keep each signature on one line; a floating base's
/// (`__B`, its pose, and `__JV`, a `6 × (6 + n)` Jacobian) only when the base floats.
pub fn aliases(
    dof: &proc_macro2::Literal,
    velocities: Option<&proc_macro2::Literal>,
) -> TokenStream {
    let floating = velocities.map(|v| {
        quote! {
            type __B<T> = __cs::nalgebra::Isometry3<T>;
            type __JV<T> = __cs::nalgebra::SMatrix<T, 6, #v>;
        }
    });
    quote! {
        type __Q<T> = __cs::nalgebra::SVector<T, #dof>;
        type __P<T> = __cs::nalgebra::Vector3<T>;
        type __R<T> = __cs::nalgebra::Matrix3<T>;
        type __J<T> = __cs::nalgebra::SMatrix<T, 6, #dof>;
        #floating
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
    pub fn frame_functions(&mut self, sig: &Signature, which: Poses) -> FrameFunctions {
        let sym = self.sym;
        // The frames with functions, each under its `FrameId` index (its place in the list).
        let public = &self.model.public_frames;
        let frame_names = self.model.public_frame_names();
        let floating = which == Poses::Floating;
        let none = Inputs {
            base: floating,
            ..Inputs::NONE
        };
        let (generics, t) = (sig.method_generics, sig.scalar);
        let frames = match (&sym.floating, which) {
            (Some(f), Poses::Floating) => &f.frames,
            _ => &sym.frames,
        };
        let prefix = if floating { "floating_" } else { "" };
        let n = sym.vars.coords + if floating { 6 } else { 0 };
        let count = frame_names.len();
        // Poses of every frame, then Jacobians (the order of OPERATION_COUNTS).
        let mut poses = Vec::with_capacity(count);
        for (&f, name) in public.iter().zip(&frame_names) {
            let frame = &frames[f];
            let mut roots: Vec<Id> = frame.rotation.iter().flatten().copied().collect();
            roots.extend(frame.position);
            let fname = format!("{prefix}frame_pose({name})");
            let straight = self.body(&fname, &roots, none, |r| {
                let rows = r[..9].chunks(3).map(|row| quote!([#(#row),*]));
                let p = &r[9..];
                quote!((__cs::math::matrix([#(#rows),*]), __cs::math::vector([#(#p),*])))
            });
            poses.push(match which {
                Poses::Fixed => {
                    self.recursive_instead(&fname, straight, |t| Some(pose_body(t, &t.chains[f])))
                }
                Poses::Floating => straight,
            });
        }
        let mut jacobians = Vec::with_capacity(count);
        for (&f, name) in public.iter().zip(&frame_names) {
            let jacobian = frames[f].jacobian.concat();
            let fname = format!("{prefix}frame_jacobian({name})");
            let layout = if floating {
                Layout::Columns
            } else {
                Layout::Rows
            };
            let straight = self.matrix_in(&fname, jacobian, (6, n, layout), none);
            jacobians.push(match which {
                Poses::Fixed => self
                    .recursive_instead(&fname, straight, |t| Some(jacobian_body(t, &t.chains[f]))),
                Poses::Floating => straight,
            });
        }
        let mut methods = TokenStream::new();
        let mut arms: [Vec<TokenStream>; 3] = Default::default();
        for (f, (pose, jacobian)) in poses.iter().zip(&jacobians).enumerate() {
            let pose_fn = format_ident!("__{}frame_pose_{}", prefix, f);
            let jacobian_fn = format_ident!("__{}frame_jacobian_{}", prefix, f);
            let name = &frame_names[f];
            let pose_inline = self.inline_hint(&format!("{prefix}frame_pose({name})"));
            let jacobian_inline = self.inline_hint(&format!("{prefix}frame_jacobian({name})"));
            let (base_arg, base, jacobian_type) = if floating {
                (quote!(base: &__B<#t>,), quote!(base,), quote!(__JV<#t>))
            } else {
                (quote!(), quote!(), quote!(__J<#t>))
            };
            // Each body in the closure `Real::in_widest_registers` runs (see `methods::inherent`);
            // the public methods that match on the frame are not wrapped themselves, so that
            // for `f64` they are the code they were (wrapped, LLVM inlined the match into its
            // callers, and the Panda's flange Jacobian took 1.6 ns longer).
            let (pose, jacobian) = (widest(t, pose), widest(t, jacobian));
            methods.extend(quote! {
                #pose_inline
                fn #pose_fn #generics(&self, #base_arg q: &__Q<#t>) -> (__R<#t>, __P<#t>) { #pose }
                #jacobian_inline
                fn #jacobian_fn #generics(&self, #base_arg q: &__Q<#t>) -> #jacobian_type { #jacobian }
            });
            // The last frame is the `_` arm: there is no unreachable default.
            let pattern = if f + 1 == count {
                quote!(_)
            } else {
                let i = usize_lit(f);
                quote!(#i)
            };
            arms[0].push(quote!(#pattern => self.#pose_fn(#base q).1,));
            arms[1].push(quote!(#pattern => self.#pose_fn(#base q).0,));
            arms[2].push(quote!(#pattern => self.#jacobian_fn(#base q),));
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
