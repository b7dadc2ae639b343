//! Validation of the raw attributes as a whole, before any algebra: names resolved, the links
//! form one tree, expressions name only what exists. Every problem is reported with a span and
//! a hint, and as many problems as can be found are reported at once.

use crate::attr::{AxisSpec, RawRobot, Vec3};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Constraint, Expr, Frame, Joint, JointKind, Link, Model, Motion};
use crate::uexpr::{BinOp, Func, UExpr};
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::Ident;

/// What an expression may refer to.
#[derive(Clone, Copy, PartialEq)]
enum Scope {
    /// Parameters and numbers (masses, offsets, gravity).
    Parameters,
    /// Also joint coordinates and frame coordinates (constraints).
    Configuration,
}

struct Names {
    params: BTreeMap<String, usize>,
    coords: BTreeMap<String, usize>,
    fixed_joints: Vec<String>,
    frames: BTreeMap<String, usize>,
}

/// Turns the raw description into a validated [`Model`]; `None` when errors were reported.
pub fn check(cx: &mut Ctxt, raw: &RawRobot, span: Span) -> Option<Model> {
    let mut names = Names {
        params: BTreeMap::new(),
        coords: BTreeMap::new(),
        fixed_joints: Vec::new(),
        frames: BTreeMap::new(),
    };
    for (i, p) in raw.params.iter().enumerate() {
        names.params.insert(p.name.to_string(), i);
    }

    // Links and frames share one namespace.
    let mut frame_decl: BTreeMap<String, Span> = BTreeMap::new();
    for (i, l) in raw.links.iter().enumerate() {
        declare(cx, &mut frame_decl, &l.name, "link or frame");
        names.frames.entry(l.name.to_string()).or_insert(i);
    }
    for (i, f) in raw.frames.iter().enumerate() {
        declare(cx, &mut frame_decl, &f.name, "link or frame");
        names
            .frames
            .entry(f.name.to_string())
            .or_insert(raw.links.len() + i);
    }
    if raw.links.is_empty() {
        cx.error(span, "a robot needs links and joints: add `#[statics(link(base), link(arm, mass = m), joint(q1, revolute, parent = base, child = arm, axis = z))]`");
        return None;
    }

    // Joints: names (shared with parameters), kinds, parent and child links.
    let mut expr_decl: BTreeMap<String, Span> = BTreeMap::new();
    for p in &raw.params {
        expr_decl.insert(p.name.to_string(), p.name.span());
    }
    let link_index: BTreeMap<String, usize> = raw
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.to_string(), i))
        .collect();
    let link_names: Vec<String> = raw.links.iter().map(|l| l.name.to_string()).collect();
    let mut kinds = Vec::new();
    for j in &raw.joints {
        if let std::collections::btree_map::Entry::Vacant(e) = expr_decl.entry(j.name.to_string()) {
            e.insert(j.name.span());
        } else {
            cx.error(
                j.name.span(),
                format!("`{}` is already the name of a parameter or joint; joint and parameter names must be unique", j.name),
            );
        }
        let kind = match &j.kind {
            Some(k) if k == "revolute" => Some(JointKind::Revolute),
            Some(k) if k == "prismatic" => Some(JointKind::Prismatic),
            Some(k) if k == "fixed" => Some(JointKind::Fixed),
            Some(k) => {
                let ks = k.to_string();
                cx.error(
                    k.span(),
                    format!(
                        "unknown joint type `{ks}`: expected revolute, prismatic or fixed{}",
                        suggestion(&ks, ["revolute", "prismatic", "fixed"])
                    ),
                );
                None
            }
            None => {
                cx.error(
                    j.name.span(),
                    format!(
                        "joint `{}` needs a type: `joint({}, revolute, ...)` (or prismatic, fixed)",
                        j.name, j.name
                    ),
                );
                None
            }
        };
        kinds.push(kind);
        if kind == Some(JointKind::Fixed) {
            names.fixed_joints.push(j.name.to_string());
        } else if kind.is_some() {
            let n = names.coords.len();
            names.coords.insert(j.name.to_string(), n);
        }
    }
    // Coordinates keep declaration order.
    let coords: Vec<String> = {
        let mut v: Vec<(usize, String)> =
            names.coords.iter().map(|(k, &i)| (i, k.clone())).collect();
        v.sort();
        v.into_iter().map(|(_, k)| k).collect()
    };

    let mut parent_of: Vec<Option<usize>> = vec![None; raw.links.len()];
    let mut joints = Vec::new();
    for (ji, j) in raw.joints.iter().enumerate() {
        let resolve_link = |cx: &mut Ctxt, id: &Option<Ident>, role: &str| -> Option<usize> {
            let Some(id) = id else {
                cx.error(
                    j.name.span(),
                    format!(
                        "joint `{}` has no {role} link: add `{role} = <link>`",
                        j.name
                    ),
                );
                return None;
            };
            match link_index.get(&id.to_string()) {
                Some(&i) => Some(i),
                None => {
                    let s = id.to_string();
                    let hint = if names.frames.contains_key(&s) {
                        format!("; `{s}` is a frame, and joints connect links (attach the frame to a link instead)")
                    } else {
                        suggestion(&s, link_names.iter().map(String::as_str))
                    };
                    cx.error(
                        id.span(),
                        format!("unknown link `{s}`: declare it with `link({s}, ...)`{hint}"),
                    );
                    None
                }
            }
        };
        let parent = resolve_link(cx, &j.parent, "parent");
        let child = resolve_link(cx, &j.child, "child");
        if let (Some(p), Some(c)) = (parent, child) {
            if p == c {
                cx.error(
                    j.child.as_ref().map_or(j.name.span(), Ident::span),
                    format!(
                        "joint `{}` connects link `{}` to itself",
                        j.name, raw.links[c].name
                    ),
                );
            } else if let Some(prev) = parent_of[c] {
                cx.error(
                    j.child.as_ref().map_or(j.name.span(), Ident::span),
                    format!(
                        "link `{}` already has a parent joint (`{}`); a link has one parent (for a closed loop, use a loop-closure constraint)",
                        raw.links[c].name, raw.joints[prev].name
                    ),
                );
            } else {
                parent_of[c] = Some(ji);
            }
        }
        let kind = kinds[ji];
        let axis = match (kind, &j.axis) {
            (Some(JointKind::Fixed), Some(ax)) => {
                cx.error(axis_span(ax), "a fixed joint has no axis; remove `axis`");
                None
            }
            (Some(JointKind::Fixed), None) | (None, _) => Some([0.0, 0.0, 1.0]),
            (Some(_), None) => {
                cx.error(
                    j.name.span(),
                    format!(
                        "joint `{}` needs an axis: `axis = z` (or x, y, -z, [ax, ay, az])",
                        j.name
                    ),
                );
                None
            }
            (Some(_), Some(ax)) => constant_axis(cx, ax, &names),
        };
        let xyz = j
            .xyz
            .as_ref()
            .map(|v| vec_expr(cx, v, &names, Scope::Parameters));
        let rpy = j
            .rpy
            .as_ref()
            .map(|v| vec_expr(cx, v, &names, Scope::Parameters));
        if let (Some(p), Some(c), Some(kind), Some(axis)) = (parent, child, kind, axis) {
            let motion = (kind != JointKind::Fixed).then(|| Motion {
                coord: names.coords[&j.name.to_string()],
                multiplier: 1.0,
                offset: 0.0,
            });
            joints.push(Joint {
                name: j.name.to_string(),
                kind,
                parent: p,
                child: c,
                axis,
                xyz: xyz.flatten().unwrap_or_else(|| Expr::vec3([0.0; 3])),
                rpy: rpy.flatten().unwrap_or_else(|| Expr::vec3([0.0; 3])),
                motion,
            });
        }
    }

    // One tree: exactly one root, every link reached from it.
    let roots: Vec<usize> = (0..raw.links.len())
        .filter(|&i| parent_of[i].is_none())
        .collect();
    let root = match roots.first() {
        Some(&r) => r,
        None => {
            cx.error(raw.links[0].name.span(), "the joints form a cycle: every link has a parent, so there is no base link; a closed loop is described with a loop-closure constraint");
            return None;
        }
    };
    for &extra in &roots[1..] {
        cx.error(
            raw.links[extra].name.span(),
            format!(
                "link `{}` is not connected to the base link `{}`: add a joint with `child = {}` (a robot is one tree)",
                raw.links[extra].name, raw.links[root].name, raw.links[extra].name
            ),
        );
    }
    // Links whose parent chain never reaches the root lie on a cycle.
    let mut reported_cycle = false;
    for start in 0..raw.links.len() {
        let mut seen = vec![false; raw.links.len()];
        let mut l = start;
        while let Some(ji) = parent_of[l] {
            if seen[l] {
                if !reported_cycle {
                    cx.error(
                        raw.joints[ji].name.span(),
                        format!("joint `{}` closes a cycle of links; a kinematic tree has no cycles (describe a closed loop with a loop-closure constraint)", raw.joints[ji].name),
                    );
                    reported_cycle = true;
                }
                break;
            }
            seen[l] = true;
            let Some(p) = raw.joints[ji]
                .parent
                .as_ref()
                .and_then(|p| link_index.get(&p.to_string()))
            else {
                break;
            };
            l = *p;
        }
    }

    // Links, frames, gravity, wrenches, constraints.
    let links: Vec<Link> = raw
        .links
        .iter()
        .map(|l| Link {
            name: l.name.to_string(),
            mass: l
                .mass
                .as_ref()
                .and_then(|m| expr(cx, m, &names, Scope::Parameters))
                .unwrap_or(Expr::Num(0.0)),
            com: l
                .com
                .as_ref()
                .and_then(|c| vec_expr(cx, c, &names, Scope::Parameters))
                .unwrap_or_else(|| Expr::vec3([0.0; 3])),
        })
        .collect();
    for l in &raw.links {
        if let Some(m) = &l.mass {
            if let Some(v) =
                expr(&mut Ctxt::new(), m, &names, Scope::Parameters).and_then(|e| e.as_constant())
            {
                if v < 0.0 {
                    cx.error(
                        m.span(),
                        format!("the mass of link `{}` is negative ({v})", l.name),
                    );
                }
            }
        }
    }
    let mut frames = Vec::new();
    for f in &raw.frames {
        let link = match &f.link {
            Some(id) => match link_index.get(&id.to_string()) {
                Some(&i) => Some(i),
                None => {
                    let s = id.to_string();
                    cx.error(
                        id.span(),
                        format!(
                            "unknown link `{s}` for frame `{}`{}",
                            f.name,
                            suggestion(&s, link_names.iter().map(String::as_str))
                        ),
                    );
                    None
                }
            },
            None => {
                cx.error(
                    f.name.span(),
                    format!(
                        "frame `{}` must be attached to a link: add `link = <link>`",
                        f.name
                    ),
                );
                None
            }
        };
        let xyz = f
            .xyz
            .as_ref()
            .map(|v| vec_expr(cx, v, &names, Scope::Parameters))
            .unwrap_or_else(|| Some(Expr::vec3([0.0; 3])));
        let rpy = f
            .rpy
            .as_ref()
            .map(|v| vec_expr(cx, v, &names, Scope::Parameters))
            .unwrap_or_else(|| Some(Expr::vec3([0.0; 3])));
        if let (Some(link), Some(xyz), Some(rpy)) = (link, xyz, rpy) {
            frames.push(Frame {
                name: f.name.to_string(),
                link,
                xyz,
                rpy,
            });
        }
    }
    let gravity = match &raw.gravity {
        Some(v) => {
            vec_expr(cx, v, &names, Scope::Parameters).unwrap_or_else(|| Expr::vec3([0.0; 3]))
        }
        None => Expr::vec3([0.0, 0.0, -9.81]),
    };
    let mut wrenches = Vec::new();
    for w in &raw.wrenches {
        if let Some(f) = frame_ref(cx, w, &names) {
            if wrenches.contains(&f) {
                cx.error(
                    w.span(),
                    format!("a wrench site at `{w}` is declared twice"),
                );
            }
            wrenches.push(f);
        }
    }
    let mut constraint_decl = BTreeMap::new();
    let mut constraints = Vec::new();
    for c in &raw.constraints {
        declare(cx, &mut constraint_decl, &c.name, "constraint");
        if let Some(e) = expr(cx, &c.expr, &names, Scope::Configuration) {
            constraints.push(Constraint {
                name: c.name.to_string(),
                expr: e,
                unilateral: false,
            });
        }
    }
    if coords.is_empty() && !cx.has_errors() {
        cx.error(
            span,
            "the robot has no moving joint: add a revolute or prismatic joint",
        );
    }

    if cx.has_errors() {
        return None;
    }
    // Order joints parent-first (breadth first from the root, declaration order among siblings).
    let mut ordered = Vec::with_capacity(joints.len());
    let mut queue = vec![root];
    let mut k = 0;
    while k < queue.len() {
        let l = queue[k];
        k += 1;
        for j in joints.iter().filter(|j| j.parent == l) {
            ordered.push(j.clone());
            queue.push(j.child);
        }
    }
    Some(Model {
        params: raw.params.iter().map(|p| p.name.to_string()).collect(),
        coords,
        links,
        joints: ordered,
        root,
        frames,
        gravity,
        wrenches,
        constraints,
    })
}

