//! Parsing of `#[statics(...)]` attributes into a raw description that keeps every span.
//!
//! Grammar (each attribute holds a comma-separated list of items):
//!
//! ```text
//! gravity = [gx, gy, gz]
//! link(NAME, mass = e, com = [x, y, z])
//! joint(NAME, revolute | prismatic | fixed, parent = LINK, child = LINK,
//!       axis = x | y | z | -x | -y | -z | [ax, ay, az], xyz = [x, y, z], rpy = [r, p, y])
//! frame(NAME, link = LINK, xyz = [x, y, z], rpy = [r, p, y])
//! wrench(FRAME, ...)
//! constraint(NAME = e, ...)
//! urdf = "robot.urdf", urdf_mass(LINK = e, ...), urdf_mimic = substitute | constraint
//! ```
//!
//! Nothing is resolved here; names are checked in `check`.

use crate::ctxt::{did_you_mean, suggestion, Ctxt};
use crate::uexpr::{self, UExpr};
use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{Expr, Ident, Token};

/// Three expressions, e.g. a position, with the span of the brackets.
#[derive(Clone, Debug)]
pub struct Vec3 {
    pub items: [UExpr; 3],
    pub span: Span,
}

/// A joint axis as written.
#[derive(Clone, Debug)]
pub enum AxisSpec {
    /// `x`, `-y`, ...: a unit axis and its sign.
    Named(usize, f64, Span),
    /// `[ax, ay, az]`.
    Vector(Vec3),
}

#[derive(Clone, Debug)]
pub struct RawLink {
    pub name: Ident,
    pub mass: Option<UExpr>,
    pub com: Option<Vec3>,
}

#[derive(Clone, Debug)]
pub struct RawJoint {
    pub name: Ident,
    pub kind: Option<Ident>,
    pub parent: Option<Ident>,
    pub child: Option<Ident>,
    pub axis: Option<AxisSpec>,
    pub xyz: Option<Vec3>,
    pub rpy: Option<Vec3>,
}

#[derive(Clone, Debug)]
pub struct RawFrame {
    pub name: Ident,
    pub link: Option<Ident>,
    pub xyz: Option<Vec3>,
    pub rpy: Option<Vec3>,
}

/// A struct field used as a parameter.
#[derive(Clone, Debug)]
pub struct RawParam {
    pub name: Ident,
}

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
    /// Contacts, loop closures, distances and couplings, in declaration order.
    pub constraint_kinds: Vec<crate::constraint_attr::RawKind>,
    /// `urdf = "..."`, `urdf_mass(...)`, `urdf_mimic = ...`: the robot read from a URDF file.
    pub urdf: crate::urdf::RawUrdf,
}

/// One argument inside `item(...)`.
pub(crate) enum Arg {
    /// A bare name: `base`, `revolute`.
    Flag(Ident),
    /// `key = value`.
    KeyValue(Ident, Expr),
    /// Any other expression.
    Positional(Expr),
}

impl Parse for Arg {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        use syn::ext::IdentExt;
        if input.peek(Ident::peek_any) {
            // A bare name may be a Rust keyword (`loop`, `type`): names are not expressions.
            let fork = input.fork();
            fork.call(Ident::parse_any)?;
            if fork.is_empty() || fork.peek(Token![,]) {
                return Ok(Arg::Flag(input.call(Ident::parse_any)?));
            }
        }
        if input.peek(Ident::peek_any) && input.peek2(Token![=]) && !input.peek2(Token![==]) {
            let key: Ident = input.call(Ident::parse_any)?;
            input.parse::<Token![=]>()?;
            let value: Expr = input.parse()?;
            return Ok(Arg::KeyValue(key, value));
        }
        let e: Expr = input.parse()?;
        if let Expr::Path(p) = &e {
            if let Some(id) = p.path.get_ident() {
                return Ok(Arg::Flag(id.clone()));
            }
        }
        Ok(Arg::Positional(e))
    }
}

/// One item of a `#[statics(...)]` list.
struct Item {
    key: Ident,
    value: Option<Expr>,
    args: Option<Vec<Arg>>,
}

