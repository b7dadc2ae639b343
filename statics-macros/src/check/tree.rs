//! The kinematic tree described by `link(...)` and `joint(...)` attributes: joint kinds,
//! parent and child links, axes and origins, and the tree property (one root, no cycle).

use super::resolve::{constant_axis, declare, expr, vec_expr, Names, Scope};
use crate::ctxt::{suggestion, Ctxt};
use crate::model::{Expr, Joint, JointKind, Limits, Link, Motion, Report};
use crate::parse::expr::RawExpr;
use crate::parse::{keys, RawJoint, RawRobot};
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::Ident;

/// The kinematic tree of a robot, from attributes or from a URDF file.
pub struct Tree {
    pub links: Vec<Link>,
    /// Parent-first order.
    pub joints: Vec<Joint>,
    pub root: usize,
    /// Joint coordinate names, in `q` order.
    pub coords: Vec<String>,
    /// The limits of each coordinate, in `q` order.
    pub limits: Vec<Limits>,
    /// What `MODEL_REPORT` says of the tree.
    pub report: Report,
    /// What a robot file says of its base (`Some`: it floats, and how the file says it).
    pub file_base: Option<String>,
}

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
    let kinds = joint_kinds(cx, raw, names);
    // Coordinates keep declaration order.
    let coords: Vec<String> = {
        let mut v: Vec<(usize, String)> =
            names.coords.iter().map(|(k, &i)| (i, k.clone())).collect();
        v.sort();
        v.into_iter().map(|(_, k)| k).collect()
    };
    let limits = coordinate_limits(cx, raw, names, &kinds, coords.len());
    let report = Report {
        source: "attributes".to_string(),
        root_rule: "the first link declared",
        kinds: coords
            .iter()
            .map(|c| {
                let kind = raw.joints.iter().zip(&kinds).find(|(j, _)| j.name == c);
                match kind.and_then(|(_, k)| *k) {
                    Some(JointKind::Prismatic) => "prismatic",
                    _ => "revolute",
                }
            })
            .collect(),
        ..Report::default()
    };
    let mut ends = JointEnds::new(raw);
    // Whether a link name was declared twice or a joint's link is missing or unknown: the tree
    // checks below would then report consequences of that error, not mistakes of their own.
    ends.unresolved = frame_decl.len() < raw.links.len();
    let joints = joints(cx, raw, names, &kinds, &mut ends);
    let root = root(cx, raw, &ends)?;
    let links = links(cx, raw, names);
    if cx.has_errors() {
        // No model is built after an error, but the frames, wrenches and constraints are still
        // checked (against these names), so that their mistakes are reported together with
        // the tree's. The joints are left out: they may not form a tree.
        return Some(Tree {
            links,
            joints: Vec::new(),
            root,
            coords,
            limits,
            report,
            file_base: None,
        });
    }
    Some(Tree {
        links,
        joints: parent_first(&joints, root),
        root,
        coords,
        limits,
        report,
        file_base: None,
    })
}

/// Which setting of a joint's limits a problem is about.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum LimitPart {
    Range,
    Effort,
    Velocity,
}

/// What is wrong with `l`, from any source: a range whose lower end is above its upper end, a
/// negative effort or velocity (they bound magnitudes).
pub fn limit_problems(l: &Limits) -> Vec<(LimitPart, String)> {
    let mut out = Vec::new();
    if l.lower > l.upper {
        let (lower, upper) = (l.lower, l.upper);
        out.push((
            LimitPart::Range,
            format!("the lower limit {lower} is above the upper limit {upper}"),
        ));
    }
    for (part, what, v) in [
        (LimitPart::Effort, "effort", l.effort),
        (LimitPart::Velocity, "velocity", l.velocity),
    ] {
        if v < 0.0 {
            out.push((
                part,
                format!("the {what} limit is negative ({v}): it bounds a magnitude"),
            ));
        }
    }
    out
}

