//! Constraint rows from `constraint`, `contact`, `closure`, `distance` and `coupling`: names
//! resolved, rows expanded and normalised.
//!
//! Contacts are written as the penetration depth `φ` along the outward unit normal `n̂` (the
//! normal points to the robot's side), so `∇φ = −n̂ᵀ J_x` and `J_φᵀ λ` is the torque with which
//! the robot pushes into the surface with a force of `λ` newtons: `λ ≥ 0` is compressive.

use super::resolve::{declare, expr, frame_ref, vec_expr, Names, Scope};
use crate::parse::constraint::{RawConstraint, RawSurface};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Constraint, ConstraintKind, Expr};
use std::collections::BTreeMap;
use syn::Ident;

fn b(e: Expr) -> Box<Expr> {
    Box::new(e)
}
fn add(a: Expr, c: Expr) -> Expr {
    Expr::Add(b(a), b(c))
}
fn sub(a: Expr, c: Expr) -> Expr {
    Expr::Sub(b(a), b(c))
}
fn mul(a: Expr, c: Expr) -> Expr {
    Expr::Mul(b(a), b(c))
}
fn div(a: Expr, c: Expr) -> Expr {
    Expr::Div(b(a), b(c))
}
fn dot(a: &[Expr; 3], c: &[Expr; 3]) -> Expr {
    let t = |k: usize| mul(a[k].clone(), c[k].clone());
    add(add(t(0), t(1)), t(2))
}
fn norm(a: &[Expr; 3]) -> Expr {
    Expr::Sqrt(b(dot(a, a)))
}
fn point(frame: usize) -> [Expr; 3] {
    [0, 1, 2].map(|k| Expr::FramePos(frame, k))
}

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

