//! `<worldbody>` and its `<body>` tree: body frames, joints, sites, and each body's mass
//! from `<inertial>` or from its geoms. Bodies are numbered as MuJoCo numbers them
//! (depth-first, document order), and so are joints and sites (body by body).

use super::defaults::{class_of, value};
use super::desc::{Body, Joint, JointType, MassFrom, Pos, Rot, Site, IDENTITY};
use super::mass::{combine, Shape};
use super::orient;
use super::reader::{FromGeom, Reader};
use super::xml::El;
use std::collections::BTreeMap;

/// The orientation attributes, in the order MuJoCo lists them.
const ORIENTATIONS: [&str; 5] = ["quat", "axisangle", "euler", "xyaxes", "zaxis"];

/// Elements that add bodies or geometry in ways not read: refused rather than read past,
/// since the robot would silently lose parts.
const REFUSED: [&str; 6] = [
    "frame",
    "replicate",
    "attach",
    "composite",
    "flexcomp",
    "plugin",
];

/// Bodies nest at most this deep (the reader walks them recursively; a robot has tens).
const MAX_DEPTH: usize = 500;

/// The `<worldbody>` elements, in document order: body 0, named `world`.
pub fn world<'a, 'i>(r: &mut Reader<'a, 'i>, worlds: &[El<'a, 'i>]) {
    let Some(&first) = worlds.first() else {
        return;
    };
    let pos = r.doc.pos(first);
    r.desc.bodies.push(Body {
        name: "world".to_string(),
        pos,
        parent: 0,
        xyz: [0.0; 3],
        rot: IDENTITY,
        mass: 0.0,
        com: [0.0; 3],
        mass_from: MassFrom::Nothing,
        joints: Vec::new(),
    });
    let mut names = BTreeMap::new();
    names.insert("world".to_string(), pos);
    for &el in worlds {
        contents(r, el, (0, 0), 0, &mut names);
    }
}

/// The children of body `index` (class `class` inherited): joints, sites and the mass
/// first, then the child bodies (so that ids follow MuJoCo's order).
fn contents<'a, 'i>(
    r: &mut Reader<'a, 'i>,
    el: El<'a, 'i>,
    (index, depth): (usize, usize),
    class: usize,
    names: &mut BTreeMap<String, Pos>,
) {
    let kids = r.doc.kids(el);
    let mut geoms = Vec::new();
    let mut inertial = None;
    for &kid in &kids {
        match kid.tag() {
            "body" => {}
            "joint" if index == 0 => {
                let p = r.doc.pos(kid);
                r.doc.error(
                    p,
                    "a <joint> directly in <worldbody> would move the world: put it in a <body>",
                );
            }
            "joint" => joint(r, kid, index, class),
            "freejoint" => free(r, kid, index),
            "geom" => geoms.push(kid),
            "site" => site(r, kid, index, class),
            "inertial" => inertial = Some(kid),
            t if REFUSED.contains(&t) => {
                let p = r.doc.pos(kid);
                r.doc.error(p, format!("<{t}> is not supported: write its bodies, joints and geoms out as plain <body> elements"));
            }
            other => {
                let parent = if index == 0 { "worldbody" } else { "body" };
                r.doc.ignore(format!("<{other}> in <{parent}>"));
            }
        }
    }
    if index > 0 {
        mass(r, index, class, inertial, &geoms);
    } else if !geoms.is_empty() {
        for _ in &geoms {
            r.doc.ignore("<geom> in <worldbody>".to_string());
        }
    }
    for &kid in kids.iter().filter(|k| k.tag() == "body") {
        if depth >= MAX_DEPTH {
            let p = r.doc.pos(kid);
            r.doc.error(p, format!("bodies nest more than {MAX_DEPTH} deep: a robot description has far fewer levels"));
            return;
        }
        body(r, kid, (index, depth + 1), class, names);
    }
}

