//! The body of every method of [`METHODS`], written in the order `OPERATION_COUNTS` lists
//! them: the single-block quantities in table order, then `evaluate` (which combines them),
//! then the per-frame functions.

use super::codegen::{matrix_tokens, Codegen, Inputs, Layout};
use super::frames::{FrameFunctions, Poses, Signature};
use super::methods::{Dim, Method, Output, Value, FLOATING_METHODS, METHODS};
use super::recursive::gravity_body;
use proc_macro2::TokenStream;
use quote::quote;

/// One body per entry of [`METHODS`], and the hidden per-frame methods.
pub struct Bodies {
    pub methods: Vec<TokenStream>,
    pub frame_methods: TokenStream,
}

/// Writes every body.
pub fn bodies(code: &mut Codegen, method_generics: &TokenStream) -> Bodies {
    let mut out = vec![TokenStream::new(); METHODS.len()];
    for (m, body) in METHODS.iter().zip(&mut out) {
        if let Value::Expressions(roots) = m.value {
            let roots = roots(code.sym);
            *body = expressions(code, m, roots, Layout::Rows);
        }
        if m.name == "gravity_torque" {
            let straight = std::mem::take(body);
            *body = code.recursive_instead(m.name, straight, |t| {
                t.masses.as_ref().map(|masses| gravity_body(t, masses))
            });
        }
    }
    for (m, body) in METHODS.iter().zip(&mut out) {
        if let Value::Evaluation = m.value {
            *body = evaluate(code, inputs(m));
        }
    }
    let scalar = code.scalar.clone();
    let frames: FrameFunctions = code.frame_functions(
        &Signature {
            method_generics,
            scalar: &scalar,
        },
        Poses::Fixed,
    );
    for (m, body) in METHODS.iter().zip(&mut out) {
        if let Value::Frame(part) = m.value {
            *body = frames.body(part).clone();
        }
    }
    Bodies {
        methods: out,
        frame_methods: frames.methods,
    }
}

/// One body per entry of [`FLOATING_METHODS`] and their per-frame methods, written after
/// every other body (a fixed base's code does not change).
pub fn floating_bodies(code: &mut Codegen, method_generics: &TokenStream) -> Bodies {
    let mut out = vec![TokenStream::new(); FLOATING_METHODS.len()];
    for (m, body) in FLOATING_METHODS.iter().zip(&mut out) {
        if let Value::Expressions(roots) = m.value {
            let roots = roots(code.sym);
            *body = expressions(code, m, roots, Layout::Columns);
        }
    }
    let scalar = code.scalar.clone();
    let frames: FrameFunctions = code.frame_functions(
        &Signature {
            method_generics,
            scalar: &scalar,
        },
        Poses::Floating,
    );
    for (m, body) in FLOATING_METHODS.iter().zip(&mut out) {
        if let Value::FloatingFrame(part) = m.value {
            *body = frames.body(part).clone();
        }
    }
    Bodies {
        methods: out,
        frame_methods: frames.methods,
    }
}

fn inputs(m: &Method) -> Inputs {
    Inputs {
        multipliers: m.reads_multipliers(),
        wrenches: m.reads_wrenches(),
        base: m.reads_base(),
    }
}

/// A quantity's body, shaped as its output (a matrix written as `layout` says).
fn expressions(
    code: &mut Codegen,
    m: &Method,
    roots: Vec<crate::sym::Id>,
    layout: Layout,
) -> TokenStream {
    let dim = |d: Dim| match d {
        Dim::N => code.sym.vars.coords,
        Dim::K => code.sym.vars.constraints,
        Dim::P => code.sym.regressor.names.len(),
        Dim::B => code.sym.regressor.base.len(),
        Dim::V => 6 + code.sym.vars.coords,
        Dim::Fixed(v) => v,
    };
    match m.output {
        Output::Matrix(r, c) => {
            let (rows, cols) = (dim(r), dim(c));
            code.matrix_in(m.name, roots, (rows, cols, layout), inputs(m))
        }
        Output::Scalar => code.body(m.name, &roots, inputs(m), |r| r[0].clone()),
        _ => code.body(m.name, &roots, inputs(m), vector),
    }
}

fn vector(rows: &[TokenStream]) -> TokenStream {
    quote!(__cs::math::vector([#(#rows),*]))
}

/// `evaluate`: every quantity of `Evaluation` from one block.
fn evaluate(code: &mut Codegen, inputs: Inputs) -> TokenStream {
    let sym = code.sym;
    let (n, k) = (sym.vars.coords, sym.vars.constraints);
    let mut roots = vec![sym.potential];
    roots.extend(&sym.gravity_torque);
    roots.extend(&sym.constraints);
    roots.extend(sym.constraint_jacobian.iter().flatten());
    for &f in &code.model.wrenches {
        roots.extend(sym.frames[f].jacobian.iter().flatten());
    }
    roots.extend(&sym.actuator_torque);
    let sites = code.model.wrenches.len();
    let t = code.scalar.clone();
    code.body("evaluate", &roots, inputs, move |r| {
        let potential = &r[0];
        let mut at = 1;
        let mut take = |len: usize| {
            let s = &r[at..at + len];
            at += len;
            s
        };
        let gravity = take(n);
        let constraints = take(k);
        let jphi = matrix_tokens(&t, take(k * n), k, n);
        let site_jacobians: Vec<TokenStream> = (0..sites)
            .map(|_| matrix_tokens(&t, take(6 * n), 6, n))
            .collect();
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
