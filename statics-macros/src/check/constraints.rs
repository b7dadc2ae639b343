//! Constraint rows from `constraint`, `contact`, `closure`, `distance` and `coupling`: names
//! resolved, rows expanded and normalised.
//!
//! Contacts are written as the penetration depth `φ` along the outward unit normal `n̂` (the
//! normal points to the robot's side), so `∇φ = −n̂ᵀ J_x` and `J_φᵀ λ` is the torque with which
//! the robot pushes into the surface with a force of `λ` newtons: `λ ≥ 0` is compressive.

use super::algebra::{add, b, div, dot, mul, norm, point, sub};
use super::resolve::{declare, expr, frame_ref, vec_expr, Names, Scope};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Constraint, ConstraintKind, Expr, Friction};
use crate::parse::constraint::{RawConstraint, RawSurface};
use crate::parse::expr::RawExpr;
use std::collections::BTreeMap;
use syn::Ident;

/// A unit vector: normalised numerically when constant, symbolically otherwise.
fn unit(cx: &mut Ctxt, v: [Expr; 3], span: proc_macro2::Span, what: &str) -> Option<[Expr; 3]> {
    let c: Option<Vec<f64>> = v.iter().map(Expr::as_constant).collect();
    match c {
        Some(c) => {
            let n = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            if !(n.is_finite() && n > 1e-12) {
                cx.error(span, format!("the {what} cannot be zero"));
                return None;
            }
            Some([
                Expr::Num(c[0] / n),
                Expr::Num(c[1] / n),
                Expr::Num(c[2] / n),
            ])
        }
        None => {
            let n = norm(&v);
            Some(v.map(|e| div(e, n.clone())))
        }
    }
}

/// Penetration depth and outward unit normal of a round surface of radius `r`, from the radial
/// vector `v` (point minus centre, or minus the axis): outside, `φ = r − |v|` and `n̂ = v/|v|`;
/// inside, `φ = |v| − r` and `n̂ = −v/|v|`.
fn radial(v: [Expr; 3], r: Expr, inside: bool) -> (Expr, [Expr; 3]) {
    let dist = norm(&v);
    let phi = if inside {
        sub(dist.clone(), r)
    } else {
        sub(r, dist.clone())
    };
    let n = v.map(|e| {
        let u = div(e, dist.clone());
        if inside {
            Expr::Neg(b(u))
        } else {
            u
        }
    });
    (phi, n)
}

/// The rows resolved so far, with their names (each declared once).
struct Rows {
    declared: BTreeMap<String, proc_macro2::Span>,
    rows: Vec<Constraint>,
}

impl Rows {
    /// The row `name` + `suffix` (`loop_x` of `closure(loop, ...)`).
    fn push(
        &mut self,
        cx: &mut Ctxt,
        name: &Ident,
        suffix: &str,
        expr: Expr,
        unilateral: bool,
        kind: ConstraintKind,
    ) {
        let full = Ident::new(&format!("{name}{suffix}"), name.span());
        declare(cx, &mut self.declared, &full, "constraint");
        self.rows.push(Constraint {
            name: full.to_string(),
            expr,
            unilateral,
            kind,
            friction: None,
        });
    }
}

/// `friction = μ`: an expression of parameters and numbers; a number must be `≥ 0`.
fn friction_coefficient(cx: &mut Ctxt, mu: &RawExpr, names: &Names) -> Option<Expr> {
    let e = expr(cx, mu, names, Scope::Parameters)?;
    match e.as_constant() {
        Some(v) if v < 0.0 => {
            cx.error(
                mu.span(),
                format!("a friction coefficient is `≥ 0`, and this one is {v}: the cone `‖f_t‖ ≤ μ f_n` would be empty"),
            );
            None
        }
        _ => Some(e),
    }
}

/// Which frames a joint moves, by frame index (links, then declared frames), and the name of
/// the base link: what tells a row that constrains nothing.
pub struct Moving {
    pub frames: Vec<bool>,
    pub base: String,
}

