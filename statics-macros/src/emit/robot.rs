//! The generated API of one robot: inherent constants and methods on the robot struct, and
//! the `ConstrainedStatics` impl that forwards to them, both rendered from the table of
//! [`METHODS`](super::methods::METHODS).

use super::bodies::{bodies, floating_bodies};
use super::codegen::{usize_lit, Codegen};
use super::counts::OpCount;
use super::formulas::{document, Notation};
use super::locals::Locals;
use super::methods::{forward, inherent, Types, FLOATING_METHODS, METHODS};
use crate::model::{Form, Limits, Model};
use crate::statics::Symbolic;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

/// What the derive writes for one robot.
pub struct Generated {
    /// The impls.
    pub tokens: TokenStream,
    /// Operation counts of each generated function (summed over match arms).
    #[cfg_attr(not(test), allow(dead_code))]
    pub ops: Vec<(String, OpCount)>,
    /// The formulas as plain text and LaTeX.
    #[cfg_attr(not(test), allow(dead_code))]
    pub formulas: (String, String),
}

/// The whole generated impl for the robot `name` (`scalar`: the struct's type parameter).
pub fn generate(name: &Ident, scalar: Option<&Ident>, model: &Model, sym: &Symbolic) -> Generated {
    let locals = Locals::new(model, sym);
    let formulas = [Notation::Text, Notation::Latex]
        .map(|notation| document(&name.to_string(), model, sym, &locals.vars.short, notation));
    let [text, latex] = formulas;
    let mut code = Codegen {
        model,
        sym,
        locals,
        ops: Vec::new(),
        scalar: scalar
            .cloned()
            .unwrap_or_else(|| Ident::new("T", Span::call_site())),
        generic_struct: scalar.is_some(),
        tables: (model.form != Form::Straight)
            .then(|| crate::recursive::tables(model))
            .flatten(),
        loops: false,
        widest_trig: 0,
    };
    let tokens = impls(&mut code, name, (&text, &latex));
    // Written after every body: whether any is a loop, or evaluates many angles, is known only
    // then.
    let tokens = if code.loops || code.widest_trig >= super::trig::KERNEL_FROM_ANGLES {
        super::trig::from_kernel(tokens)
    } else {
        tokens
    };
    Generated {
        tokens,
        ops: code.ops,
        formulas: (text, latex),
    }
}

