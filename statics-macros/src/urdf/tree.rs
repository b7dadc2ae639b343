//! The kinematic tree of a URDF file: structural checks (links exist, one parent per link, one
//! root, no cycle, mimic sources), depth-first joint order, coordinates, masses.

use super::xml::{self, Description, Diag, UJoint, UKind};
use super::{load, mass, MimicMode};
use crate::attr::RawRobot;
use crate::check::{Names, Scope, Tree};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Constraint, ConstraintKind, Expr, Joint, JointKind, Link, Motion};
use proc_macro2::Span;
use std::collections::BTreeMap;

/// Reads the URDF file named by `raw.urdf` into a [`Tree`]; registers link names (as frames),
/// coordinates and fixed joints in `names`. Constraint rows the file implies (mimic joints
/// under `urdf_mimic = constraint`) are appended to `rows`.
pub fn tree(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &mut Names,
    span: Span,
    rows: &mut Vec<Constraint>,
) -> Option<Tree> {
    let u = &raw.urdf;
    let Some(lit) = &u.path else {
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
        return None;
    };
    let lit_span = lit.span();
    for l in &raw.links {
        cx.error(l.name.span(), format!("`link({}, ...)` cannot be combined with `urdf = ...`: the URDF file describes every link and joint; attach extra points with `frame(NAME, link = LINK, xyz = [..])`", l.name));
    }
    for j in &raw.joints {
        cx.error(j.name.span(), format!("`joint({}, ...)` cannot be combined with `urdf = ...`: the URDF file describes every link and joint (edit the file to change them)", j.name));
    }
    let path = u.resolved.clone().unwrap_or_else(|| lit.value().into());
    let text = match load::read(&path, &lit.value()) {
        Ok(t) => t,
        Err(e) => {
            cx.error(lit_span, e);
            return None;
        }
    };
    // Positions name the file as the attribute writes it (the span is on that literal), not
    // the resolved absolute path: shorter, and the same on every machine.
    let mut diag = Diag::new(lit.value());
    let desc = xml::parse(&text, &mut diag);
    let built = desc
        .and_then(|d| Builder::new(d, &mut diag).build(u.mimic.map(|m| m.0).unwrap_or_default()));
    for e in &diag.errors {
        cx.error(lit_span, e);
    }
    let built = built?;
    finish(cx, raw, names, built, lit_span, rows)
}

/// The file's tree before it meets the attributes.
struct Built {
    desc: Description,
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

struct Builder<'a> {
    desc: Description,
    diag: &'a mut Diag,
}

impl<'a> Builder<'a> {
    fn new(desc: Description, diag: &'a mut Diag) -> Self {
        Builder { desc, diag }
    }

    fn build(self, mode: MimicMode) -> Option<Built> {
        let Builder { desc, diag } = self;
        let before = diag.errors.len();
        let link_index: BTreeMap<&str, usize> = desc
            .links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.as_str(), i))
            .collect();
        let link_names: Vec<&str> = desc.links.iter().map(|l| l.name.as_str()).collect();
        let n = desc.links.len();
        let mut parent_of: Vec<Option<usize>> = vec![None; n];
        let mut ends = Vec::new();
        for (ji, j) in desc.joints.iter().enumerate() {
            let find = |diag: &mut Diag, r: &xml::Named, role: &str| match link_index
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
        if diag.errors.len() > before {
            return None;
        }
        let roots: Vec<usize> = (0..n).filter(|&l| parent_of[l].is_none()).collect();
        let Some(&root) = roots.first() else {
            let j = &desc.joints[parent_of[0].unwrap_or(0)];
            diag.error(j.pos, "the joints form a cycle: every link is the child of a joint, so there is no root link; a URDF robot is a tree");
            return None;
        };
        for &extra in &roots[1..] {
            let (r, e) = (&desc.links[root], &desc.links[extra]);
            diag.error(e.pos, format!("the file has two root links, `{}` (line {}) and `{}`: neither is the child of a joint; connect `{}` to the robot with a joint (a robot is one tree)", r.name, r.pos.row, e.name, e.name));
        }
        // Depth-first from the root, children in document order.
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
        if roots.len() == 1 {
            if let Some(l) = (0..n).find(|&l| !reached[l]) {
                let j = &desc.joints[parent_of[l].unwrap_or(0)];
                diag.error(j.pos, format!("joint `{}` closes a cycle of links (link `{}` is not reached from the root link `{}`): a URDF robot is a tree", j.name, desc.links[l].name, desc.links[root].name));
            }
        }
        if diag.errors.len() > before {
            return None;
        }
        let (motion, coords, couplings) = motions(&desc, &order, mode, diag)?;
        Some(Built {
            desc,
            root,
            order,
            motion,
            coords,
            couplings,
            ends,
        })
    }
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
    let is_coord =
        |j: &UJoint| j.kind != UKind::Fixed && (j.mimic.is_none() || mode == MimicMode::Constraint);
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
        if j.kind == UKind::Fixed {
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
            if s.kind == UKind::Fixed {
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
    b: Built,
    lit_span: Span,
    rows: &mut Vec<Constraint>,
) -> Option<Tree> {
    let file = raw
        .urdf
        .path
        .as_ref()
        .map(syn::LitStr::value)
        .unwrap_or_default();
    let desc = &b.desc;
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
    for j in desc.joints.iter().filter(|j| j.kind == UKind::Fixed) {
        names.fixed_joints.push(j.name.clone());
    }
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
        let Some(e) = crate::check::expr(cx, &m.mass, names, Scope::Parameters) else {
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
    let joints: Vec<Joint> = b
        .order
        .iter()
        .map(|&ji| {
            let j = &desc.joints[ji];
            Joint {
                name: j.name.clone(),
                kind: match j.kind {
                    UKind::Revolute | UKind::Continuous => JointKind::Revolute,
                    UKind::Prismatic => JointKind::Prismatic,
                    UKind::Fixed => JointKind::Fixed,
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
    mass::merge_fixed(&mut links, &joints, b.root);
    let coord_index: BTreeMap<usize, usize> = b
        .coords
        .iter()
        .enumerate()
        .map(|(i, (_, ji))| (*ji, i))
        .collect();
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
        });
    }
    if cx.has_errors() {
        return None;
    }
    Some(Tree {
        links,
        joints,
        root: b.root,
        coords: b.coords.into_iter().map(|(n, _)| n).collect(),
    })
}
