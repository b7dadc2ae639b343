//! The generated API: inherent constants and methods on the robot struct, and the
//! `ConstrainedStatics` impl that forwards to them.

use super::block::{emit, Block, OpCount, VarNames};
use super::names::{is_identifier, local_name, user_ident};
use crate::model::Model;
use crate::statics::Symbolic;
use crate::sym::{Graph, Id};
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote};
use std::collections::BTreeSet;

/// Which inputs a generated function takes.
#[derive(Clone, Copy)]
pub struct Inputs {
    multipliers: bool,
    wrenches: bool,
}

impl Inputs {
    /// `q` only.
    pub const NONE: Inputs = Inputs {
        multipliers: false,
        wrenches: false,
    };
    /// `q` and the multipliers `λ`.
    const MULTIPLIERS: Inputs = Inputs {
        multipliers: true,
        wrenches: false,
    };
    /// `q` and the wrenches.
    const WRENCHES: Inputs = Inputs {
        multipliers: false,
        wrenches: true,
    };
    /// `q`, the wrenches and the multipliers.
    const ALL: Inputs = Inputs {
        multipliers: true,
        wrenches: true,
    };
}

pub struct Ctx<'a> {
    pub model: &'a Model,
    pub sym: &'a Symbolic,
    names: VarNames,
    reserved: BTreeSet<String>,
    /// Local names of multipliers and wrench sites.
    multiplier_names: Vec<Ident>,
    wrench_names: Vec<Ident>,
    /// Operation counts by function name.
    pub ops: Vec<(String, OpCount)>,
    /// The scalar type: the struct's own parameter, or `T` on each method of an `f64` struct.
    scalar: Ident,
    /// Whether the struct is generic over its scalar.
    generic_struct: bool,
    /// Local names of the joint coordinates.
    coord_idents: Vec<Ident>,
    /// The local name of zero, for results with several zero entries.
    zero: Ident,
    /// The formulas as plain text and as LaTeX.
    formulas: (String, String),
}

/// What the derive writes for one robot.
pub struct Generated {
    /// The impls.
    pub tokens: TokenStream,
    /// Operation counts of each generated function (summed over match arms).
    #[allow(dead_code)]
    pub ops: Vec<(String, OpCount)>,
    /// The formulas as plain text and LaTeX.
    #[allow(dead_code)]
    pub formulas: (String, String),
    /// The path of the facade crate (`::constrained_statics` unless renamed).
    pub krate: TokenStream,
}