/// Whether `e` names something that moves: a joint coordinate, or a coordinate or rotation
/// entry of a frame that a joint moves (every frame, without `moving`). A row that does not
/// is constant, its Jacobian row zero. (Names only: `q1 - q1` counts as moving.)
fn names_motion(e: &Expr, moving: Option<&Moving>) -> bool {
    let frame = |f: usize| moving.is_none_or(|m| m.frames.get(f).copied().unwrap_or(true));
    e.nodes().any(|n| match n {
        Expr::Coord(_) => true,
        Expr::FramePos(f, _) | Expr::FrameRot(f, _, _) => frame(*f),
        _ => false,
    })
}

/// The frames `e` names, in order, once each.
fn named_frames(e: &Expr, out: &mut Vec<usize>) {
    for n in e.nodes() {
        if let Expr::FramePos(f, _) | Expr::FrameRot(f, _, _) = n {
            if !out.contains(f) {
                out.push(*f);
            }
        }
    }
}

/// The error for `constraint(name = e)` when `e` (written as `raw`) constrains nothing.
fn constant_row(
    cx: &mut Ctxt,
    name: &Ident,
    raw: &RawExpr,
    e: &Expr,
    names: &Names,
    moving: Option<&Moving>,
) {
    let mut frames = Vec::new();
    named_frames(e, &mut frames);
    let frame_name = |f: &usize| {
        names
            .frames
            .iter()
            .find(|(_, &i)| i == *f)
            .map_or(String::new(), |(n, _)| format!("`{n}`"))
    };
    // The robot's own names as examples: its first coordinate and a frame that moves (the
    // last declared, most likely a tool).
    let coord = names
        .coords
        .iter()
        .find(|(_, &i)| i == 0)
        .map_or("q1", |(n, _)| n.as_str());
    let moving_frame = moving
        .and_then(|m| m.frames.iter().rposition(|&moves| moves))
        .and_then(|f| names.frames.iter().find(|(_, &i)| i == f))
        .map_or("frame", |(n, _)| n.as_str());
    let why = match frames.as_slice() {
        [] => "it names no joint coordinate and no frame coordinate, only parameters and numbers"
            .to_string(),
        [f] => format!(
            "it names no joint coordinate, and no joint moves frame {}",
            frame_name(f)
        ),
        fs => format!(
            "it names no joint coordinate, and no joint moves frames {}",
            fs.iter().map(frame_name).collect::<Vec<_>>().join(", ")
        ),
    };
    cx.error_between(
        raw.span(),
        raw.end_span(),
        format!("constraint `{name}` constrains nothing that moves: {why}, so its row of the constraint Jacobian would be zero; write it in joint coordinates (`{coord}`) or in coordinates of a frame that a joint moves (`{moving_frame}.x`)"),
    );
}

/// The error for a contact, closure or distance `name` whose frames no joint moves.
fn fixed_frames(
    cx: &mut Ctxt,
    what: &str,
    name: &Ident,
    frames: &[&Ident],
    moving: Option<&Moving>,
) {
    let (Some(m), Some(first)) = (moving, frames.first()) else {
        return;
    };
    let (which, them, fix) = match frames {
        [a, b] => (
            format!("neither `{a}` nor `{b}` moves"),
            "them",
            "at least one of its frames",
        ),
        _ => (format!("frame `{first}` does not move"), "it", "its frame"),
    };
    cx.error(
        first.span(),
        format!(
            "{what} `{name}` constrains nothing that moves: {which} (no joint lies between {them} and the base link `{}`), so its row of the constraint Jacobian would be zero; put {fix} on a link that a joint moves",
            m.base
        ),
    );
}

