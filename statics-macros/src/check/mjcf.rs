//! The kinematic tree of an MJCF file's [`Description`], as MuJoCo composes it.
//!
//! Semantics (MuJoCo 3's `mj_kinematics`):
//! - a body's frame is its parent's moved by `pos` and its orientation; each of its joints,
//!   in document order, then moves it: a hinge rotates it by `q − ref` about the joint's
//!   `axis` through the joint's `pos`, a slide translates it by `(q − ref)·axis`, both given
//!   in the body frame as the joints before it left it. Our coordinates are MuJoCo's `qpos`
//!   (so `q = ref` draws the body as the file does, and the limits are the `range` as
//!   written), in MuJoCo's joint order (document order, body by body);
//! - a body with several joints becomes a chain of massless links, one per joint, named
//!   after the joint (`body/joint` when that name is taken) at the joint's anchor; the body's
//!   own link carries its mass and is where the last joint leaves it;
//! - a body without joints is welded to its parent: its mass is merged at compile time with
//!   the moving body it hangs from ([`merge`](super::merge)), and it stays a frame;
//! - every body is a frame named after it (`world` for the world body), every site a frame
//!   named after the site (massless, fixed to its body);
//! - `equality connect` gives three rows `NAME_x/_y/_z` (the anchor on body1 and the same
//!   point of body2 at `qpos0` coincide, in world axes), `weld` three more `NAME_rx/_ry/_rz`
//!   (the relative orientation stays the one of `relpose`, or of `qpos0`), as `closure(...)`
//!   rows are formed; `equality joint` one row `NAME`, `q1 − ref1 − (c0 + c1·(q2 − ref2))`.
//!   An unnamed constraint is named `equalityN` (N its MuJoCo id).

use super::algebra::{add, mul, sub};
use super::merge;
use super::resolve::Names;
use super::tree::{limit_problems, Tree};
use crate::ctxt::{suggestion, Ctxt};
use crate::mjcf::desc::{self, Description, Diag, Ends, Equality, JointType, Rot};
use crate::mjcf::orient::{apply, mat_mul, quat_matrix, rpy, transpose};
use crate::mjcf::Source;
use crate::model::{
    Constraint, ConstraintKind, Expr, Joint, JointKind, Limits, Link, Motion, Report,
};
use crate::parse::RawRobot;
use proc_macro2::Span;
use std::collections::BTreeMap;

/// The tree of the MJCF file that `raw.mjcf` names, with the file's gravity; registers
/// frames and coordinates in `names` and appends the equality rows to `rows`.
pub fn tree(
    cx: &mut Ctxt,
    raw: &RawRobot,
    source: Option<&Source>,
    names: &mut Names,
    rows: &mut Vec<Constraint>,
) -> Option<(Tree, [f64; 3])> {
    let (Some(lit), Some(source)) = (&raw.mjcf.path, source) else {
        return None;
    };
    let span = lit.span();
    combined(cx, raw, span);
    let desc = match &source.read {
        Ok(desc) => desc,
        Err(messages) => {
            for m in messages {
                cx.error(span, m);
            }
            return None;
        }
    };
    let mut diag = Diag::new(desc.files.clone());
    let mut built = build(desc, &mut diag);
    let file_base = desc.free.as_ref().map(|f| {
        float_free_body(desc, &mut built, f, &mut diag);
        format!("the file's free joint `{}`", f.name)
    });
    rows.extend(equalities(desc, &built, &mut diag));
    let limits = limits(desc, &mut diag);
    if built.coords.is_empty() && diag.errors.is_empty() {
        let m = match &desc.free {
            Some(f) => format!("the robot floats (free joint `{}`) but has no hinge or slide joint: a floating robot needs at least one joint coordinate (a lone rigid body is not supported yet)", f.name),
            None => "the robot has no moving joint: a robot needs a hinge or slide joint in a <body>".to_string(),
        };
        diag.error(desc.model, m);
    }
    for e in &diag.errors {
        cx.error(span, e);
    }
    register(cx, names, desc, &built, span);
    if cx.has_errors() {
        return None;
    }
    let report = report(raw, desc, &built);
    let tree = Tree {
        links: built.links,
        joints: built.joints,
        root: built.root,
        coords: built.coords,
        limits,
        report,
        file_base,
    };
    Some((tree, desc.gravity))
}