/// One `<body>`.
fn body<'a, 'i>(
    r: &mut Reader<'a, 'i>,
    el: El<'a, 'i>,
    (parent, depth): (usize, usize),
    class: usize,
    names: &mut BTreeMap<String, Pos>,
) {
    let index = r.desc.bodies.len();
    let pos = r.doc.pos(el);
    let name = el
        .attr("name")
        .map_or_else(|| format!("body{index}"), str::to_string);
    if let Some(first) = names.get(&name) {
        let m = format!("body `{name}` is defined twice (first at line {}, column {}): body names must be unique", first.row, first.col);
        r.doc.error(pos, m);
    }
    names.insert(name.clone(), pos);
    let xyz = vec3(r, el, "pos").unwrap_or([0.0; 3]);
    let rot = orientation(r, el, None).unwrap_or(IDENTITY);
    if el
        .attr("gravcomp")
        .is_some_and(|g| g.trim().parse::<f64>() != Ok(0.0))
    {
        // A passive force in MuJoCo (`qfrc_passive`), like joint springs: not in V or g.
        r.doc
            .ignore("body `gravcomp` (MuJoCo's gravity compensation: not in V)".to_string());
    }
    r.desc.bodies.push(Body {
        name,
        pos,
        parent,
        xyz,
        rot,
        mass: 0.0,
        com: [0.0; 3],
        mass_from: MassFrom::Nothing,
        joints: Vec::new(),
    });
    let Some(child_class) = class_of(&mut r.doc, &r.classes, el, "childclass", class) else {
        return;
    };
    contents(r, el, (index, depth), child_class, names);
}

/// A vector attribute written on `el` itself (bodies have no defaults).
fn vec3(r: &mut Reader, el: El, name: &str) -> Option<[f64; 3]> {
    let t = el.attr(name)?;
    r.doc.exactly::<3>(el, name, t, "0 0 1")
}

/// A numeric attribute of `el` or its class, with `N` numbers.
fn get<const N: usize>(
    r: &mut Reader,
    el: El,
    class: usize,
    name: &str,
    example: &str,
) -> Option<Option<[f64; N]>> {
    match value(&r.classes, el, class, name) {
        None => Some(None),
        Some((at, t)) => r.doc.exactly::<N>(at, name, t, example).map(Some),
    }
}

/// The orientation of `el` (its own attributes, then its class chain when `class` is
/// given); `None` after an error.
fn orientation(r: &mut Reader, el: El, class: Option<usize>) -> Option<Rot> {
    let mut levels = vec![el];
    if let Some(c) = class {
        let mut c = Some(c);
        while let Some(i) = c {
            let Some(k) = r.classes.list.get(i) else {
                break;
            };
            levels.extend(k.elems.get(el.tag()).copied());
            c = k.parent;
        }
    }
    for level in levels {
        let given: Vec<&str> = ORIENTATIONS
            .into_iter()
            .filter(|o| level.attr(o).is_some())
            .collect();
        match given.as_slice() {
            [] => continue,
            [one] => return rotation(r, level, one),
            [first, second, ..] => {
                let p = r.doc.value_pos(level, second);
                r.doc.error(
                    p,
                    format!(
                        "<{}> gives its orientation twice, as `{first}` and `{second}`: keep one",
                        level.tag()
                    ),
                );
                return None;
            }
        }
    }
    Some(IDENTITY)
}

