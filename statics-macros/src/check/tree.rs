//! The kinematic tree described by `link(...)` and `joint(...)` attributes: joint kinds,
//! parent and child links, axes and origins, and the tree property (one root, no cycle).

use super::resolve::{constant_axis, declare, expr, vec_expr, Names, Scope};
use super::Tree;
use crate::parse::{keys, RawRobot};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Expr, Joint, JointKind, Link, Motion};
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::Ident;

/// Checks the attribute-described tree; registers link and joint names in `names`.
pub fn attribute_tree(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &mut Names,
    span: Span,
) -> Option<Tree> {
    if raw.links.is_empty() {
        if cx.has_errors() {
            // Most likely the links were written wrongly, and that is reported already.
            return None;
        }
        cx.error(span, "a robot needs links and joints: add `#[statics(link(base), link(arm, mass = m), joint(q1, revolute, parent = base, child = arm, axis = z))]`");
        return None;
    }
    let mut frame_decl: BTreeMap<String, Span> = BTreeMap::new();
    for (i, l) in raw.links.iter().enumerate() {
        declare(cx, &mut frame_decl, &l.name, "link");
        names.frames.entry(l.name.to_string()).or_insert(i);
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
        } else if raw.params.iter().any(|p| p.name == j.name) {
            cx.error(
                j.name.span(),
                format!("joint `{}` has the name of the struct field `{}`: a joint's name is its coordinate, and coordinates and parameters share one namespace; rename the joint or the field", j.name, j.name),
            );
        } else {
            cx.error(
                j.name.span(),
                format!("duplicate joint name `{}`: a joint's name is its coordinate, so joint names must be unique; rename one of them", j.name),
            );
        }
        let kind = match &j.kind {
            Some(k) if k == "revolute" => Some(JointKind::Revolute),
            Some(k) if k == "prismatic" => Some(JointKind::Prismatic),
            Some(k) if k == "fixed" => Some(JointKind::Fixed),
            Some(k) => {
                let ks = k.to_string();
                let hint = match ks.as_str() {
                    "continuous" | "hinge" => "; write `revolute`: a revolute joint's coordinate is the angle itself, without limits (as a URDF `continuous` joint)".to_string(),
                    "slider" | "linear" => "; write `prismatic` for a sliding joint".to_string(),
                    "floating" | "planar" => "; a floating or planar base can be modelled as a chain of prismatic and revolute joints".to_string(),
                    _ => suggestion(&ks, keys::JOINT_KINDS),
                };
                cx.error(
                    k.span(),
                    format!(
                        "unknown joint type `{ks}`: expected revolute, prismatic or fixed{hint}"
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
        } else if !names.coords.contains_key(&j.name.to_string()) {
            // A joint whose type is wrong (reported above) still names a coordinate, so that
            // constraints using it add no "unknown name" errors.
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
    // Whether a link name was declared twice or a joint's link is missing or unknown: the tree
    // checks below would then report consequences of that error, not mistakes of their own.
    let mut unresolved = frame_decl.len() < raw.links.len();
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
        unresolved |= parent.is_none() || child.is_none();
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
                cx.error(ax.span(), "a fixed joint has no axis; remove `axis`");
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
            (Some(_), Some(ax)) => constant_axis(cx, ax, names),
        };
        let xyz = j
            .xyz
            .as_ref()
            .map(|v| vec_expr(cx, v, names, Scope::Parameters));
        let rpy = j
            .rpy
            .as_ref()
            .map(|v| vec_expr(cx, v, names, Scope::Parameters));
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
        None if unresolved => return None,
        None => {
            cx.error(raw.links[0].name.span(), "the joints form a cycle: every link has a parent, so there is no base link; a closed loop is described with a loop-closure constraint");
            return None;
        }
    };
    for &extra in roots[1..].iter().filter(|_| !unresolved) {
        cx.error(
            raw.links[extra].name.span(),
            format!(
                "link `{}` is not connected to the base link `{}`: add a joint with `child = {}` (a robot is one tree)",
                raw.links[extra].name, raw.links[root].name, raw.links[extra].name
            ),
        );
    }
    // Links whose parent chain never reaches the root lie on a cycle.
    let mut reported_cycle = unresolved;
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

    let links: Vec<Link> = raw
        .links
        .iter()
        .map(|l| Link {
            name: l.name.to_string(),
            mass: l
                .mass
                .as_ref()
                .and_then(|m| expr(cx, m, names, Scope::Parameters))
                .unwrap_or(Expr::Num(0.0)),
            com: l
                .com
                .as_ref()
                .and_then(|c| vec_expr(cx, c, names, Scope::Parameters))
                .unwrap_or_else(|| Expr::vec3([0.0; 3])),
        })
        .collect();
    for l in &raw.links {
        if let Some(m) = &l.mass {
            if let Some(v) =
                expr(&mut Ctxt::new(), m, names, Scope::Parameters).and_then(|e| e.as_constant())
            {
                if v < 0.0 {
                    cx.error_between(
                        m.span(),
                        m.end_span(),
                        format!("the mass of link `{}` is negative ({v} kg): a mass is at least 0 (a load that lifts the link is a `wrench` at one of its frames)", l.name),
                    );
                }
            }
        }
    }
    if cx.has_errors() {
        // No model is built after an error, but the frames, wrenches and constraints are still
        // checked (against these names), so that their mistakes are reported together with
        // the tree's. The joints are left out: they may not form a tree.
        return Some(Tree {
            links,
            joints: Vec::new(),
            root,
            coords,
        });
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
    Some(Tree {
        links,
        joints: ordered,
        root,
        coords,
    })
}