impl Parse for Item {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let key: Ident = input.call(syn::ext::IdentExt::parse_any)?;
        if input.peek(Token![=]) {
            input.parse::<Token![=]>()?;
            let value: Expr = input.parse()?;
            return Ok(Item {
                key,
                value: Some(value),
                args: None,
            });
        }
        if input.peek(syn::token::Paren) {
            let content;
            syn::parenthesized!(content in input);
            let args = Punctuated::<Arg, Token![,]>::parse_terminated(&content)?;
            return Ok(Item {
                key,
                value: None,
                args: Some(args.into_iter().collect()),
            });
        }
        Ok(Item {
            key,
            value: None,
            args: None,
        })
    }
}

const ITEMS: [&str; 14] = [
    "crate",
    "urdf",
    "urdf_mass",
    "urdf_mimic",
    "gravity",
    "link",
    "joint",
    "frame",
    "wrench",
    "constraint",
    "contact",
    "closure",
    "distance",
    "coupling",
];

/// Reads the struct's fields and every `#[statics(...)]` attribute.
pub fn parse_input(cx: &mut Ctxt, input: &syn::DeriveInput) -> RawRobot {
    let mut raw = RawRobot::default();
    parse_fields(cx, input, &mut raw);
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
                for item in items {
                    parse_item(cx, item, &mut raw);
                }
            }
            Err(e) => cx.syn_error(e),
        }
    }
    raw
}

fn parse_fields(cx: &mut Ctxt, input: &syn::DeriveInput, raw: &mut RawRobot) {
    // Either `f64` fields, or one scalar type parameter `T` that every field has.
    let params = &input.generics.params;
    let mut generics_ok = true;
    match params.iter().collect::<Vec<_>>().as_slice() {
        [] => {}
        [syn::GenericParam::Type(t)] if t.bounds.is_empty() && t.default.is_none() => {
            raw.scalar = Some(t.ident.clone());
        }
        [syn::GenericParam::Type(t)] if t.default.is_none() => {
            generics_ok = false;
            let (name, ty) = (&input.ident, &t.ident);
            cx.error_spanned(
                &t.bounds,
                format!("remove the bounds on `{ty}`: write `struct {name}<{ty}>`; the derive adds `{ty}: Real` itself"),
            );
        }
        _ => {
            generics_ok = false;
            cx.error_spanned(
            params,
            "a robot struct has either `f64` fields, or one scalar type parameter that all its fields share (`struct Arm<T> { l1: T }`), with no bounds: the derive adds `T: Real`",
            )
        }
    }
    if let Some(w) = &input.generics.where_clause {
        cx.error_spanned(
            w,
            "a robot struct takes no `where` clause: the derive adds `T: Real` itself",
        );
    }
    let fields = match &input.data {
        syn::Data::Struct(s) => &s.fields,
        syn::Data::Enum(e) => {
            cx.error(e.enum_token.span, "`ConstrainedStatics` is derived on a struct whose named `f64` fields are the robot's parameters, not on an enum");
            return;
        }
        syn::Data::Union(u) => {
            cx.error(
                u.union_token.span,
                "`ConstrainedStatics` is derived on a struct, not on a union",
            );
            return;
        }
    };
    match fields {
        syn::Fields::Named(named) => {
            for f in &named.named {
                let Some(name) = f.ident.clone() else { continue };
                let ok = match &raw.scalar {
                    Some(t) => matches!(&f.ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident(t)),
                    None => is_f64(&f.ty),
                };
                if !ok && generics_ok {
                    let message = match &raw.scalar {
                        Some(t) => format!("parameter `{name}` must be of the scalar type `{t}` (every field of a robot struct is a parameter)"),
                        None => format!("parameter `{name}` must be an `f64` (every field of a robot struct is a parameter): write `{name}: f64`, or make the struct generic over its scalar, `struct {}<T> {{ {name}: T, .. }}`", input.ident),
                    };
                    cx.error_spanned(&f.ty, message);
                }
                raw.params.push(RawParam { name });
            }
        }
        syn::Fields::Unit => {}
        syn::Fields::Unnamed(u) => cx.error_spanned(
            u,
            "parameters must be named fields (`struct Arm { l1: f64 }`), so expressions can refer to them",
        ),
    }
}

