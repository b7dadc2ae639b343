//! Parsing of the constraint kinds beyond plain `constraint(name = expr)`:
//!
//! ```text
//! contact(NAME, frame = F, plane = [nx, ny, nz], offset = d)            n̂·x = d
//! contact(NAME, frame = F, sphere = [cx, cy, cz], radius = r [, inside]) |x − c| = r
//! contact(NAME, frame = F, cylinder = [ax, ay, az], through = [px, py, pz], radius = r [, inside])
//! contact(NAME, frame = F, surface = ψ(x, y, z))                          ψ = 0, ψ > 0 free side
//! contact(..., bilateral)                                                 may pull as well as push
//! closure(NAME, frames = [A, B], axes = [x, y, z], align = [x, y, z])     p_A = p_B, R_A ≈ R_B
//! distance(NAME, frames = [A, B], length = d)                             |p_A − p_B| = d
//! coupling(NAME, joint = J, source = I, ratio = a, offset = b)            q_J = a·q_I + b
//! ```

use crate::attr::{
    arg_span, ident_value, known_key, leading_name, set_once, unknown_key, vec3, Arg, RawRobot,
    Vec3,
};
use crate::ctxt::Ctxt;
use crate::uexpr::{self, UExpr};
use proc_macro2::Span;
use syn::{Expr, Ident};

/// The surface of a contact.
#[derive(Clone, Debug)]
pub enum RawSurface {
    /// Outward normal and offset: `n̂·x = d`.
    Plane {
        normal: Vec3,
        offset: Option<UExpr>,
    },
    Sphere {
        center: Vec3,
        radius: UExpr,
    },
    Cylinder {
        axis: Vec3,
        through: Option<Vec3>,
        radius: UExpr,
    },
    /// `ψ(x, y, z)`, positive on the robot's side.
    General(UExpr),
}

/// One declared constraint of a structured kind.
#[derive(Clone, Debug)]
pub enum RawKind {
    /// `constraint(name = expr)`.
    Plain { name: Ident, expr: UExpr },
    Contact {
        name: Ident,
        frame: Ident,
        surface: RawSurface,
        /// The robot is inside the sphere or cylinder.
        inside: bool,
        bilateral: bool,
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
        length: UExpr,
    },
    Coupling {
        name: Ident,
        joint: Ident,
        source: Ident,
        ratio: Option<UExpr>,
        offset: Option<UExpr>,
    },
}

/// Parses `contact(...)`, `closure(...)`, `distance(...)` or `coupling(...)`.
pub fn parse(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>, raw: &mut RawRobot) {
    let kind = item.to_string();
    let example = match kind.as_str() {
        "contact" => "contact(tip_on_table, frame = tip, plane = [0.0, 0.0, 1.0], offset = 0.0)",
        "closure" => "closure(loop, frames = [coupler_end, rocker_end], axes = [x, y])",
        "distance" => "distance(rod, frames = [a, b], length = d)",
        _ => "coupling(gear, joint = q3, source = q2, ratio = -1.0, offset = 0.0)",
    };
    let Some((name, rest)) = leading_name(cx, item, args, example) else {
        return;
    };
    let parsed = match kind.as_str() {
        "contact" => contact(cx, name, rest, example),
        "closure" | "distance" => closure(cx, &kind, name, rest, example),
        _ => coupling(cx, name, rest, example),
    };
    if let Some(k) = parsed {
        raw.constraint_kinds.push(k);
    }
}

fn expr(cx: &mut Ctxt, v: &Expr) -> Option<UExpr> {
    uexpr::parse(cx, v)
}