/// Items that describe the robot a second time.
fn combined(cx: &mut Ctxt, raw: &RawRobot, span: Span) {
    if raw.urdf.is_used() {
        cx.error(span, "`mjcf = ...` cannot be combined with `urdf`, `urdf_mass` or `urdf_mimic`: a robot is read from one file");
    }
    for l in &raw.links {
        cx.error(l.name.span(), format!("`link({}, ...)` cannot be combined with `mjcf = ...`: the MJCF file describes every body and joint; attach extra points with `frame(NAME, link = BODY, xyz = [..])`", l.name));
    }
    for j in &raw.joints {
        cx.error(j.name.span(), format!("`joint({}, ...)` cannot be combined with `mjcf = ...`: the MJCF file describes every body and joint (edit the file to change them)", j.name));
    }
    if raw.gravity.is_some() {
        cx.error(span, "`gravity = ...` cannot be combined with `mjcf = ...`: the gravity is the file's <option gravity=\"...\"> (default 0 0 -9.81)");
    }
}

/// The links and joints before they meet the attributes.
struct Built {
    links: Vec<Link>,
    joints: Vec<Joint>,
    /// The link of each body and of each site.
    body_link: Vec<usize>,
    site_link: Vec<usize>,
    coords: Vec<String>,
    merged: Vec<merge::Merged>,
    /// The root link: the world, or a free body.
    root: usize,
}

/// Bodies (with their joint chains), masses merged across welds, then sites.
fn build(desc: &Description, diag: &mut Diag) -> Built {
    let mut taken: BTreeMap<String, desc::Pos> = BTreeMap::new();
    for b in &desc.bodies {
        taken.entry(b.name.clone()).or_insert(b.pos);
    }
    let mut b = Built {
        links: Vec::new(),
        joints: Vec::new(),
        body_link: Vec::new(),
        site_link: Vec::new(),
        coords: Vec::new(),
        merged: Vec::new(),
        root: 0,
    };
    let scale = total_mass_scale(desc);
    for (i, body) in desc.bodies.iter().enumerate() {
        let link = push_link(&mut b.links, &body.name, body.mass * scale, body.com);
        b.body_link.push(link);
        // A free body is not welded to the world: it is the root (`float_free_body`).
        let free = desc.free.as_ref().is_some_and(|f| f.body == i);
        if free {
            b.root = link;
        } else if i > 0 {
            body_joints(desc, i, link, &mut b, &mut taken);
        }
    }
    b.merged = merge::merge_fixed(&mut b.links, &b.joints, b.root);
    for s in &desc.sites {
        if let Some(first) = taken.get(&s.name) {
            let m = format!("site `{}` has the name of a body or joint frame (line {}): bodies and sites are frames of one namespace here, rename the site", s.name, first.row);
            diag.error(s.pos, m);
        }
        taken.insert(s.name.clone(), s.pos);
        let link = push_link(&mut b.links, &s.name, 0.0, [0.0; 3]);
        b.site_link.push(link);
        let parent = b.body_link[s.body];
        b.joints.push(fixed(&s.name, parent, link, s.xyz, &s.rot));
    }
    b
}