/// One orientation attribute as a matrix (angles in the compiler's unit).
fn rotation(r: &mut Reader, el: El, form: &str) -> Option<Rot> {
    let t = el.attr(form).unwrap_or("");
    let unit = if r.compiler.degree {
        std::f64::consts::PI / 180.0
    } else {
        1.0
    };
    let q = match form {
        "quat" => orient::normalised(r.doc.exactly::<4>(el, form, t, "1 0 0 0")?),
        "axisangle" => {
            let [x, y, z, a] = r.doc.exactly::<4>(el, form, t, "0 0 1 90")?;
            orient::axis_angle_quat([x, y, z], a * unit)
        }
        "euler" => {
            let e = r.doc.exactly::<3>(el, form, t, "0 0 90")?;
            Some(orient::euler_quat(e.map(|a| a * unit), r.compiler.eulerseq))
        }
        "xyaxes" => {
            let v = r.doc.exactly::<6>(el, form, t, "1 0 0 0 1 0")?;
            return orient::xyaxes_matrix(v).or_else(|| {
                let p = r.doc.value_pos(el, form);
                r.doc.error(
                    p,
                    format!(
                        "<{} xyaxes=\"{t}\">: the x axis is zero or the y axis is parallel to it",
                        el.tag()
                    ),
                );
                None
            });
        }
        _ => orient::zaxis_quat(r.doc.exactly::<3>(el, form, t, "0 0 1")?),
    };
    match q {
        Some(q) => Some(orient::quat_matrix(q)),
        None => {
            let p = r.doc.value_pos(el, form);
            r.doc.error(
                p,
                format!(
                    "<{} {form}=\"{t}\">: a zero vector gives no orientation",
                    el.tag()
                ),
            );
            None
        }
    }
}

/// `<joint>`: a hinge or slide.
fn joint(r: &mut Reader, el: El, body: usize, class: usize) {
    let Some(class) = class_of(&mut r.doc, &r.classes, el, "class", class) else {
        return;
    };
    let index = r.desc.joints.len();
    let pos = r.doc.pos(el);
    let name = el
        .attr("name")
        .map_or_else(|| format!("joint{index}"), str::to_string);
    let kind = match value(&r.classes, el, class, "type") {
        None | Some((_, "hinge")) => Some(JointType::Hinge),
        Some((_, "slide")) => Some(JointType::Slide),
        Some((_, "free")) => {
            record_free(r, name, pos, body);
            return;
        }
        Some((at, "ball")) => {
            let p = r.doc.value_pos(at, "type");
            let instead = "a ball joint can be written as three hinge joints with axes 1 0 0, 0 1 0 and 0 0 1 in one body";
            r.doc.error(p, format!("joint `{name}`: `ball` joints are not supported (hinge, slide and free are): {instead}"));
            None
        }
        Some((at, t)) => {
            let p = r.doc.value_pos(at, "type");
            let hint = crate::ctxt::suggestion(t, ["hinge", "slide", "ball", "free"]);
            r.doc.error(
                p,
                format!(
                    "joint `{name}`: unknown joint type `{t}`: expected hinge, slide or free{hint}"
                ),
            );
            None
        }
    };
    let anchor = get::<3>(r, el, class, "pos", "0 0 0");
    let axis = get::<3>(r, el, class, "axis", "0 0 1").and_then(|a| unit_axis(r, el, class, a));
    let reference = get::<1>(r, el, class, "ref", "0");
    let stiffness = get::<1>(r, el, class, "stiffness", "0");
    let Some(kind) = kind else { return };
    let unit = if kind == JointType::Hinge && r.compiler.degree {
        std::f64::consts::PI / 180.0
    } else {
        1.0
    };
    let range = limits(r, el, class, &name).map(|o| o.map(|(a, b, p)| (a * unit, b * unit, p)));
    let (Some(anchor), Some(axis), Some(reference), Some(stiffness), Some(range)) =
        (anchor, axis, reference, stiffness, range)
    else {
        return;
    };
    r.desc.joints.push(Joint {
        name,
        pos,
        kind,
        anchor: anchor.unwrap_or([0.0; 3]),
        axis,
        reference: reference.map_or(0.0, |[v]| v * unit),
        range,
        stiffness: stiffness.map_or(0.0, |[v]| v),
    });
    r.desc.bodies[body].joints.push(index);
}