fn is_f64(ty: &syn::Type) -> bool {
    matches!(ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident("f64"))
}

fn parse_item(cx: &mut Ctxt, item: Item, raw: &mut RawRobot) {
    let key = item.key.to_string();
    match (key.as_str(), item.value, item.args) {
        ("gravity", Some(v), None) => {
            if raw.gravity.is_some() {
                cx.error(item.key.span(), "gravity is given twice");
            }
            raw.gravity = vec3(cx, &v);
        }
        ("link", None, Some(args)) => parse_link(cx, &item.key, args, raw),
        ("joint", None, Some(args)) => parse_joint(cx, &item.key, args, raw),
        ("frame", None, Some(args)) => parse_frame(cx, &item.key, args, raw),
        ("wrench", None, Some(args)) => {
            for a in args {
                match a {
                    Arg::Flag(f) => raw.wrenches.push(f),
                    other => cx.error(arg_span(&other), "expected a frame name: `wrench(ee)`"),
                }
            }
        }
        ("constraint", None, Some(args)) => {
            for a in args {
                match a {
                    Arg::KeyValue(name, e) => {
                        if let Some(expr) = uexpr::parse(cx, &e) {
                            raw.constraint_kinds.push(crate::constraint_attr::RawKind::Plain { name, expr });
                        }
                    }
                    other => cx.error(
                        arg_span(&other),
                        "expected `name = expression`, e.g. `constraint(wall = ee.x - x0)`",
                    ),
                }
            }
        }
        ("contact" | "closure" | "distance" | "coupling", None, Some(args)) => {
            crate::constraint_attr::parse(cx, &item.key, args, raw)
        }
        ("crate", Some(v), None) => match &v {
            Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) => match s.parse::<syn::Path>() {
                Ok(path) => raw.krate = Some(path),
                Err(_) => cx.error_spanned(s, "expected the path of the renamed `constrained-statics` crate, e.g. `crate = \"my_statics\"`"),
            },
            other => cx.error_spanned(other, "`crate` takes the path of the renamed `constrained-statics` dependency as a string: `crate = \"my_statics\"`"),
        },
        ("urdf" | "urdf_mass" | "urdf_mimic", value, args) => {
            crate::urdf::parse_item(cx, &item.key, value, args, &mut raw.urdf)
        }
        ("gravity", _, _) => cx.error(item.key.span(), "write gravity as `gravity = [gx, gy, gz]`"),
        ("link" | "joint" | "frame" | "wrench" | "constraint" | "contact" | "closure"
        | "distance" | "coupling", _, _) => cx.error(
            item.key.span(),
            format!("`{key}` takes its settings in parentheses: `{key}(...)`"),
        ),
        (_, value, args) => {
            cx.error(
                item.key.span(),
                format!(
                    "unknown item `{key}`: expected one of gravity, link, joint, frame, wrench, constraint, contact, closure, distance, coupling, urdf, urdf_mass, urdf_mimic, crate{}",
                    suggestion(&key, ITEMS)
                ),
            );
            // Read it as the item it is likely meant to be, so that what it declares exists
            // and the typo is the only error.
            if let Some(meant) = did_you_mean(&key, ITEMS).filter(|m| *m != "crate") {
                let key = Ident::new(meant, item.key.span());
                parse_item(cx, Item { key, value, args }, raw);
            }
        }
    }
}

pub(crate) fn arg_span(a: &Arg) -> Span {
    match a {
        Arg::Flag(i) => i.span(),
        Arg::KeyValue(k, _) => k.span(),
        Arg::Positional(e) => e.span(),
    }
}

