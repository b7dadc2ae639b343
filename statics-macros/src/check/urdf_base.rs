//! A URDF file's `floating` joint: the usual way to say that the robot's root link (the trunk)
//! is free. The joint's parent is the world: a root link without mass and without other
//! children. Both are taken out of the description, and the joint's child becomes the root,
//! the floating base (whose pose is then an argument; the joint's `<origin>` does not matter).

use crate::urdf::desc::{Description, Diag, JointType};
use std::borrow::Cow;

/// The description without its floating joint and world link, and how the file said it
/// (`None`: no floating joint, the description as it is). `None` overall after an error.
pub fn strip_floating<'a>(
    desc: &'a Description,
    diag: &mut Diag,
) -> Option<(Cow<'a, Description>, Option<String>)> {
    let floating: Vec<usize> = (0..desc.joints.len())
        .filter(|&j| desc.joints[j].kind == JointType::Floating)
        .collect();
    let Some(&ji) = floating.first() else {
        return Some((Cow::Borrowed(desc), None));
    };
    let j = &desc.joints[ji];
    let before = diag.errors.len();
    for &extra in &floating[1..] {
        let e = &desc.joints[extra];
        diag.error(e.pos, format!("joint `{}` is a second floating joint (the first is `{}`, line {}): a robot has one floating base; make one of them fixed", e.name, j.name, j.pos.row));
    }
    let world = &j.parent.name;
    if let Some(p) = desc.joints.iter().find(|o| o.child.name == *world) {
        diag.error(j.pos, format!("floating joint `{}` must be at the root: its parent `{world}` is the child of joint `{}` (line {}), not the root link; a floating joint joins the root link (the world) to the base, so make `{}` fixed (or revolute, …)", j.name, p.name, p.pos.row, j.name));
        return None;
    }
    if let Some(l) = desc.links.iter().find(|l| l.name == *world) {
        if l.inertial.as_ref().is_some_and(|i| i.mass != 0.0) {
            diag.error(l.pos, format!("link `{world}` is the world above floating joint `{}`, but it has mass: it would be fixed to the world while the robot floats; move its <inertial> to `{}`", j.name, j.child.name));
        }
    }
    for o in desc
        .joints
        .iter()
        .filter(|o| o.parent.name == *world && o.name != j.name)
    {
        diag.error(o.pos, format!("joint `{}` hangs from `{world}`, the world above floating joint `{}`: attach it to the base `{}` (or to another link of the robot)", o.name, j.name, j.child.name));
    }
    if diag.errors.len() > before {
        return None;
    }
    let mut stripped = desc.clone();
    stripped.joints.remove(ji);
    stripped.links.retain(|l| l.name != *world);
    let how = format!("the file's floating joint `{}`", j.name);
    Some((Cow::Owned(stripped), Some(how)))
}