/// The unit axis (default `0 0 1`); a zero axis is an error.
fn unit_axis(r: &mut Reader, el: El, class: usize, a: Option<[f64; 3]>) -> Option<[f64; 3]> {
    let v = a.unwrap_or([0.0, 0.0, 1.0]);
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 1e-14 {
        return Some(v.map(|x| x / n));
    }
    let at = value(&r.classes, el, class, "axis").map_or(el, |(at, _)| at);
    let p = r.doc.value_pos(at, "axis");
    r.doc.error(
        p,
        "the joint axis is zero: give its direction, e.g. axis=\"0 0 1\"",
    );
    None
}

/// `range` when the joint is limited, as MuJoCo 3 decides it: `limited="true"` needs a
/// range, `"false"` drops it, `"auto"` (the default) limits the joint when a range is given
/// and `compiler autolimits` is on (and is an error when it is off).
fn limits(r: &mut Reader, el: El, class: usize, name: &str) -> Option<Option<(f64, f64, Pos)>> {
    let range = get::<2>(r, el, class, "range", "-90 90")?;
    let range_pos =
        value(&r.classes, el, class, "range").map(|(at, _)| r.doc.value_pos(at, "range"));
    let limited = value(&r.classes, el, class, "limited");
    let on = match (limited.map(|l| l.1), range) {
        (Some("false"), _) | (None | Some("auto"), None) => false,
        (Some("true"), Some(_)) => true,
        (Some("true"), None) => {
            let p = r.doc.pos(el);
            r.doc.error(p, format!("joint `{name}` is limited=\"true\" but has no `range`: add range=\"lower upper\""));
            return None;
        }
        (None | Some("auto"), Some(_)) if r.compiler.autolimits => true,
        (None | Some("auto"), Some(_)) => {
            let p = r.doc.pos(el);
            r.doc.error(p, format!("joint `{name}` has a `range` but no `limited`, and <compiler autolimits=\"false\">: write limited=\"true\" (or \"false\")"));
            return None;
        }
        (Some(other), _) => {
            let (at, _) = limited.unwrap_or((el, ""));
            let p = r.doc.value_pos(at, "limited");
            r.doc.error(
                p,
                format!("joint `{name}`: limited=\"{other}\": expected `true`, `false` or `auto`"),
            );
            return None;
        }
    };
    Some(match (on, range) {
        (true, Some([a, b])) => Some((a, b, range_pos.unwrap_or_default())),
        _ => None,
    })
}

/// `<freejoint>`: the body floats, as with `<joint type="free">`.
fn free(r: &mut Reader, el: El, body: usize) {
    let name = el
        .attr("name")
        .map_or_else(|| "free".to_string(), str::to_string);
    let pos = r.doc.pos(el);
    record_free(r, name, pos, body);
}

/// A free joint of `body`: one per file, in a body that is a child of the world.
fn record_free(r: &mut Reader, name: String, pos: Pos, body: usize) {
    if let Some(first) = &r.desc.free {
        let m = format!("free joint `{name}` is a second floating base (`{}` is the first, line {}): a robot has one floating base", first.name, first.pos.row);
        r.doc.error(pos, m);
        return;
    }
    if r.desc.bodies[body].parent != 0 {
        let b = &r.desc.bodies[body].name;
        r.doc.error(pos, format!("free joint `{name}`: a floating base must be a body directly in <worldbody>, but `{b}` is inside another body; move the joint to the root body (or fix `{b}` to its parent)"));
        return;
    }
    r.desc.free = Some(crate::mjcf::desc::Free { name, pos, body });
}

/// `<site>`: a frame on its body.
fn site(r: &mut Reader, el: El, body: usize, class: usize) {
    let Some(class) = class_of(&mut r.doc, &r.classes, el, "class", class) else {
        return;
    };
    let index = r.desc.sites.len();
    let pos = r.doc.pos(el);
    let name = el
        .attr("name")
        .map_or_else(|| format!("site{index}"), str::to_string);
    let placed = match get::<6>(r, el, class, "fromto", "0 0 0 0 0 1") {
        None => None,
        Some(Some(f)) => site_fromto(r, el, class, f),
        Some(None) => {
            let xyz = get::<3>(r, el, class, "pos", "0 0 0");
            let rot = orientation(r, el, Some(class));
            xyz.zip(rot).map(|(p, r)| (p.unwrap_or([0.0; 3]), r))
        }
    };
    let Some((xyz, rot)) = placed else { return };
    r.desc.sites.push(Site {
        name,
        pos,
        body,
        xyz,
        rot,
    });
}

