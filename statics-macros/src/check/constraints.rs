//! Constraint rows from `constraint`, `contact`, `closure`, `distance` and `coupling`: names
//! resolved, rows expanded and normalised.
//!
//! Contacts are written as the penetration depth `φ` along the outward unit normal `n̂` (the
//! normal points to the robot's side), so `∇φ = −n̂ᵀ J_x` and `J_φᵀ λ` is the torque with which
//! the robot pushes into the surface with a force of `λ` newtons: `λ ≥ 0` is compressive.

use super::algebra::{add, b, div, dot, mul, norm, point, sub};
use super::resolve::{declare, expr, frame_ref, vec_expr, Names, Scope};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Constraint, ConstraintKind, Expr};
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
        });
    }
}

/// All constraint rows, in declaration order.
pub fn resolve(cx: &mut Ctxt, constraints: &[RawConstraint], names: &Names) -> Vec<Constraint> {
    let mut rows = Rows {
        declared: BTreeMap::new(),
        rows: Vec::new(),
    };
    for c in constraints {
        match c {
            RawConstraint::Plain { name, expr: e } => {
                if let Some(e) = expr(cx, e, names, Scope::Configuration) {
                    rows.push(cx, name, "", e, false, ConstraintKind::Plain);
                }
            }
            RawConstraint::Contact {
                name,
                frame,
                surface,
                inside,
                bilateral,
            } => {
                let Some(f) = frame_ref(cx, frame, names) else {
                    continue;
                };
                let unilateral = !bilateral;
                let Some((phi, kind)) = contact(cx, names, f, surface, *inside) else {
                    continue;
                };
                rows.push(cx, name, "", phi, unilateral, kind);
            }
            RawConstraint::Closure {
                name,
                frames,
                axes,
                align,
            } => closure(cx, names, &mut rows, name, frames, axes, align),
            RawConstraint::Distance {
                name,
                frames,
                length,
            } => {
                if let Some(phi) = distance(cx, names, frames, length) {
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

/// `closure(...)`: one row per position axis (`_x`, ...), then one per aligned axis (`_rx`).
fn closure(
    cx: &mut Ctxt,
    names: &Names,
    rows: &mut Rows,
    name: &Ident,
    frames: &(Ident, Ident),
    axes: &[(u8, proc_macro2::Span)],
    align: &[(u8, proc_macro2::Span)],
) {
    let (Some(fa), Some(fb)) = (
        frame_ref(cx, &frames.0, names),
        frame_ref(cx, &frames.1, names),
    ) else {
        return;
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
}

/// `distance(...)`: `|p_A − p_B| − d`.
fn distance(
    cx: &mut Ctxt,
    names: &Names,
    frames: &(Ident, Ident),
    length: &RawExpr,
) -> Option<Expr> {
    let fa = frame_ref(cx, &frames.0, names);
    let fb = frame_ref(cx, &frames.1, names);
    let d = expr(cx, length, names, Scope::Parameters);
    let (fa, fb, d) = (fa?, fb?, d?);
    let (pa, pb) = (point(fa), point(fb));
    let v: [Expr; 3] = [0, 1, 2].map(|k| sub(pa[k].clone(), pb[k].clone()));
    Some(sub(norm(&v), d))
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
