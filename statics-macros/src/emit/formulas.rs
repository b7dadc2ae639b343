//! The robot's formulas as readable mathematics — plain text and LaTeX — with common
//! subexpressions named, the way a computer-algebra system prints them.
//!
//! The same [`plan`](super::plan) as the generated Rust decides which subexpressions get a
//! name, so the formulas are the code, written for a reader.

use super::plan::{plan, Binding};
use super::terms::{self, FACTOR, PRODUCT, SUM};
use crate::model::Model;
use crate::statics::Symbolic;
use crate::sym::{Graph, Id, Node, VarId};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write;

/// Output notation.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Notation {
    Text,
    Latex,
}

struct Printer<'a> {
    g: &'a Graph,
    notation: Notation,
    vars: &'a [String],
    bound: BTreeMap<Id, String>,
}

/// `q1` → `q_{1}`, `lambda_wall` → `\lambda_{\mathrm{wall}}`, `theta` → `\theta`.
fn latex_name(name: &str) -> String {
    const GREEK: [&str; 15] = [
        "alpha", "beta", "gamma", "delta", "epsilon", "theta", "lambda", "mu", "nu", "rho",
        "sigma", "tau", "phi", "psi", "omega",
    ];
    let word = |w: &str| {
        if GREEK.contains(&w) {
            format!("\\{w}")
        } else if w.chars().count() == 1 {
            w.to_string()
        } else {
            format!("\\mathrm{{{}}}", w.replace('_', "\\_"))
        }
    };
    let (head, tail) = match name.split_once('_') {
        Some((h, t)) => (h, Some(t)),
        None => (name, None),
    };
    let digits = head.trim_start_matches(|c: char| !c.is_ascii_digit());
    let stem = &head[..head.len() - digits.len()];
    let mut sub = Vec::new();
    if !digits.is_empty() && !stem.is_empty() && stem.chars().all(|c| c.is_ascii_alphabetic()) {
        sub.push(digits.to_string());
    }
    let base = if sub.is_empty() {
        word(head)
    } else {
        word(stem)
    };
    if let Some(t) = tail {
        sub.push(word(t));
    }
    if sub.is_empty() {
        base
    } else {
        format!("{base}_{{{}}}", sub.join(","))
    }
}

fn number(v: f64) -> String {
    let mut s = format!("{v:?}");
    if s.ends_with(".0") {
        s.truncate(s.len() - 2);
    }
    s
}