/// All constraint rows, in declaration order; a row that constrains nothing (no joint
/// coordinate, no frame that a joint moves) is an error.
pub fn resolve(
    cx: &mut Ctxt,
    constraints: &[RawConstraint],
    names: &Names,
    moving: Option<&Moving>,
) -> Vec<Constraint> {
    let mut rows = Rows {
        declared: BTreeMap::new(),
        rows: Vec::new(),
    };
    let moves = |f: usize| moving.is_none_or(|m| m.frames.get(f).copied().unwrap_or(true));
    for c in constraints {
        match c {
            RawConstraint::Plain { name, expr: raw } => {
                if let Some(e) = expr(cx, raw, names, Scope::Configuration) {
                    // Without a coordinate at all, that is the error that matters.
                    if !names.coords.is_empty() && !names_motion(&e, moving) {
                        constant_row(cx, name, raw, &e, names, moving);
                    }
                    rows.push(cx, name, "", e, false, ConstraintKind::Plain);
                }
            }
            RawConstraint::Contact {
                name,
                frame,
                surface,
                inside,
                bilateral,
                friction,
            } => {
                let Some(f) = frame_ref(cx, frame, names) else {
                    continue;
                };
                if !moves(f) {
                    fixed_frames(cx, "contact", name, &[frame], moving);
                }
                let unilateral = !bilateral;
                let mu = friction
                    .as_ref()
                    .and_then(|mu| friction_coefficient(cx, mu, names));
                let Some((phi, kind)) = contact(cx, names, f, surface, *inside) else {
                    continue;
                };
                rows.push(cx, name, "", phi, unilateral, kind);
                if let Some(row) = rows.rows.last_mut() {
                    row.friction = mu.map(|mu| Friction { mu, frame: f });
                }
            }
            RawConstraint::Closure {
                name,
                frames,
                axes,
                align,
            } => {
                if let Some((a, b)) = closure(cx, names, &mut rows, name, frames, axes, align) {
                    if !moves(a) && !moves(b) {
                        fixed_frames(cx, "closure", name, &[&frames.0, &frames.1], moving);
                    }
                }
            }
            RawConstraint::Distance {
                name,
                frames,
                length,
            } => {
                if let Some((phi, a, b)) = distance(cx, names, frames, length) {
                    if !moves(a) && !moves(b) {
                        fixed_frames(cx, "distance", name, &[&frames.0, &frames.1], moving);
                    }
                    rows.push(cx, name, "", phi, false, ConstraintKind::Plain);
                }
            }
            RawConstraint::Coupling {
                name,
                joint,
                source,
                ratio,
                offset,
            } => {
                let (ratio, offset) = (ratio.as_ref(), offset.as_ref());
                if let Some(phi) = coupling(cx, names, joint, source, ratio, offset) {
                    rows.push(cx, name, "", phi, false, ConstraintKind::Plain);
                }
            }
        }
    }
    rows.rows
}

/// The penetration depth of frame `f` into `surface`, and the row's kind (its normal).
fn contact(
    cx: &mut Ctxt,
    names: &Names,
    f: usize,
    surface: &RawSurface,
    inside: bool,
) -> Option<(Expr, ConstraintKind)> {
    let p = point(f);
    let (phi, normal) = match surface {
        RawSurface::Plane { normal, offset } => {
            let (Some(n), d) = (
                vec_expr(cx, normal, names, Scope::Parameters),
                offset
                    .as_ref()
                    .map(|o| expr(cx, o, names, Scope::Parameters)),
            ) else {
                return None;
            };
            let n = unit(cx, n, normal.span, "plane normal")?;
            let d = match d {
                Some(Some(d)) => d,
                Some(None) => return None,
                None => Expr::Num(0.0),
            };
            // Penetration depth d − n̂·p.
            (sub(d, dot(&n, &p)), n)
        }
        RawSurface::Sphere { center, radius } => {
            let c = vec_expr(cx, center, names, Scope::Parameters);
            let r = expr(cx, radius, names, Scope::Parameters);
            let (c, r) = (c?, r?);
            let v: [Expr; 3] = [0, 1, 2].map(|k| sub(p[k].clone(), c[k].clone()));
            radial(v, r, inside)
        }
        RawSurface::Cylinder {
            axis,
            through,
            radius,
        } => {
            let a = vec_expr(cx, axis, names, Scope::Parameters);
            let o = match through {
                Some(t) => vec_expr(cx, t, names, Scope::Parameters),
                None => Some(Expr::vec3([0.0; 3])),
            };
            let r = expr(cx, radius, names, Scope::Parameters);
            let (a, o, r) = (a?, o?, r?);
            let a = unit(cx, a, axis.span, "cylinder axis")?;
            let v: [Expr; 3] = [0, 1, 2].map(|k| sub(p[k].clone(), o[k].clone()));
            let along = dot(&v, &a);
            let perp: [Expr; 3] =
                [0, 1, 2].map(|k| sub(v[k].clone(), mul(along.clone(), a[k].clone())));
            radial(perp, r, inside)
        }
        RawSurface::General(psi) => {
            let psi = expr(cx, psi, names, Scope::Surface)?;
            return Some((Expr::Num(0.0), ConstraintKind::Surface { frame: f, psi }));
        }
    };
    Some((phi, ConstraintKind::Contact { normal }))
}