/// Splits `item(NAME, ...)` into its name and the remaining arguments.
pub(crate) fn leading_name(
    cx: &mut Ctxt,
    item: &Ident,
    args: Vec<Arg>,
    example: &str,
) -> Option<(Ident, Vec<Arg>)> {
    let mut it = args.into_iter();
    match it.next() {
        Some(Arg::Flag(name)) => Some((name, it.collect())),
        Some(other) => {
            cx.error(
                arg_span(&other),
                format!("the first setting of `{item}` is its name: `{example}`"),
            );
            None
        }
        None => {
            cx.error(item.span(), format!("`{item}` needs a name: `{example}`"));
            None
        }
    }
}

pub(crate) fn unknown_key(cx: &mut Ctxt, item: &str, key: &Ident, allowed: &[&str]) {
    let k = key.to_string();
    cx.error(
        key.span(),
        format!(
            "unknown setting `{k}` for `{item}`: expected one of {}{}",
            allowed.join(", "),
            suggestion(&k, allowed.iter().copied())
        ),
    );
}

/// `arg`, or for a `key = value` whose key is not in `allowed` the error and, when the key is a
/// likely typo of an allowed one, the argument under that key (so the item is read as meant and
/// does not also report the setting as missing).
pub(crate) fn known_key(cx: &mut Ctxt, item: &str, arg: Arg, allowed: &[&str]) -> Option<Arg> {
    match arg {
        Arg::KeyValue(k, v) if !allowed.iter().any(|a| k == a) => {
            unknown_key(cx, item, &k, allowed);
            let meant = did_you_mean(&k.to_string(), allowed.iter().copied())?;
            Some(Arg::KeyValue(Ident::new(meant, k.span()), v))
        }
        arg => Some(arg),
    }
}

pub(crate) fn set_once<T>(cx: &mut Ctxt, slot: &mut Option<T>, value: Option<T>, key: &Ident) {
    if slot.is_some() {
        cx.error(key.span(), format!("`{key}` is given twice"));
    }
    if value.is_some() {
        *slot = value;
    }
}

fn parse_link(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>, raw: &mut RawRobot) {
    const KEYS: [&str; 2] = ["mass", "com"];
    let Some((name, rest)) = leading_name(
        cx,
        item,
        args,
        "link(upper_arm, mass = m1, com = [l1 / 2.0, 0.0, 0.0])",
    ) else {
        return;
    };
    let mut link = RawLink {
        name,
        mass: None,
        com: None,
    };
    for a in rest {
        let Some(a) = known_key(cx, "link", a, &KEYS) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "mass" => {
                let e = uexpr::parse(cx, &v);
                set_once(cx, &mut link.mass, e, &k);
            }
            Arg::KeyValue(k, v) if k == "com" => {
                let e = vec3(cx, &v);
                set_once(cx, &mut link.com, e, &k);
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "link", &k, &KEYS),
            Arg::Positional(e) => {
                cx.error_spanned(&e, "expected `mass = ...` or `com = [x, y, z]`")
            }
        }
    }
    raw.links.push(link);
}

fn parse_joint(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>, raw: &mut RawRobot) {
    const KEYS: [&str; 5] = ["parent", "child", "axis", "xyz", "rpy"];
    let example = "joint(q1, revolute, parent = base, child = upper_arm, axis = z)";
    let Some((name, rest)) = leading_name(cx, item, args, example) else {
        return;
    };
    let mut joint = RawJoint {
        name,
        kind: None,
        parent: None,
        child: None,
        axis: None,
        xyz: None,
        rpy: None,
    };
    for a in rest {
        let Some(a) = known_key(cx, "joint", a, &KEYS) else {
            continue;
        };
        match a {
            Arg::Flag(k) if joint.kind.is_none() => joint.kind = Some(k),
            Arg::KeyValue(k, v) if k == "parent" || k == "child" => {
                let id = ident_value(cx, &v, "a link name");
                if k == "parent" {
                    set_once(cx, &mut joint.parent, id, &k);
                } else {
                    set_once(cx, &mut joint.child, id, &k);
                }
            }
            Arg::KeyValue(k, v) if k == "axis" => {
                let ax = axis(cx, &v);
                set_once(cx, &mut joint.axis, ax, &k);
            }
            Arg::KeyValue(k, v) if k == "xyz" || k == "rpy" => {
                let e = vec3(cx, &v);
                if k == "xyz" {
                    set_once(cx, &mut joint.xyz, e, &k);
                } else {
                    set_once(cx, &mut joint.rpy, e, &k);
                }
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "joint", &k, &KEYS),
            Arg::Positional(e) => {
                cx.error_spanned(&e, format!("unexpected value; a joint reads `{example}`"))
            }
        }
    }
    raw.joints.push(joint);
}

