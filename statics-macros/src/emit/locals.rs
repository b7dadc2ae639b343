//! The local names of the generated functions: one per variable of the symbolic engine
//! (parameters, coordinates, multipliers, wrench components), the helpers every function binds
//! (`num`, `zero`), and the names no binding may take.

use super::block::VarNames;
use super::names::{fresh_ident, is_identifier, local_name, user_ident};
use crate::model::Model;
use crate::statics::Symbolic;
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};
use std::collections::BTreeSet;

/// The names of one robot's generated code.
pub struct Locals {
    /// Tokens and short names of every variable, and the constant conversion.
    pub vars: VarNames,
    /// Names a binding must not take (arguments, parameters, coordinates, the locals below).
    pub reserved: BTreeSet<String>,
    /// The local of each multiplier.
    pub multipliers: Vec<Ident>,
    /// The local of each wrench site.
    pub wrenches: Vec<Ident>,
    /// The local of each joint coordinate.
    pub coords: Vec<Ident>,
    /// The local of zero, for results with several zero entries.
    pub zero: Ident,
    /// The locals of a floating base's rotation entries (row by row) and origin.
    pub base_rotation: Vec<Ident>,
    pub base_translation: Vec<Ident>,
}

impl Locals {
    /// The names for `model`, in an order that keeps them stable (multipliers, wrench sites,
    /// `num`, `zero`, then coordinates that are not identifiers).
    pub fn new(model: &Model, sym: &Symbolic) -> Locals {
        let mut reserved: BTreeSet<String> = ["q", "lambda", "wrenches", "self", "f", "__cs", "T"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        if sym.vars.base {
            reserved.insert("base".to_string());
        }
        reserved.extend(model.params.iter().cloned());
        reserved.extend(model.coords.iter().cloned());
        let multipliers: Vec<Ident> = model
            .constraints
            .iter()
            .map(|c| fresh_ident(&mut reserved, &local_name(&format!("lambda_{}", c.name))))
            .collect();
        let frame_names = model.frame_names();
        let wrenches: Vec<Ident> = model
            .wrenches
            .iter()
            .map(|&f| fresh_ident(&mut reserved, &local_name(&format!("w_{}", frame_names[f]))))
            .collect();
        let num = fresh_ident(&mut reserved, "num");
        let zero = fresh_ident(&mut reserved, "zero");
        // Joint names from URDF files need not be identifiers (`joint-1`): locals get a
        // sanitised, unique name; JOINT_NAMES keeps the file's.
        let coords: Vec<Ident> = model
            .coords
            .iter()
            .map(|c| {
                if c.starts_with("r#") || is_identifier(c) {
                    user_ident(c)
                } else {
                    fresh_ident(&mut reserved, &local_name(c))
                }
            })
            .collect();
        // Only a floating base has them, so that a fixed base's names stay as they were.
        let (base_rotation, base_translation) = if sym.vars.base {
            let r = (0..9)
                .map(|e| fresh_ident(&mut reserved, &format!("r_b{}{}", e / 3, e % 3)))
                .collect();
            let p = ["x", "y", "z"]
                .iter()
                .map(|k| fresh_ident(&mut reserved, &format!("p_b{k}")))
                .collect();
            (r, p)
        } else {
            (Vec::new(), Vec::new())
        };
        let vars = var_names(model, sym, &coords, &multipliers, &wrenches, num);
        let mut vars = vars;
        for (e, id) in base_rotation.iter().enumerate() {
            let var = sym.vars.base_rotation(e / 3, e % 3).index();
            vars.tokens[var] = quote!(#id);
            vars.short[var] = id.to_string();
        }
        for (k, id) in base_translation.iter().enumerate() {
            let var = sym.vars.base_translation(k).index();
            vars.tokens[var] = quote!(#id);
            vars.short[var] = id.to_string();
        }
        Locals {
            vars,
            reserved,
            multipliers,
            wrenches,
            coords,
            zero,
            base_rotation,
            base_translation,
        }
    }
}

/// Tokens and a short name for every variable of the symbolic engine.
fn var_names(
    model: &Model,
    sym: &Symbolic,
    coords: &[Ident],
    multipliers: &[Ident],
    wrenches: &[Ident],
    num: Ident,
) -> VarNames {
    let v = &sym.vars;
    let mut tokens = vec![TokenStream::new(); v.count()];
    let mut short = vec![String::new(); v.count()];
    for (i, p) in model.params.iter().enumerate() {
        let id = user_ident(p);
        tokens[v.param(i).index()] = quote!(#id);
        short[v.param(i).index()] = local_name(p);
    }
    for (i, id) in coords.iter().enumerate() {
        tokens[v.coord(i).index()] = quote!(#id);
        short[v.coord(i).index()] = local_name(&id.to_string());
    }
    for (i, m) in multipliers.iter().enumerate() {
        tokens[v.multiplier(i).index()] = quote!(#m);
        short[v.multiplier(i).index()] = m.to_string();
    }
    for (s, w) in wrenches.iter().enumerate() {
        for (k, (field, axis)) in WRENCH_COMPONENTS.iter().enumerate() {
            let (field, axis) = (format_ident!("{}", field), format_ident!("{}", axis));
            tokens[v.wrench(s, k).index()] = quote!(#w.#field.#axis);
            short[v.wrench(s, k).index()] = format!("{w}_{field}_{axis}");
        }
    }
    VarNames { tokens, short, num }
}

/// The six components of a wrench, in the order of the engine's wrench variables.
const WRENCH_COMPONENTS: [(&str, &str); 6] = [
    ("force", "x"),
    ("force", "y"),
    ("force", "z"),
    ("moment", "x"),
    ("moment", "y"),
    ("moment", "z"),
];
