//! The constraint items:
//!
//! ```text
//! constraint(NAME = e, ...)                                               φ = e
//! contact(NAME, frame = F, plane = [nx, ny, nz], offset = d)            n̂·x = d
//! contact(NAME, frame = F, sphere = [cx, cy, cz], radius = r [, inside]) |x − c| = r
//! contact(NAME, frame = F, cylinder = [ax, ay, az], through = [px, py, pz], radius = r [, inside])
//! contact(NAME, frame = F, surface = ψ(x, y, z))                          ψ = 0, ψ > 0 free side
//! contact(..., bilateral)                                                 may pull as well as push
//! contact(..., friction = mu)                                             Coulomb friction coefficient
//! closure(NAME, frames = [A, B], axes = [x, y, z], align = [x, y, z])     p_A = p_B, R_A ≈ R_B
//! distance(NAME, frames = [A, B], length = d)                             |p_A − p_B| = d
//! coupling(NAME, joint = J, source = I, ratio = a, offset = b)            q_J = a·q_I + b
//! ```

use super::args::{
    arg_span, frame_pair, ident_value, known_key, leading_name, unknown_key, vec3, Arg, Slot,
};
use super::args::{Syntax, Vec3};
use super::expr::{self, RawExpr};
use super::keys;
use crate::ctxt::Ctxt;
use proc_macro2::Span;
use syn::{Expr, Ident};

/// The surface of a contact.
#[derive(Clone, Debug)]
pub enum RawSurface {
    /// Outward normal and offset: `n̂·x = d`.
    Plane {
        normal: Vec3,
        offset: Option<RawExpr>,
    },
    Sphere {
        center: Vec3,
        radius: RawExpr,
    },
    Cylinder {
        axis: Vec3,
        through: Option<Vec3>,
        radius: RawExpr,
    },
    /// `ψ(x, y, z)`, positive on the robot's side.
    General(RawExpr),
}

/// One declared constraint item.
#[derive(Clone, Debug)]
pub enum RawConstraint {
    /// `constraint(name = expr)`.
    Plain { name: Ident, expr: RawExpr },
    Contact {
        name: Ident,
        frame: Ident,
        surface: RawSurface,
        /// The robot is inside the sphere or cylinder.
        inside: bool,
        bilateral: bool,
        /// `friction = μ`, the Coulomb coefficient of the contact's friction cone.
        friction: Option<RawExpr>,
    },
    Closure {
        name: Ident,
        frames: (Ident, Ident),
        /// Position components (0 = x, 1 = y, 2 = z), each with its span.
        axes: Vec<(u8, Span)>,
        /// Orientation alignment about these world axes.
        align: Vec<(u8, Span)>,
    },
    Distance {
        name: Ident,
        frames: (Ident, Ident),
        length: RawExpr,
    },
    Coupling {
        name: Ident,
        joint: Ident,
        source: Ident,
        ratio: Option<RawExpr>,
        offset: Option<RawExpr>,
    },
}

/// `constraint(NAME = e, ...)`: one plain row per name.
pub fn plain(cx: &mut Ctxt, args: Vec<Arg>) -> Vec<RawConstraint> {
    let mut rows = Vec::new();
    for a in args {
        match a {
            Arg::KeyValue(name, e) => {
                if let Some(expr) = expr::parse(cx, &e) {
                    rows.push(RawConstraint::Plain { name, expr });
                }
            }
            other => cx.error(
                arg_span(&other),
                "expected `name = expression`, e.g. `constraint(wall = ee.x - x0)`",
            ),
        }
    }
    rows
}

/// Parses `contact(...)`, `closure(...)`, `distance(...)` or `coupling(...)`.
pub fn structured(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>) -> Option<RawConstraint> {
    let kind = item.to_string();
    let example = match kind.as_str() {
        "contact" => "contact(tip_on_table, frame = tip, plane = [0.0, 0.0, 1.0], offset = 0.0)",
        "closure" => "closure(loop, frames = [coupler_end, rocker_end], axes = [x, y])",
        "distance" => "distance(rod, frames = [a, b], length = d)",
        _ => "coupling(gear, joint = q3, source = q2, ratio = -1.0, offset = 0.0)",
    };
    let (name, mut rest) = leading_name(cx, item, args, example)?;
    if kind != "contact" {
        rest.retain(|a| match a {
            Arg::KeyValue(k, _) if k == "friction" => {
                cx.error(k.span(), format!("`friction` is a setting of contacts, and a {kind} has no friction cone: `contact(NAME, frame = F, plane = [0.0, 0.0, 1.0], friction = 0.6)`"));
                false
            }
            _ => true,
        });
    }
    match kind.as_str() {
        "contact" => contact(cx, name, rest, example),
        "closure" | "distance" => closure(cx, &kind, name, rest, example),
        _ => coupling(cx, name, rest, example),
    }
}

