//! URDF XML to a plain [`Description`] that keeps the position of everything it read.
//!
//! Only well-formed XML without a DTD is accepted (roxmltree's default `allow_dtd: false`:
//! no entity declarations, hence no entity expansion), with a cap on the number of nodes.
//! Every problem is reported with its `line:col`, and as many as can be found at once.

use super::desc::*;
use crate::ctxt::suggestion;
use roxmltree::{Document, Node, ParsingOptions};
use std::collections::BTreeMap;

/// The most XML nodes read (a 16 MiB file of tiny elements stays below it).
pub const MAX_NODES: u32 = 4_000_000;

struct Reader<'a, 'input> {
    doc: &'a Document<'input>,
    diag: &'a mut Diag,
    /// What was read past, with how many there are.
    ignored: BTreeMap<String, usize>,
}

/// Parses URDF text; `None` when errors were reported into `diag`.
pub fn parse(text: &str, diag: &mut Diag) -> Option<Description> {
    let options = ParsingOptions {
        allow_dtd: false,
        nodes_limit: MAX_NODES,
        ..ParsingOptions::default()
    };
    let doc = match Document::parse_with_options(text, options) {
        Ok(doc) => doc,
        Err(e) => {
            xml_error(text, &e, diag);
            return None;
        }
    };
    let mut r = Reader {
        doc: &doc,
        diag,
        ignored: BTreeMap::new(),
    };
    let before = r.diag.errors.len();
    let mut desc = r.robot();
    desc.ignored = std::mem::take(&mut r.ignored);
    (r.diag.errors.len() == before).then_some(desc)
}

/// A roxmltree error with its position and a hint.
fn xml_error(text: &str, e: &roxmltree::Error, diag: &mut Diag) {
    use roxmltree::Error as E;
    let end = end_pos(text);
    let p = e.pos();
    let message = e.to_string().replace(&format!(" at {p}"), "");
    let (pos, hint) = match e {
        E::DtdDetected => {
            let at = text.find("<!DOCTYPE").map_or(Pos { row: 1, col: 1 }, |i| pos_of(text, i));
            (
                at,
                "a URDF file must not contain a DTD (<!DOCTYPE ...>); entity declarations are not expanded: remove the DTD and write the values out",
            )
        }
        E::UnexpectedEndOfStream | E::UnclosedRootNode => (
            end,
            "the file ends inside an element: close every <tag> with </tag>, or end it with />",
        ),
        E::UnexpectedCloseTag(..) => (
            Pos { row: p.row, col: p.col },
            "the tags are not nested properly: an element is closed by the wrong end tag, or one is left unclosed",
        ),
        E::NodesLimitReached => (
            Pos { row: 1, col: 1 },
            "the file has too many XML nodes for a robot description",
        ),
        E::UnknownEntityReference(..) | E::EntityReferenceLoop(..) => (
            Pos { row: p.row, col: p.col },
            "only the predefined XML entities (&lt; &gt; &amp; &quot; &apos;) and character references are accepted",
        ),
        _ => (Pos { row: p.row, col: p.col }, "the file is not well-formed XML"),
    };
    diag.error(pos, format!("invalid XML: {message}; {hint}"));
}

fn pos_of(text: &str, byte: usize) -> Pos {
    let before = &text[..byte.min(text.len())];
    let row = before.matches('\n').count() as u32 + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    let col = before[line_start..].chars().count() as u32 + 1;
    Pos { row, col }
}

fn end_pos(text: &str) -> Pos {
    pos_of(text, text.len())
}

fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == tag)
}

const JOINT_TYPES: [&str; 6] = [
    "revolute",
    "continuous",
    "prismatic",
    "fixed",
    "floating",
    "planar",
];

impl Reader<'_, '_> {
    fn pos(&self, byte: usize) -> Pos {
        let p = self.doc.text_pos_at(byte);
        Pos {
            row: p.row,
            col: p.col,
        }
    }

    fn node_pos(&self, node: Node) -> Pos {
        self.pos(node.range().start)
    }

