//! Validation of the raw description as a whole, before any algebra: names resolved, the links
//! form one tree, expressions name only what exists. Every problem is reported with a span and
//! a hint, and as many problems as can be found are reported at once. The result is the
//! validated [`Model`].
//!
//! One module per part: `tree` (the tree of `link`/`joint` items), `urdf` (the tree of a
//! URDF file's description, with `merge` for fixed-joint masses) or `mjcf` (an MJCF file's,
//! with its gravity and equality rows), `resolve` (names and expressions), `constraints`
//! (one resolver per constraint kind), `springs` (one term of the potential per spring),
//! `algebra` (the expressions both build); this module checks frames, gravity and wrench
//! sites and puts the model together.

mod algebra;
mod base;
mod constraints;
mod form;
mod merge;
mod mjcf;
mod resolve;
mod springs;
mod tree;
mod urdf;
mod urdf_base;

use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Expr, Form, Frame, Link, Model};
use crate::parse::RawRobot;
use crate::urdf::Source;
use proc_macro2::Span;
use resolve::{declare, frame_ref, vec_expr, Names, Scope};
use std::collections::BTreeMap;
use tree::Tree;

/// Turns the raw description (and the URDF file it names, read) into a validated [`Model`];
/// `None` when errors were reported. (The derive calls [`check_files`], which takes the MJCF
/// file as well.)
#[cfg(test)]
pub fn check(cx: &mut Ctxt, raw: &RawRobot, source: Option<&Source>, span: Span) -> Option<Model> {
    check_files(cx, raw, source, None, span)
}

/// [`check`] with the MJCF file `mjcf = "..."` names, read, as well.
pub fn check_files(
    cx: &mut Ctxt,
    raw: &RawRobot,
    source: Option<&Source>,
    mjcf_source: Option<&crate::mjcf::Source>,
    span: Span,
) -> Option<Model> {
    let mut names = Names::default();
    for (i, p) in raw.params.iter().enumerate() {
        names.params.insert(p.name.to_string(), i);
    }
    let mut urdf_rows = Vec::new();
    let mut mjcf_rows = Vec::new();
    let mut file_gravity = None;
    let tree = if raw.mjcf.path.is_some() {
        let (tree, g) = mjcf::tree(cx, raw, mjcf_source, &mut names, &mut mjcf_rows)?;
        file_gravity = Some(Expr::vec3(g));
        tree
    } else if raw.urdf.is_used() {
        urdf::tree(cx, raw, source, &mut names, span, &mut urdf_rows)?
    } else {
        tree::attribute_tree(cx, raw, &mut names, span)?
    };
    let Tree {
        links,
        joints,
        root,
        coords,
        limits,
        report,
        file_base,
    } = tree;
    let floating = base::base(cx, raw, file_base);
    let frames = frames(cx, raw, &links, &mut names);
    let gravity = match (&raw.gravity, file_gravity) {
        (_, Some(g)) => g,
        (Some(v), None) => {
            vec_expr(cx, v, &names, Scope::Parameters).unwrap_or_else(|| Expr::vec3([0.0; 3]))
        }
        (None, None) => Expr::vec3([0.0, 0.0, -9.81]),
    };
    let wrenches = wrench_sites(cx, raw, &names);
    // Which frames move, for the rows that would constrain nothing: known only for a tree
    // without errors and with a coordinate (without one, that is the error that matters).
    // (On a floating base every frame moves.)
    let moving = (!cx.has_errors() && !coords.is_empty() && floating.is_none()).then(|| {
        constraints::Moving {
            frames: moving_frames(&links, &joints, &frames),
            base: links[root].name.clone(),
        }
    });
    let mut constraints = constraints::resolve(cx, &raw.constraints, &names, moving.as_ref());
    urdf::append_rows(cx, raw, &mut constraints, urdf_rows);
    mjcf::append_rows(cx, raw, &mut constraints, mjcf_rows);
    let springs = springs::resolve(cx, &raw.springs, &joints, &names);
    if coords.is_empty() && !cx.has_errors() {
        no_moving_joint(cx, raw, source, span);
    }
    let public_frames = public_frames(cx, raw, &names, &links, &frames, &wrenches, &constraints);
    if cx.has_errors() {
        return None;
    }
    let mut model = Model {
        params: raw.params.iter().map(|p| p.name.to_string()).collect(),
        coords,
        limits,
        links,
        joints,
        root,
        floating,
        frames,
        public_frames,
        gravity,
        wrenches,
        constraints,
        springs,
        report,
        form: Form::Auto,
    };
    model.form = form::form(cx, raw.form, &model);
    (!cx.has_errors()).then_some(model)
}

