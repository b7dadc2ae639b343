//! The kinematic tree of a URDF file's [`Description`]: structural checks (links exist, one
//! parent per link, one root, no cycle, mimic sources), depth-first joint order, coordinates,
//! masses (with `urdf_mass`), and the constraint rows of mimic joints.
//!
//! Semantics:
//! - `revolute` and `continuous` joints rotate about their axis by their coordinate (a
//!   continuous joint is a revolute joint without limits: its coordinate is the angle itself,
//!   not wrapped);
//! - `prismatic` joints translate along their axis; `fixed` joints do not move;
//! - a `<mimic>` joint is, by default, no coordinate: its value `multiplier · q_source +
//!   offset` is substituted symbolically (chains of mimics compose). With
//!   `urdf_mimic = constraint` it is a coordinate of its own, tied by a constraint row
//!   `q_joint − (multiplier · q_source + offset)` named `<joint>_mimic`;
//! - coordinates are the moving (non-mimic) joints in depth-first order from the root link,
//!   children in document order; every link is a frame named after it;
//! - masses on fixed joints are merged at compile time into one body per rigid group (see
//!   [`merge`](super::merge)), while every link stays a frame.

use super::merge;
use super::resolve::{expr, Names, Scope};
use super::tree::{limit_problems, LimitPart, Tree};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{
    Constraint, ConstraintKind, Expr, Joint, JointKind, Limits, Link, Motion, Report,
};
use crate::parse::urdf::MimicMode;
use crate::parse::RawRobot;
use crate::urdf::desc::{self, Description, Diag, JointType};
use crate::urdf::Source;
use proc_macro2::Span;
use std::collections::BTreeMap;

/// The tree of the URDF file `source` that `raw.urdf` names; registers link names (as
/// frames), coordinates and fixed joints in `names`. Constraint rows the file implies (mimic
/// joints under `urdf_mimic = constraint`) are appended to `rows`.
pub fn tree(
    cx: &mut Ctxt,
    raw: &RawRobot,
    source: Option<&Source>,
    names: &mut Names,
    span: Span,
    rows: &mut Vec<Constraint>,
) -> Option<Tree> {
    let u = &raw.urdf;
    let (Some(lit), Some(source)) = (&u.path, source) else {
        without_file(cx, raw, span);
        return None;
    };
    let lit_span = lit.span();
    for l in &raw.links {
        cx.error(l.name.span(), format!("`link({}, ...)` cannot be combined with `urdf = ...`: the URDF file describes every link and joint; attach extra points with `frame(NAME, link = LINK, xyz = [..])`", l.name));
    }
    for j in &raw.joints {
        cx.error(j.name.span(), format!("`joint({}, ...)` cannot be combined with `urdf = ...`: the URDF file describes every link and joint (edit the file to change them)", j.name));
    }
    let desc = match &source.read {
        Ok(desc) => desc,
        Err(messages) => {
            for m in messages {
                cx.error(lit_span, m);
            }
            return None;
        }
    };
    let mut diag = Diag::new(source.written.clone());
    let stripped = super::urdf_base::strip_floating(desc, &mut diag);
    let built = stripped
        .as_ref()
        .and_then(|(desc, _)| build(desc, &mut diag, u.mimic.map(|m| m.0).unwrap_or_default()));
    for e in &diag.errors {
        cx.error(lit_span, e);
    }
    let (desc, file_base) = stripped?;
    let mut tree = finish(cx, raw, names, &desc, built?, lit_span, rows)?;
    tree.file_base = file_base;
    Some(tree)
}

/// `urdf_mass` or `urdf_mimic` without `urdf = "..."`.
fn without_file(cx: &mut Ctxt, raw: &RawRobot, span: Span) {
    let u = &raw.urdf;
    let at = u
        .masses
        .first()
        .map(|m| m.span)
        .or(u.mimic.map(|m| m.1))
        .unwrap_or(span);
    match (u.masses.first(), raw.links.first()) {
        // A robot of `link(...)` items: its masses are given there.
        (Some(m), Some(_)) => cx.error(
            at,
            format!("`urdf_mass` sets the masses of a URDF file's links (with `urdf = \"robots/arm.urdf\"`); give the mass of a `link(...)` item in it: `link({}, mass = ...)`", m.link),
        ),
        _ => cx.error(
            at,
            "`urdf_mass` and `urdf_mimic` apply to a URDF file: add `urdf = \"robots/arm.urdf\"`",
        ),
    }
}