    fn robot(&mut self) -> Description {
        let mut desc = Description::default();
        let robot = self.doc.root_element();
        desc.robot = self.node_pos(robot);
        // A namespace declaration alone is not xacro (xacro leaves it on <robot> and its
        // markup in comments); what xacro would still have to expand is.
        if let Some((p, what)) = self.xacro_leftover() {
            self.diag.error(p, format!("this file still contains xacro: {what}; expand it to plain URDF first, e.g. `xacro robot.urdf.xacro > robot.urdf`, and name the expanded file"));
            return desc;
        }
        if robot.tag_name().name() != "robot" {
            let p = self.node_pos(robot);
            let name = robot.tag_name().name().to_string();
            self.diag.error(
                p,
                format!("the root element is <{name}>; a URDF file has one <robot> element"),
            );
            return desc;
        }
        let mut link_seen: BTreeMap<String, Pos> = BTreeMap::new();
        let mut joint_seen: BTreeMap<String, Pos> = BTreeMap::new();
        for node in robot.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "link" => {
                    if let Some(l) = self.link(node) {
                        if let Some(first) = link_seen.get(&l.name) {
                            let msg = format!(
                                "link `{}` is defined twice (first at line {}, column {}); link names must be unique",
                                l.name, first.row, first.col
                            );
                            self.diag.error(l.pos, msg);
                        } else {
                            link_seen.insert(l.name.clone(), l.pos);
                            desc.links.push(l);
                        }
                    }
                }
                "joint" => {
                    if let Some(j) = self.joint(node) {
                        if let Some(first) = joint_seen.get(&j.name) {
                            let msg = format!(
                                "joint `{}` is defined twice (first at line {}, column {}); joint names must be unique",
                                j.name, first.row, first.col
                            );
                            self.diag.error(j.pos, msg);
                        } else {
                            joint_seen.insert(j.name.clone(), j.pos);
                            desc.joints.push(j);
                        }
                    }
                }
                other => self.ignore(other, "robot"),
            }
        }
        if desc.links.is_empty() && self.diag.errors.is_empty() {
            let p = self.node_pos(robot);
            self.diag.error(p, "the <robot> has no <link>: a URDF robot needs at least a base link and a moving joint");
        }
        desc
    }

    /// The first piece of xacro markup left in the document (comments aside): an element or
    /// attribute in the xacro namespace, or a `${...}` / `$(...)` substitution in a value.
    fn xacro_leftover(&self) -> Option<(Pos, String)> {
        let is_xacro = |ns: Option<&str>| ns.is_some_and(|n| n.contains("xacro"));
        for node in self.doc.descendants().filter(Node::is_element) {
            if is_xacro(node.tag_name().namespace()) {
                let name = node.tag_name().name();
                return Some((self.node_pos(node), format!("the element <xacro:{name}>")));
            }
            for a in node.attributes() {
                let tag = node.tag_name().name();
                if is_xacro(a.namespace()) {
                    let p = self.pos(a.range().start);
                    return Some((p, format!("the attribute `xacro:{}` of <{tag}>", a.name())));
                }
                if let Some(i) = a.value().find("${").or_else(|| a.value().find("$(")) {
                    let p = self.pos(a.range_value().start);
                    let sub: String = a.value()[i..].chars().take(40).collect();
                    let what = format!("the substitution `{sub}` in <{tag} {}=\"...\">", a.name());
                    return Some((p, what));
                }
            }
        }
        None
    }

    /// Counts an element `<tag>` in `<parent>` as read past.
    fn ignore(&mut self, tag: &str, parent: &str) {
        *self
            .ignored
            .entry(format!("<{tag}> in <{parent}>"))
            .or_insert(0) += 1;
    }

    /// Counts the element children of `node` that are not in `read` as read past.
    fn ignore_others(&mut self, node: Node, read: &[&str]) {
        let parent = node.tag_name().name();
        for c in node.children().filter(Node::is_element) {
            let tag = c.tag_name().name();
            if !read.contains(&tag) {
                self.ignore(tag, parent);
            }
        }
    }

    /// A required attribute, reported at its element when missing.
    fn required<'n>(
        &mut self,
        node: Node<'n, '_>,
        attribute: &str,
        example: &str,
    ) -> Option<&'n str> {
        let v = node.attribute(attribute);
        if v.is_none() {
            let p = self.node_pos(node);
            let tag = node.tag_name().name().to_string();
            self.diag.error(
                p,
                format!("<{tag}> is missing the required attribute `{attribute}`: write {example}"),
            );
        }
        v
    }

    fn name(&mut self, node: Node, what: &str) -> Option<String> {
        let example = format!("<{what} name=\"...\">");
        let name = self.required(node, "name", &example)?;
        if name.trim().is_empty() {
            let p = self.node_pos(node);
            self.diag.error(p, format!("<{what}> has an empty name"));
            return None;
        }
        Some(name.to_string())
    }

    /// The position of an attribute's value (or of its element).
    fn value_pos(&self, node: Node, attribute: &str) -> Pos {
        match node.attribute_node(attribute) {
            Some(a) => self.pos(a.range_value().start),
            None => self.node_pos(node),
        }
    }

    /// `part` (a slice of the attribute's value) as a finite number.
    fn number_text(&mut self, node: Node, attribute: &str, part: &str) -> Option<f64> {
        let t = part.trim();
        match t.parse::<f64>() {
            Ok(v) if v.is_finite() => Some(v),
            _ => {
                let whole = node.attribute(attribute).unwrap_or(part);
                let mut p = self.value_pos(node, attribute);
                // Point at the offending number when the value is stored verbatim.
                let raw = node
                    .attribute_node(attribute)
                    .map(|a| a.range_value().len());
                let offset = (t.as_ptr() as usize).wrapping_sub(whole.as_ptr() as usize);
                if raw == Some(whole.len())
                    && offset <= whole.len()
                    && !whole[..offset].contains('\n')
                {
                    p.col += whole[..offset].chars().count() as u32;
                }
                let tag = node.tag_name().name().to_string();
                let comma = t.replacen(',', ".", 1);
                let hint = if t.contains("${") || t.contains("$(") {
                    "; this is a xacro expression: expand the file with xacro first".to_string()
                } else if t.contains(',') && comma.parse::<f64>().is_ok_and(f64::is_finite) {
                    format!("; write a decimal point, `{comma}`")
                } else {
                    String::new()
                };
                self.diag.error(
                    p,
                    format!("<{tag} {attribute}=\"{whole}\">: `{t}` is not a finite number{hint}"),
                );
                None
            }
        }
    }

    /// An optional numeric attribute.
    fn number(&mut self, node: Node, attribute: &str) -> Option<Option<f64>> {
        match node.attribute(attribute) {
            None => Some(None),
            Some(text) => self.number_text(node, attribute, text).map(Some),
        }
    }

    /// An optional attribute of three numbers separated by spaces.
    fn vector(&mut self, node: Node, attribute: &str) -> Option<Option<[f64; 3]>> {
        let Some(text) = node.attribute(attribute) else {
            return Some(None);
        };
        let parts: Vec<&str> = text.split_whitespace().collect();
        if parts.len() != 3 {
            let p = self.value_pos(node, attribute);
            let tag = node.tag_name().name().to_string();
            self.diag.error(
                p,
                format!("<{tag} {attribute}=\"{text}\">: expected three numbers separated by spaces, e.g. {attribute}=\"0 0 1\""),
            );
            return None;
        }
        let a = self.number_text(node, attribute, parts[0]);
        let b = self.number_text(node, attribute, parts[1]);
        let c = self.number_text(node, attribute, parts[2]);
        Some(Some([a?, b?, c?]))
    }

    /// `<origin xyz rpy>` (both default to zeros).
    fn origin(&mut self, parent: Node) -> Option<([f64; 3], [f64; 3])> {
        let Some(o) = child(parent, "origin") else {
            return Some(([0.0; 3], [0.0; 3]));
        };
        let xyz = self.vector(o, "xyz");
        let rpy = self.vector(o, "rpy");
        Some((xyz?.unwrap_or([0.0; 3]), rpy?.unwrap_or([0.0; 3])))
    }

    fn link(&mut self, node: Node) -> Option<Link> {
        self.ignore_others(node, &["inertial"]);
        let name = self.name(node, "link");
        let pos = self.node_pos(node);
        let inertial = match child(node, "inertial") {
            None => Some(None),
            Some(i) => self.inertial(i).map(Some),
        };
        Some(Link {
            name: name?,
            pos,
            inertial: inertial?,
        })
    }

    fn inertial(&mut self, node: Node) -> Option<Inertial> {
        self.ignore_others(node, &["origin", "mass"]);
        let origin = self.origin(node);
        let mass = match child(node, "mass") {
            None => {
                let p = self.node_pos(node);
                self.diag.error(
                    p,
                    "<inertial> has no <mass>: add <mass value=\"...\"/> (kilograms), or remove <inertial> for a massless link",
                );
                None
            }
            Some(m) => {
                let text = self.required(m, "value", "<mass value=\"1.5\"/>");
                let v = text.and_then(|t| self.number_text(m, "value", t));
                if let Some(v) = v.filter(|v| *v < 0.0) {
                    let p = self.value_pos(m, "value");
                    self.diag.error(
                        p,
                        format!("the mass is negative ({v}); masses are in kilograms, ≥ 0"),
                    );
                    None
                } else {
                    v
                }
            }
        };
        let (xyz, rpy) = origin?;
        Some(Inertial {
            mass: mass?,
            xyz,
            rpy,
        })
    }

    fn link_ref(&mut self, joint: Node, tag: &str, name: &str) -> Option<Named> {
        let Some(node) = child(joint, tag) else {
            let p = self.node_pos(joint);
            self.diag.error(
                p,
                format!("joint `{name}` has no <{tag}>: add <{tag} link=\"...\"/>"),
            );
            return None;
        };
        let link = self.required(node, "link", &format!("<{tag} link=\"...\"/>"))?;
        Some(Named {
            name: link.to_string(),
            pos: self.node_pos(node),
        })
    }

    fn joint(&mut self, node: Node) -> Option<Joint> {
        self.ignore_others(
            node,
            &["parent", "child", "origin", "axis", "mimic", "limit"],
        );
        let pos = self.node_pos(node);
        let name = self.name(node, "joint")?;
        let kind = match self.required(
            node,
            "type",
            "type=\"revolute\" (or continuous, prismatic, fixed)",
        ) {
            None => None,
            Some("revolute") => Some(JointType::Revolute),
            Some("continuous") => Some(JointType::Continuous),
            Some("prismatic") => Some(JointType::Prismatic),
            Some("fixed") => Some(JointType::Fixed),
            Some("floating") => Some(JointType::Floating),
            Some("planar") => {
                let p = self.value_pos(node, "type");
                let instead = "a planar joint can be modelled as two prismatic joints and a revolute joint in a chain, through massless links";
                self.diag.error(p, format!("joint `{name}`: `planar` joints are not supported yet (revolute, continuous, prismatic, fixed and floating are); {instead}"));
                None
            }
            Some(t) => {
                let p = self.value_pos(node, "type");
                let hint = suggestion(t, JOINT_TYPES);
                self.diag.error(p, format!("joint `{name}`: unknown joint type `{t}`: expected revolute, continuous, prismatic, fixed or floating{hint}"));
                None
            }
        };
        let parent = self.link_ref(node, "parent", &name);
        let child_link = self.link_ref(node, "child", &name);
        let origin = self.origin(node);
        let axis = match child(node, "axis") {
            None => Some([1.0, 0.0, 0.0]),
            Some(a) => match self.required(a, "xyz", "<axis xyz=\"0 0 1\"/>") {
                None => None,
                Some(_) => self
                    .vector(a, "xyz")
                    .flatten()
                    .and_then(|v| self.unit(a, v, &name, kind)),
            },
        };
        let mimic = match child(node, "mimic") {
            None => Some(None),
            Some(m) => self.mimic(m, kind),
        };
        let limit = match child(node, "limit") {
            None => Some(None),
            Some(l) => self.limit(l).map(Some),
        };
        let (xyz, rpy) = origin?;
        Some(Joint {
            name,
            pos,
            kind: kind?,
            parent: parent?,
            child: child_link?,
            xyz,
            rpy,
            axis: axis?,
            mimic: mimic?,
            limit: limit?,
        })
    }

    /// `<limit>`: its numbers as written.
    fn limit(&mut self, node: Node) -> Option<Limit> {
        let lower = self.number(node, "lower");
        let upper = self.number(node, "upper");
        let effort = self.number(node, "effort");
        let velocity = self.number(node, "velocity");
        Some(Limit {
            pos: self.node_pos(node),
            lower: lower?,
            upper: upper?,
            effort: effort?,
            velocity: velocity?,
        })
    }

    /// The normalised axis; a zero axis is an error for a moving joint.
    fn unit(
        &mut self,
        node: Node,
        v: [f64; 3],
        joint: &str,
        kind: Option<JointType>,
    ) -> Option<[f64; 3]> {
        let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if matches!(kind, Some(JointType::Fixed | JointType::Floating)) {
            return Some([1.0, 0.0, 0.0]);
        }
        if !(norm.is_finite() && norm > 1e-12) {
            let p = self.value_pos(node, "xyz");
            self.diag.error(
                p,
                format!("joint `{joint}` has a zero axis: give its direction, e.g. <axis xyz=\"0 0 1\"/>"),
            );
            return None;
        }
        Some(v.map(|x| x / norm))
    }

    /// `<mimic>`; on a fixed joint, which does not move, it is ignored (as urdfdom and
    /// Pinocchio do).
    fn mimic(&mut self, node: Node, kind: Option<JointType>) -> Option<Option<Mimic>> {
        if matches!(kind, Some(JointType::Fixed | JointType::Floating)) {
            self.ignore("mimic", "fixed joint");
            return Some(None);
        }
        let pos = self.node_pos(node);
        let source = self.required(node, "joint", "<mimic joint=\"...\"/>");
        let multiplier = self.number(node, "multiplier");
        let offset = self.number(node, "offset");
        Some(Some(Mimic {
            joint: source?.to_string(),
            pos,
            multiplier: multiplier?.unwrap_or(1.0),
            offset: offset?.unwrap_or(0.0),
        }))
    }
}