/// Makes the free body the root: the world link and the weld from the world to it are taken
/// out (the body's pose is the base pose). Everything else must hang from the free body.
fn float_free_body(desc: &Description, b: &mut Built, free: &desc::Free, diag: &mut Diag) {
    let body = &desc.bodies[free.body];
    for (i, other) in desc.bodies.iter().enumerate().skip(1) {
        if other.parent == 0 && i != free.body {
            diag.error(other.pos, format!("body `{}` is fixed to the world, but `{}` floats (free joint `{}`): a floating robot is the one tree of bodies under its free body; move `{}` into it or out of the file", other.name, body.name, free.name, other.name));
        }
    }
    if let Some(&j) = body.joints.first() {
        let j = &desc.joints[j];
        diag.error(j.pos, format!("joint `{}` is in body `{}` with the free joint `{}`: put the body's other joints in a child body", j.name, body.name, free.name));
    }
    for s in desc.sites.iter().filter(|s| s.body == 0) {
        diag.error(s.pos, format!("site `{}` is on the world, but the robot floats (free joint `{}`): the world is no frame of a floating robot; put the site on a body", s.name, free.name));
    }
    if let Some(eq) = desc.equalities.first() {
        let pos = match eq {
            Equality::Connect { pos, .. }
            | Equality::Weld { pos, .. }
            | Equality::Joint { pos, .. } => *pos,
        };
        diag.error(pos, format!("equality constraints are not supported on a floating base yet (free joint `{}`): remove them or fix the base", free.name));
    }
    if !diag.errors.is_empty() {
        return;
    }
    let link = b.body_link[free.body];
    b.links.remove(0);
    let shift = |l: usize| l - 1;
    for j in &mut b.joints {
        (j.parent, j.child) = (shift(j.parent), shift(j.child));
    }
    for l in b.body_link.iter_mut().skip(1).chain(&mut b.site_link) {
        *l = shift(*l);
    }
    // (The world was in no rigid group: the groups grow from the free body.)
    for m in &mut b.merged {
        m.carrier = shift(m.carrier);
        for l in &mut m.members {
            *l = shift(*l);
        }
    }
    b.root = shift(link);
}

/// `settotalmass`: the factor that brings the bodies' total mass to it.
fn total_mass_scale(desc: &Description) -> f64 {
    let total: f64 = desc.bodies.iter().map(|b| b.mass).sum();
    match desc.total_mass {
        Some(m) if total > 0.0 => m / total,
        _ => 1.0,
    }
}

fn push_link(links: &mut Vec<Link>, name: &str, mass: f64, com: [f64; 3]) -> usize {
    links.push(Link {
        name: name.to_string(),
        mass: Expr::Num(mass),
        com: Expr::vec3(com),
    });
    links.len() - 1
}

fn fixed(name: &str, parent: usize, child: usize, xyz: [f64; 3], rot: &Rot) -> Joint {
    Joint {
        name: name.to_string(),
        kind: JointKind::Fixed,
        parent,
        child,
        axis: [1.0, 0.0, 0.0],
        xyz: Expr::vec3(xyz),
        rpy: Expr::vec3(rpy(rot)),
        motion: None,
    }
}

/// The joints from body `i`'s parent to its link `link`: a weld, or one joint per MuJoCo
/// joint through massless links at the anchors (see the module's docs).
fn body_joints(
    desc: &Description,
    i: usize,
    link: usize,
    b: &mut Built,
    taken: &mut BTreeMap<String, desc::Pos>,
) {
    let body = &desc.bodies[i];
    let parent = b.body_link[body.parent];
    let Some((&last, _)) = body.joints.split_last() else {
        b.joints
            .push(fixed(&body.name, parent, link, body.xyz, &body.rot));
        return;
    };
    let (mut prev, mut anchor) = (parent, [0.0; 3]);
    for (k, &ji) in body.joints.iter().enumerate() {
        let j = &desc.joints[ji];
        let (xyz, rot) = if k == 0 {
            let a = apply(&body.rot, j.anchor);
            ([0, 1, 2].map(|c| body.xyz[c] + a[c]), body.rot)
        } else {
            ([0, 1, 2].map(|c| j.anchor[c] - anchor[c]), desc::IDENTITY)
        };
        let child = if ji == last && j.anchor == [0.0; 3] {
            link
        } else {
            let mut name = j.name.clone();
            if taken.contains_key(&name) {
                name = format!("{}/{}", body.name, j.name);
            }
            taken.insert(name.clone(), j.pos);
            push_link(&mut b.links, &name, 0.0, [0.0; 3])
        };
        b.joints.push(Joint {
            name: j.name.clone(),
            kind: match j.kind {
                JointType::Hinge => JointKind::Revolute,
                JointType::Slide => JointKind::Prismatic,
            },
            parent: prev,
            child,
            axis: j.axis,
            xyz: Expr::vec3(xyz),
            rpy: Expr::vec3(rpy(&rot)),
            motion: Some(Motion {
                coord: ji,
                multiplier: 1.0,
                offset: -j.reference,
            }),
        });
        b.coords.push(j.name.clone());
        (prev, anchor) = (child, j.anchor);
    }
    if prev != link {
        b.joints.push(fixed(
            &body.name,
            prev,
            link,
            anchor.map(|x| -x),
            &desc::IDENTITY,
        ));
    }
}