fn expr(cx: &mut Ctxt, v: &Expr) -> Option<RawExpr> {
    expr::parse(cx, v)
}

/// The settings of a contact as written; the surface's value is read once its kind is known.
#[derive(Default)]
struct ContactSettings {
    frame: Slot<Ident>,
    offset: Slot<RawExpr>,
    through: Slot<Vec3>,
    radius: Slot<RawExpr>,
    /// `plane = ...`, `sphere = ...`, `cylinder = ...` or `surface = ...`.
    shape: Option<(Ident, Syntax)>,
    inside: bool,
    bilateral: bool,
    friction: Slot<RawExpr>,
}

fn contact(cx: &mut Ctxt, name: Ident, args: Vec<Arg>, example: &str) -> Option<RawConstraint> {
    let mut s = ContactSettings::default();
    for a in args {
        let Some(a) = known_key(cx, "contact", a, &keys::CONTACT) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "frame" => {
                let id = ident_value(cx, &v, "a frame or link name");
                s.frame.set(cx, &k, id);
            }
            Arg::KeyValue(k, v) if k == "offset" || k == "radius" || k == "friction" => {
                let e = expr(cx, &v);
                let slot = match k.to_string().as_str() {
                    "offset" => &mut s.offset,
                    "radius" => &mut s.radius,
                    _ => &mut s.friction,
                };
                slot.set(cx, &k, e);
            }
            Arg::KeyValue(k, v) if k == "through" => {
                let e = vec3(cx, &v);
                s.through.set(cx, &k, e);
            }
            Arg::KeyValue(k, v) if keys::SURFACES.iter().any(|s| k == s) => {
                if let Some((prev, _)) = &s.shape {
                    cx.error(
                        k.span(),
                        format!("a contact has one surface, and `{prev}` is already given"),
                    );
                } else {
                    s.shape = Some((k, v));
                }
            }
            Arg::Flag(k) if k == "inside" => s.inside = true,
            Arg::Flag(k) if k == "bilateral" => s.bilateral = true,
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "contact", &k, &keys::CONTACT),
            Arg::Positional(e) => cx.error(
                arg_span(&Arg::Positional(e)),
                format!("unexpected value; a contact reads `{example}`"),
            ),
        }
    }
    let frame_given = s.frame.given();
    let Some(frame) = s.frame.get() else {
        if !frame_given {
            cx.error(
                name.span(),
                format!("contact `{name}` needs the frame that touches the surface: `frame = tip`"),
            );
        }
        return None;
    };
    let Some((shape, value)) = s.shape else {
        cx.error(name.span(), format!("contact `{name}` needs a surface: `plane = [nx, ny, nz]`, `sphere = [cx, cy, cz]`, `cylinder = [ax, ay, az]` or `surface = ψ(x, y, z)`"));
        return None;
    };
    let (offset, through, radius) = (s.offset.get(), s.through.get(), s.radius.get());
    let surface = surface(cx, &shape, &value, offset, through, radius)?;
    if s.inside && matches!(surface, RawSurface::Plane { .. } | RawSurface::General(_)) {
        cx.error(shape.span(), "`inside` applies to sphere and cylinder contacts; for a plane or surface, orient the normal (ψ > 0 on the robot's side)");
    }
    let friction = s.friction.get();
    if let (true, Some(mu)) = (s.bilateral, &friction) {
        cx.error(mu.span(), format!("contact `{name}` is `bilateral`, but a friction cone needs a contact that only pushes (`‖f_t‖ ≤ μ f_n` with `f_n ≥ 0`): remove `bilateral` or `friction`"));
    }
    Some(RawConstraint::Contact {
        name,
        frame,
        surface,
        inside: s.inside,
        bilateral: s.bilateral,
        friction,
    })
}

/// The surface `shape = value` with the settings it takes.
fn surface(
    cx: &mut Ctxt,
    shape: &Ident,
    value: &Expr,
    offset: Option<RawExpr>,
    through: Option<Vec3>,
    radius: Option<RawExpr>,
) -> Option<RawSurface> {
    let need_radius = |cx: &mut Ctxt, radius: Option<RawExpr>| {
        if radius.is_none() {
            cx.error(
                shape.span(),
                format!("a `{shape}` contact needs `radius = r`"),
            );
        }
        radius
    };
    Some(match shape.to_string().as_str() {
        "plane" => RawSurface::Plane {
            normal: vec3(cx, value)?,
            offset,
        },
        "sphere" => RawSurface::Sphere {
            center: vec3(cx, value)?,
            radius: need_radius(cx, radius)?,
        },
        "cylinder" => RawSurface::Cylinder {
            axis: vec3(cx, value)?,
            through,
            radius: need_radius(cx, radius)?,
        },
        _ => RawSurface::General(expr(cx, value)?),
    })
}

