//! The front end: the struct and its `#[statics(...)]` attributes read into a [`RawRobot`]
//! that keeps every span. Nothing is resolved here (names are checked in `check`), and this
//! module imports nothing from the later stages.
//!
//! Grammar (each attribute holds a comma-separated list of items):
//!
//! ```text
//! gravity = [gx, gy, gz]
//! base = fixed | floating                                       see `base`
//! form = straight | recursive                                  see `form`
//! link(NAME, mass = e, com = [x, y, z])
//! joint(NAME, revolute | prismatic | fixed, parent = LINK, child = LINK,
//!       axis = x | y | z | -x | -y | -z | [ax, ay, az], xyz = [x, y, z], rpy = [r, p, y])
//! joint(NAME, floating, child = ROOT)                          see `base`
//! frame(NAME, link = LINK, xyz = [x, y, z], rpy = [r, p, y])
//! frames = [FRAME, ...]                                        the frames given functions
//! wrench(FRAME, ...)
//! constraint(NAME = e, ...)
//! contact(...), closure(...), distance(...), coupling(...)     see `constraint`
//! spring(NAME, joint = J | between = [A, B], ...)              see `spring`
//! urdf = "robot.urdf", urdf_mass(LINK = e, ...), urdf_mimic = substitute | constraint
//! mjcf = "robot.xml"
//! crate = "path::to::constrained_statics"
//! ```
//!
//! One module per part: [`args`] (shared argument shapes), [`keys`] (the grammar's words),
//! [`fields`] (the struct), [`tree`] (links, joints, frames, wrenches), [`constraint`],
//! [`spring`], [`urdf`], [`mjcf`], [`base`] (fixed or floating), [`form`] (straight-line code or loops), and [`expr`] (the expression
//! language of every value).

pub mod args;
pub mod base;
pub mod constraint;
pub mod expr;
mod fields;
pub mod form;
pub mod keys;
pub mod mjcf;
pub mod spring;
pub mod tree;
pub mod urdf;

pub use args::Vec3;
pub use fields::RawParam;
pub use tree::{AxisSpec, RawFrame, RawJoint, RawLink};

use crate::ctxt::{did_you_mean, suggestion, Ctxt};
use args::{vec3, Item};
use constraint::RawConstraint;
use syn::punctuated::Punctuated;
use syn::{Expr, Ident, Token};

/// Everything the attributes and the struct say, unresolved.
#[derive(Default)]
pub struct RawRobot {
    /// `crate = "path"`: where the facade crate is, when the user renamed it.
    pub krate: Option<syn::Path>,
    /// The struct's scalar type parameter, if it is generic (`struct Arm<T>`).
    pub scalar: Option<Ident>,
    pub params: Vec<RawParam>,
    pub gravity: Option<Vec3>,
    pub links: Vec<RawLink>,
    pub joints: Vec<RawJoint>,
    pub frames: Vec<RawFrame>,
    pub wrenches: Vec<Ident>,
    /// Constraints, contacts, loop closures, distances and couplings, in declaration order.
    pub constraints: Vec<RawConstraint>,
    /// Joint springs, springs between frames and constant-force springs, in declaration order.
    pub springs: Vec<spring::RawSpring>,
    /// `urdf = "..."`, `urdf_mass(...)`, `urdf_mimic = ...`: the robot read from a URDF file.
    pub urdf: urdf::RawUrdf,
    /// `mjcf = "..."`: the robot read from an MJCF (MuJoCo XML) file.
    pub mjcf: mjcf::RawMjcf,
    /// `base = ...` and `joint(NAME, floating, ...)`: whether the base is free.
    pub base: base::RawBase,
    /// `frames = [a, b, ...]`: the frames that get frame functions (all by default), with the
    /// span of the list.
    pub public_frames: Option<(Vec<Ident>, proc_macro2::Span)>,
    /// `form = straight | recursive` (the derive chooses by size without it).
    pub form: Option<form::RawForm>,
}

/// Reads the struct's fields and every `#[statics(...)]` attribute.
pub fn robot(cx: &mut Ctxt, input: &syn::DeriveInput) -> RawRobot {
    let fields = fields::fields(cx, input);
    let mut raw = RawRobot {
        scalar: fields.scalar,
        params: fields.params,
        ..RawRobot::default()
    };
    // On an enum, a union or a tuple struct every name in the attributes would be unknown:
    // the one error about the item's shape is the one that matters.
    let named =
        matches!(&input.data, syn::Data::Struct(s) if !matches!(s.fields, syn::Fields::Unnamed(_)));
    for attr in input.attrs.iter().filter(|_| named) {
        if !attr.path().is_ident("statics") {
            continue;
        }
        let items = attr.parse_args_with(Punctuated::<Item, Token![,]>::parse_terminated);
        match items {
            Ok(items) => {
                for it in items {
                    item(cx, it, &mut raw);
                }
            }
            Err(e) => cx.syn_error(e),
        }
    }
    raw
}