/// `closure(...)`: one row per position axis (`_x`, ...), then one per aligned axis (`_rx`);
/// the two frames, when they resolve.
fn closure(
    cx: &mut Ctxt,
    names: &Names,
    rows: &mut Rows,
    name: &Ident,
    frames: &(Ident, Ident),
    axes: &[(u8, proc_macro2::Span)],
    align: &[(u8, proc_macro2::Span)],
) -> Option<(usize, usize)> {
    let (Some(fa), Some(fb)) = (
        frame_ref(cx, &frames.0, names),
        frame_ref(cx, &frames.1, names),
    ) else {
        return None;
    };
    for &(k, _) in axes {
        let phi = sub(Expr::FramePos(fa, k), Expr::FramePos(fb, k));
        let suffix = format!("_{}", ["x", "y", "z"][k as usize]);
        rows.push(cx, name, &suffix, phi, false, ConstraintKind::Plain);
    }
    // Rotation error about world axis k: ½ vee(M − Mᵀ)ₖ with M = R_a R_bᵀ.
    let m = |i: u8, j: u8| {
        let t = |l: u8| mul(Expr::FrameRot(fa, i, l), Expr::FrameRot(fb, j, l));
        add(add(t(0), t(1)), t(2))
    };
    for &(k, _) in align {
        let (i, j) = [(2, 1), (0, 2), (1, 0)][k as usize];
        let phi = mul(Expr::Num(0.5), sub(m(i, j), m(j, i)));
        let suffix = format!("_r{}", ["x", "y", "z"][k as usize]);
        rows.push(cx, name, &suffix, phi, false, ConstraintKind::Plain);
    }
    Some((fa, fb))
}

/// `distance(...)`: `|p_A − p_B| − d`, with the two frames.
fn distance(
    cx: &mut Ctxt,
    names: &Names,
    frames: &(Ident, Ident),
    length: &RawExpr,
) -> Option<(Expr, usize, usize)> {
    let fa = frame_ref(cx, &frames.0, names);
    let fb = frame_ref(cx, &frames.1, names);
    let d = expr(cx, length, names, Scope::Parameters);
    let (fa, fb, d) = (fa?, fb?, d?);
    let (pa, pb) = (point(fa), point(fb));
    let v: [Expr; 3] = [0, 1, 2].map(|k| sub(pa[k].clone(), pb[k].clone()));
    Some((sub(norm(&v), d), fa, fb))
}

/// `coupling(...)`: `q_J − (a·q_I + b)`.
fn coupling(
    cx: &mut Ctxt,
    names: &Names,
    joint: &Ident,
    source: &Ident,
    ratio: Option<&RawExpr>,
    offset: Option<&RawExpr>,
) -> Option<Expr> {
    let coord = |cx: &mut Ctxt, id: &Ident| match names.coords.get(&id.to_string()) {
        Some(&c) => Some(c),
        None => {
            let s = id.to_string();
            cx.error(
                id.span(),
                format!(
                    "unknown joint `{s}` (a coupling relates two non-fixed joints){}",
                    suggestion(&s, names.coords.keys().map(String::as_str))
                ),
            );
            None
        }
    };
    let (j, i) = (coord(cx, joint), coord(cx, source));
    let a = ratio.map_or(Some(Expr::Num(1.0)), |r| {
        expr(cx, r, names, Scope::Parameters)
    });
    let c = offset.map_or(Some(Expr::Num(0.0)), |o| {
        expr(cx, o, names, Scope::Parameters)
    });
    let (j, i, a, c) = (j?, i?, a?, c?);
    if i == j {
        cx.error(source.span(), "a joint cannot be coupled to itself");
        return None;
    }
    Some(sub(Expr::Coord(j), add(mul(a, Expr::Coord(i)), c)))
}