/// The declared frames, which share the namespace of links (registered in `names`).
fn frames(cx: &mut Ctxt, raw: &RawRobot, links: &[Link], names: &mut Names) -> Vec<Frame> {
    let link_names: Vec<String> = links.iter().map(|l| l.name.clone()).collect();
    let link_index: BTreeMap<String, usize> = link_names
        .iter()
        .enumerate()
        .map(|(i, l)| (l.clone(), i))
        .collect();
    let mut frame_decl: BTreeMap<String, Span> = BTreeMap::new();
    for (i, f) in raw.frames.iter().enumerate() {
        if link_index.contains_key(&f.name.to_string()) {
            cx.error(
                f.name.span(),
                format!(
                    "`{}` is already the name of a link; frame names must differ from link names (a link is itself a frame at its origin: name it where a frame is expected, or rename this frame)",
                    f.name
                ),
            );
            continue;
        }
        declare(cx, &mut frame_decl, &f.name, "frame");
        names
            .frames
            .entry(f.name.to_string())
            .or_insert(links.len() + i);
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
        let offset = |v: &Option<crate::parse::Vec3>, cx: &mut Ctxt| {
            v.as_ref()
                .map(|v| vec_expr(cx, v, names, Scope::Parameters))
                .unwrap_or_else(|| Some(Expr::vec3([0.0; 3])))
        };
        let xyz = offset(&f.xyz, cx);
        let rpy = offset(&f.rpy, cx);
        if let (Some(link), Some(xyz), Some(rpy)) = (link, xyz, rpy) {
            frames.push(Frame {
                name: f.name.to_string(),
                link,
                xyz,
                rpy,
            });
        }
    }
    frames
}

/// Whether a joint moves each frame (links, then declared frames): a link moves when the
/// joint to its parent does or its parent moves (`joints` is parent-first).
fn moving_frames(links: &[Link], joints: &[crate::model::Joint], frames: &[Frame]) -> Vec<bool> {
    let mut moving = vec![false; links.len()];
    for j in joints {
        moving[j.child] = moving[j.parent] || j.motion.is_some();
    }
    let declared: Vec<bool> = frames.iter().map(|f| moving[f.link]).collect();
    moving.extend(declared);
    moving
}

/// The frame of each `wrench(...)` site, each declared once.
fn wrench_sites(cx: &mut Ctxt, raw: &RawRobot, names: &Names) -> Vec<usize> {
    let mut wrenches = Vec::new();
    for w in &raw.wrenches {
        if let Some(f) = frame_ref(cx, w, names) {
            if wrenches.contains(&f) {
                cx.error(
                    w.span(),
                    format!("a wrench site at `{w}` is declared twice"),
                );
            }
            wrenches.push(f);
        }
    }
    wrenches
}

/// `frames = [...]` resolved, with the wrench sites and friction contacts' frames (whose
/// functions the run-time helpers call); every frame without the item.
fn public_frames(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &Names,
    links: &[Link],
    frames: &[Frame],
    wrenches: &[usize],
    constraints: &[crate::model::Constraint],
) -> Vec<usize> {
    let all = links.len() + frames.len();
    let Some((list, _)) = &raw.public_frames else {
        return (0..all).collect();
    };
    let mut public = vec![false; all];
    for id in list {
        if let Some(f) = frame_ref(cx, id, names) {
            if public[f] {
                cx.error(id.span(), format!("`{id}` is listed twice in `frames`"));
            }
            public[f] = true;
        }
    }
    for &f in wrenches {
        public[f] = true;
    }
    for c in constraints {
        if let Some(fr) = &c.friction {
            public[fr.frame] = true;
        }
    }
    (0..all).filter(|&f| public[f]).collect()
}

/// The error for a robot without a coordinate, at what made every joint fixed.
fn no_moving_joint(cx: &mut Ctxt, raw: &RawRobot, source: Option<&Source>, span: Span) {
    let fixed = raw.joints.iter().find_map(|j| j.kind.as_ref());
    match (&raw.urdf.path, fixed) {
        (Some(path), _) => {
            // At the <robot> element: the mistake is the file's as a whole.
            let at = source
                .and_then(|s| Some((s.written.as_str(), s.read.as_ref().ok()?.robot)))
                .map(|(file, p)| format!("{file}:{}:{}: ", p.row, p.col))
                .unwrap_or_default();
            cx.error(
                path.span(),
                format!("{at}the robot has no moving joint: the URDF file's joints are all fixed (or mimic joints); a robot needs a revolute, continuous or prismatic joint"),
            )
        }
        (None, Some(kind)) => cx.error(
            kind.span(),
            "the robot has no moving joint, every joint is `fixed`: make one `revolute` or `prismatic` (with an `axis`)",
        ),
        (None, None) => cx.error(
            span,
            "the robot has no joint: add one, e.g. `joint(q1, revolute, parent = base, child = arm, axis = z)`",
        ),
    }
}