fn contact(cx: &mut Ctxt, name: Ident, args: Vec<Arg>, example: &str) -> Option<RawKind> {
    const KEYS: [&str; 10] = [
        "frame",
        "plane",
        "offset",
        "sphere",
        "cylinder",
        "through",
        "radius",
        "surface",
        "inside",
        "bilateral",
    ];
    let (mut frame, mut offset, mut through, mut radius) = (None, None, None, None);
    let mut shape: Option<(Ident, Expr)> = None;
    let (mut inside, mut bilateral) = (false, false);
    // A setting given with a value that was reported as wrong is not also reported as missing.
    let mut frame_given = false;
    for a in args {
        let Some(a) = known_key(cx, "contact", a, &KEYS) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "frame" => {
                frame_given = true;
                let id = ident_value(cx, &v, "a frame or link name");
                set_once(cx, &mut frame, id, &k);
            }
            Arg::KeyValue(k, v) if k == "offset" => {
                let e = expr(cx, &v);
                set_once(cx, &mut offset, e, &k);
            }
            Arg::KeyValue(k, v) if k == "radius" => {
                let e = expr(cx, &v);
                set_once(cx, &mut radius, e, &k);
            }
            Arg::KeyValue(k, v) if k == "through" => {
                let e = vec3(cx, &v);
                set_once(cx, &mut through, e, &k);
            }
            Arg::KeyValue(k, v)
                if ["plane", "sphere", "cylinder", "surface"]
                    .iter()
                    .any(|s| k == s) =>
            {
                if let Some((prev, _)) = &shape {
                    cx.error(
                        k.span(),
                        format!("a contact has one surface, and `{prev}` is already given"),
                    );
                } else {
                    shape = Some((k, v));
                }
            }
            Arg::Flag(k) if k == "inside" => inside = true,
            Arg::Flag(k) if k == "bilateral" => bilateral = true,
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "contact", &k, &KEYS),
            Arg::Positional(e) => cx.error(
                arg_span(&Arg::Positional(e)),
                format!("unexpected value; a contact reads `{example}`"),
            ),
        }
    }
    let Some(frame) = frame else {
        if !frame_given {
            cx.error(
                name.span(),
                format!("contact `{name}` needs the frame that touches the surface: `frame = tip`"),
            );
        }
        return None;
    };
    let Some((shape, value)) = shape else {
        cx.error(name.span(), format!("contact `{name}` needs a surface: `plane = [nx, ny, nz]`, `sphere = [cx, cy, cz]`, `cylinder = [ax, ay, az]` or `surface = ψ(x, y, z)`"));
        return None;
    };
    let need_radius = |cx: &mut Ctxt, radius: Option<UExpr>| {
        if radius.is_none() {
            cx.error(
                shape.span(),
                format!("a `{shape}` contact needs `radius = r`"),
            );
        }
        radius
    };
    let surface = match shape.to_string().as_str() {
        "plane" => RawSurface::Plane {
            normal: vec3(cx, &value)?,
            offset,
        },
        "sphere" => RawSurface::Sphere {
            center: vec3(cx, &value)?,
            radius: need_radius(cx, radius)?,
        },
        "cylinder" => RawSurface::Cylinder {
            axis: vec3(cx, &value)?,
            through,
            radius: need_radius(cx, radius)?,
        },
        _ => RawSurface::General(expr(cx, &value)?),
    };
    if inside && matches!(surface, RawSurface::Plane { .. } | RawSurface::General(_)) {
        cx.error(shape.span(), "`inside` applies to sphere and cylinder contacts; for a plane or surface, orient the normal (ψ > 0 on the robot's side)");
    }
    Some(RawKind::Contact {
        name,
        frame,
        surface,
        inside,
        bilateral,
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
                .and_then(|id| ["x", "y", "z"].iter().position(|n| id == n)),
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
) -> Option<RawKind> {
    let keys: &[&str] = if kind == "closure" {
        &["frames", "axes", "align"]
    } else {
        &["frames", "length"]
    };
    let (mut frames, mut axes, mut align, mut length) = (None, None, None, None);
    // A setting given with a value that was reported as wrong is not also reported as missing.
    let (mut frames_given, mut length_given) = (false, false);
    for a in args {
        let Some(a) = known_key(cx, kind, a, keys) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "frames" => {
                frames_given = true;
                let pair = frame_pair(cx, &v);
                set_once(cx, &mut frames, pair, &k);
            }
            Arg::KeyValue(k, v) if k == "axes" && kind == "closure" => {
                let l = Some(axis_list(cx, &v));
                set_once(cx, &mut axes, l, &k);
            }
            Arg::KeyValue(k, v) if k == "align" && kind == "closure" => {
                let l = Some(axis_list(cx, &v));
                set_once(cx, &mut align, l, &k);
            }
            Arg::KeyValue(k, v) if k == "length" && kind == "distance" => {
                length_given = true;
                let e = expr(cx, &v);
                set_once(cx, &mut length, e, &k);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, kind, &k, keys),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; write `{example}`"))
            }
        }
    }
    let Some(frames) = frames else {
        if !frames_given {
            cx.error(
                name.span(),
                format!("`{name}` needs the two frames it joins: `frames = [a, b]`"),
            );
        }
        return None;
    };
    if kind == "distance" {
        let Some(length) = length else {
            if !length_given {
                cx.error(name.span(), format!("distance `{name}` needs `length = d`"));
            }
            return None;
        };
        return Some(RawKind::Distance {
            name,
            frames,
            length,
        });
    }
    let axes = axes.unwrap_or_else(|| vec![(0, name.span()), (1, name.span()), (2, name.span())]);
    let align = align.unwrap_or_default();
    if axes.is_empty() && align.is_empty() {
        cx.error(name.span(), format!("closure `{name}` constrains nothing: give `axes = [x, y, z]` and/or `align = [...]`"));
        return None;
    }
    Some(RawKind::Closure {
        name,
        frames,
        axes,
        align,
    })
}