/// The `limits`, `effort` and `velocity` of each coordinate (numbers: `JOINT_LIMITS` is a
/// constant); unbounded where absent.
fn coordinate_limits(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &Names,
    kinds: &[Option<JointKind>],
    count: usize,
) -> Vec<Limits> {
    let mut out = vec![Limits::UNBOUNDED; count];
    for (j, kind) in raw.joints.iter().zip(kinds) {
        let first = j
            .limits
            .as_ref()
            .map(|r| r.span)
            .or(j.effort.as_ref().map(RawExpr::span))
            .or(j.velocity.as_ref().map(RawExpr::span));
        if *kind == Some(JointKind::Fixed) {
            if let Some(at) = first {
                cx.error(at, format!("joint `{}` is fixed and has no limits: remove `limits`, `effort` and `velocity`", j.name));
            }
            continue;
        }
        let Some(&c) = names.coords.get(&j.name.to_string()) else {
            continue;
        };
        let number = |cx: &mut Ctxt, e: &RawExpr, what: &str| {
            let v = expr(cx, e, names, Scope::Parameters)?;
            let v = v.as_constant();
            if v.is_none() {
                cx.error_between(e.span(), e.end_span(), format!("the {what} of joint `{}` must be a number (`JOINT_LIMITS` is a constant), e.g. `limits = [-2.9, 2.9], effort = 87.0`", j.name));
            }
            v
        };
        let mut l = Limits::UNBOUNDED;
        if let Some(r) = &j.limits {
            let lower = number(cx, &r.lower, "lower limit");
            let upper = number(cx, &r.upper, "upper limit");
            if let (Some(lower), Some(upper)) = (lower, upper) {
                (l.lower, l.upper) = (lower, upper);
            }
        }
        for (what, e, slot) in [
            ("effort", &j.effort, &mut l.effort),
            ("velocity", &j.velocity, &mut l.velocity),
        ] {
            if let Some(v) = e.as_ref().and_then(|e| number(cx, e, what)) {
                *slot = v;
            }
        }
        for (part, problem) in limit_problems(&l) {
            let name = &j.name;
            match (part, &j.limits, &j.effort, &j.velocity) {
                (LimitPart::Range, Some(r), _, _) => cx.error(
                    r.span,
                    format!(
                        "joint `{name}`: {problem}: write `limits = [{:?}, {:?}]`",
                        l.upper, l.lower
                    ),
                ),
                (LimitPart::Effort, _, Some(e), _) | (LimitPart::Velocity, _, _, Some(e)) => {
                    cx.error_between(e.span(), e.end_span(), format!("joint `{name}`: {problem}"))
                }
                _ => {}
            }
        }
        out[c] = l;
    }
    out
}

/// Each joint's kind (`None` when wrong, reported); joint names are registered as
/// coordinates (or fixed joints) and may not repeat or take a parameter's name.
fn joint_kinds(cx: &mut Ctxt, raw: &RawRobot, names: &mut Names) -> Vec<Option<JointKind>> {
    let mut expr_decl: BTreeMap<String, Span> = BTreeMap::new();
    for p in &raw.params {
        expr_decl.insert(p.name.to_string(), p.name.span());
    }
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
        let kind = joint_kind(cx, j);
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
    kinds
}