fn axis_list(cx: &mut Ctxt, v: &Expr) -> Vec<(u8, Span)> {
    let Expr::Array(arr) = v else {
        cx.error_spanned(v, "expected a list of axes such as `[x, y]`");
        return Vec::new();
    };
    let mut out: Vec<(u8, Span)> = Vec::new();
    for e in &arr.elems {
        let k = match e {
            Expr::Path(p) => p
                .path
                .get_ident()
                .and_then(|id| keys::AXES.iter().position(|n| id == n)),
            _ => None,
        };
        match k {
            Some(k) if out.iter().any(|(j, _)| *j == k as u8) => {
                cx.error_spanned(e, "this axis is listed twice")
            }
            Some(k) => out.push((k as u8, syn::spanned::Spanned::span(e))),
            None => cx.error_spanned(e, "expected `x`, `y` or `z`"),
        }
    }
    out
}

fn closure(
    cx: &mut Ctxt,
    kind: &str,
    name: Ident,
    args: Vec<Arg>,
    example: &str,
) -> Option<RawConstraint> {
    let keys: &[&str] = if kind == "closure" {
        &keys::CLOSURE
    } else {
        &keys::DISTANCE
    };
    let (mut frames, mut axes, mut align, mut length) = (
        Slot::default(),
        Slot::default(),
        Slot::default(),
        Slot::default(),
    );
    for a in args {
        let Some(a) = known_key(cx, kind, a, keys) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "frames" => {
                let pair = frame_pair(cx, &v, "frames");
                frames.set(cx, &k, pair);
            }
            Arg::KeyValue(k, v) if (k == "axes" || k == "align") && kind == "closure" => {
                let l = Some(axis_list(cx, &v));
                let slot = if k == "axes" { &mut axes } else { &mut align };
                slot.set(cx, &k, l);
            }
            Arg::KeyValue(k, v) if k == "length" && kind == "distance" => {
                let e = expr(cx, &v);
                length.set(cx, &k, e);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, kind, &k, keys),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; write `{example}`"))
            }
        }
    }
    let frames_given = frames.given();
    let Some(frames) = frames.get() else {
        if !frames_given {
            cx.error(
                name.span(),
                format!("`{name}` needs the two frames it joins: `frames = [a, b]`"),
            );
        }
        return None;
    };
    if kind == "distance" {
        let length_given = length.given();
        let Some(length) = length.get() else {
            if !length_given {
                cx.error(name.span(), format!("distance `{name}` needs `length = d`"));
            }
            return None;
        };
        return Some(RawConstraint::Distance {
            name,
            frames,
            length,
        });
    }
    let axes = axes
        .get()
        .unwrap_or_else(|| vec![(0, name.span()), (1, name.span()), (2, name.span())]);
    let align = align.get().unwrap_or_default();
    if axes.is_empty() && align.is_empty() {
        cx.error(name.span(), format!("closure `{name}` constrains nothing: give `axes = [x, y, z]` and/or `align = [...]`"));
        return None;
    }
    Some(RawConstraint::Closure {
        name,
        frames,
        axes,
        align,
    })
}

fn coupling(cx: &mut Ctxt, name: Ident, args: Vec<Arg>, example: &str) -> Option<RawConstraint> {
    let (mut joint, mut source) = (Slot::default(), Slot::default());
    let (mut ratio, mut offset) = (Slot::default(), Slot::default());
    for a in args {
        let Some(a) = known_key(cx, "coupling", a, &keys::COUPLING) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "joint" || k == "source" => {
                let id = ident_value(cx, &v, "a joint name");
                let slot = if k == "joint" {
                    &mut joint
                } else {
                    &mut source
                };
                slot.set(cx, &k, id);
            }
            Arg::KeyValue(k, v) if k == "ratio" || k == "offset" => {
                let e = expr(cx, &v);
                let slot = if k == "ratio" {
                    &mut ratio
                } else {
                    &mut offset
                };
                slot.set(cx, &k, e);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "coupling", &k, &keys::COUPLING),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; write `{example}`"))
            }
        }
    }
    // Either joint written, even twice or with a wrong value, counts: only a missing one is
    // reported here.
    let written = joint.times() + source.times();
    match (joint.get(), source.get()) {
        (Some(joint), Some(source)) => Some(RawConstraint::Coupling {
            name,
            joint,
            source,
            ratio: ratio.get(),
            offset: offset.get(),
        }),
        _ => {
            if written < 2 {
                cx.error(
                    name.span(),
                    format!(
                        "coupling `{name}` needs `joint = ...` and `source = ...`: `{example}`"
                    ),
                );
            }
            None
        }
    }
}