/// Each coordinate's `range` (unbounded when the joint is not limited).
fn limits(desc: &Description, diag: &mut Diag) -> Vec<Limits> {
    let mut out = Vec::new();
    for j in &desc.joints {
        let Some((lower, upper, pos)) = j.range else {
            out.push(Limits::UNBOUNDED);
            continue;
        };
        let l = Limits {
            lower,
            upper,
            ..Limits::UNBOUNDED
        };
        for (_, problem) in limit_problems(&l) {
            diag.error(pos, format!("joint `{}`: {problem}: swap them", j.name));
        }
        out.push(l);
    }
    out
}

/// Link names as frames, joint names as coordinates (which may not be a parameter's name,
/// nor repeat).
fn register(cx: &mut Ctxt, names: &mut Names, desc: &Description, b: &Built, span: Span) {
    let diag = Diag::new(desc.files.clone());
    for (i, j) in desc.joints.iter().enumerate() {
        if names.params.contains_key(&j.name) {
            cx.error(span, format!("{}: joint `{}` has the name of a struct field: rename the field (joint coordinates and parameters share one namespace)", diag.at(j.pos), j.name));
        }
        if let Some(&first) = names.coords.get(&j.name) {
            let p = desc.joints[first].pos;
            cx.error(span, format!("{}: joint `{}` is defined twice (first at line {}, column {}): joint names must be unique", diag.at(j.pos), j.name, p.row, p.col));
        }
        names.coords.insert(j.name.clone(), i);
    }
    for (i, l) in b.links.iter().enumerate() {
        names.frames.entry(l.name.clone()).or_insert(i);
    }
}

/// A body's pose at `qpos0` (every joint at its `ref`): the chain of body frames.
fn pose0(desc: &Description, body: usize) -> ([f64; 3], Rot) {
    let mut chain = vec![body];
    while let Some(&b) = chain.last() {
        if b == 0 {
            break;
        }
        chain.push(desc.bodies[b].parent);
    }
    let (mut p, mut r) = ([0.0; 3], desc::IDENTITY);
    for &b in chain.iter().rev().filter(|&&b| b != 0) {
        let body = &desc.bodies[b];
        let d = apply(&r, body.xyz);
        p = [0, 1, 2].map(|k| p[k] + d[k]);
        r = mat_mul(&r, &body.rot);
    }
    (p, r)
}

/// The rows of every equality constraint.
fn equalities(desc: &Description, b: &Built, diag: &mut Diag) -> Vec<Constraint> {
    let mut rows = Vec::new();
    for (i, eq) in desc.equalities.iter().enumerate() {
        let (name, pos) = match eq {
            Equality::Connect { name, pos, .. }
            | Equality::Weld { name, pos, .. }
            | Equality::Joint { name, pos, .. } => (name, *pos),
        };
        let name = name.clone().unwrap_or_else(|| format!("equality{i}"));
        let before = rows.len();
        match eq {
            Equality::Connect { ends, .. } => {
                if let Some(p) = pair(desc, b, diag, ends, None, false) {
                    weld_rows(&name, &p, false, &mut rows);
                }
            }
            Equality::Weld { ends, relpose, .. } => {
                let rel = relpose.map(|(p, q)| (p, quat_matrix(q)));
                if let Some(p) = pair(desc, b, diag, ends, rel, true) {
                    weld_rows(&name, &p, true, &mut rows);
                }
            }
            Equality::Joint {
                joint1,
                joint2,
                coef,
                ..
            } => rows.extend(coupling_row(
                desc,
                diag,
                &name,
                joint1,
                joint2.as_ref(),
                *coef,
            )),
        }
        if rows[before..]
            .iter()
            .any(|r| rows[..before].iter().any(|o| o.name == r.name))
        {
            diag.error(
                pos,
                format!("two equality constraints are named `{name}`: rename one"),
            );
        }
    }
    rows
}

fn plain(name: String, expr: Expr) -> Constraint {
    Constraint {
        name,
        expr,
        unilateral: false,
        kind: ConstraintKind::Plain,
        friction: None,
    }
}