fn declare(cx: &mut Ctxt, seen: &mut BTreeMap<String, Span>, name: &Ident, what: &str) {
    let s = name.to_string();
    if let std::collections::btree_map::Entry::Vacant(e) = seen.entry(s.clone()) {
        e.insert(name.span());
    } else {
        cx.error(
            name.span(),
            format!("duplicate {what} name `{s}`; names must be unique"),
        );
    }
}

fn axis_span(ax: &AxisSpec) -> Span {
    match ax {
        AxisSpec::Named(_, _, s) => *s,
        AxisSpec::Vector(v) => v.span,
    }
}

fn constant_axis(cx: &mut Ctxt, ax: &AxisSpec, names: &Names) -> Option<[f64; 3]> {
    match ax {
        AxisSpec::Named(k, sign, _) => {
            let mut a = [0.0; 3];
            a[*k] = *sign;
            Some(a)
        }
        AxisSpec::Vector(v) => {
            let e = vec_expr(cx, v, names, Scope::Parameters)?;
            let vals: Option<Vec<f64>> = e.iter().map(Expr::as_constant).collect();
            let Some(vals) = vals else {
                cx.error(v.span, "a joint axis must be a constant direction made of numbers, e.g. `[0.0, 1.0, 1.0]`");
                return None;
            };
            let norm = (vals[0] * vals[0] + vals[1] * vals[1] + vals[2] * vals[2]).sqrt();
            if !(norm.is_finite() && norm > 1e-12) {
                cx.error(
                    v.span,
                    "a joint axis cannot be zero: give a direction such as `[0.0, 0.0, 1.0]`",
                );
                return None;
            }
            Some([vals[0] / norm, vals[1] / norm, vals[2] / norm])
        }
    }
}

