//! Whether the root link is fixed to the world or floating: `base = floating`, or the
//! attributes' `joint(NAME, floating, child = ROOT)`. (A URDF file's `floating` joint and an
//! MJCF `<freejoint>` are read by their formats' checks, which report here what they found.)

use crate::ctxt::Ctxt;
use crate::model::Floating;
use crate::parse::{RawJoint, RawRobot};
use proc_macro2::Span;

/// What a robot file says of its base: `Some(how)` when it makes the root link float.
pub type FileBase = Option<String>;

/// The base of the robot: the attributes' items, and what a file said (`file`).
pub fn base(cx: &mut Ctxt, raw: &RawRobot, file: FileBase) -> Option<Floating> {
    let b = &raw.base;
    for j in &b.joints {
        floating_joint(cx, raw, j);
    }
    if let Some(extra) = b.joints.get(1) {
        cx.error(
            extra.name.span(),
            format!(
                "a robot has one floating base, and `{}` is already its floating joint; remove one",
                b.joints[0].name
            ),
        );
    }
    if let (Some(fixed), true) = (b.fixed, b.is_floating() || file.is_some()) {
        let why = match (&file, b.joints.first()) {
            (Some(how), _) => how.clone(),
            (None, Some(j)) => format!("joint `{}` is floating", j.name),
            (None, None) => "`base = floating` is given too".to_string(),
        };
        cx.error(
            fixed,
            format!("`base = fixed`, but {why}: remove `base = fixed` (or make the base fixed in the description)"),
        );
    }
    if let Some(j) = b.joints.first() {
        return Some(Floating {
            said_by: format!("joint `{}` (floating)", j.name),
        });
    }
    match (file, b.floating) {
        (Some(how), _) => Some(Floating { said_by: how }),
        (None, Some(_)) => Some(Floating {
            said_by: "`base = floating`".to_string(),
        }),
        (None, None) => None,
    }
}

/// `joint(NAME, floating, child = ROOT)`: no parent (the world is), the root link as its child,
/// nothing else (the base pose is an argument, so there is no axis, origin or limit).
fn floating_joint(cx: &mut Ctxt, raw: &RawRobot, j: &RawJoint) {
    let root = raw.links.first().map(|l| l.name.to_string());
    if raw.urdf.is_used() || raw.mjcf.path.is_some() {
        cx.error(
            j.name.span(),
            format!("`joint({}, floating, ...)` cannot be combined with a robot file: write `base = floating` to make the file's root link float", j.name),
        );
        return;
    }
    if let Some(p) = &j.parent {
        cx.error(
            p.span(),
            format!(
                "a floating joint joins the base to the world, so it has no parent link: remove `parent = {p}`{}",
                root.as_ref()
                    .map(|r| format!(" (its child is the base, `{r}`)"))
                    .unwrap_or_default()
            ),
        );
    }
    match (&j.child, &root) {
        (None, Some(r)) => cx.error(
            j.name.span(),
            format!(
                "floating joint `{}` needs its child, the base: `joint({}, floating, child = {r})`",
                j.name, j.name
            ),
        ),
        (Some(c), Some(r)) if c != r => {
            let declared = raw.links.iter().any(|l| l.name == *c);
            let fix = if declared {
                format!("declare `{c}` first if it is the base")
            } else {
                format!("`{c}` is not a declared link")
            };
            cx.error(
                c.span(),
                format!("a floating joint must be at the root: its child is the base, the first link declared, `{r}`; {fix}"),
            );
        }
        _ => {}
    }
    let extras: [(&str, Option<Span>); 6] = [
        ("axis", j.axis.as_ref().map(|a| a.span())),
        ("xyz", j.xyz.as_ref().map(|v| v.span)),
        ("rpy", j.rpy.as_ref().map(|v| v.span)),
        ("limits", j.limits.as_ref().map(|l| l.span)),
        ("effort", j.effort.as_ref().map(|e| e.span())),
        ("velocity", j.velocity.as_ref().map(|e| e.span())),
    ];
    for (key, at) in extras {
        if let Some(at) = at {
            cx.error(
                at,
                format!("a floating joint has no `{key}`: the base pose is an argument of the `floating_*` functions (`base: &Isometry3`); remove `{key}`"),
            );
        }
    }
    if raw.joints.iter().any(|o| o.name == j.name) || raw.params.iter().any(|p| p.name == j.name) {
        cx.error(
            j.name.span(),
            format!(
                "`{}` is already the name of a joint or a field; rename the floating joint",
                j.name
            ),
        );
    }
}