/// The body (or world) a constraint end names.
fn body_of(desc: &Description, diag: &mut Diag, n: &desc::Named) -> Option<usize> {
    let found = desc.bodies.iter().position(|b| b.name == n.name);
    if found.is_none() {
        let all = desc.bodies.iter().map(|b| b.name.as_str());
        let hint = suggestion(&n.name, all);
        diag.error(n.pos, format!("there is no body `{}`{hint}", n.name));
    }
    found
}

fn site_of(desc: &Description, diag: &mut Diag, n: &desc::Named) -> Option<usize> {
    let found = desc.sites.iter().position(|s| s.name == n.name);
    if found.is_none() {
        let hint = suggestion(&n.name, desc.sites.iter().map(|s| s.name.as_str()));
        diag.error(n.pos, format!("there is no site `{}`{hint}", n.name));
    }
    found
}

/// World position of the point `local` of frame `f`: `p_f + R_f·local`.
fn point(f: usize, local: [f64; 3]) -> [Expr; 3] {
    [0, 1, 2].map(|i| {
        (0..3).fold(Expr::FramePos(f, i), |acc, l| {
            add(acc, mul(Expr::FrameRot(f, i, l as u8), Expr::Num(local[l])))
        })
    })
}

/// The two ends of a connect or weld: each end's frame and the point on it, and the
/// constant rotation `C` of body 2 in body 1's frame (identity between sites).
struct Pair {
    fa: usize,
    fb: usize,
    pa: [f64; 3],
    pb: [f64; 3],
    c: Rot,
}

/// The ends of `ends` as frames (`weld`: the anchor is on body 2 and `relpose` or `qpos0`
/// places body 2 in body 1; `connect`: the anchor is on body 1 and body 2's point is where
/// it is at `qpos0`).
fn pair(
    desc: &Description,
    b: &Built,
    diag: &mut Diag,
    ends: &Ends,
    relpose: Option<([f64; 3], Rot)>,
    weld: bool,
) -> Option<Pair> {
    let (body1, body2, anchor) = match ends {
        Ends::Sites { site1, site2 } => {
            let s1 = site_of(desc, diag, site1);
            let s2 = site_of(desc, diag, site2);
            let (fa, fb) = (b.site_link[s1?], b.site_link[s2?]);
            let (pa, pb, c) = ([0.0; 3], [0.0; 3], desc::IDENTITY);
            return Some(Pair { fa, fb, pa, pb, c });
        }
        Ends::Bodies {
            body1,
            body2,
            anchor,
        } => (body1, body2, *anchor),
    };
    let b1 = body_of(desc, diag, body1);
    let b2 = body2.as_ref().map_or(Some(0), |n| body_of(desc, diag, n));
    let (b1, b2) = (b1?, b2?);
    let ((p1, r1), (p2, r2)) = (pose0(desc, b1), pose0(desc, b2));
    let (p12, c) = relpose.unwrap_or_else(|| {
        let d = [0, 1, 2].map(|k| p2[k] - p1[k]);
        (apply(&transpose(&r1), d), mat_mul(&transpose(&r1), &r2))
    });
    let (pa, pb) = if weld {
        let a = apply(&c, anchor);
        ([0, 1, 2].map(|k| p12[k] + a[k]), anchor)
    } else {
        let w = apply(&r1, anchor);
        let d = [0, 1, 2].map(|k| p1[k] + w[k] - p2[k]);
        (anchor, apply(&transpose(&r2), d))
    };
    let (fa, fb) = (b.body_link[b1], b.body_link[b2]);
    Some(Pair { fa, fb, pa, pb, c })
}