fn parse_frame(cx: &mut Ctxt, item: &Ident, args: Vec<Arg>, raw: &mut RawRobot) {
    const KEYS: [&str; 3] = ["link", "xyz", "rpy"];
    let Some((name, rest)) = leading_name(
        cx,
        item,
        args,
        "frame(tool, link = forearm, xyz = [l2, 0.0, 0.0])",
    ) else {
        return;
    };
    let mut frame = RawFrame {
        name,
        link: None,
        xyz: None,
        rpy: None,
    };
    for a in rest {
        let Some(a) = known_key(cx, "frame", a, &KEYS) else {
            continue;
        };
        match a {
            Arg::KeyValue(k, v) if k == "link" => {
                let id = ident_value(cx, &v, "a link name");
                set_once(cx, &mut frame.link, id, &k);
            }
            Arg::KeyValue(k, v) if k == "xyz" || k == "rpy" => {
                let e = vec3(cx, &v);
                if k == "xyz" {
                    set_once(cx, &mut frame.xyz, e, &k);
                } else {
                    set_once(cx, &mut frame.rpy, e, &k);
                }
            }
            Arg::KeyValue(k, _) | Arg::Flag(k) => unknown_key(cx, "frame", &k, &KEYS),
            Arg::Positional(e) => {
                cx.error_spanned(&e, "expected `link = ...`, `xyz = [...]` or `rpy = [...]`")
            }
        }
    }
    raw.frames.push(frame);
}

pub(crate) fn ident_value(cx: &mut Ctxt, v: &Expr, what: &str) -> Option<Ident> {
    if let Expr::Path(p) = v {
        if let Some(id) = p.path.get_ident() {
            return Some(id.clone());
        }
    }
    cx.error_spanned(v, format!("expected {what}"));
    None
}

/// `[a, b, c]`.
pub fn vec3(cx: &mut Ctxt, v: &Expr) -> Option<Vec3> {
    let Expr::Array(arr) = v else {
        cx.error_spanned(v, "expected three values in brackets: `[x, y, z]`");
        return None;
    };
    if arr.elems.len() != 3 {
        cx.error_spanned(
            arr,
            format!(
                "expected three values `[x, y, z]`, found {}",
                arr.elems.len()
            ),
        );
        return None;
    }
    let parsed: Vec<Option<UExpr>> = arr.elems.iter().map(|e| uexpr::parse(cx, e)).collect();
    let mut it = parsed.into_iter();
    let (a, b, c) = (it.next()??, it.next()??, it.next()??);
    Some(Vec3 {
        items: [a, b, c],
        span: arr.span(),
    })
}

fn axis(cx: &mut Ctxt, v: &Expr) -> Option<AxisSpec> {
    let named = |e: &Expr| -> Option<(usize, Span)> {
        if let Expr::Path(p) = e {
            let id = p.path.get_ident()?;
            let k = ["x", "y", "z"].iter().position(|n| id == n)?;
            return Some((k, id.span()));
        }
        None
    };
    if let Some((k, span)) = named(v) {
        return Some(AxisSpec::Named(k, 1.0, span));
    }
    if let Expr::Unary(u) = v {
        if matches!(u.op, syn::UnOp::Neg(_)) {
            if let Some((k, _)) = named(&u.expr) {
                return Some(AxisSpec::Named(k, -1.0, u.span()));
            }
        }
    }
    if let Expr::Array(_) = v {
        return vec3(cx, v).map(AxisSpec::Vector);
    }
    cx.error_spanned(
        v,
        "expected an axis: `x`, `y`, `z`, `-x`, `-y`, `-z` or `[ax, ay, az]`",
    );
    None
}