impl Printer<'_> {
    fn var(&self, v: VarId) -> String {
        let n = &self.vars[v.index()];
        match self.notation {
            Notation::Text => n.clone(),
            Notation::Latex => latex_name(n),
        }
    }

    fn name(&self, n: &str) -> String {
        match self.notation {
            Notation::Text => n.to_string(),
            Notation::Latex => latex_name(n),
        }
    }

    fn paren(&self, s: String, prec: u8, ctx: u8) -> String {
        if terms::needs_parens(prec, ctx) {
            match self.notation {
                Notation::Text => format!("({s})"),
                Notation::Latex => format!("\\left({s}\\right)"),
            }
        } else {
            s
        }
    }

    /// A term without its sign (the sign is printed as an operator).
    fn unsigned(&self, negated: bool, id: Id) -> String {
        if !negated {
            return self.expr(id, PRODUCT);
        }
        match self.g.node(id) {
            Node::Const(bits) => number(-f64::from_bits(bits)),
            Node::Mul(c, t) => {
                let v = self.g.as_const(c).unwrap_or(-1.0);
                let rest = self.expr(t, PRODUCT);
                if v == -1.0 {
                    rest
                } else {
                    format!("{}{}{rest}", number(-v), self.times())
                }
            }
            _ => self.expr(id, PRODUCT),
        }
    }

    fn times(&self) -> &'static str {
        match self.notation {
            Notation::Text => "*",
            Notation::Latex => " \\, ",
        }
    }

    fn func(&self, f: &str, arg: Id) -> String {
        match self.notation {
            Notation::Text => format!("{f}({})", self.expr(arg, 0)),
            Notation::Latex => format!("\\{f}\\left({}\\right)", self.expr(arg, 0)),
        }
    }

    fn expr(&self, id: Id, ctx: u8) -> String {
        if let Some(n) = self.bound.get(&id) {
            return n.clone();
        }
        match self.g.node(id) {
            Node::Const(bits) => {
                let v = f64::from_bits(bits);
                self.paren(number(v), if v < 0.0 { SUM } else { FACTOR }, ctx)
            }
            Node::Var(v) => self.var(v),
            Node::Add(..) => {
                let ts = terms::signed_terms(self.g, id, &|i| self.bound.contains_key(&i));
                let parts: Vec<(bool, String)> = ts
                    .iter()
                    .map(|&(neg, t)| (neg, self.unsigned(neg, t)))
                    .collect();
                let mut s = String::new();
                for (i, (neg, t)) in parts.iter().enumerate() {
                    match (i, neg) {
                        (0, true) => s.push('-'),
                        (0, false) => {}
                        (_, true) => s.push_str(" - "),
                        (_, false) => s.push_str(" + "),
                    }
                    s.push_str(t);
                }
                self.paren(s, SUM, ctx)
            }
            Node::Mul(..) => {
                let fs = terms::factors(self.g, id, &|i| self.bound.contains_key(&i));
                let mut s = String::new();
                let mut neg = false;
                for (i, &f) in fs.iter().enumerate() {
                    let piece = match self.g.as_const(f) {
                        Some(v) if i == 0 && v == -1.0 => {
                            neg = true;
                            continue;
                        }
                        Some(v) if i == 0 && v < 0.0 => {
                            neg = true;
                            number(-v)
                        }
                        _ => self.expr(f, FACTOR),
                    };
                    if !s.is_empty() {
                        s.push_str(self.times());
                    }
                    s.push_str(&piece);
                }
                let s = if neg { format!("-{s}") } else { s };
                self.paren(s, if neg { SUM } else { PRODUCT }, ctx)
            }
            Node::Div(a, b) => match self.notation {
                Notation::Text => {
                    let s = format!("{}/{}", self.expr(a, PRODUCT), self.expr(b, FACTOR));
                    self.paren(s, PRODUCT, ctx)
                }
                Notation::Latex => format!("\\frac{{{}}}{{{}}}", self.expr(a, 0), self.expr(b, 0)),
            },
            Node::Sin(a) => self.func("sin", a),
            Node::Cos(a) => self.func("cos", a),
            Node::Sqrt(a) => match self.notation {
                Notation::Text => format!("sqrt({})", self.expr(a, 0)),
                Notation::Latex => format!("\\sqrt{{{}}}", self.expr(a, 0)),
            },
            Node::Powi(a, n) => match self.notation {
                Notation::Text => format!("{}^{n}", self.expr(a, FACTOR + 1)),
                Notation::Latex => format!("{}^{{{n}}}", self.expr(a, FACTOR + 1)),
            },
        }
    }
}

/// One section: named subexpressions, then `label = value` for each root.
fn section(
    out: &mut String,
    g: &Graph,
    notation: Notation,
    vars: &[String],
    title: &str,
    rows: &[(String, Id)],
) {
    let roots: Vec<Id> = rows.iter().map(|(_, r)| *r).collect();
    let plan = plan(
        g,
        &roots,
        vars,
        &vars.iter().cloned().collect::<BTreeSet<_>>(),
    );
    let mut p = Printer {
        g,
        notation,
        vars,
        bound: BTreeMap::new(),
    };
    let mut lines: Vec<(String, String)> = Vec::new();
    for b in &plan.bindings {
        match b {
            Binding::Value { id, name } => {
                let value = p.expr(*id, 0);
                lines.push((p.name(name), value));
                p.bound.insert(*id, p.name(name));
            }
            Binding::SinCos {
                arg,
                sin,
                cos,
                sin_name,
                cos_name,
            } => {
                lines.push((p.name(sin_name), p.func("sin", *arg)));
                lines.push((p.name(cos_name), p.func("cos", *arg)));
                p.bound.insert(*sin, p.name(sin_name));
                p.bound.insert(*cos, p.name(cos_name));
            }
        }
    }
    let results: Vec<(String, String)> = rows
        .iter()
        .map(|(label, r)| (label.clone(), p.expr(*r, 0)))
        .collect();
    match notation {
        Notation::Text => {
            let _ = writeln!(out, "{title}");
            for (n, v) in &lines {
                let _ = writeln!(out, "    {n} = {v}");
            }
            for (n, v) in &results {
                let _ = writeln!(out, "  {n} = {v}");
            }
            out.push('\n');
        }
        Notation::Latex => {
            let _ = writeln!(out, "% {title}\n\\begin{{aligned}}");
            for (n, v) in lines.iter().chain(&results) {
                let _ = writeln!(out, "  {n} &= {v} \\\\");
            }
            let _ = writeln!(out, "\\end{{aligned}}\n");
        }
    }
}