/// The rows of a connect (positions) or weld (positions and orientations).
fn weld_rows(name: &str, p: &Pair, weld: bool, rows: &mut Vec<Constraint>) {
    let (qa, qb) = (point(p.fa, p.pa), point(p.fb, p.pb));
    for (k, (x, y)) in qa.into_iter().zip(qb).enumerate() {
        rows.push(plain(format!("{name}_{}", ["x", "y", "z"][k]), sub(x, y)));
    }
    if !weld {
        return;
    }
    // Ra = R_a·C (body 2's orientation as body 1 carries it), Rb = R_b; the rotation error
    // about world axis k is ½ vee(Ra Rbᵀ − Rb Raᵀ)ₖ, as `closure(..., align = ...)` forms it.
    let ra = |i: u8, l: u8| {
        (0..3).fold(Expr::Num(0.0), |acc, m| {
            let c = Expr::Num(p.c[m][l as usize]);
            add(acc, mul(Expr::FrameRot(p.fa, i, m as u8), c))
        })
    };
    let m = |i: u8, j: u8| {
        (0..3u8).fold(Expr::Num(0.0), |acc, l| {
            add(acc, mul(ra(i, l), Expr::FrameRot(p.fb, j, l)))
        })
    };
    for (k, (i, j)) in [(2, 1), (0, 2), (1, 0)].into_iter().enumerate() {
        let phi = mul(Expr::Num(0.5), sub(m(i, j), m(j, i)));
        rows.push(plain(format!("{name}_r{}", ["x", "y", "z"][k]), phi));
    }
}

/// `q1 − ref1 − (c0 + c1·(q2 − ref2))`.
fn coupling_row(
    desc: &Description,
    diag: &mut Diag,
    name: &str,
    joint1: &desc::Named,
    joint2: Option<&desc::Named>,
    [c0, c1]: [f64; 2],
) -> Option<Constraint> {
    let find = |n: &desc::Named, diag: &mut Diag| {
        let found = desc.joints.iter().position(|j| j.name == n.name);
        if found.is_none() {
            let hint = suggestion(&n.name, desc.joints.iter().map(|j| j.name.as_str()));
            diag.error(
                n.pos,
                format!("there is no hinge or slide joint `{}`{hint}", n.name),
            );
        }
        found
    };
    let j1 = find(joint1, diag)?;
    let j2 = match joint2 {
        Some(n) => Some(find(n, diag)?),
        None => None,
    };
    let rel = |j: usize| sub(Expr::Coord(j), Expr::Num(desc.joints[j].reference));
    let target = match j2 {
        Some(j2) if j2 == j1 => {
            diag.error(joint1.pos, "a joint cannot be coupled to itself");
            return None;
        }
        Some(j2) => add(Expr::Num(c0), mul(Expr::Num(c1), rel(j2))),
        None => Expr::Num(c0),
    };
    Some(plain(name.to_string(), sub(rel(j1), target)))
}

/// What `MODEL_REPORT` says of the file.
fn report(raw: &RawRobot, desc: &Description, b: &Built) -> Report {
    let kinds = desc
        .joints
        .iter()
        .map(|j| match j.kind {
            JointType::Hinge => "hinge",
            JointType::Slide => "slide",
        })
        .collect();
    let link = |l: usize| b.links[l].name.as_str();
    let merged = b
        .merged
        .iter()
        .map(|m| {
            let others: Vec<&str> = m.members[1..].iter().map(|&l| link(l)).collect();
            format!(
                "{} carries {} kg, its own and that of {}",
                link(m.carrier),
                m.mass,
                others.join(", ")
            )
        })
        .collect();
    let mut ignored: Vec<(String, usize)> =
        desc.ignored.iter().map(|(k, &n)| (k.clone(), n)).collect();
    let springs = desc.joints.iter().filter(|j| j.stiffness != 0.0).count();
    if springs > 0 {
        ignored.push((
            "joint `stiffness` (MuJoCo joint springs: not in V)".to_string(),
            springs,
        ));
    }
    let file = raw
        .mjcf
        .path
        .as_ref()
        .map(syn::LitStr::value)
        .unwrap_or_default();
    Report {
        source: format!("MJCF file `{file}`"),
        root_rule: "the world body",
        kinds,
        merged,
        mimics: Vec::new(),
        ignored,
    }
}

/// Appends the file's equality rows after the declared constraints; a name clash is an
/// error.
pub fn append_rows(
    cx: &mut Ctxt,
    raw: &RawRobot,
    constraints: &mut Vec<Constraint>,
    rows: Vec<Constraint>,
) {
    let span = raw
        .mjcf
        .path
        .as_ref()
        .map_or_else(Span::call_site, |l| l.span());
    for row in rows {
        if constraints.iter().any(|c| c.name == row.name) {
            let m = format!("the equality constraint row `{}` has the name of a declared constraint: rename the declared one", row.name);
            cx.error(span, m);
        }
        constraints.push(row);
    }
}