/// All constraint rows, in declaration order.
pub fn resolve(cx: &mut Ctxt, kinds: &[RawConstraint], names: &Names) -> Vec<Constraint> {
    let mut declared = BTreeMap::new();
    let mut rows = Vec::new();
    let mut push = |cx: &mut Ctxt,
                    name: &Ident,
                    suffix: &str,
                    expr: Expr,
                    unilateral: bool,
                    kind: ConstraintKind| {
        let full = Ident::new(&format!("{name}{suffix}"), name.span());
        declare(cx, &mut declared, &full, "constraint");
        rows.push(Constraint {
            name: full.to_string(),
            expr,
            unilateral,
            kind,
        });
    };
    for k in kinds {
        match k {
            RawConstraint::Plain { name, expr: e } => {
                if let Some(e) = expr(cx, e, names, Scope::Configuration) {
                    push(cx, name, "", e, false, ConstraintKind::Plain);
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
                let p = point(f);
                let unilateral = !bilateral;
                match surface {
                    RawSurface::Plane { normal, offset } => {
                        let (Some(n), d) = (
                            vec_expr(cx, normal, names, Scope::Parameters),
                            offset
                                .as_ref()
                                .map(|o| expr(cx, o, names, Scope::Parameters)),
                        ) else {
                            continue;
                        };
                        let Some(n) = unit(cx, n, normal.span, "plane normal") else {
                            continue;
                        };
                        let d = match d {
                            Some(Some(d)) => d,
                            Some(None) => continue,
                            None => Expr::Num(0.0),
                        };
                        // Penetration depth d − n̂·p.
                        let phi = sub(d, dot(&n, &p));
                        push(
                            cx,
                            name,
                            "",
                            phi,
                            unilateral,
                            ConstraintKind::Contact { normal: n },
                        );
                    }
                    RawSurface::Sphere { center, radius } => {
                        let c = vec_expr(cx, center, names, Scope::Parameters);
                        let r = expr(cx, radius, names, Scope::Parameters);
                        let (Some(c), Some(r)) = (c, r) else { continue };
                        let v: [Expr; 3] = [0, 1, 2].map(|k| sub(p[k].clone(), c[k].clone()));
                        let (phi, n) = radial(v, r, *inside);
                        push(
                            cx,
                            name,
                            "",
                            phi,
                            unilateral,
                            ConstraintKind::Contact { normal: n },
                        );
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
                        let (Some(a), Some(o), Some(r)) = (a, o, r) else {
                            continue;
                        };
                        let Some(a) = unit(cx, a, axis.span, "cylinder axis") else {
                            continue;
                        };
                        let v: [Expr; 3] = [0, 1, 2].map(|k| sub(p[k].clone(), o[k].clone()));
                        let along = dot(&v, &a);
                        let perp: [Expr; 3] =
                            [0, 1, 2].map(|k| sub(v[k].clone(), mul(along.clone(), a[k].clone())));
                        let (phi, n) = radial(perp, r, *inside);
                        push(
                            cx,
                            name,
                            "",
                            phi,
                            unilateral,
                            ConstraintKind::Contact { normal: n },
                        );
                    }
                    RawSurface::General(psi) => {
                        if let Some(psi) = expr(cx, psi, names, Scope::Surface) {
                            push(
                                cx,
                                name,
                                "",
                                Expr::Num(0.0),
                                unilateral,
                                ConstraintKind::Surface { frame: f, psi },
                            );
                        }
                    }
                }
            }
            RawConstraint::Closure {
                name,
                frames,
                axes,
                align,
            } => {
                let (Some(fa), Some(fb)) = (
                    frame_ref(cx, &frames.0, names),
                    frame_ref(cx, &frames.1, names),
                ) else {
                    continue;
                };
                for &(k, _) in axes {
                    let phi = sub(Expr::FramePos(fa, k), Expr::FramePos(fb, k));
                    push(
                        cx,
                        name,
                        &format!("_{}", ["x", "y", "z"][k as usize]),
                        phi,
                        false,
                        ConstraintKind::Plain,
                    );
                }
                // Rotation error about world axis k: ½ vee(M − Mᵀ)ₖ with M = R_a R_bᵀ.
                let m = |i: u8, j: u8| {
                    let t = |l: u8| mul(Expr::FrameRot(fa, i, l), Expr::FrameRot(fb, j, l));
                    add(add(t(0), t(1)), t(2))
                };
                for &(k, _) in align {
                    let (i, j) = [(2, 1), (0, 2), (1, 0)][k as usize];
                    let phi = mul(Expr::Num(0.5), sub(m(i, j), m(j, i)));
                    push(
                        cx,
                        name,
                        &format!("_r{}", ["x", "y", "z"][k as usize]),
                        phi,
                        false,
                        ConstraintKind::Plain,
                    );
                }
            }
            RawConstraint::Distance {
                name,
                frames,
                length,
            } => {
                let fa = frame_ref(cx, &frames.0, names);
                let fb = frame_ref(cx, &frames.1, names);
                let d = expr(cx, length, names, Scope::Parameters);
                let (Some(fa), Some(fb), Some(d)) = (fa, fb, d) else {
                    continue;
                };
                let (pa, pb) = (point(fa), point(fb));
                let v: [Expr; 3] = [0, 1, 2].map(|k| sub(pa[k].clone(), pb[k].clone()));
                push(cx, name, "", sub(norm(&v), d), false, ConstraintKind::Plain);
            }
            RawConstraint::Coupling {
                name,
                joint,
                source,
                ratio,
                offset,
            } => {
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
                let a = ratio.as_ref().map_or(Some(Expr::Num(1.0)), |r| {
                    expr(cx, r, names, Scope::Parameters)
                });
                let c = offset.as_ref().map_or(Some(Expr::Num(0.0)), |o| {
                    expr(cx, o, names, Scope::Parameters)
                });
                let (Some(j), Some(i), Some(a), Some(c)) = (j, i, a, c) else {
                    continue;
                };
                if i == j {
                    cx.error(source.span(), "a joint cannot be coupled to itself");
                    continue;
                }
                let phi = sub(Expr::Coord(j), add(mul(a, Expr::Coord(i)), c));
                push(cx, name, "", phi, false, ConstraintKind::Plain);
            }
        }
    }
    rows
}