/// A document being written: where it goes and how.
struct Doc<'a> {
    out: String,
    g: &'a Graph,
    notation: Notation,
    vars: &'a [String],
}

impl Doc<'_> {
    fn section(&mut self, title: &str, rows: &[(String, Id)]) {
        section(&mut self.out, self.g, self.notation, self.vars, title, rows);
    }

    /// `text` in plain text, `tex` in LaTeX.
    fn label(&self, text: String, tex: String) -> String {
        match self.notation {
            Notation::Text => text,
            Notation::Latex => tex,
        }
    }
}

/// V, g(q), φ, J_φ and the frame positions of a robot, in `notation`.
pub fn document(
    name: &str,
    model: &Model,
    sym: &Symbolic,
    vars: &[String],
    notation: Notation,
) -> String {
    let mut doc = Doc {
        out: String::new(),
        g: &sym.graph,
        notation,
        vars,
    };
    match notation {
        Notation::Text => {
            let _ = writeln!(
                doc.out,
                "{name}: closed-form statics, q = ({})\n",
                model.coords.join(", ")
            );
        }
        Notation::Latex => {
            let coords: Vec<String> = model.coords.iter().map(|c| latex_name(c)).collect();
            let _ = writeln!(
                doc.out,
                "% {name}: closed-form statics, q = ({})\n",
                coords.join(", ")
            );
        }
    }
    let potential = [(doc.label("V".into(), "V".into()), sym.potential)];
    doc.section("potential energy", &potential);
    if !model.springs.is_empty() {
        let parts = [
            (
                doc.label("V_weight".into(), "V_{\\mathrm{weight}}".into()),
                sym.weight_potential,
            ),
            (
                doc.label("V_springs".into(), "V_{\\mathrm{springs}}".into()),
                sym.spring_potential,
            ),
        ];
        doc.section("its parts: the links' weight and the springs", &parts);
    }
    let grav: Vec<(String, Id)> = model
        .coords
        .iter()
        .zip(&sym.gravity_torque)
        .map(|(c, &id)| {
            let tex = format!("g_{{{}}}", latex_name(c));
            (doc.label(format!("g_{c}"), tex), id)
        })
        .collect();
    doc.section("gravity torque g = dV/dq", &grav);
    if !model.constraints.is_empty() {
        constraint_sections(&mut doc, model, sym);
    }
    let mut pos = Vec::new();
    let names = model.public_frame_names();
    for (f, frame) in names
        .iter()
        .zip(model.public_frames.iter().map(|&i| &sym.frames[i]))
    {
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let tex = format!("{axis}_{{\\mathrm{{{}}}}}", f.replace('_', "\\_"));
            pos.push((doc.label(format!("{f}.{axis}"), tex), frame.position[k]));
        }
    }
    doc.section("frame origins (world axes)", &pos);
    doc.out
}

/// `φ` and `J_φ`.
fn constraint_sections(doc: &mut Doc, model: &Model, sym: &Symbolic) {
    let tex_name = |c: &str| c.replace('_', "\\_");
    let phi: Vec<(String, Id)> = model
        .constraints
        .iter()
        .zip(&sym.constraints)
        .map(|(c, &id)| {
            let tex = format!("\\phi_{{\\mathrm{{{}}}}}", tex_name(&c.name));
            (doc.label(format!("phi_{}", c.name), tex), id)
        })
        .collect();
    doc.section("constraints phi(q)", &phi);
    let mut jac = Vec::new();
    for (c, row) in model.constraints.iter().zip(&sym.constraint_jacobian) {
        for (q, &id) in model.coords.iter().zip(row) {
            let tex = format!(
                "\\frac{{\\partial \\phi_{{\\mathrm{{{}}}}}}}{{\\partial {}}}",
                tex_name(&c.name),
                latex_name(q)
            );
            jac.push((doc.label(format!("dphi_{}/d{q}", c.name), tex), id));
        }
    }
    doc.section("constraint Jacobian J_phi = dphi/dq", &jac);
}