/// A site placed by `fromto`, as MuJoCo places it (`pos` and the orientation are then not
/// read): at the middle, its z axis along `from − to`.
fn site_fromto(r: &mut Reader, el: El, class: usize, f: [f64; 6]) -> Option<([f64; 3], Rot)> {
    let kind = value(&r.classes, el, class, "type").map_or("sphere", |(_, t)| t);
    let at = value(&r.classes, el, class, "fromto").map_or(el, |(at, _)| at);
    let p = r.doc.value_pos(at, "fromto");
    if !["capsule", "cylinder", "box", "ellipsoid"].contains(&kind) {
        r.doc.error(p, format!("a `{kind}` site cannot be placed by `fromto`: give it type=\"capsule\" (or cylinder, box, ellipsoid), or use `pos`"));
        return None;
    }
    let z = [f[0] - f[3], f[1] - f[4], f[2] - f[5]];
    let Some(q) = orient::zaxis_quat(z) else {
        r.doc.error(p, "the site's `fromto` has zero length");
        return None;
    };
    let mid = [0, 1, 2].map(|k| (f[k] + f[k + 3]) / 2.0);
    Some((mid, orient::quat_matrix(q)))
}

/// The body's mass and centre of mass: `<inertial>` or the geoms, per `inertiafromgeom`;
/// then `boundmass`.
fn mass(r: &mut Reader, body: usize, class: usize, inertial: Option<El>, geoms: &[El]) {
    let use_geoms = match r.compiler.from_geom {
        FromGeom::Always => true,
        FromGeom::Never => false,
        FromGeom::Auto => inertial.is_none(),
    };
    let found = match (use_geoms, inertial) {
        (true, _) => from_geoms(r, body, class, geoms, inertial.is_some()),
        (false, Some(i)) => explicit(r, i),
        (false, None) => Some((0.0, [0.0; 3], MassFrom::Nothing)),
    };
    let Some((m, c, from)) = found else { return };
    let b = &mut r.desc.bodies[body];
    b.mass = m.max(r.compiler.boundmass);
    // MuJoCo leaves the inertial frame of a body that gets no mass at the body's `pos`
    // (read in the body's own frame): it matters only when `boundmass` gives it a mass.
    b.com = if from == MassFrom::Nothing { b.xyz } else { c };
    b.mass_from = from;
}

/// `<inertial mass pos>` (both required, as MuJoCo requires them).
fn explicit(r: &mut Reader, el: El) -> Option<(f64, [f64; 3], MassFrom)> {
    let need = |name: &str, example: &str, r: &mut Reader| match el.attr(name) {
        Some(_) => Some(()),
        None => {
            let p = r.doc.pos(el);
            r.doc.error(p, format!("<inertial> is missing the required attribute `{name}`: write {name}=\"{example}\""));
            None
        }
    };
    need("mass", "1", r)?;
    need("pos", "0 0 0", r)?;
    let [m] = r.doc.exactly::<1>(el, "mass", el.attr("mass")?, "1")?;
    let c = r.doc.exactly::<3>(el, "pos", el.attr("pos")?, "0 0 0")?;
    if m < 0.0 {
        let p = r.doc.value_pos(el, "mass");
        r.doc.error(
            p,
            format!("the mass is negative ({m}); masses are in kilograms, ≥ 0"),
        );
        return None;
    }
    Some((m, c, MassFrom::Inertial))
}

