//! A small URDF reader built on roxmltree, independent of the derive macro's parser.
//!
//! Read: `<robot name>`, its direct `<link>` children (`<inertial>` with `<origin>` and
//! `<mass>`; a link without `<inertial>` is massless) and `<joint>` children (`type`,
//! `<parent>`, `<child>`, `<origin>`, `<axis>`, `<limit>`, `<mimic>`). Everything else
//! (visuals, collisions, inertia tensors, transmissions, gazebo tags) is ignored.

use nalgebra::{Isometry3, Vector3};
use roxmltree::{Document, Node};

use crate::model::{pose_xyz_rpy, JointType, RefJoint, RefRobot};

impl RefRobot {
    /// Parses URDF text into a validated robot (gravity [`crate::DEFAULT_GRAVITY`]).
    ///
    /// The root link is the link that is no joint's child. Coordinates are the non-fixed,
    /// non-mimic joints in depth-first order from the root, children in document order.
    ///
    /// # Errors
    /// Malformed XML, missing or malformed attributes (`file:line:col`-style positions
    /// are given as `line:col`), unsupported joint types (`floating`, `planar`), and
    /// every structural error of [`crate::RefRobotBuilder::build`].
    pub fn from_urdf(text: &str) -> Result<RefRobot, String> {
        let doc = Document::parse(text).map_err(|e| format!("invalid XML: {e}"))?;
        let robot = doc.root_element();
        if robot.tag_name().name() != "robot" {
            return Err(at(&doc, robot, "the root element must be <robot>"));
        }
        let mut builder = RefRobot::builder(robot.attribute("name").unwrap_or(""));
        for node in robot.children().filter(Node::is_element) {
            match node.tag_name().name() {
                "link" => {
                    let name = required(&doc, node, "name")?;
                    let (mass, com) = match child(node, "inertial") {
                        Some(inertial) => parse_inertial(&doc, inertial)?,
                        None => (0.0, [0.0; 3]),
                    };
                    builder = builder.link(name, mass, com);
                }
                "joint" => builder = builder.joint(parse_joint(&doc, node)?),
                _ => {}
            }
        }
        builder.build()
    }
}

/// `(mass, com)` of an `<inertial>` element. Its `<origin rpy>` is parsed (and checked)
/// but does not move the centre of mass.
fn parse_inertial(doc: &Document, inertial: Node) -> Result<(f64, [f64; 3]), String> {
    let origin = parse_origin(doc, child(inertial, "origin"))?;
    let mass_node =
        child(inertial, "mass").ok_or_else(|| at(doc, inertial, "<inertial> without <mass>"))?;
    let mass = number(doc, mass_node, required(doc, mass_node, "value")?)?;
    let com = origin.translation.vector;
    Ok((mass, [com.x, com.y, com.z]))
}

/// One `<joint>` element.
fn parse_joint(doc: &Document, node: Node) -> Result<RefJoint, String> {
    let name = required(doc, node, "name")?;
    let joint_type = match required(doc, node, "type")? {
        "revolute" => JointType::Revolute,
        "continuous" => JointType::Continuous,
        "prismatic" => JointType::Prismatic,
        "fixed" => JointType::Fixed,
        other => {
            return Err(at(
                doc,
                node,
                &format!("joint `{name}`: unsupported type `{other}`"),
            ))
        }
    };
    let link_of = |tag: &str| -> Result<&str, String> {
        let element = child(node, tag)
            .ok_or_else(|| at(doc, node, &format!("joint `{name}` without <{tag}>")))?;
        required(doc, element, "link")
    };
    let parent = link_of("parent")?;
    let child_link = link_of("child")?;
    let origin = parse_origin(doc, child(node, "origin"))?;
    let axis = match child(node, "axis") {
        Some(axis) => vector(doc, axis, required(doc, axis, "xyz")?)?,
        None => [1.0, 0.0, 0.0],
    };
    let axis = Vector3::from(axis);
    if joint_type != JointType::Fixed && axis.norm() <= 1e-12 {
        return Err(at(doc, node, &format!("joint `{name}` has a zero axis")));
    }
    let mut joint = RefJoint::new(name, joint_type, parent, child_link, origin, axis);
    if let Some(limit) = child(node, "limit") {
        let lower = optional_number(doc, limit, "lower")?.unwrap_or(0.0);
        let upper = optional_number(doc, limit, "upper")?.unwrap_or(0.0);
        if joint_type != JointType::Continuous {
            joint = joint.with_limits(lower, upper);
        }
    }
    // A fixed joint does not move: urdfdom and Pinocchio ignore a <mimic> on it.
    if let Some(mimic) = child(node, "mimic").filter(|_| joint_type != JointType::Fixed) {
        let source = required(doc, mimic, "joint")?;
        let multiplier = optional_number(doc, mimic, "multiplier")?.unwrap_or(1.0);
        let offset = optional_number(doc, mimic, "offset")?.unwrap_or(0.0);
        joint = joint.with_mimic(source, multiplier, offset);
    }
    Ok(joint)
}

/// An optional `<origin xyz rpy>` (both attributes default to zeros).
fn parse_origin(doc: &Document, origin: Option<Node>) -> Result<Isometry3<f64>, String> {
    let Some(origin) = origin else {
        return Ok(Isometry3::identity());
    };
    let xyz = match origin.attribute("xyz") {
        Some(text) => vector(doc, origin, text)?,
        None => [0.0; 3],
    };
    let rpy = match origin.attribute("rpy") {
        Some(text) => vector(doc, origin, text)?,
        None => [0.0; 3],
    };
    Ok(pose_xyz_rpy(xyz, rpy))
}

/// The first child element with the given tag.
fn child<'a, 'input>(node: Node<'a, 'input>, tag: &str) -> Option<Node<'a, 'input>> {
    node.children()
        .find(|c| c.is_element() && c.tag_name().name() == tag)
}

/// A required attribute.
fn required<'a>(doc: &Document, node: Node<'a, '_>, attribute: &str) -> Result<&'a str, String> {
    node.attribute(attribute).ok_or_else(|| {
        at(
            doc,
            node,
            &format!(
                "<{}> without attribute `{attribute}`",
                node.tag_name().name()
            ),
        )
    })
}

/// An optional numeric attribute.
fn optional_number(doc: &Document, node: Node, attribute: &str) -> Result<Option<f64>, String> {
    node.attribute(attribute)
        .map(|text| number(doc, node, text))
        .transpose()
}

/// A finite number.
fn number(doc: &Document, node: Node, text: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(value) if value.is_finite() => Ok(value),
        _ => Err(at(doc, node, &format!("`{text}` is not a finite number"))),
    }
}

/// Three whitespace-separated finite numbers.
fn vector(doc: &Document, node: Node, text: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = text.split_whitespace().collect();
    if parts.len() != 3 {
        return Err(at(doc, node, &format!("`{text}` is not three numbers")));
    }
    Ok([
        number(doc, node, parts[0])?,
        number(doc, node, parts[1])?,
        number(doc, node, parts[2])?,
    ])
}

/// `line:col: message` for a node.
fn at(doc: &Document, node: Node, message: &str) -> String {
    let pos = doc.text_pos_at(node.range().start);
    format!("{}:{}: {message}", pos.row, pos.col)
}