/// The file's tree before it meets the attributes.
struct Built {
    root: usize,
    /// Joint indices (into `desc.joints`) in depth-first order.
    order: Vec<usize>,
    /// Per joint: its motion, `None` for fixed joints.
    motion: Vec<Option<Motion>>,
    /// Coordinate names and the joint of each.
    coords: Vec<(String, usize)>,
    /// Mimic couplings `(joint, source coordinate joint, multiplier, offset)` under
    /// `urdf_mimic = constraint`.
    couplings: Vec<(usize, usize, f64, f64)>,
    /// `(parent, child)` link indices per joint.
    ends: Vec<(usize, usize)>,
}

/// The structural checks, in the order that makes each message about a mistake of its own:
/// joint ends, then one root, then no cycle, then the mimic joints.
fn build(desc: &Description, diag: &mut Diag, mode: MimicMode) -> Option<Built> {
    let before = diag.errors.len();
    let (ends, parent_of) = joint_ends(desc, diag);
    if diag.errors.len() > before {
        return None;
    }
    let root = root(desc, diag, &parent_of)?;
    let order = depth_first(desc, diag, &ends, &parent_of, root);
    if diag.errors.len() > before {
        return None;
    }
    let (motion, coords, couplings) = motions(desc, &order, mode, diag)?;
    Some(Built {
        root,
        order,
        motion,
        coords,
        couplings,
        ends,
    })
}

/// `(parent, child)` link indices of every joint (`usize::MAX` for a missing link), and the
/// parent joint of every link.
fn joint_ends(desc: &Description, diag: &mut Diag) -> (Vec<(usize, usize)>, Vec<Option<usize>>) {
    let link_index: BTreeMap<&str, usize> = desc
        .links
        .iter()
        .enumerate()
        .map(|(i, l)| (l.name.as_str(), i))
        .collect();
    let link_names: Vec<&str> = desc.links.iter().map(|l| l.name.as_str()).collect();
    let mut parent_of: Vec<Option<usize>> = vec![None; desc.links.len()];
    let mut ends = Vec::new();
    for (ji, j) in desc.joints.iter().enumerate() {
        let find = |diag: &mut Diag, r: &desc::Named, role: &str| match link_index
            .get(r.name.as_str())
        {
            Some(&i) => Some(i),
            None => {
                let hint = suggestion(&r.name, link_names.iter().copied());
                diag.error(r.pos, format!("joint `{}`: {role} link `{}` does not exist: correct the name or add <link name=\"{}\"/>{hint}", j.name, r.name, r.name));
                None
            }
        };
        let p = find(diag, &j.parent, "parent");
        let c = find(diag, &j.child, "child");
        let (Some(p), Some(c)) = (p, c) else {
            ends.push((usize::MAX, usize::MAX));
            continue;
        };
        if p == c {
            diag.error(
                j.child.pos,
                format!(
                    "joint `{}` connects link `{}` to itself",
                    j.name, j.child.name
                ),
            );
        } else if let Some(prev) = parent_of[c] {
            let first = &desc.joints[prev];
            diag.error(j.child.pos, format!("link `{}` is the child of two joints, `{}` (line {}) and `{}`: a URDF robot is a tree, every link has one parent joint (write a closed loop as a `constraint`)", j.child.name, first.name, first.pos.row, j.name));
        } else {
            parent_of[c] = Some(ji);
        }
        ends.push((p, c));
    }
    (ends, parent_of)
}

/// The one link that is no joint's child.
fn root(desc: &Description, diag: &mut Diag, parent_of: &[Option<usize>]) -> Option<usize> {
    let roots: Vec<usize> = (0..parent_of.len())
        .filter(|&l| parent_of[l].is_none())
        .collect();
    let Some(&root) = roots.first() else {
        let first = parent_of.first().copied().flatten().unwrap_or(0);
        if let Some(j) = desc.joints.get(first) {
            diag.error(j.pos, "the joints form a cycle: every link is the child of a joint, so there is no root link; a URDF robot is a tree");
        }
        return None;
    };
    for &extra in &roots[1..] {
        let (r, e) = (&desc.links[root], &desc.links[extra]);
        diag.error(e.pos, format!("the file has two root links, `{}` (line {}) and `{}`: neither is the child of a joint; connect `{}` to the robot with a joint (a robot is one tree)", r.name, r.pos.row, e.name, e.name));
    }
    Some(root)
}