/// The inherent impl and the trait impl.
fn impls(code: &mut Codegen, name: &Ident, formulas: (&str, &str)) -> TokenStream {
    let t = code.scalar.clone();
    let v = &code.sym.vars;
    let (nl, kl, wl) = (
        usize_lit(v.coords),
        usize_lit(v.constraints),
        usize_lit(v.wrench_sites),
    );
    let r = &code.sym.regressor;
    let (pl, bl) = (usize_lit(r.names.len()), usize_lit(r.base.len()));
    let vl = usize_lit(6 + v.coords);
    let floating = v.base;
    let types = Types {
        private: quote!(__cs),
        scalar: quote!(#t),
        n: quote!(#nl),
        k: quote!(#kl),
        w: quote!(#wl),
        p: quote!(#pl),
        b: quote!(#bl),
        v: quote!(#vl),
    };
    // An `f64` struct has generic methods; a generic struct a generic impl.
    let (impl_generics, self_ty, method_generics, path) = if code.generic_struct {
        let (g, s, p) = (
            quote!(<#t: __cs::Real>),
            quote!(#name<#t>),
            quote!(#name::<#t>),
        );
        (g, s, quote!(), p)
    } else {
        (
            quote!(),
            quote!(#name),
            quote!(<#t: __cs::Real>),
            quote!(#name),
        )
    };
    let bodies = bodies(code, &method_generics);
    let methods = METHODS
        .iter()
        .zip(&bodies.methods)
        .map(|(m, body)| inherent(m, &types, &method_generics, body));
    let forwards = METHODS
        .iter()
        .filter(|m| m.in_trait)
        .map(|m| forward(m, &types, &path));
    // Before the constants, so that OPERATION_COUNTS lists the floating functions too.
    let floating_impls = floating.then(|| {
        let generics = Generics {
            impl_generics: &impl_generics,
            self_ty: &self_ty,
            method_generics: &method_generics,
            path: &path,
        };
        floating_impls(code, &types, &generics)
    });
    let constants = constants(code, name, formulas);
    let frame_aliases = super::frames::aliases(&nl, floating.then_some(&vl));
    let frame_methods = bodies.frame_methods;
    let base_map = base_parameter_map(code, name);
    let reads = field_reads(code, name);
    quote! {
        #frame_aliases

        #base_map

        #reads

        #[automatically_derived]
        #[allow(unused_variables, clippy::all, clippy::pedantic, clippy::nursery)]
        impl #impl_generics #self_ty {
            #constants

            #(#methods)*

            #frame_methods
        }

        #[automatically_derived]
        impl<#t: __cs::Real> __cs::ConstrainedStatics<#nl, #kl, #wl, #t> for #self_ty {
            const JOINT_NAMES: [&'static str; #nl] = #path::JOINT_NAMES;
            const JOINT_LIMITS: [__cs::JointLimits; #nl] = #path::JOINT_LIMITS;
            const FRAME_NAMES: &'static [&'static str] = &#path::FRAME_NAMES;
            const CONSTRAINT_NAMES: [&'static str; #kl] = #path::CONSTRAINT_NAMES;
            const UNILATERAL: [bool; #kl] = #path::UNILATERAL;
            const WRENCH_FRAMES: [&'static str; #wl] = #path::WRENCH_FRAMES;
            const SPRING_NAMES: &'static [&'static str] = &#path::SPRING_NAMES;
            #[inline]
            fn frame(name: &str) -> ::core::option::Option<__cs::FrameId<Self>> { #path::frame(name) }
            #(#forwards)*
        }

        #floating_impls
    }
}

/// How the impls are written for a generic or an `f64` struct.
struct Generics<'a> {
    impl_generics: &'a TokenStream,
    self_ty: &'a TokenStream,
    method_generics: &'a TokenStream,
    path: &'a TokenStream,
}

/// A floating base's inherent methods and its `FloatingBase` impl (after every other body).
fn floating_impls(code: &mut Codegen, types: &Types, g: &Generics) -> TokenStream {
    let bodies = floating_bodies(code, g.method_generics);
    let methods = FLOATING_METHODS
        .iter()
        .zip(&bodies.methods)
        .map(|(m, body)| inherent(m, types, g.method_generics, body));
    let forwards = FLOATING_METHODS.iter().map(|m| forward(m, types, g.path));
    let frame_methods = bodies.frame_methods;
    let (impl_generics, self_ty, t) = (g.impl_generics, g.self_ty, &code.scalar);
    let v = &code.sym.vars;
    let (nl, kl, wl) = (
        usize_lit(v.coords),
        usize_lit(v.constraints),
        usize_lit(v.wrench_sites),
    );
    let vl = usize_lit(6 + v.coords);
    quote! {
        #[automatically_derived]
        #[allow(unused_variables, clippy::all, clippy::pedantic, clippy::nursery)]
        impl #impl_generics #self_ty {
            #(#methods)*

            #frame_methods
        }

        #[automatically_derived]
        impl<#t: __cs::Real> __cs::FloatingBase<#nl, #vl, #kl, #wl, #t> for #self_ty {
            #(#forwards)*
        }
    }
}

/// A read of every field where rustc's dead-code analysis sees it (a closure in the anonymous
/// const is live code, a method the user does not call is not): otherwise a field that only
/// uncalled methods read, or that no formula keeps (a mass on the base link), is "never read"
/// in the user's crate. A statement after the items of the const's block.
fn field_reads(code: &Codegen, name: &Ident) -> TokenStream {
    if code.model.params.is_empty() {
        return TokenStream::new();
    }
    let fields = code
        .model
        .params
        .iter()
        .map(|p| super::names::user_ident(p));
    let self_ty = if code.generic_struct {
        quote!(#name<f64>)
    } else {
        quote!(#name)
    };
    quote! {
        let _ = |robot: &#self_ty| {
            let _ = (#(&robot.#fields,)*);
        };
    }
}

/// `base_parameter_map()`, in `f64` (on `Name<f64>` for a generic struct): the runtime's
/// least squares over the configurations the derive sampled.
fn base_parameter_map(code: &Codegen, name: &Ident) -> TokenStream {
    let r = &code.sym.regressor;
    let v = &code.sym.vars;
    let (nl, pl, bl) = (
        usize_lit(v.coords),
        usize_lit(r.names.len()),
        usize_lit(r.base.len()),
    );
    let sl = usize_lit(r.samples.len());
    let samples = r.samples.iter().map(|q| {
        let q = q.iter().map(|&x| super::constant::plain(x));
        quote!([#(#q),*])
    });
    let base = r.base.iter().map(|&c| usize_lit(c));
    let (self_ty, call) = if code.generic_struct {
        (quote!(#name<f64>), quote!(self.gravity_regressor(&q)))
    } else {
        (quote!(#name), quote!(self.gravity_regressor::<f64>(&q)))
    };
    quote! {
        #[automatically_derived]
        impl #self_ty {
            /// The map `M` from the inertial parameters to the base parameters, `π_b = M π`, so
            /// that `gravity_regressor(q) π = base_regressor(q) (M π)` for every `q` and `π`
            /// (`BASE_PARAMETERS` names the rows). It depends on the robot's lengths, so it is
            /// computed for `self`, by least squares over the configurations the derive
            /// sampled (allocation-free; call it once, not in a control loop).
            pub fn base_parameter_map(&self) -> __cs::nalgebra::SMatrix<f64, #bl, #pl> {
                const SAMPLES: [[f64; #nl]; #sl] = [#(#samples),*];
                const BASE: [usize; #bl] = [#(#base),*];
                __cs::regressor::base_parameter_map::<#nl, #pl, #bl>(#sl, &BASE, |s| {
                    let q = __cs::nalgebra::SVector::<f64, #nl>::from(SAMPLES[s]);
                    #call
                })
            }
        }
    }
}

/// The inherent constants, `formulas` and `frame`.
fn constants(
    code: &Codegen,
    name: &Ident,
    (formulas_text, formulas_latex): (&str, &str),
) -> TokenStream {
    let model = code.model;
    let v = &code.sym.vars;
    let (nl, kl, wl) = (
        usize_lit(v.coords),
        usize_lit(v.constraints),
        usize_lit(v.wrench_sites),
    );
    let frame_names = model.frame_names();
    let public_names = model.public_frame_names();
    let frame_names_doc = if public_names.len() == frame_names.len() {
        quote!(#[doc = r" Frame names: links, then declared frames."])
    } else {
        quote!(#[doc = r" The frames with functions (`frames = [...]`, the wrench sites and the friction contacts'), links then declared frames."])
    };
    let fl = usize_lit(public_names.len());
    let joint_names = &model.coords;
    let joint_limits = model.limits.iter().map(limits);
    let constraint_names: Vec<&String> = model.constraints.iter().map(|c| &c.name).collect();
    let unilateral: Vec<bool> = model.constraints.iter().map(|c| c.unilateral).collect();
    let friction_frames = model.constraints.iter().map(|c| match &c.friction {
        Some(f) => {
            let name = &frame_names[f.frame];
            quote!(::core::option::Option::Some(#name))
        }
        None => quote!(::core::option::Option::None),
    });
    let wrench_frames: Vec<&String> = model.wrenches.iter().map(|&f| &frame_names[f]).collect();
    let spring_names: Vec<&String> = model.springs.iter().map(|s| &s.name).collect();
    let sl = usize_lit(spring_names.len());
    let r = &code.sym.regressor;
    let inertial = &r.names;
    let base_names = r.base.iter().map(|&c| &r.names[c]);
    let (pl, bl) = (usize_lit(r.names.len()), usize_lit(r.base.len()));
    let frame_arms = public_names.iter().enumerate().map(|(i, f)| {
        let i = Literal::u16_unsuffixed(i as u16);
        quote!(#f => ::core::option::Option::Some(__cs::FrameId::__new(#i)),)
    });
    let op_counts = code.ops.iter().map(|(name, o)| {
        let c = o.as_array().map(|x| Literal::u32_unsuffixed(x as u32));
        quote!(__cs::count(#name, [#(#c),*]))
    });
    let op_len = usize_lit(code.ops.len());
    let model_report = super::report::report(&name.to_string(), model);
    quote! {
        /// Number of joint coordinates.
        pub const DOF: usize = #nl;
        /// Number of constraint rows.
        pub const CONSTRAINTS: usize = #kl;
        /// Joint coordinate names, in the order of `q`.
        pub const JOINT_NAMES: [&'static str; #nl] = [#(#joint_names),*];
        /// The limits of each joint coordinate, in the order of `q` (infinite where none is
        /// given).
        pub const JOINT_LIMITS: [__cs::JointLimits; #nl] = [#(#joint_limits),*];
        #frame_names_doc
        pub const FRAME_NAMES: [&'static str; #fl] = [#(#public_names),*];
        /// Constraint row names, in the order of `φ` and `λ`.
        pub const CONSTRAINT_NAMES: [&'static str; #kl] = [#(#constraint_names),*];
        /// Which constraint rows are unilateral contacts.
        pub const UNILATERAL: [bool; #kl] = [#(#unilateral),*];
        /// For each contact row declared with `friction = μ`, the frame whose origin touches
        /// (`contact_friction` gives `μ`, `contact_normals` the normal).
        pub const FRICTION_FRAMES: [::core::option::Option<&'static str>; #kl] = [#(#friction_frames),*];
        /// Frames of the declared wrench sites, in the order of the `wrenches` array.
        pub const WRENCH_FRAMES: [&'static str; #wl] = [#(#wrench_frames),*];
        /// Spring names, in declaration order (their energies make `spring_potential`).
        pub const SPRING_NAMES: [&'static str; #sl] = [#(#spring_names),*];
        /// The inertial parameters `π`, `link.m`, `link.mx`, `link.my`, `link.mz` (mass and
        /// first moments in the link frame), in the order of the regressor's columns.
        pub const INERTIAL_PARAMETERS: [&'static str; #pl] = [#(#inertial),*];
        /// The base parameters, named by their leading inertial parameter (the other
        /// parameters grouped into each are in `base_parameter_map()`), in the order of
        /// `base_regressor`'s columns.
        pub const BASE_PARAMETERS: [&'static str; #bl] = [#(#base_names),*];

        /// The robot's formulas — `V`, `g(q)`, `φ`, `J_φ` and the frame origins — as plain
        /// text, with common subexpressions named (what the generated code computes).
        pub const FORMULAS_TEXT: &'static str = #formulas_text;
        /// The same formulas as LaTeX (`aligned` environments).
        pub const FORMULAS_LATEX: &'static str = #formulas_latex;

        /// What the derive made of the robot's description: the coordinates with their joint
        /// types, axes and limits, the fixed joints, the masses merged across them, the mimic
        /// joints, the constraint rows, and what was read past in a robot file.
        pub const MODEL_REPORT: &'static str = #model_report;

        /// Arithmetic of each generated function, counted on the emitted code. Frame
        /// functions are counted per frame: `frame_jacobian(name)`, and `frame_pose(name)`
        /// for the orientation and origin, which `frame_rotation` and `frame_position`
        /// compute together (inlined, the unused part is optimised away).
        pub const OPERATION_COUNTS: [(&'static str, __cs::OperationCount); #op_len] = [#(#op_counts),*];

        /// The robot's formulas in the chosen notation.
        pub fn formulas(notation: __cs::Notation) -> &'static str {
            match notation {
                __cs::Notation::Text => Self::FORMULAS_TEXT,
                __cs::Notation::Latex => Self::FORMULAS_LATEX,
            }
        }

        /// Looks a frame (link or declared frame) up by name.
        pub fn frame(name: &str) -> ::core::option::Option<__cs::FrameId<Self>> {
            match name {
                #(#frame_arms)*
                _ => ::core::option::Option::None,
            }
        }
    }
}

/// `JointLimits::new(lower, upper, effort, velocity)`, or `JointLimits::UNBOUNDED`.
fn limits(l: &Limits) -> TokenStream {
    if *l == Limits::UNBOUNDED {
        return quote!(__cs::JointLimits::UNBOUNDED);
    }
    let [a, b, c, d] = [l.lower, l.upper, l.effort, l.velocity].map(super::constant::plain);
    quote!(__cs::JointLimits::new(#a, #b, #c, #d))
}