/// The whole generated impl for the robot `name`.
pub fn generate(name: &Ident, scalar: Option<&Ident>, model: &Model, sym: &Symbolic) -> Generated {
    let mut reserved: BTreeSet<String> = ["q", "lambda", "wrenches", "self", "f", "__cs", "T"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    reserved.extend(model.params.iter().cloned());
    reserved.extend(model.coords.iter().cloned());
    let fresh = |reserved: &mut BTreeSet<String>, base: String| {
        let mut n = base.clone();
        let mut k = 2;
        while reserved.contains(&n) {
            n = format!("{base}_{k}");
            k += 1;
        }
        reserved.insert(n.clone());
        user_ident(&n)
    };
    let multiplier_names: Vec<Ident> = model
        .constraints
        .iter()
        .map(|c| fresh(&mut reserved, local_name(&format!("lambda_{}", c.name))))
        .collect();
    let frame_names = model.frame_names();
    let wrench_names: Vec<Ident> = model
        .wrenches
        .iter()
        .map(|&f| fresh(&mut reserved, local_name(&format!("w_{}", frame_names[f]))))
        .collect();

    let num = fresh(&mut reserved, "num".to_string());
    let zero = fresh(&mut reserved, "zero".to_string());
    let v = &sym.vars;
    let mut tokens = vec![TokenStream::new(); v.count()];
    let mut short = vec![String::new(); v.count()];
    for (i, p) in model.params.iter().enumerate() {
        let id = user_ident(p);
        tokens[v.param(i) as usize] = quote!(#id);
        short[v.param(i) as usize] = local_name(p);
    }
    // Joint names from URDF files need not be identifiers (`joint-1`): locals get a
    // sanitised, unique name; JOINT_NAMES keeps the file's.
    let coord_idents: Vec<Ident> = model
        .coords
        .iter()
        .map(|c| {
            if c.starts_with("r#") || is_identifier(c) {
                user_ident(c)
            } else {
                fresh(&mut reserved, local_name(c))
            }
        })
        .collect();
    for (i, id) in coord_idents.iter().enumerate() {
        tokens[v.coord(i) as usize] = quote!(#id);
        short[v.coord(i) as usize] = local_name(&id.to_string());
    }
    for (i, m) in multiplier_names.iter().enumerate() {
        tokens[v.multiplier(i) as usize] = quote!(#m);
        short[v.multiplier(i) as usize] = m.to_string();
    }
    for (s, w) in wrench_names.iter().enumerate() {
        for (k, part) in [
            "force.x", "force.y", "force.z", "moment.x", "moment.y", "moment.z",
        ]
        .iter()
        .enumerate()
        {
            let (field, axis) = part.split_once('.').unwrap_or(("force", "x"));
            let (field, axis) = (format_ident!("{}", field), format_ident!("{}", axis));
            tokens[v.wrench(s, k) as usize] = quote!(#w.#field.#axis);
            short[v.wrench(s, k) as usize] = format!("{w}_{field}_{axis}");
        }
    }
    let mut cx = Ctx {
        model,
        sym,
        names: VarNames {
            tokens,
            short: short.clone(),
            num,
        },
        reserved,
        multiplier_names,
        wrench_names,
        ops: Vec::new(),
        scalar: scalar
            .cloned()
            .unwrap_or_else(|| Ident::new("T", Span::call_site())),
        generic_struct: scalar.is_some(),
        coord_idents,
        zero,
        formulas: (String::new(), String::new()),
    };
    let text = super::formulas::document(
        &name.to_string(),
        model,
        sym,
        &short,
        super::formulas::Notation::Text,
    );
    let latex = super::formulas::document(
        &name.to_string(),
        model,
        sym,
        &short,
        super::formulas::Notation::Latex,
    );
    cx.formulas = (text, latex);
    let tokens = cx.impl_tokens(name);
    Generated {
        tokens,
        ops: cx.ops,
        formulas: cx.formulas,
        krate: quote!(::constrained_statics),
    }
}

pub fn usize_lit(n: usize) -> Literal {
    Literal::usize_unsuffixed(n)
}

impl Ctx<'_> {
    /// A function body computing `roots`, wrapped by `finish` into the return value.
    pub fn body(
        &mut self,
        fname: &str,
        roots: &[Id],
        inputs: Inputs,
        finish: impl FnOnce(&[TokenStream]) -> TokenStream,
    ) -> TokenStream {
        let block: Block = emit(&self.sym.graph, roots, &self.names, &self.reserved);
        match self.ops.iter_mut().find(|(n, _)| n == fname) {
            Some((_, o)) => o.add(&block.ops),
            None => self.ops.push((fname.to_string(), block.ops)),
        }
        let v = &self.sym.vars;
        let used = |var: u32| block.used_vars.contains(&var);
        // Arguments are destructured in one statement, before any user-named local exists.
        let mut pats = Vec::new();
        let mut vals = Vec::new();
        if (0..v.coords).any(|i| used(v.coord(i))) {
            let names: Vec<TokenStream> = (0..v.coords)
                .map(|i| {
                    if used(v.coord(i)) {
                        let id = &self.coord_idents[i];
                        quote!(#id)
                    } else {
                        quote!(_)
                    }
                })
                .collect();
            pats.push(quote!([[#(#names),*]]));
            vals.push(quote!(q.data.0));
        }
        if inputs.multipliers && (0..v.constraints).any(|i| used(v.multiplier(i))) {
            let names: Vec<TokenStream> = (0..v.constraints)
                .map(|i| {
                    if used(v.multiplier(i)) {
                        let id = &self.multiplier_names[i];
                        quote!(#id)
                    } else {
                        quote!(_)
                    }
                })
                .collect();
            pats.push(quote!([[#(#names),*]]));
            vals.push(quote!(lambda.data.0));
        }
        if inputs.wrenches && !self.wrench_names.is_empty() {
            let names: Vec<TokenStream> = self
                .wrench_names
                .iter()
                .enumerate()
                .map(|(s, w)| {
                    if (0..6).any(|k| used(v.wrench(s, k))) {
                        quote!(#w)
                    } else {
                        quote!(_)
                    }
                })
                .collect();
            pats.push(quote!([#(#names),*]));
            vals.push(quote!(wrenches));
        }
        let destructure = match pats.len() {
            0 => quote!(),
            1 => {
                let (p, x) = (&pats[0], &vals[0]);
                quote!(let #p = #x;)
            }
            _ => quote!(let (#(#pats),*) = (#(#vals),*);),
        };
        let params: Vec<TokenStream> = (0..v.params)
            .filter(|&i| used(v.param(i)))
            .map(|i| {
                let id = user_ident(&self.model.params[i]);
                if self.generic_struct {
                    quote!(let #id = self.#id;)
                } else {
                    let t = &self.scalar;
                    quote!(let #id = __cs::math::num::<#t>(self.#id);)
                }
            })
            .collect();
        let mut statements = block.statements;
        // Several zero entries (sparse Jacobians) read one `zero` instead of converting 0 each.
        let zeros = roots.iter().filter(|&&r| r == Graph::ZERO).count();
        let mut root_tokens = block.roots;
        if zeros > 1 {
            let (zero, num) = (&self.zero, &self.names.num);
            statements.push(quote!(let #zero = #num(0.0);));
            for (tokens, _) in root_tokens
                .iter_mut()
                .zip(roots)
                .filter(|(_, &r)| r == Graph::ZERO)
            {
                *tokens = quote!(#zero);
            }
        }
        let result = finish(&root_tokens);
        let convert = if block.uses_constants {
            let (num, t) = (&self.names.num, &self.scalar);
            quote!(let #num = __cs::math::num::<#t>;)
        } else {
            quote!()
        };
        quote! {
            #destructure
            #(#params)*
            #convert
            #(#statements)*
            #result
        }
    }

    fn impl_tokens(&mut self, name: &Ident) -> TokenStream {
        let model = self.model;
        let sym = self.sym;
        let n = sym.vars.coords;
        let k = sym.vars.constraints;
        let w = sym.vars.wrench_sites;
        let (nl, kl, wl) = (usize_lit(n), usize_lit(k), usize_lit(w));
        let frame_names = model.frame_names();
        let fl = usize_lit(frame_names.len());
        let joint_names = &model.coords;
        let constraint_names: Vec<&String> = model.constraints.iter().map(|c| &c.name).collect();
        let unilateral: Vec<bool> = model.constraints.iter().map(|c| c.unilateral).collect();
        let wrench_frames: Vec<&String> = model.wrenches.iter().map(|&f| &frame_names[f]).collect();
        let frame_arms = frame_names.iter().enumerate().map(|(i, f)| {
            let i = Literal::u16_unsuffixed(i as u16);
            quote!(#f => ::core::option::Option::Some(__cs::FrameId::__new(#i)),)
        });
        let (none, with_lambda, with_wrenches, all) = (
            Inputs::NONE,
            Inputs::MULTIPLIERS,
            Inputs::WRENCHES,
            Inputs::ALL,
        );
        let vector = |rows: &[TokenStream]| quote!(__cs::math::vector([#(#rows),*]));

        let potential = self.body("potential", &[sym.potential], none, |r| r[0].clone());
        let gravity_torque = self.body("gravity_torque", &sym.gravity_torque, none, vector);
        let gravity_stiffness = self.square("gravity_stiffness", &sym.gravity_stiffness, none);
        let constraints = { self.body("constraints", &sym.constraints, none, vector) };
        let normal_rows: Vec<Vec<Id>> = (0..3)
            .map(|r| sym.contact_normals.iter().map(|n| n[r]).collect())
            .collect();
        let contact_normals = self.matrix("contact_normals", &normal_rows, 3, k, none);
        let constraint_jacobian =
            self.matrix("constraint_jacobian", &sym.constraint_jacobian, k, n, none);
        let constraint_curvature = self.square(
            "constraint_curvature",
            &sym.constraint_curvature,
            with_lambda,
        );
        let wrench_torque = self.body("wrench_torque", &sym.wrench_torque, with_wrenches, vector);
        let wrench_stiffness =
            self.square("wrench_stiffness", &sym.wrench_stiffness, with_wrenches);
        let actuator_torque = self.body("actuator_torque", &sym.actuator_torque, all, vector);
        let evaluate = self.evaluate_body(all);

        let scalar = self.scalar.clone();
        let t = &scalar;
        let q_ty = quote!(&__cs::nalgebra::SVector<#t, #nl>);
        let l_ty = quote!(&__cs::nalgebra::SVector<#t, #kl>);
        let w_ty = quote!(&[__cs::Wrench<#t>; #wl]);
        let vec_n = quote!(__cs::nalgebra::SVector<#t, #nl>);
        let mat_nn = quote!(__cs::nalgebra::SMatrix<#t, #nl, #nl>);
        // An `#t` struct has generic methods; a generic struct a generic impl.
        let (impl_generics, self_ty, method_generics) = if self.generic_struct {
            (quote!(<#t: __cs::Real>), quote!(#name<#t>), quote!())
        } else {
            (quote!(), quote!(#name), quote!(<#t: __cs::Real>))
        };
        let path = if self.generic_struct {
            quote!(#name::<#t>)
        } else {
            quote!(#name)
        };
        let frames = self.frame_functions(&super::frames::Signature {
            method_generics: &method_generics,
            scalar: t,
        });
        let frame_aliases = super::frames::aliases(&nl);
        let (frame_position, frame_rotation, frame_jacobian, frame_methods) = (
            frames.position,
            frames.rotation,
            frames.jacobian,
            frames.methods,
        );
        let (formulas_text, formulas_latex) = (&self.formulas.0, &self.formulas.1);
        let op_counts = self.ops.iter().map(|(name, o)| {
            let c = [
                o.adds, o.muls, o.divs, o.negs, o.sqrts, o.powi, o.sin_cos, o.trig,
            ]
            .map(|x| Literal::u32_unsuffixed(x as u32));
            quote!(__cs::count(#name, [#(#c),*]))
        });
        let op_len = usize_lit(self.ops.len());
        quote! {
            #frame_aliases

            #[automatically_derived]
            #[allow(unused_variables, clippy::all, clippy::pedantic, clippy::nursery)]
            impl #impl_generics #self_ty {
                /// Number of joint coordinates.
                pub const DOF: usize = #nl;
                /// Number of constraint rows.
                pub const CONSTRAINTS: usize = #kl;
                /// Joint coordinate names, in the order of `q`.
                pub const JOINT_NAMES: [&'static str; #nl] = [#(#joint_names),*];
                /// Frame names: links, then declared frames.
                pub const FRAME_NAMES: [&'static str; #fl] = [#(#frame_names),*];
                /// Constraint row names, in the order of `φ` and `λ`.
                pub const CONSTRAINT_NAMES: [&'static str; #kl] = [#(#constraint_names),*];
                /// Which constraint rows are unilateral contacts.
                pub const UNILATERAL: [bool; #kl] = [#(#unilateral),*];
                /// Frames of the declared wrench sites, in the order of the `wrenches` array.
                pub const WRENCH_FRAMES: [&'static str; #wl] = [#(#wrench_frames),*];

                /// The robot's formulas — `V`, `g(q)`, `φ`, `J_φ` and the frame origins — as plain
                /// text, with common subexpressions named (what the generated code computes).
                pub const FORMULAS_TEXT: &'static str = #formulas_text;
                /// The same formulas as LaTeX (`aligned` environments).
                pub const FORMULAS_LATEX: &'static str = #formulas_latex;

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

                /// Gravitational potential energy `V(q)`, joules.
                #[inline]
                pub fn potential #method_generics(&self, q: #q_ty) -> #t { #potential }

                /// Gravity torque `g(q) = ∂V/∂q`.
                #[inline]
                pub fn gravity_torque #method_generics(&self, q: #q_ty) -> #vec_n { #gravity_torque }

                /// Gravity stiffness `∂g/∂q = ∇²V`.
                #[inline]
                pub fn gravity_stiffness #method_generics(&self, q: #q_ty) -> #mat_nn { #gravity_stiffness }

                /// Origin of frame `f` in world coordinates.
                #[inline]
                pub fn frame_position #method_generics(&self, f: __cs::FrameId<Self>, q: #q_ty) -> __cs::nalgebra::Vector3<#t> { #frame_position }

                /// Orientation of frame `f` (columns are its axes in world coordinates).
                #[inline]
                pub fn frame_rotation #method_generics(&self, f: __cs::FrameId<Self>, q: #q_ty) -> __cs::nalgebra::Matrix3<#t> { #frame_rotation }

                /// Geometric Jacobian of frame `f`: rows 0–2 linear, rows 3–5 angular velocity, world axes.
                #[inline]
                pub fn frame_jacobian #method_generics(&self, f: __cs::FrameId<Self>, q: #q_ty) -> __cs::nalgebra::SMatrix<#t, 6, #nl> { #frame_jacobian }

                /// Constraint values `φ(q)`.
                #[inline]
                pub fn constraints #method_generics(&self, q: #q_ty) -> __cs::nalgebra::SVector<#t, #kl> { #constraints }

                /// Outward unit normal of each contact row (columns; zero for other rows).
                #[inline]
                pub fn contact_normals #method_generics(&self, q: #q_ty) -> __cs::nalgebra::SMatrix<#t, 3, #kl> { #contact_normals }

                /// Constraint Jacobian `J_φ = ∂φ/∂q`.
                #[inline]
                pub fn constraint_jacobian #method_generics(&self, q: #q_ty) -> __cs::nalgebra::SMatrix<#t, #kl, #nl> { #constraint_jacobian }

                /// `Σᵢ λᵢ ∇²φᵢ`.
                #[inline]
                pub fn constraint_curvature #method_generics(&self, q: #q_ty, lambda: #l_ty) -> #mat_nn { #constraint_curvature }

                /// `Σᵢ Jᵢᵀ wᵢ` over the declared wrench sites (wrenches exerted by the robot).
                #[inline]
                pub fn wrench_torque #method_generics(&self, q: #q_ty, wrenches: #w_ty) -> #vec_n { #wrench_torque }

                /// `∂(Σᵢ Jᵢᵀ wᵢ)/∂q` for wrenches fixed in world axes.
                #[inline]
                pub fn wrench_stiffness #method_generics(&self, q: #q_ty, wrenches: #w_ty) -> #mat_nn { #wrench_stiffness }

                /// Potential, gravity torque, constraints, constraint Jacobian, wrench-site
                /// Jacobians and actuator torque at one `q`, in one pass sharing trigonometry and
                /// common subexpressions (cheaper than the calls one by one).
                #[inline]
                pub fn evaluate #method_generics(&self, q: #q_ty, wrenches: #w_ty, lambda: #l_ty) -> __cs::Evaluation<#t, #nl, #kl, #wl> { #evaluate }

                /// Required actuator torques `τ_a = g(q) + Σᵢ Jᵢᵀ wᵢ + J_φᵀ λ` (wrenches exerted by the robot).
                #[inline]
                pub fn actuator_torque #method_generics(&self, q: #q_ty, wrenches: #w_ty, lambda: #l_ty) -> #vec_n { #actuator_torque }

                #frame_methods
            }

            #[automatically_derived]
            impl<#t: __cs::Real> __cs::ConstrainedStatics<#nl, #kl, #wl, #t> for #self_ty {
                const JOINT_NAMES: [&'static str; #nl] = #path::JOINT_NAMES;
                const FRAME_NAMES: &'static [&'static str] = &#path::FRAME_NAMES;
                const CONSTRAINT_NAMES: [&'static str; #kl] = #path::CONSTRAINT_NAMES;
                const UNILATERAL: [bool; #kl] = #path::UNILATERAL;
                const WRENCH_FRAMES: [&'static str; #wl] = #path::WRENCH_FRAMES;
                #[inline]
                fn frame(name: &str) -> ::core::option::Option<__cs::FrameId<Self>> { #path::frame(name) }
                #[inline]
                fn potential(&self, q: #q_ty) -> #t { #path::potential(self, q) }
                #[inline]
                fn gravity_torque(&self, q: #q_ty) -> #vec_n { #path::gravity_torque(self, q) }
                #[inline]
                fn gravity_stiffness(&self, q: #q_ty) -> #mat_nn { #path::gravity_stiffness(self, q) }
                #[inline]
                fn frame_position(&self, f: __cs::FrameId<Self>, q: #q_ty) -> __cs::nalgebra::Vector3<#t> { #path::frame_position(self, f, q) }
                #[inline]
                fn frame_rotation(&self, f: __cs::FrameId<Self>, q: #q_ty) -> __cs::nalgebra::Matrix3<#t> { #path::frame_rotation(self, f, q) }
                #[inline]
                fn frame_jacobian(&self, f: __cs::FrameId<Self>, q: #q_ty) -> __cs::nalgebra::SMatrix<#t, 6, #nl> { #path::frame_jacobian(self, f, q) }
                #[inline]
                fn constraints(&self, q: #q_ty) -> __cs::nalgebra::SVector<#t, #kl> { #path::constraints(self, q) }
                #[inline]
                fn contact_normals(&self, q: #q_ty) -> __cs::nalgebra::SMatrix<#t, 3, #kl> { #path::contact_normals(self, q) }
                #[inline]
                fn constraint_jacobian(&self, q: #q_ty) -> __cs::nalgebra::SMatrix<#t, #kl, #nl> { #path::constraint_jacobian(self, q) }
                #[inline]
                fn constraint_curvature(&self, q: #q_ty, lambda: #l_ty) -> #mat_nn { #path::constraint_curvature(self, q, lambda) }
                #[inline]
                fn wrench_torque(&self, q: #q_ty, wrenches: #w_ty) -> #vec_n { #path::wrench_torque(self, q, wrenches) }
                #[inline]
                fn wrench_stiffness(&self, q: #q_ty, wrenches: #w_ty) -> #mat_nn { #path::wrench_stiffness(self, q, wrenches) }
                #[inline]
                fn evaluate(&self, q: #q_ty, wrenches: #w_ty, lambda: #l_ty) -> __cs::Evaluation<#t, #nl, #kl, #wl> { #path::evaluate(self, q, wrenches, lambda) }
                #[inline]
                fn actuator_torque(&self, q: #q_ty, wrenches: #w_ty, lambda: #l_ty) -> #vec_n { #path::actuator_torque(self, q, wrenches, lambda) }
            }
        }
    }

    /// `evaluate`: every quantity of [`Evaluation`](statics_runtime) from one block.
    fn evaluate_body(&mut self, inputs: Inputs) -> TokenStream {
        let sym = self.sym;
        let (n, k) = (sym.vars.coords, sym.vars.constraints);
        let mut roots = vec![sym.potential];
        roots.extend(&sym.gravity_torque);
        roots.extend(&sym.constraints);
        roots.extend(sym.constraint_jacobian.iter().flatten());
        for &f in &self.model.wrenches {
            roots.extend(sym.frames[f].jacobian.iter().flatten());
        }
        roots.extend(&sym.actuator_torque);
        let sites = self.model.wrenches.len();
        let t = self.scalar.clone();
        self.body("evaluate", &roots, inputs, move |r| {
            let matrix = |entries: &[TokenStream], rows: usize, cols: usize| {
                if entries.is_empty() {
                    let (rl, cl) = (usize_lit(rows), usize_lit(cols));
                    return quote!(__cs::nalgebra::SMatrix::<#t, #rl, #cl>::zeros());
                }
                let rs = entries.chunks(cols.max(1)).map(|row| quote!([#(#row),*]));
                quote!(__cs::math::matrix([#(#rs),*]))
            };
            let potential = &r[0];
            let mut at = 1;
            let mut take = |len: usize| {
                let s = &r[at..at + len];
                at += len;
                s
            };
            let gravity = take(n);
            let constraints = take(k);
            let jphi = matrix(take(k * n), k, n);
            let site_jacobians: Vec<TokenStream> =
                (0..sites).map(|_| matrix(take(6 * n), 6, n)).collect();
            let tau = take(n);
            quote!(__cs::Evaluation {
                potential: #potential,
                gravity_torque: __cs::math::vector([#(#gravity),*]),
                constraints: __cs::math::vector([#(#constraints),*]),
                constraint_jacobian: #jphi,
                site_jacobians: [#(#site_jacobians),*],
                actuator_torque: __cs::math::vector([#(#tau),*]),
            })
        })
    }

    /// A row-major `rows × cols` matrix of expressions as an `SMatrix`.
    pub fn matrix(
        &mut self,
        fname: &str,
        m: &[Vec<Id>],
        rows: usize,
        cols: usize,
        inputs: Inputs,
    ) -> TokenStream {
        let mut roots: Vec<Id> = m.iter().flatten().copied().collect();
        debug_assert_eq!(roots.len(), rows * cols);
        if roots.iter().all(|&r| r == Graph::ZERO) {
            roots.clear();
        }
        let t = self.scalar.clone();
        self.body(fname, &roots, inputs, move |r| {
            // An empty matrix (no constraints) still needs its shape.
            if r.is_empty() {
                let (rl, cl) = (usize_lit(rows), usize_lit(cols));
                return quote!(__cs::nalgebra::SMatrix::<#t, #rl, #cl>::zeros());
            }
            let rows = r.chunks(cols.max(1)).map(|row| quote!([#(#row),*]));
            quote!(__cs::math::matrix([#(#rows),*]))
        })
    }

    fn square(&mut self, fname: &str, m: &[Vec<Id>], inputs: Inputs) -> TokenStream {
        let n = m.len();
        self.matrix(fname, m, n, n, inputs)
    }
}