/// Joint indices depth-first from the root, children in document order; a link not reached
/// lies on a cycle.
fn depth_first(
    desc: &Description,
    diag: &mut Diag,
    ends: &[(usize, usize)],
    parent_of: &[Option<usize>],
    root: usize,
) -> Vec<usize> {
    let n = parent_of.len();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (ji, &(p, _)) in ends.iter().enumerate() {
        children[p].push(ji);
    }
    let mut order = Vec::new();
    let mut reached = vec![false; n];
    let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
    reached[root] = true;
    while let Some(ji) = stack.pop() {
        let c = ends[ji].1;
        if reached[c] {
            continue;
        }
        reached[c] = true;
        order.push(ji);
        stack.extend(children[c].iter().rev().copied());
    }
    let single_root = (0..n).filter(|&l| parent_of[l].is_none()).count() == 1;
    if single_root {
        if let Some(l) = (0..n).find(|&l| !reached[l]) {
            let j = &desc.joints[parent_of[l].unwrap_or(0)];
            diag.error(j.pos, format!("joint `{}` closes a cycle of links (link `{}` is not reached from the root link `{}`): a URDF robot is a tree", j.name, desc.links[l].name, desc.links[root].name));
        }
    }
    order
}

type Motions = (
    Vec<Option<Motion>>,
    Vec<(String, usize)>,
    Vec<(usize, usize, f64, f64)>,
);

/// Coordinates in depth-first order, and how every joint moves with them.
fn motions(
    desc: &Description,
    order: &[usize],
    mode: MimicMode,
    diag: &mut Diag,
) -> Option<Motions> {
    let joints = &desc.joints;
    let by_name: BTreeMap<&str, usize> = joints
        .iter()
        .enumerate()
        .map(|(i, j)| (j.name.as_str(), i))
        .collect();
    let is_coord = |j: &desc::Joint| {
        j.kind != JointType::Fixed && (j.mimic.is_none() || mode == MimicMode::Constraint)
    };
    let mut coord_of = vec![None; joints.len()];
    let mut coords = Vec::new();
    for &ji in order {
        if is_coord(&joints[ji]) {
            coord_of[ji] = Some(coords.len());
            coords.push((joints[ji].name.clone(), ji));
        }
    }
    let before = diag.errors.len();
    let mut motion = vec![None; joints.len()];
    let mut couplings = Vec::new();
    for &ji in order {
        let j = &joints[ji];
        if j.kind == JointType::Fixed {
            continue;
        }
        if let Some(c) = coord_of[ji] {
            motion[ji] = Some(Motion {
                coord: c,
                multiplier: 1.0,
                offset: 0.0,
            });
        }
        let Some(m) = &j.mimic else { continue };
        // Follow the mimic chain to a coordinate: value = k·q + b.
        let (mut k, mut b) = (m.multiplier, m.offset);
        let mut src = m.joint.as_str();
        let mut steps = 0;
        let resolved = loop {
            let Some(&si) = by_name.get(src) else {
                let names: Vec<&str> = joints.iter().map(|j| j.name.as_str()).collect();
                diag.error(
                    m.pos,
                    format!(
                        "joint `{}` mimics `{src}`, which is not a joint of the file{}",
                        j.name,
                        suggestion(src, names)
                    ),
                );
                break None;
            };
            let s = &joints[si];
            if s.kind == JointType::Fixed {
                diag.error(m.pos, format!("joint `{}` mimics the fixed joint `{src}`, which does not move: mimic a moving joint, or make `{}` fixed", j.name, j.name));
                break None;
            }
            if si == ji || steps > joints.len() {
                diag.error(m.pos, format!("the mimic joints starting at `{}` form a cycle: a mimic chain must end at a joint without <mimic>", j.name));
                break None;
            }
            match (&s.mimic, mode) {
                (Some(sm), MimicMode::Substitute) => {
                    b += k * sm.offset;
                    k *= sm.multiplier;
                    src = sm.joint.as_str();
                    steps += 1;
                }
                _ => break Some(si),
            }
        };
        let Some(si) = resolved else { continue };
        match mode {
            MimicMode::Substitute => {
                motion[ji] = coord_of[si].map(|c| Motion {
                    coord: c,
                    multiplier: k,
                    offset: b,
                });
            }
            MimicMode::Constraint => couplings.push((ji, si, m.multiplier, m.offset)),
        }
    }
    (diag.errors.len() == before).then_some((motion, coords, couplings))
}