/// `revolute`, `prismatic` or `fixed`, with a hint for the names other tools use.
fn joint_kind(cx: &mut Ctxt, j: &RawJoint) -> Option<JointKind> {
    match &j.kind {
        Some(k) if k == "revolute" => Some(JointKind::Revolute),
        Some(k) if k == "prismatic" => Some(JointKind::Prismatic),
        Some(k) if k == "fixed" => Some(JointKind::Fixed),
        Some(k) => {
            let ks = k.to_string();
            let hint = match ks.as_str() {
                "continuous" | "hinge" => "; write `revolute`: a revolute joint's coordinate is the angle itself, without limits (as a URDF `continuous` joint)".to_string(),
                "slider" | "linear" => "; write `prismatic` for a sliding joint".to_string(),
                "planar" => "; a planar joint can be modelled as two `prismatic` joints and a `revolute` joint in a chain, through massless links".to_string(),
                "floating" | "free" => "; a floating joint can be modelled as a chain of three `prismatic` and three `revolute` joints, through massless links".to_string(),
                _ => suggestion(&ks, keys::JOINT_KINDS),
            };
            cx.error(
                k.span(),
                format!("unknown joint type `{ks}`: expected revolute, prismatic or fixed{hint}"),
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
    }
}

/// Which link is whose child, as far as the joints' links resolve.
struct JointEnds {
    link_names: Vec<String>,
    link_index: BTreeMap<String, usize>,
    /// The parent joint of each link.
    parent_of: Vec<Option<usize>>,
    /// Whether a link is unknown, missing or declared twice (see `attribute_tree`).
    unresolved: bool,
}

impl JointEnds {
    fn new(raw: &RawRobot) -> Self {
        JointEnds {
            link_names: raw.links.iter().map(|l| l.name.to_string()).collect(),
            link_index: raw
                .links
                .iter()
                .enumerate()
                .map(|(i, l)| (l.name.to_string(), i))
                .collect(),
            parent_of: vec![None; raw.links.len()],
            unresolved: false,
        }
    }

    /// The index of the link `role = id` of joint `j`.
    fn link(
        &self,
        cx: &mut Ctxt,
        names: &Names,
        j: &RawJoint,
        id: &Option<Ident>,
        role: &str,
    ) -> Option<usize> {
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
        match self.link_index.get(&id.to_string()) {
            Some(&i) => Some(i),
            None => {
                let s = id.to_string();
                let hint = if names.frames.contains_key(&s) {
                    format!("; `{s}` is a frame, and joints connect links (attach the frame to a link instead)")
                } else {
                    suggestion(&s, self.link_names.iter().map(String::as_str))
                };
                cx.error(
                    id.span(),
                    format!("unknown link `{s}`: declare it with `link({s}, ...)`{hint}"),
                );
                None
            }
        }
    }
}

/// The joints whose links, kind and axis resolved, in declaration order; records each link's
/// parent joint in `ends`.
fn joints(
    cx: &mut Ctxt,
    raw: &RawRobot,
    names: &Names,
    kinds: &[Option<JointKind>],
    ends: &mut JointEnds,
) -> Vec<Joint> {
    let mut joints = Vec::new();
    for (ji, j) in raw.joints.iter().enumerate() {
        let parent = ends.link(cx, names, j, &j.parent, "parent");
        let child = ends.link(cx, names, j, &j.child, "child");
        ends.unresolved |= parent.is_none() || child.is_none();
        if let (Some(p), Some(c)) = (parent, child) {
            let at = j.child.as_ref().map_or(j.name.span(), Ident::span);
            if p == c {
                cx.error(
                    at,
                    format!(
                        "joint `{}` connects link `{}` to itself",
                        j.name, raw.links[c].name
                    ),
                );
            } else if let Some(prev) = ends.parent_of[c] {
                cx.error(
                    at,
                    format!(
                        "link `{}` already has a parent joint (`{}`); a link has one parent (for a closed loop, use a loop-closure constraint)",
                        raw.links[c].name, raw.joints[prev].name
                    ),
                );
            } else {
                ends.parent_of[c] = Some(ji);
            }
        }
        let kind = kinds[ji];
        let axis = joint_axis(cx, j, kind, names);
        let offset = |v: &Option<crate::parse::Vec3>, cx: &mut Ctxt| {
            v.as_ref()
                .map(|v| vec_expr(cx, v, names, Scope::Parameters))
        };
        let xyz = offset(&j.xyz, cx);
        let rpy = offset(&j.rpy, cx);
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
    joints
}

/// The unit axis of a moving joint (`z` stands in for a fixed joint and a wrong kind).
fn joint_axis(
    cx: &mut Ctxt,
    j: &RawJoint,
    kind: Option<JointKind>,
    names: &Names,
) -> Option<[f64; 3]> {
    match (kind, &j.axis) {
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
    }
}

/// One tree: exactly one root, every link reached from it.
fn root(cx: &mut Ctxt, raw: &RawRobot, ends: &JointEnds) -> Option<usize> {
    let parent_of = &ends.parent_of;
    let roots: Vec<usize> = (0..raw.links.len())
        .filter(|&i| parent_of[i].is_none())
        .collect();
    let root = match roots.first() {
        Some(&r) => r,
        None if ends.unresolved => return None,
        None => {
            cx.error(raw.links[0].name.span(), "the joints form a cycle: every link has a parent, so there is no base link; a closed loop is described with a loop-closure constraint");
            return None;
        }
    };
    for &extra in roots[1..].iter().filter(|_| !ends.unresolved) {
        cx.error(
            raw.links[extra].name.span(),
            format!(
                "link `{}` is not connected to the base link `{}`: add a joint with `child = {}` (a robot is one tree)",
                raw.links[extra].name, raw.links[root].name, raw.links[extra].name
            ),
        );
    }
    // Links whose parent chain never reaches the root lie on a cycle.
    let mut reported_cycle = ends.unresolved;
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
                .and_then(|p| ends.link_index.get(&p.to_string()))
            else {
                break;
            };
            l = *p;
        }
    }
    if !reported_cycle && roots.len() == 1 {
        first_link_is_root(cx, raw, ends, root);
    }
    Some(root)
}

/// The first declared link is the base, fixed to the world: a tree whose root is another link
/// is most likely one whose joint has `parent` and `child` swapped, which would silently fix
/// the wrong link to the world.
fn first_link_is_root(cx: &mut Ctxt, raw: &RawRobot, ends: &JointEnds, root: usize) {
    let Some(ji) = ends.parent_of[0] else {
        return;
    };
    let (first, root) = (&raw.links[0].name, &raw.links[root].name);
    let j = &raw.joints[ji];
    let parent = j.parent.as_ref().map_or(String::new(), Ident::to_string);
    let at = j.child.as_ref().map_or(j.name.span(), Ident::span);
    cx.error(
        at,
        format!(
            "joint `{}` makes `{first}` a child of `{parent}`, but `{first}` is declared first, and the first link declared is the base, fixed to the world: a joint's `parent` is the link nearer the base, so swap `parent` and `child` (or, if `{root}` is the base, declare it first)",
            j.name
        ),
    );
}

/// The links with their masses and centres of mass; a negative constant mass is an error.
fn links(cx: &mut Ctxt, raw: &RawRobot, names: &Names) -> Vec<Link> {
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
    links
}

/// Joints parent-first: breadth first from the root, declaration order among siblings.
fn parent_first(joints: &[Joint], root: usize) -> Vec<Joint> {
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
    ordered
}