/// One item, dispatched on its key and shape.
fn item(cx: &mut Ctxt, item: Item, raw: &mut RawRobot) {
    let key = item.key.to_string();
    let list = keys::LIST_ITEMS.contains(&key.as_str());
    match (key.as_str(), item.value, item.args) {
        ("gravity", Some(v), None) => {
            if raw.gravity.is_some() {
                cx.error(item.key.span(), "gravity is given twice");
            }
            raw.gravity = vec3(cx, &v);
        }
        ("link", None, Some(args)) => raw.links.extend(tree::link(cx, &item.key, args)),
        ("joint", None, Some(args)) => {
            if let Some(j) = tree::joint(cx, &item.key, args) {
                if j.kind.as_ref().is_some_and(|k| k == "floating") {
                    raw.base.joints.push(j);
                } else {
                    raw.joints.push(j);
                }
            }
        }
        ("frames", Some(v), None) => public_frames(cx, &item.key, &v, raw),
        ("base", value, args) => {
            let value = value.filter(|_| args.is_none());
            base::item(cx, &item.key, value, &mut raw.base)
        }
        ("form", value, args) => {
            let value = value.filter(|_| args.is_none());
            form::item(cx, &item.key, value, &mut raw.form)
        }
        ("frame", None, Some(args)) => raw.frames.extend(tree::frame(cx, &item.key, args)),
        ("wrench", None, Some(args)) => raw.wrenches.extend(tree::wrenches(cx, args)),
        ("constraint", None, Some(args)) => raw.constraints.extend(constraint::plain(cx, args)),
        (k, None, Some(args)) if keys::CONSTRAINT_ITEMS.contains(&k) => raw
            .constraints
            .extend(constraint::structured(cx, &item.key, args)),
        ("spring", None, Some(args)) => raw.springs.extend(spring::spring(cx, &item.key, args)),
        ("crate", Some(v), None) => krate(cx, &v, raw),
        (k, value, args) if keys::URDF_ITEMS.contains(&k) => {
            urdf::item(cx, &item.key, value, args, &mut raw.urdf)
        }
        (k, value, args) if keys::MJCF_ITEMS.contains(&k) => {
            let value = value.filter(|_| args.is_none());
            mjcf::item(cx, &item.key, value, &mut raw.mjcf)
        }
        ("gravity", _, _) => cx.error(item.key.span(), "write gravity as `gravity = [gx, gy, gz]`"),
        ("frames", _, _) => cx.error(
            item.key.span(),
            "write the frames that get functions as a list: `frames = [tool, flange]`",
        ),
        _ if list => cx.error(
            item.key.span(),
            format!("`{key}` takes its settings in parentheses: `{key}(...)`"),
        ),
        (_, value, args) => {
            cx.error(
                item.key.span(),
                format!(
                    "unknown item `{key}`: expected one of {}{}",
                    keys::ITEMS.join(", "),
                    suggestion(&key, keys::ITEMS)
                ),
            );
            // Read it as the item it is likely meant to be, so that what it declares exists
            // and the typo is the only error.
            if let Some(meant) = did_you_mean(&key, keys::ITEMS).filter(|m| *m != "crate") {
                let key = Ident::new(meant, item.key.span());
                self::item(cx, Item { key, value, args }, raw);
            }
        }
    }
}

/// `frames = [a, b, ...]`: frame and link names.
fn public_frames(cx: &mut Ctxt, key: &Ident, v: &Expr, raw: &mut RawRobot) {
    let example = "`frames = [tool, flange]`: the frames (links or declared frames) whose pose and Jacobian functions are generated";
    let Expr::Array(list) = v else {
        cx.error_spanned(
            v,
            format!("expected a list of frame names in brackets: {example}"),
        );
        return;
    };
    if raw.public_frames.is_some() {
        cx.error(key.span(), "`frames` is given twice");
        return;
    }
    let mut names = Vec::new();
    for e in &list.elems {
        match e {
            Expr::Path(p) if p.path.get_ident().is_some() => {
                names.extend(p.path.get_ident().cloned());
            }
            other => cx.error_spanned(other, format!("expected a frame name: {example}")),
        }
    }
    if names.is_empty() && list.elems.is_empty() {
        cx.error_spanned(
            v,
            format!("`frames = []` leaves no frame with functions; list at least one, {example}"),
        );
    }
    raw.public_frames = Some((names, syn::spanned::Spanned::span(v)));
}

/// `crate = "path"`.
fn krate(cx: &mut Ctxt, v: &Expr, raw: &mut RawRobot) {
    match v {
        Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) => match s.parse::<syn::Path>() {
            Ok(path) => raw.krate = Some(path),
            Err(_) => cx.error_spanned(s, "expected the path of the renamed `constrained-statics` crate, e.g. `crate = \"my_statics\"`"),
        },
        other => cx.error_spanned(other, "`crate` takes the path of the renamed `constrained-statics` dependency as a string: `crate = \"my_statics\"`"),
    }
}