/// Turns the file's tree into the model's [`Tree`], with the attributes' `urdf_mass`.
fn finish(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &mut Names,
    desc: &Description,
    b: Built,
    lit_span: Span,
    rows: &mut Vec<Constraint>,
) -> Option<Tree> {
    register_names(cx, raw, names, desc, &b, lit_span);
    let mut links = links(cx, raw, names, desc);
    let joints: Vec<Joint> = b
        .order
        .iter()
        .map(|&ji| {
            let j = &desc.joints[ji];
            Joint {
                name: j.name.clone(),
                kind: match j.kind {
                    JointType::Revolute | JointType::Continuous => JointKind::Revolute,
                    JointType::Prismatic => JointKind::Prismatic,
                    // (A floating joint was taken out before.)
                    JointType::Fixed | JointType::Floating => JointKind::Fixed,
                },
                parent: b.ends[ji].0,
                child: b.ends[ji].1,
                axis: j.axis,
                xyz: Expr::vec3(j.xyz),
                rpy: Expr::vec3(j.rpy),
                motion: b.motion[ji].clone(),
            }
        })
        .collect();
    let merged = merge::merge_fixed(&mut links, &joints, b.root);
    rows.extend(mimic_rows(desc, &b));
    let limits = coordinate_limits(cx, raw, desc, &b, lit_span);
    let report = report(raw, desc, &b, &merged);
    if cx.has_errors() {
        return None;
    }
    Some(Tree {
        links,
        joints,
        root: b.root,
        coords: b.coords.into_iter().map(|(n, _)| n).collect(),
        limits,
        report,
        file_base: None,
    })
}

/// What `MODEL_REPORT` says of the file: the joint type of each coordinate, the merged rigid
/// groups, the mimic joints, and what was read past.
fn report(raw: &RawRobot, desc: &Description, b: &Built, merged: &[merge::Merged]) -> Report {
    let kinds = b
        .coords
        .iter()
        .map(|(_, ji)| match desc.joints[*ji].kind {
            JointType::Continuous => "continuous",
            JointType::Prismatic => "prismatic",
            _ => "revolute",
        })
        .collect();
    let link = |l: usize| desc.links[l].name.as_str();
    let merged = merged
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
    let coord_name = |c: usize| b.coords[c].0.as_str();
    let mut mimics = Vec::new();
    for &ji in &b.order {
        let j = &desc.joints[ji];
        let Some(m) = &j.mimic else { continue };
        let line = match (&b.motion[ji], b.coords.iter().any(|(_, c)| *c == ji)) {
            (_, true) => format!(
                "{} = {} · {} + {}: a coordinate of its own, tied by the row `{}_mimic`",
                j.name, m.multiplier, m.joint, m.offset, j.name
            ),
            (Some(mo), false) => format!(
                "{} = {} · {} + {}: substituted (no coordinate)",
                j.name,
                mo.multiplier,
                coord_name(mo.coord),
                mo.offset
            ),
            (None, false) => format!("{}: mimics {}, not resolved", j.name, m.joint),
        };
        mimics.push(line);
    }
    Report {
        source: format!("URDF file `{}`", written(raw)),
        root_rule: "the root of the file's tree",
        kinds,
        merged,
        mimics,
        ignored: desc.ignored.iter().map(|(k, &n)| (k.clone(), n)).collect(),
    }
}

/// Each coordinate's `<limit>`: the range of a `continuous` joint is unbounded, an absent
/// `effort` or `velocity` is infinite, and inside `<limit>` an absent `lower` or `upper` is 0
/// (as urdfdom reads it); no `<limit>` at all is unbounded.
fn coordinate_limits(
    cx: &mut Ctxt,
    raw: &RawRobot,
    desc: &Description,
    b: &Built,
    lit_span: Span,
) -> Vec<Limits> {
    let file = written(raw);
    let mut out = Vec::with_capacity(b.coords.len());
    for (name, ji) in &b.coords {
        let j = &desc.joints[*ji];
        let Some(l) = &j.limit else {
            out.push(Limits::UNBOUNDED);
            continue;
        };
        let range = if j.kind == JointType::Continuous {
            (f64::NEG_INFINITY, f64::INFINITY)
        } else {
            (l.lower.unwrap_or(0.0), l.upper.unwrap_or(0.0))
        };
        let limits = Limits {
            lower: range.0,
            upper: range.1,
            effort: l.effort.unwrap_or(f64::INFINITY),
            velocity: l.velocity.unwrap_or(f64::INFINITY),
        };
        let at = format!("{file}:{}:{}", l.pos.row, l.pos.col);
        for (part, problem) in limit_problems(&limits) {
            let fix = if part == LimitPart::Range {
                ": swap them"
            } else {
                ""
            };
            cx.error(lit_span, format!("{at}: joint `{name}`: {problem}{fix}"));
        }
        out.push(limits);
    }
    out
}