fn frame_pair(cx: &mut Ctxt, v: &Expr) -> Option<(Ident, Ident)> {
    if let Expr::Array(arr) = v {
        if arr.elems.len() == 2 {
            let a = ident_value(cx, &arr.elems[0], "a frame or link name");
            let b = ident_value(cx, &arr.elems[1], "a frame or link name");
            return Some((a?, b?));
        }
        let n = arr.elems.len();
        let first = match arr.elems.first() {
            Some(Expr::Path(p)) => p.path.get_ident().map(|i| i.to_string()),
            _ => None,
        };
        let fix = match (n, first) {
            (1, Some(f)) => format!("`frames = [{f}, <frame or link>]`"),
            _ => "`frames = [a, b]`".to_string(),
        };
        cx.error_spanned(
            v,
            format!("expected two frames or links, found {n}: write {fix}"),
        );
        return None;
    }
    cx.error_spanned(v, "expected two frames: `[a, b]`");
    None
}

fn coupling(cx: &mut Ctxt, name: Ident, args: Vec<Arg>, example: &str) -> Option<RawKind> {
    const KEYS: [&str; 4] = ["joint", "source", "ratio", "offset"];
    let (mut joint, mut source, mut ratio, mut offset) = (None, None, None, None);
    // A setting given with a value that was reported as wrong is not also reported as missing.
    let mut joints_given = 0;
    for a in args {
        let Some(a) = known_key(cx, "coupling", a, &KEYS) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "joint" || k == "source" => {
                joints_given += 1;
                let id = ident_value(cx, &v, "a joint name");
                if k == "joint" {
                    set_once(cx, &mut joint, id, &k);
                } else {
                    set_once(cx, &mut source, id, &k);
                }
            }
            Arg::KeyValue(k, v) if k == "ratio" || k == "offset" => {
                let e = expr(cx, &v);
                if k == "ratio" {
                    set_once(cx, &mut ratio, e, &k);
                } else {
                    set_once(cx, &mut offset, e, &k);
                }
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "coupling", &k, &KEYS),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; write `{example}`"))
            }
        }
    }
    match (joint, source) {
        (Some(joint), Some(source)) => Some(RawKind::Coupling {
            name,
            joint,
            source,
            ratio,
            offset,
        }),
        _ => {
            if joints_given < 2 {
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