fn vec_expr(cx: &mut Ctxt, v: &Vec3, names: &Names, scope: Scope) -> Option<[Expr; 3]> {
    let a = expr(cx, &v.items[0], names, scope);
    let b = expr(cx, &v.items[1], names, scope);
    let c = expr(cx, &v.items[2], names, scope);
    Some([a?, b?, c?])
}

fn frame_ref(cx: &mut Ctxt, id: &Ident, names: &Names) -> Option<usize> {
    let s = id.to_string();
    match names.frames.get(&s) {
        Some(&f) => Some(f),
        None => {
            let all: Vec<&str> = names.frames.keys().map(String::as_str).collect();
            cx.error(id.span(), format!("unknown frame `{s}`: declare it with `frame({s}, link = ...)` or name a link{}", suggestion(&s, all)));
            None
        }
    }
}

fn expr(cx: &mut Ctxt, e: &UExpr, names: &Names, scope: Scope) -> Option<Expr> {
    let bx = |x: Option<Expr>| x.map(Box::new);
    Some(match e {
        UExpr::Num(v, _) => Expr::Num(*v),
        UExpr::Name(id) => {
            let s = id.to_string();
            if let Some(&p) = names.params.get(&s) {
                Expr::Param(p)
            } else if let Some(&c) = names.coords.get(&s) {
                if scope == Scope::Parameters {
                    cx.error(id.span(), format!("`{s}` is a joint coordinate; masses, offsets, axes and gravity may use only parameters (struct fields) and numbers"));
                    return None;
                }
                Expr::Coord(c)
            } else if names.fixed_joints.contains(&s) {
                cx.error(
                    id.span(),
                    format!("`{s}` is a fixed joint and has no coordinate"),
                );
                return None;
            } else if names.frames.contains_key(&s) {
                cx.error(
                    id.span(),
                    format!(
                        "`{s}` is a frame; use one of its coordinates: `{s}.x`, `{s}.y` or `{s}.z`"
                    ),
                );
                return None;
            } else {
                let mut candidates: Vec<&str> = names.params.keys().map(String::as_str).collect();
                if scope == Scope::Configuration {
                    candidates.extend(names.coords.keys().map(String::as_str));
                }
                let what = if scope == Scope::Configuration {
                    "a struct field (parameter) or a joint"
                } else {
                    "a struct field (parameter)"
                };
                cx.error(
                    id.span(),
                    format!(
                        "unknown name `{s}`: expected {what}{}",
                        suggestion(&s, candidates)
                    ),
                );
                return None;
            }
        }
        UExpr::Coord(frame, axis, span) => {
            if scope == Scope::Parameters {
                cx.error(*span, "frame coordinates can only be used in constraints");
                return None;
            }
            Expr::FramePos(frame_ref(cx, frame, names)?, *axis)
        }
        UExpr::Neg(a, _) => Expr::Neg(bx(expr(cx, a, names, scope))?),
        UExpr::Bin(op, a, b, _) => {
            let a = expr(cx, a, names, scope);
            let b = expr(cx, b, names, scope);
            let (a, b) = (Box::new(a?), Box::new(b?));
            match op {
                BinOp::Add => Expr::Add(a, b),
                BinOp::Sub => Expr::Sub(a, b),
                BinOp::Mul => Expr::Mul(a, b),
                BinOp::Div => Expr::Div(a, b),
            }
        }
        UExpr::Call(f, a, _) => {
            let a = bx(expr(cx, a, names, scope))?;
            match f {
                Func::Sin => Expr::Sin(a),
                Func::Cos => Expr::Cos(a),
                Func::Sqrt => Expr::Sqrt(a),
            }
        }
        UExpr::Powi(a, n, _) => Expr::Powi(bx(expr(cx, a, names, scope))?, *n),
    })
}