/// Link names as frames, coordinates and fixed joints; a coordinate may not have a
/// parameter's name.
fn register_names(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &mut Names,
    desc: &Description,
    b: &Built,
    lit_span: Span,
) {
    let file = written(raw);
    for (name, ji) in &b.coords {
        let p = desc.joints[*ji].pos;
        if names.params.contains_key(name) {
            cx.error(lit_span, format!("{file}:{}:{}: joint `{name}` has the name of a struct field: rename the field (joint coordinates and parameters share one namespace)", p.row, p.col));
        }
    }
    for (i, l) in desc.links.iter().enumerate() {
        names.frames.entry(l.name.clone()).or_insert(i);
    }
    for (i, (name, _)) in b.coords.iter().enumerate() {
        names.coords.insert(name.clone(), i);
    }
    for j in desc.joints.iter().filter(|j| j.kind == JointType::Fixed) {
        names.fixed_joints.push(j.name.clone());
    }
}

/// The file's links with their masses, or the `urdf_mass` expressions that replace them.
fn links(cx: &mut Ctxt, raw: &RawRobot, names: &Names, desc: &Description) -> Vec<Link> {
    let mut links: Vec<Link> = desc
        .links
        .iter()
        .map(|l| {
            let (m, c) = l
                .inertial
                .as_ref()
                .map_or((0.0, [0.0; 3]), |i| (i.mass, i.xyz));
            Link {
                name: l.name.clone(),
                mass: Expr::Num(m),
                com: Expr::vec3(c),
            }
        })
        .collect();
    let link_names: Vec<&str> = desc.links.iter().map(|l| l.name.as_str()).collect();
    for m in &raw.urdf.masses {
        let Some(i) = link_names.iter().position(|l| *l == m.link) else {
            cx.error(
                m.span,
                format!(
                    "`urdf_mass`: the URDF file has no link `{}`{}",
                    m.link,
                    suggestion(&m.link, link_names.iter().copied())
                ),
            );
            continue;
        };
        let Some(e) = expr(cx, &m.mass, names, Scope::Parameters) else {
            continue;
        };
        if let Some(v) = e.as_constant().filter(|v| *v < 0.0) {
            cx.error(
                m.mass.span(),
                format!("the mass of link `{}` is negative ({v})", m.link),
            );
        }
        links[i].mass = e;
    }
    links
}

/// `q_joint − (multiplier · q_source + offset)`, named `<joint>_mimic`, for every mimic joint
/// under `urdf_mimic = constraint`.
fn mimic_rows(desc: &Description, b: &Built) -> Vec<Constraint> {
    let coord_index: BTreeMap<usize, usize> = b
        .coords
        .iter()
        .enumerate()
        .map(|(i, (_, ji))| (*ji, i))
        .collect();
    let mut rows = Vec::new();
    for &(ji, si, k, off) in &b.couplings {
        let name = format!("{}_mimic", desc.joints[ji].name);
        let (Some(&c), Some(&s)) = (coord_index.get(&ji), coord_index.get(&si)) else {
            continue;
        };
        let scaled = Expr::Mul(Box::new(Expr::Num(k)), Box::new(Expr::Coord(s)));
        let target = Expr::Add(Box::new(scaled), Box::new(Expr::Num(off)));
        rows.push(Constraint {
            name,
            expr: Expr::Sub(Box::new(Expr::Coord(c)), Box::new(target)),
            unilateral: false,
            kind: ConstraintKind::Plain,
            friction: None,
        });
    }
    rows
}

/// Appends the constraint rows the URDF file implies (mimic couplings under
/// `urdf_mimic = constraint`) after the declared ones; a name clash is an error.
pub fn append_rows(
    cx: &mut Ctxt,
    raw: &RawRobot,
    constraints: &mut Vec<Constraint>,
    rows: Vec<Constraint>,
) {
    let span = raw
        .urdf
        .path
        .as_ref()
        .map_or_else(Span::call_site, |l| l.span());
    for row in rows {
        if constraints.iter().any(|c| c.name == row.name) {
            cx.error(
                span,
                format!(
                    "the mimic joint's coupling row `{}` has the name of a declared constraint: rename the declared one",
                    row.name
                ),
            );
        }
        constraints.push(row);
    }
}

/// The file as the attribute writes it (what messages name).
fn written(raw: &RawRobot) -> String {
    raw.urdf
        .path
        .as_ref()
        .map(syn::LitStr::value)
        .unwrap_or_default()
}