/// The mass and centre of the geoms in the inertia groups.
fn from_geoms(
    r: &mut Reader,
    body: usize,
    class: usize,
    geoms: &[El],
    has_inertial: bool,
) -> Option<(f64, [f64; 3], MassFrom)> {
    let mut parts = Vec::new();
    let mut ok = true;
    let why = if has_inertial {
        "`compiler inertiafromgeom=\"true\"` takes its mass from its geoms".to_string()
    } else {
        format!(
            "body `{}` has no <inertial>, so its mass comes from its geoms",
            r.desc.bodies[body].name
        )
    };
    for &g in geoms {
        match geom(r, g, class, &why) {
            Some(Some(part)) => parts.push(part),
            Some(None) => {}
            None => ok = false,
        }
    }
    if !ok {
        return None;
    }
    let n = parts.len();
    let (m, c) = combine(&parts);
    Some((
        m,
        c,
        if n == 0 {
            MassFrom::Nothing
        } else {
            MassFrom::Geoms(n)
        },
    ))
}

/// One geom's `(mass, centre)`; `Some(None)` for a geom outside the inertia groups. `why`
/// says why its mass is needed (for a shape without a volume).
fn geom(r: &mut Reader, el: El, class: usize, why: &str) -> Option<Option<(f64, [f64; 3])>> {
    let class = class_of(&mut r.doc, &r.classes, el, "class", class)?;
    let group = get::<1>(r, el, class, "group", "0")?.map_or(0.0, |[g]| g) as i64;
    if group < r.compiler.groups.0 || group > r.compiler.groups.1 {
        return Some(None);
    }
    let (type_at, type_name) = value(&r.classes, el, class, "type").unwrap_or((el, "sphere"));
    let Some(shape) = Shape::of(type_name) else {
        let p = r.doc.value_pos(type_at, "type");
        let m = format!("{why}, and the volume of a `{type_name}` geom is not computed here: add <inertial pos=\"...\" mass=\"...\"/> to the body (or give the geom a `group` outside `compiler inertiagrouprange`)");
        r.doc.error(p, m);
        return None;
    };
    let fromto = get::<6>(r, el, class, "fromto", "0 0 0 0 0 1")?;
    if fromto.is_some() && shape == Shape::Sphere {
        let at = value(&r.classes, el, class, "fromto").map_or(el, |(at, _)| at);
        let p = r.doc.value_pos(at, "fromto");
        r.doc.error(p, "a sphere geom cannot be placed by `fromto` (MuJoCo refuses it): use `pos`, or a capsule");
        return None;
    }
    let size_at = value(&r.classes, el, class, "size");
    let size = match size_at {
        Some((at, t)) => r.doc.numbers(at, "size", t)?,
        None => Vec::new(),
    };
    let need = shape.sizes(fromto.is_some());
    if size.len() < need {
        let p = size_at.map_or_else(|| r.doc.pos(el), |(at, _)| r.doc.value_pos(at, "size"));
        r.doc.error(p, format!("a `{type_name}` geom needs {need} `size` numbers here, found {}: its mass is computed from them", size.len()));
        return None;
    }
    let s = [0, 1, 2].map(|i| size.get(i).copied().unwrap_or(0.0));
    let (centre, half) = match fromto {
        Some(f) => {
            let d = [f[3] - f[0], f[4] - f[1], f[5] - f[2]];
            let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let mid = [0, 1, 2].map(|k| (f[k] + f[k + 3]) / 2.0);
            (mid, Some(len / 2.0))
        }
        None => (
            get::<3>(r, el, class, "pos", "0 0 0")?.unwrap_or([0.0; 3]),
            None,
        ),
    };
    let volume = shape.volume(s, half);
    let mass = match get::<1>(r, el, class, "mass", "1")? {
        Some([m]) => m,
        None => get::<1>(r, el, class, "density", "1000")?.map_or(1000.0, |[d]| d) * volume,
    };
    if mass < 0.0 {
        let p = r.doc.pos(el);
        r.doc
            .error(p, format!("the geom's mass is negative ({mass})"));
        return None;
    }
    Some(Some((mass, centre)))
}
